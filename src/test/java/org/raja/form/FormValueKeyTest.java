package org.raja.form;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;

import java.util.Objects;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.Vector3D;

/** The value keys and descriptions forms give {@code raja check}, and the defaults a user's form gets. */
class FormValueKeyTest {
    /** A user's form without {@code equals}: it cannot be compared. */
    private static class Slab extends BasicForm {
        final double h;

        Slab(double h) {
            this.h = h;
        }

        @Override
        public int roots(double ox, double oy, double oz, double dx, double dy, double dz, double[] out) {
            return 0;
        }

        @Override
        public Vector3D normal(double x, double y, double z) {
            return new Vector3D(0, 0, 1);
        }

        @Override
        protected boolean closedContains(double x, double y, double z) {
            return Math.abs(z) <= h;
        }

        @Override
        protected boolean openContains(double x, double y, double z) {
            return Math.abs(z) < h;
        }

        @Override
        public String toString() {
            return "h=" + h;
        }
    }

    /** The same form with {@code equals}: the form is its own key. */
    private static final class EqualSlab extends Slab {
        EqualSlab(double h) {
            super(h);
        }

        @Override
        public boolean equals(Object o) {
            return o instanceof EqualSlab s && s.h == h;
        }

        @Override
        public int hashCode() {
            return Objects.hash(h);
        }
    }

    @Test
    void aUsersFormIsItsOwnKeyWhenItDefinesEqualsAndIsDescribedByItsClassAndText() {
        assertNull(new Slab(1).valueKey());
        EqualSlab s = new EqualSlab(1);
        assertSame(s, s.valueKey());
        assertEquals(new EqualSlab(1).valueKey(), s.valueKey());
        assertEquals("Slab h=1.0", new Slab(1).describe());
        assertEquals("EqualSlab h=1.0", s.describe());
    }

    @Test
    void theElementaryFormsGiveTheirParameters() {
        Point3D o = new Point3D(1, 2, 3);
        Vector3D z = new Vector3D(0, 0, 1);
        assertEquals(new Sphere(o, 2).valueKey(), new Sphere(new Point3D(1, 2, 3), 2).valueKey());
        assertNotEquals(new Sphere(o, 2).valueKey(), new Sphere(o, 3).valueKey());
        assertEquals("Sphere (center " + o + ", radius 2.0)", new Sphere(o, 2).describe());
        assertEquals("Plane (origin " + o + ", normal " + z + ")", new Plane(o, z).describe());
        assertEquals(new Cone(o, z, 0.5).valueKey(), new Cone(o, new Vector3D(0, 0, 1), 0.5).valueKey());
        assertNotEquals(new Cone(o, z, 0.5).valueKey(), new Cylinder(o, z, 0.5).valueKey());
    }
}
