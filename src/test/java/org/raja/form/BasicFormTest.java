package org.raja.form;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.raja.TestGeometry.param;
import static org.raja.TestGeometry.randomInBall;
import static org.raja.TestGeometry.randomOnSide;
import static org.raja.TestGeometry.randomPoint;
import static org.raja.TestGeometry.randomUnit;

import java.util.Arrays;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.raja.LightRay;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.geometry.LocalGeometry;

/** The logic every basic form shares: acne-corrected crossings and identity-aware containment. */
class BasicFormTest {

    /**
     * A form with scripted crossings, to test the filtering of {@link BasicForm#intersections}
     * alone: whatever the ray, the crossings are at the parameters {@code ROOTS}, and the normal
     * depends only on the x coordinate (the rays below run along x from the origin).
     */
    private static final class ScriptedForm extends BasicForm {
        static final double[] ROOTS = {-1, 0, 1, 2, 3, 4, 5};

        @Override
        public int maxRoots() {
            return ROOTS.length;
        }

        @Override
        public int roots(double ox, double oy, double oz, double dx, double dy, double dz, double[] out) {
            System.arraycopy(ROOTS, 0, out, 0, ROOTS.length);
            return ROOTS.length;
        }

        @Override
        public Vector3D normal(double x, double y, double z) {
            long k = Math.round(Math.abs(x));
            switch ((int) k) {
                case 0: // the start: facing along +x
                case 1: // the start found again: same orientation
                case 4:
                    return new Vector3D(1, 0, 0);
                case 2:
                    return new Vector3D(-1, 0, 0); // opposite orientation
                case 3:
                    return new Vector3D(0, 1, 0); // tangent to the ray: product 0
                default:
                    return new Vector3D(0, 0, -1); // tangent too
            }
        }

        @Override
        protected boolean closedContains(double x, double y, double z) {
            return x <= 0;
        }

        @Override
        protected boolean openContains(double x, double y, double z) {
            return x < 0;
        }
    }

    private static double[] crossings(BasicForm f, Ray ray, double tMax) {
        double[] out = new double[f.maxRoots()];
        int n = f.intersections(ray, tMax, out);
        return Arrays.copyOf(out, n);
    }

    @Test
    void fromAPlainPointEveryPositiveRootBelowTheBoundIsKept() {
        ScriptedForm f = new ScriptedForm();
        Ray ray = new Ray(Point3D.ORIGIN, new Vector3D(1, 0, 0));
        assertArrayEquals(new double[] {1, 2, 3, 4, 5}, crossings(f, ray, Double.POSITIVE_INFINITY));
        assertArrayEquals(new double[] {1, 2}, crossings(f, ray, 3), "the bound is exclusive");
        assertArrayEquals(new double[] {1, 2, 3}, crossings(f, ray, Math.nextUp(3.0)));
        assertArrayEquals(new double[] {}, crossings(f, ray, 1));
    }

    @Test
    void fromItsOwnHitPointRootsFacingTheSameWayAreRejected() {
        ScriptedForm f = new ScriptedForm();
        Ray ray = LocalGeometry.of(0, 0, 0, f, false).spawnRay(new Vector3D(1, 0, 0));
        assertSame(f, ray.getOriginSurface());
        assertEquals(1, ray.getOriginDot(), 0);
        // 1 and 4 face the same way as the start (product > 0): rejected; 2 faces the other way
        // (product < 0) and 3 and 5 are tangent (product 0): kept
        assertArrayEquals(new double[] {2, 3, 5}, crossings(f, ray, Double.POSITIVE_INFINITY));
        assertEquals(2, param(ray.getOrigin(), ray.getDirection(), f.intersection(ray)), 0);
        // the flip of a local geometry (complements) does not change the form's own orientation
        Ray flipped = LocalGeometry.of(0, 0, 0, f, true).spawnRay(new Vector3D(1, 0, 0));
        assertEquals(1, flipped.getOriginDot(), 0);
        assertArrayEquals(new double[] {2, 3, 5}, crossings(f, flipped, Double.POSITIVE_INFINITY));
        // a start whose own normal is tangent to the direction rejects nothing (product 0)
        Ray tangent = LocalGeometry.of(3, 0, 0, f, false).spawnRay(new Vector3D(1, 0, 0));
        assertEquals(0, tangent.getOriginDot(), 0);
        assertArrayEquals(new double[] {1, 2, 3, 4, 5}, crossings(f, tangent, Double.POSITIVE_INFINITY));
    }

    @Test
    void fromAnotherFormsHitPointNothingIsRejected() {
        ScriptedForm f = new ScriptedForm();
        ScriptedForm g = new ScriptedForm();
        Ray ray = LocalGeometry.of(0, 0, 0, g, false).spawnRay(new Vector3D(1, 0, 0));
        assertArrayEquals(new double[] {1, 2, 3, 4, 5}, crossings(f, ray, Double.POSITIVE_INFINITY));
        assertEquals(1, param(ray.getOrigin(), ray.getDirection(), f.intersection(ray)), 0);
    }

    @Test
    void lightRaysStopStrictlyBeforeTheLight() {
        ScriptedForm f = new ScriptedForm();
        LocalGeometry start = LocalGeometry.of(0, 0, 0, f, false);
        assertTrue(f.intersects(start.spawnLightRay(new Vector3D(1, 0, 0), RGB.WHITE, 2.5)));
        assertFalse(f.intersects(start.spawnLightRay(new Vector3D(1, 0, 0), RGB.WHITE, 2)), "2 is the light itself");
        assertFalse(f.intersects(start.spawnLightRay(new Vector3D(1, 0, 0), RGB.WHITE, 1.5)), "1 is the start again");
        assertTrue(f.intersects(new LightRay(Point3D.ORIGIN, new Vector3D(1, 0, 0), RGB.WHITE, 1.5)));
    }

    @Test
    void containmentOfItsOwnHitPointsIsDecidedByIdentity() {
        Sphere s = new Sphere(new Point3D(1, 2, 3), 2);
        // whatever the coordinates say, a point known to lie on the form is on its boundary
        assertTrue(s.contains(1, 2, 3, s));
        assertFalse(s.strictlyContains(1, 2, 3, s));
        assertTrue(s.contains(100, 2, 3, s));
        assertFalse(s.strictlyContains(100, 2, 3, s));
        assertTrue(s.contains(LocalGeometry.of(1, 2, 3, s, false)));
        assertFalse(s.strictlyContains(LocalGeometry.of(1, 2, 3, s, true)));
        // a point on another form is judged by arithmetic
        Plane p = new Plane(Point3D.ORIGIN, new Vector3D(0, 0, 1));
        assertTrue(s.strictlyContains(1, 2, 3, p));
        assertFalse(s.contains(100, 2, 3, p));
        assertTrue(s.strictlyContains(LocalGeometry.of(1, 2, 3, p, false)));
        assertTrue(s.strictlyContains(1, 2, 3, null));
        assertFalse(s.contains(100, 2, 3, null));
    }

    @Test
    void formOfTellsTheFormOfHitPointsOnly() {
        Sphere s = new Sphere(Point3D.ORIGIN, 1);
        assertSame(s, BasicForm.formOf(LocalGeometry.of(1, 0, 0, s, false)));
        assertNull(BasicForm.formOf(new Point3D(1, 0, 0)));
        assertThrows(IllegalArgumentException.class, () -> LocalGeometry.of(1, 0, 0, null, false));
    }

    @Test
    void normalOfAPointAndDefaultNormalDotAgreeWithTheComponents() {
        Random rnd = new Random(5001);
        BasicForm[] forms = {new Sphere(new Point3D(1, 2, 3), 2), new Cylinder(Point3D.ORIGIN, new Vector3D(1, 1, 0), 1),
            new Cone(Point3D.ORIGIN, new Vector3D(0, 1, 1), 0.6), new Plane(Point3D.ORIGIN, new Vector3D(1, 2, 3))};
        for (int i = 0; i < 1000; i++) {
            BasicForm f = forms[i % forms.length];
            Point3D p = randomPoint(rnd, 10);
            Vector3D d = randomUnit(rnd);
            Vector3D n = f.normal(p);
            assertEquals(n, f.normal(p.getX(), p.getY(), p.getZ()));
            double dot = n.getX() * d.getX() + n.getY() * d.getY() + n.getZ() * d.getZ();
            // overrides may compute it differently, but the sign (all the acne rule uses) and
            // the value agree
            assertEquals(dot, f.normalDot(p.getX(), p.getY(), p.getZ(), d.getX(), d.getY(), d.getZ()), 1e-14);
        }
    }

    @Test
    void equalFormsAreOneSurfaceWhetherOrNotTheyAreTheSameObject() {
        // Two equal spheres are one surface (issue 28): the acne rule and the identity
        // containment apply to the twin of the sphere a point was found on as to that sphere.
        // (The original knew only the same object: rounding made the twin see the start again,
        // and classify the point by arithmetic, in more than 100 of these 2000 cases each, as
        // this test asserted before.)
        Random rnd = new Random(5002);
        for (int i = 0; i < 2000; i++) {
            Point3D c = randomPoint(rnd, 10);
            double r = 0.5 + 3 * rnd.nextDouble();
            Sphere a = new Sphere(c, r);
            Sphere twin = new Sphere(c, r);
            assertTrue(a.isSameSurface(twin) && twin.isSameSurface(a));
            Point3D inside = randomInBall(rnd, c, 0.9 * r);
            LocalGeometry hit = a.intersection(new Ray(inside, randomUnit(rnd)));
            assertNotNull(hit);
            Ray inwards = hit.spawnRay(randomOnSide(rnd, hit.getNormal(), -1));
            LocalGeometry again = a.intersection(inwards);
            assertTrue(param(hit, inwards.getDirection(), again) > 1e-9, "never the start");
            LocalGeometry t = twin.intersection(inwards);
            assertTrue(param(hit, inwards.getDirection(), t) > 1e-9, "the twin never finds the start either");
            assertTrue(twin.contains(hit) && !twin.strictlyContains(hit), "a point of a is a point of its twin");
            assertTrue(a.contains(hit) && !a.strictlyContains(hit));
        }
        assertFalse(new Sphere(new Point3D(0, 0, 0), 1).isSameSurface(new Sphere(new Point3D(0, 0, 0), Math.nextUp(1.0))));
    }

    @Test
    void aRayLeavingAFaceMeetsAPlaneFacingItAtOnceAndARayTurningBackDoesNot() {
        // A block standing on the floor: its bottom face (normal -z) and the floor (normal +z)
        // are one plane; the limit of a gap closing between them.
        Plane floor = new Plane(new Point3D(3, -2, 0), new Vector3D(0, 0, 1));
        Plane bottom = new Plane(new Point3D(0.25, 0.5, 0), new Vector3D(0, 0, -2));
        assertTrue(floor.isSameSurface(bottom) && bottom.isSameSurface(floor));
        assertFalse(floor.isSameSurface(new Plane(new Point3D(0, 0, 1e-300), new Vector3D(0, 0, 1))));
        Random rnd = new Random(28);
        for (int i = 0; i < 500; i++) {
            Point3D p = new Point3D(rnd.nextDouble() - 0.5, rnd.nextDouble() - 0.5, 0);
            LocalGeometry onBottom = bottom.intersection(new Ray(new Point3D(p.getX(), p.getY(), 1), new Vector3D(
                    rnd.nextDouble() - 0.5, rnd.nextDouble() - 0.5, -1)));
            assertNotNull(onBottom);
            assertTrue(floor.contains(onBottom) && !floor.strictlyContains(onBottom), "on the floor, not in it");
            Ray down = onBottom.spawnRay(new Vector3D(rnd.nextDouble() - 0.5, rnd.nextDouble() - 0.5, -1));
            double[] roots = new double[1];
            assertEquals(1, floor.intersections(down, Double.POSITIVE_INFINITY, roots), "leaving: the floor at once");
            assertEquals(Double.MIN_VALUE, roots[0]);
            assertEquals(0, bottom.intersections(down, Double.POSITIVE_INFINITY, roots), "its own start: never");
            Ray up = onBottom.spawnRay(new Vector3D(rnd.nextDouble() - 0.5, rnd.nextDouble() - 0.5, 1));
            assertEquals(0, floor.intersections(up, Double.POSITIVE_INFINITY, roots), "turning back: no floor");
        }
    }
}
