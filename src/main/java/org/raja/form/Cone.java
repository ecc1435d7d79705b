package org.raja.form;

import java.util.List;
import org.raja.InvalidArgumentException;
import org.raja.Point3D;
import org.raja.Vector3D;
import org.raja.math.Quadratic;

/**
 * The double infinite cone of apex {@code origin}, axis {@code direction} and half-angle
 * {@code angle}: the points with {@code |(p - o)·a| >= cos(angle) |p - o|}. The outer
 * normal at p is {@code cot(angle) û ∓ csc(angle) a}, with {@code û = (p - o)/|p - o|}
 * (minus on the nappe where {@code û·a >= 0}), as in the original.
 */
public final class Cone extends BasicForm {
    private final Point3D origin;
    private final Vector3D direction;
    private final Vector3D given;
    private final double angle;
    private final double cos;
    private final double cos2;
    private final double cot;
    private final double csc;
    private final double ax;
    private final double ay;
    private final double az;

    /**
     * @param origin the apex
     * @param direction the axis, of any non-zero length (normalised here)
     * @param angle the half-angle in radians, in (0, π/2)
     * @throws IllegalArgumentException on invalid arguments
     */
    public Cone(Point3D origin, Vector3D direction, double angle) {
        this.origin = requireFinite(origin, "origin");
        this.direction = requireDirection(direction, "direction");
        this.given = direction;
        if (!(angle > 0 && angle < Math.PI / 2)) {
            throw new InvalidArgumentException("angle", angle, "angle must lie in (0, pi/2) radians, was " + angle);
        }
        this.angle = angle;
        this.cos = Math.cos(angle);
        this.cos2 = cos * cos;
        this.cot = 1 / Math.tan(angle);
        this.csc = 1 / Math.sin(angle);
        this.ax = this.direction.getX();
        this.ay = this.direction.getY();
        this.az = this.direction.getZ();
    }

    /** @return the apex */
    public Point3D getOrigin() {
        return origin;
    }

    /** @return the unit axis */
    public Vector3D getDirection() {
        return direction;
    }

    /** @return the axis as given at construction (of any length), which scene files keep */
    public Vector3D getGivenDirection() {
        return given;
    }

    /** @return the half-angle in radians */
    public double getAngle() {
        return angle;
    }

    @Override
    public int roots(double ox, double oy, double oz, double dx, double dy, double dz, double[] out) {
        double fx = ox - origin.getX();
        double fy = oy - origin.getY();
        double fz = oz - origin.getZ();
        // Solve from the point of the line closest to the apex (t = t0), so that a far
        // origin does not drown the quadratic's coefficients in cancellation.
        double t0 = -(fx * dx + fy * dy + fz * dz);
        fx += t0 * dx;
        fy += t0 * dy;
        fz += t0 * dz;
        double fa = fx * ax + fy * ay + fz * az;
        double da = dx * ax + dy * ay + dz * az;
        double a = da * da - cos2;
        double b = fa * da - cos2 * (fx * dx + fy * dy + fz * dz);
        double c = fa * fa - cos2 * (fx * fx + fy * fy + fz * fz);
        int n = Quadratic.halfB(a, b, c, out);
        for (int i = 0; i < n; i++) {
            out[i] += t0;
        }
        return n;
    }

    @Override
    public Vector3D normal(double x, double y, double z) {
        Vector3D u = new Vector3D(x - origin.getX(), y - origin.getY(), z - origin.getZ());
        if (u.norm() == 0) {
            return direction.negate(); // the apex: any choice is arbitrary
        }
        u = u.normalize();
        double s = u.dot(direction) >= 0 ? -csc : csc;
        // The original's formula, normalised: it is unit only for points exactly on the cone,
        // and rounding near the apex moves them off it.
        return new Vector3D(cot * u.getX() + s * ax, cot * u.getY() + s * ay, cot * u.getZ() + s * az).normalize();
    }

    private double excess(double x, double y, double z) {
        double fx = x - origin.getX();
        double fy = y - origin.getY();
        double fz = z - origin.getZ();
        double fa = fx * ax + fy * ay + fz * az;
        return Math.abs(fa) - cos * Math.sqrt(fx * fx + fy * fy + fz * fz);
    }

    @Override
    protected boolean closedContains(double x, double y, double z) {
        return excess(x, y, z) >= 0;
    }

    @Override
    protected boolean openContains(double x, double y, double z) {
        return excess(x, y, z) > 0;
    }

    /** Its class, centre or origin, unit vector and numbers, for {@code raja check}. */
    @Override
    public Object valueKey() {
        return List.of("Cone", coordinates(origin.getX(), origin.getY(), origin.getZ()),
                coordinates(direction.getX(), direction.getY(), direction.getZ()), angle);
    }

    @Override
    public String describe() {
        return "Cone (origin " + origin + ", direction " + direction + ", angle " + angle + ")";
    }

    @Override
    public String toString() {
        return "Cone[origin=" + origin + ", direction=" + direction + ", angle=" + angle + "]";
    }
}
