package org.raja.form;

import org.raja.Vector3D;
import org.raja.math.Quadratic;
import org.raja.shape.Bounds;

/**
 * A user's form, deliberately broken: a ball of radius 2 at the origin whose {@link #roots} or
 * {@link #normal} break the contract of {@link BasicForm} in the way its {@link Defect} says, for
 * the tests of the checking mode ({@code raja.checkForms=true}).
 */
public final class CrookedBall extends BasicForm {
    /** What is wrong with the ball. */
    public enum Defect {
        /** Nothing: a correct ball. */
        NONE,
        /** The roots come in descending order. */
        UNSORTED_ROOTS,
        /** The far root is NaN. */
        NAN_ROOT,
        /** A third root is reported, beyond {@code maxRoots()}. */
        TOO_MANY_ROOTS,
        /** The normal is {@code p - c}, of length 2, not normalised. */
        LONG_NORMAL
    }

    private static final double RADIUS = 2;
    private final Defect defect;

    /** @param defect what is wrong */
    public CrookedBall(Defect defect) {
        this.defect = defect;
    }

    @Override
    public int roots(double ox, double oy, double oz, double dx, double dy, double dz, double[] out) {
        double b = ox * dx + oy * dy + oz * dz;
        double c = ox * ox + oy * oy + oz * oz - RADIUS * RADIUS;
        int n = Quadratic.halfB(1, b, c, out);
        if (n == 2) {
            switch (defect) {
                case UNSORTED_ROOTS -> {
                    double t = out[0];
                    out[0] = out[1];
                    out[1] = t;
                }
                case NAN_ROOT -> out[1] = Double.NaN;
                case TOO_MANY_ROOTS -> {
                    if (out.length > 2) {
                        out[2] = out[1] + 1;
                    }
                    return 3;
                }
                default -> {
                }
            }
        }
        return n;
    }

    @Override
    public Vector3D normal(double x, double y, double z) {
        Vector3D n = new Vector3D(x, y, z);
        return defect == Defect.LONG_NORMAL ? n : n.normalize();
    }

    @Override
    protected boolean closedContains(double x, double y, double z) {
        return x * x + y * y + z * z <= RADIUS * RADIUS;
    }

    @Override
    protected boolean openContains(double x, double y, double z) {
        return x * x + y * y + z * z < RADIUS * RADIUS;
    }

    @Override
    public Bounds bounds() {
        return Bounds.ofBall(0, 0, 0, RADIUS);
    }

    @Override
    public String toString() {
        return "CrookedBall[" + defect + "]";
    }
}
