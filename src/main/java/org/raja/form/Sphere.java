package org.raja.form;

import java.util.List;
import org.raja.Point3D;
import org.raja.Vector3D;
import org.raja.shape.Bounds;

/** The ball {@code |p - center| <= radius}; outer normal {@code (p - c)/|p - c|}. */
public final class Sphere extends BasicForm {
    private final Point3D center;
    private final double radius;
    private final double cx;
    private final double cy;
    private final double cz;

    /**
     * @param center the centre
     * @param radius the radius, positive
     * @throws IllegalArgumentException on a non-finite centre or a radius that is not
     *         positive and finite, or either beyond {@link org.raja.Limits#MAX_MAGNITUDE}
     */
    public Sphere(Point3D center, double radius) {
        this.center = requireFinite(center, "center");
        this.radius = requirePositive(radius, "radius");
        this.cx = center.getX();
        this.cy = center.getY();
        this.cz = center.getZ();
        surfaceHash(cx, cy, cz, radius);
    }

    /** The same sphere: centre and radius exactly equal. */
    @Override
    public boolean isSameSurface(BasicForm other) {
        if (other == this) {
            return true;
        }
        return other instanceof Sphere && ((Sphere) other).cx == cx && ((Sphere) other).cy == cy
                && ((Sphere) other).cz == cz && ((Sphere) other).radius == radius;
    }

    /** @return the centre */
    public Point3D getCenter() {
        return center;
    }

    /** @return the radius */
    public double getRadius() {
        return radius;
    }

    @Override
    public Bounds bounds() {
        return Bounds.ofBall(cx, cy, cz, radius);
    }

    @Override
    public int roots(double ox, double oy, double oz, double dx, double dy, double dz, double[] out) {
        return Quadrics.ballRoots(ox - cx, oy - cy, oz - cz, dx, dy, dz, radius, 1, out);
    }

    @Override
    public Vector3D normal(double x, double y, double z) {
        return Vector3D.unit(x - cx, y - cy, z - cz);
    }

    @Override
    public double normalDot(double x, double y, double z, double dx, double dy, double dz) {
        // The sign is all the acne correction uses; the magnitude is |p - c| times the dot.
        double nx = x - cx;
        double ny = y - cy;
        double nz = z - cz;
        return (nx * dx + ny * dy + nz * dz) / Math.sqrt(nx * nx + ny * ny + nz * nz);
    }

    @Override
    protected boolean closedContains(double x, double y, double z) {
        double fx = x - cx;
        double fy = y - cy;
        double fz = z - cz;
        return fx * fx + fy * fy + fz * fz <= radius * radius;
    }

    @Override
    protected boolean openContains(double x, double y, double z) {
        double fx = x - cx;
        double fy = y - cy;
        double fz = z - cz;
        return fx * fx + fy * fy + fz * fz < radius * radius;
    }

    /** Its class, centre or origin, unit vector and numbers, for {@code raja check}. */
    @Override
    public Object valueKey() {
        return List.of("Sphere", coordinates(center.getX(), center.getY(), center.getZ()), radius);
    }

    @Override
    public String describe() {
        return "Sphere (center " + center + ", radius " + radius + ")";
    }

    @Override
    public String toString() {
        return "Sphere[center=" + center + ", radius=" + radius + "]";
    }
}
