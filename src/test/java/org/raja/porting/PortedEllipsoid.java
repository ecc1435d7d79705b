package org.raja.porting;

import org.raja.Point3D;
import org.raja.Vector3D;
import org.raja.form.BasicForm;
import org.raja.math.Quadratic;
import org.raja.shape.Bounds;

/**
 * The solid axis-aligned ellipsoid of centre {@code center} and semi-axes {@code a},
 * {@code b}, {@code c}: the points with {@code (x/a)² + (y/b)² + (z/c)² <= 1}, coordinates
 * taken from the centre. An original-style form ported to our {@link BasicForm}, as
 * docs/porting.md walks through.
 */
public final class PortedEllipsoid extends BasicForm {
    private final Point3D center;
    private final double a;
    private final double b;
    private final double c;

    /**
     * @param center the centre
     * @param a the semi-axis along x, positive
     * @param b the semi-axis along y, positive
     * @param c the semi-axis along z, positive
     * @throws IllegalArgumentException on invalid arguments
     */
    public PortedEllipsoid(Point3D center, double a, double b, double c) {
        this.center = requireFinite(center, "center");
        this.a = requirePositive(a, "a");
        this.b = requirePositive(b, "b");
        this.c = requirePositive(c, "c");
    }

    /** The original's computeIntersection: every crossing of the line, not just the first. */
    @Override
    public int roots(double ox, double oy, double oz, double dx, double dy, double dz, double[] out) {
        double px = (ox - center.getX()) / a;
        double py = (oy - center.getY()) / b;
        double pz = (oz - center.getZ()) / c;
        double ux = dx / a;
        double uy = dy / b;
        double uz = dz / c;
        // |p + t u|² = 1, with the full linear coefficient, as solve2ndOrder took it
        return Quadratic.roots(ux * ux + uy * uy + uz * uz, 2 * (px * ux + py * uy + pz * uz),
                px * px + py * py + pz * pz - 1, out);
    }

    /** The original's computeNormal: the normalised gradient. */
    @Override
    public Vector3D normal(double x, double y, double z) {
        return new Vector3D((x - center.getX()) / (a * a), (y - center.getY()) / (b * b),
                (z - center.getZ()) / (c * c)).normalize();
    }

    private double level(double x, double y, double z) {
        double px = (x - center.getX()) / a;
        double py = (y - center.getY()) / b;
        double pz = (z - center.getZ()) / c;
        return px * px + py * py + pz * pz;
    }

    /** The original's exactlyContains. */
    @Override
    protected boolean closedContains(double x, double y, double z) {
        return level(x, y, z) <= 1;
    }

    /** The original's exactlyStrictlyContains. */
    @Override
    protected boolean openContains(double x, double y, double z) {
        return level(x, y, z) < 1;
    }

    /** New in the port: the box the acceleration structures use, rounded outwards. */
    @Override
    public Bounds bounds() {
        return new Bounds(Math.nextDown(center.getX() - a), Math.nextDown(center.getY() - b),
                Math.nextDown(center.getZ() - c), Math.nextUp(center.getX() + a),
                Math.nextUp(center.getY() + b), Math.nextUp(center.getZ() + c));
    }

    @Override
    public String toString() {
        return "PortedEllipsoid[center=" + center + ", a=" + a + ", b=" + b + ", c=" + c + "]";
    }
}
