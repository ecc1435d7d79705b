package org.raja.form;

import java.util.List;
import org.raja.Point3D;
import org.raja.Vector3D;
import org.raja.shape.Bounds;

/**
 * The infinite solid cylinder {@code |w| <= r}, with {@code w} the part of
 * {@code p - origin} perpendicular to the axis; outer normal {@code w/|w|}.
 */
public final class Cylinder extends BasicForm {
    private final Point3D origin;
    private final Vector3D direction;
    private final Vector3D given;
    private final double radius;
    private final double ax;
    private final double ay;
    private final double az;
    /** Below this, the part of a unit direction perpendicular to the axis is rounding noise. */
    private static final double PARALLEL = 8 * 0x1p-52;

    /**
     * @param origin a point of the axis
     * @param direction the axis direction, of any non-zero length (normalised here)
     * @param radius the radius, positive
     * @throws IllegalArgumentException on invalid arguments
     */
    public Cylinder(Point3D origin, Vector3D direction, double radius) {
        this.origin = requireFinite(origin, "origin");
        this.direction = requireDirection(direction, "direction");
        this.given = direction;
        this.radius = requirePositive(radius, "radius");
        this.ax = this.direction.getX();
        this.ay = this.direction.getY();
        this.az = this.direction.getZ();
        double sign = ax != 0 ? Math.signum(ax) : ay != 0 ? Math.signum(ay) : Math.signum(az);
        double[] f = foot();
        surfaceHash(sign * ax, sign * ay, sign * az, radius, f[0], f[1], f[2]);
    }

    /**
     * The same cylinder: equal radii, unit axes equal or opposite, and the same point where
     * the axis is nearest the origin of coordinates (exactly, as each computes it: exact for
     * axes along the coordinate axes).
     */
    @Override
    public boolean isSameSurface(BasicForm other) {
        if (other == this) {
            return true;
        }
        if (!(other instanceof Cylinder)) {
            return false;
        }
        Cylinder c = (Cylinder) other;
        boolean same = ax == c.ax && ay == c.ay && az == c.az;
        boolean opposite = ax == -c.ax && ay == -c.ay && az == -c.az;
        if (radius != c.radius || !(same || opposite)) {
            return false;
        }
        double[] a = foot();
        double[] b = c.foot();
        return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
    }

    /** The point of the axis nearest the origin of coordinates. */
    private double[] foot() {
        double ox = origin.getX();
        double oy = origin.getY();
        double oz = origin.getZ();
        double f = ox * ax + oy * ay + oz * az;
        return new double[] {ox - f * ax, oy - f * ay, oz - f * az};
    }

    /** @return the point of the axis given at construction */
    public Point3D getOrigin() {
        return origin;
    }

    /** @return the unit axis direction */
    public Vector3D getDirection() {
        return direction;
    }

    /** @return the axis as given at construction (of any length), which scene files keep */
    public Vector3D getGivenDirection() {
        return given;
    }

    /** @return the radius */
    public double getRadius() {
        return radius;
    }

    /** @return finite along the axes perpendicular to the cylinder's axis, infinite along the others */
    @Override
    public Bounds bounds() {
        double inf = Double.POSITIVE_INFINITY;
        return new Bounds(ax == 0 ? origin.getX() - radius : -inf, ay == 0 ? origin.getY() - radius : -inf,
                az == 0 ? origin.getZ() - radius : -inf, ax == 0 ? origin.getX() + radius : inf,
                ay == 0 ? origin.getY() + radius : inf, az == 0 ? origin.getZ() + radius : inf);
    }

    @Override
    public int roots(double ox, double oy, double oz, double dx, double dy, double dz, double[] out) {
        double fx = ox - origin.getX();
        double fy = oy - origin.getY();
        double fz = oz - origin.getZ();
        double fa = fx * ax + fy * ay + fz * az;
        fx -= fa * ax;
        fy -= fa * ay;
        fz -= fa * az;
        double da = dx * ax + dy * ay + dz * az;
        double px = dx - da * ax;
        double py = dy - da * ay;
        double pz = dz - da * az;
        double len = Math.sqrt(px * px + py * py + pz * pz);
        if (len <= PARALLEL) {
            // Parallel to the axis, up to the rounding of d - (d·a)a: a crossing would lie
            // beyond 1e14 radii, where it means nothing.
            return 0;
        }
        px /= len;
        py /= len;
        pz /= len;
        // In the plane perpendicular to the axis: a circle, a line of unit direction p.
        return Quadrics.ballRoots(fx, fy, fz, px, py, pz, radius, len, out);
    }

    @Override
    public Vector3D normal(double x, double y, double z) {
        double fx = x - origin.getX();
        double fy = y - origin.getY();
        double fz = z - origin.getZ();
        double fa = fx * ax + fy * ay + fz * az;
        double wx = fx - fa * ax;
        double wy = fy - fa * ay;
        double wz = fz - fa * az;
        if (wx == 0 && wy == 0 && wz == 0) {
            // Only a point the rounding put on the axis: any perpendicular will do.
            return Math.abs(ax) < 0.9 ? Vector3D.unit(0, az, -ay) : Vector3D.unit(-az, 0, ax);
        }
        return Vector3D.unit(wx, wy, wz);
    }

    /** {@code normal(x, y, z) · d}, the same value, without the normal in the common case. */
    @Override
    public double normalDot(double x, double y, double z, double dx, double dy, double dz) {
        double fx = x - origin.getX();
        double fy = y - origin.getY();
        double fz = z - origin.getZ();
        double fa = fx * ax + fy * ay + fz * az;
        double wx = fx - fa * ax;
        double wy = fy - fa * ay;
        double wz = fz - fa * az;
        double n2 = wx * wx + wy * wy + wz * wz;
        if (n2 > 1e-300 && n2 < 1e300) {
            double l = Math.sqrt(n2); // the components of Vector3D.unit, dotted as Vector3D.dot does
            return wx / l * dx + wy / l * dy + wz / l * dz;
        }
        return super.normalDot(x, y, z, dx, dy, dz);
    }

    private double perpendicular2(double x, double y, double z) {
        double fx = x - origin.getX();
        double fy = y - origin.getY();
        double fz = z - origin.getZ();
        double fa = fx * ax + fy * ay + fz * az;
        fx -= fa * ax;
        fy -= fa * ay;
        fz -= fa * az;
        return fx * fx + fy * fy + fz * fz;
    }

    @Override
    protected boolean closedContains(double x, double y, double z) {
        return perpendicular2(x, y, z) <= radius * radius;
    }

    @Override
    protected boolean openContains(double x, double y, double z) {
        return perpendicular2(x, y, z) < radius * radius;
    }

    /** Its class, centre or origin, unit vector and numbers, for {@code raja check}. */
    @Override
    public Object valueKey() {
        return List.of("Cylinder", coordinates(origin.getX(), origin.getY(), origin.getZ()),
                coordinates(direction.getX(), direction.getY(), direction.getZ()), radius);
    }

    @Override
    public String describe() {
        return "Cylinder (origin " + origin + ", direction " + direction + ", radius " + radius + ")";
    }

    @Override
    public String toString() {
        return "Cylinder[origin=" + origin + ", direction=" + direction + ", radius=" + radius + "]";
    }
}
