package org.raja.examples.paraboloid;

import org.raja.Point3D;
import org.raja.Vector3D;
import org.raja.form.BasicForm;
import org.raja.math.Quadratic;

/**
 * The solid paraboloid of revolution of apex {@code apex}, axis {@code axis} and focal length
 * {@code focal}: with {@code q = p - apex}, {@code h = q·a} (a the unit axis) and
 * {@code w = q - h a}, the points with {@code |w|² <= 4 focal h} (the inside of the bowl).
 * Its outer normal is the normalised gradient of {@code |w|² - 4 focal h}, that is
 * {@code 2w - 4 focal a}. Unbounded, like a cylinder: cap it with a plane in an
 * {@code Intersection} to make a dish.
 *
 * <p>A line meets it where a quadratic vanishes, at most twice, and then with opposite
 * orientations (the region is convex): the acne correction that {@link BasicForm} applies by
 * default is exact for it, and nothing needs overriding but the four methods below.
 */
public final class Paraboloid extends BasicForm {
    private final Point3D apex;
    private final Vector3D axis;
    private final Vector3D givenAxis;
    private final double focal;
    private final double ax;
    private final double ay;
    private final double az;

    /**
     * @param apex the apex (the lowest point of the bowl)
     * @param axis the axis, pointing into the bowl, of any non-zero length (normalised here)
     * @param focal the focal length, positive: the focus is at {@code apex + focal a}
     * @throws IllegalArgumentException on invalid arguments
     */
    public Paraboloid(Point3D apex, Vector3D axis, double focal) {
        this.apex = requireFinite(apex, "apex");
        this.axis = requireDirection(axis, "axis");
        this.givenAxis = axis;
        this.focal = requirePositive(focal, "focal");
        this.ax = this.axis.getX();
        this.ay = this.axis.getY();
        this.az = this.axis.getZ();
    }

    /** @return the apex */
    public Point3D getApex() {
        return apex;
    }

    /** @return the unit axis */
    public Vector3D getAxis() {
        return axis;
    }

    /** @return the axis as given (scene files keep it) */
    public Vector3D getGivenAxis() {
        return givenAxis;
    }

    /** @return the focal length */
    public double getFocal() {
        return focal;
    }

    /** @return the focus, {@code apex + focal a} */
    public Point3D getFocus() {
        return apex.add(focal, axis);
    }

    @Override
    public int roots(double ox, double oy, double oz, double dx, double dy, double dz, double[] out) {
        double qx = ox - apex.getX();
        double qy = oy - apex.getY();
        double qz = oz - apex.getZ();
        double h0 = qx * ax + qy * ay + qz * az;
        double da = dx * ax + dy * ay + dz * az;
        double wx = qx - h0 * ax;
        double wy = qy - h0 * ay;
        double wz = qz - h0 * az;
        double ux = dx - da * ax;
        double uy = dy - da * ay;
        double uz = dz - da * az;
        // |w + t u|² - 4 f (h0 + t da) = a t² + 2 b t + c
        double a = ux * ux + uy * uy + uz * uz;
        double b = wx * ux + wy * uy + wz * uz - 2 * focal * da;
        double c = wx * wx + wy * wy + wz * wz - 4 * focal * h0;
        // Parallel to the axis (a = 0): a single crossing; else the stable two-root form.
        return Quadratic.halfB(a, b, c, out);
    }

    @Override
    public Vector3D normal(double x, double y, double z) {
        double qx = x - apex.getX();
        double qy = y - apex.getY();
        double qz = z - apex.getZ();
        double h = qx * ax + qy * ay + qz * az;
        return new Vector3D(2 * (qx - h * ax) - 4 * focal * ax, 2 * (qy - h * ay) - 4 * focal * ay,
                2 * (qz - h * az) - 4 * focal * az).normalize();
    }

    private double excess(double x, double y, double z) {
        double qx = x - apex.getX();
        double qy = y - apex.getY();
        double qz = z - apex.getZ();
        double h = qx * ax + qy * ay + qz * az;
        double wx = qx - h * ax;
        double wy = qy - h * ay;
        double wz = qz - h * az;
        return wx * wx + wy * wy + wz * wz - 4 * focal * h;
    }

    @Override
    protected boolean closedContains(double x, double y, double z) {
        return excess(x, y, z) <= 0;
    }

    @Override
    protected boolean openContains(double x, double y, double z) {
        return excess(x, y, z) < 0;
    }

    @Override
    public String toString() {
        return "Paraboloid[apex=" + apex + ", axis=" + axis + ", focal=" + focal + "]";
    }
}
