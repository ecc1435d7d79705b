package org.raja.form;

import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.Vector3D;
import org.raja.math.Quadratic;
import org.raja.shape.Bounds;

/** The contract check passes a correct form and catches each kind of broken one. */
class BasicFormContractTest {
    /** A unit ball at the origin, with one defect chosen by the test. */
    private static final class Ball extends BasicForm {
        enum Defect { NONE, INWARD_NORMAL, FULL_B_PASSED_AS_HALF_B, OPEN_EQUALS_CLOSED_FLIPPED, NO_ACNE_RULE, SMALL_BOUNDS }

        private final Defect defect;

        Ball(Defect defect) {
            this.defect = defect;
        }

        @Override
        public int roots(double ox, double oy, double oz, double dx, double dy, double dz, double[] out) {
            double b = ox * dx + oy * dy + oz * dz;
            double c = ox * ox + oy * oy + oz * oz - 1;
            return defect == Defect.FULL_B_PASSED_AS_HALF_B ? Quadratic.halfB(1, 2 * b, c, out)
                    : Quadratic.halfB(1, b, c, out);
        }

        @Override
        protected int rootsFromOwnSurface(double ox, double oy, double oz, double dx, double dy, double dz,
                double originDot, double[] out) {
            return defect == Defect.NO_ACNE_RULE ? roots(ox, oy, oz, dx, dy, dz, out)
                    : super.rootsFromOwnSurface(ox, oy, oz, dx, dy, dz, originDot, out);
        }

        @Override
        public Vector3D normal(double x, double y, double z) {
            Vector3D n = new Vector3D(x, y, z).normalize();
            return defect == Defect.INWARD_NORMAL ? n.negate() : n;
        }

        @Override
        protected boolean closedContains(double x, double y, double z) {
            return x * x + y * y + z * z <= 1;
        }

        @Override
        protected boolean openContains(double x, double y, double z) {
            boolean in = x * x + y * y + z * z < 1;
            return defect == Defect.OPEN_EQUALS_CLOSED_FLIPPED ? !in : in;
        }

        @Override
        public Bounds bounds() {
            return defect == Defect.SMALL_BOUNDS ? Bounds.ofBall(0, 0, 0, 0.5) : Bounds.ofBall(0, 0, 0, 1);
        }

        @Override
        public String toString() {
            return "Ball[" + defect + "]";
        }
    }

    @Test
    void aCorrectFormPasses() {
        BasicFormContract.verify(new Ball(Ball.Defect.NONE), Point3D.ORIGIN, 1);
    }

    @Test
    void eachDefectIsCaught() {
        for (Ball.Defect d : Ball.Defect.values()) {
            if (d == Ball.Defect.NONE) {
                continue;
            }
            AssertionError e = assertThrows(AssertionError.class,
                    () -> BasicFormContract.verify(new Ball(d), Point3D.ORIGIN, 1, 3, 200), d.toString());
            assertTrue(e.getMessage().contains("Ball[" + d + "]"), e.getMessage());
        }
    }

    @Test
    void aRegionTheFormDoesNotCrossIsReported() {
        assertThrows(AssertionError.class,
                () -> BasicFormContract.verify(new Ball(Ball.Defect.NONE), new Point3D(100, 0, 0), 1));
    }
}
