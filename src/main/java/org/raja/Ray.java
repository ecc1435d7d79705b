package org.raja;


/**
 * A half-line: an origin and a unit direction (normalised on construction).
 *
 * <p>A ray may also carry the data of the exact acne correction: the {@link Surface} its
 * origin lies on and the dot product of that surface's outer normal at the origin with the
 * direction. A candidate hit on the same surface whose normal faces the same way is the
 * starting point found again and is rejected (see {@code org.raja.form.BasicForm}). No
 * epsilon is involved. Rays that carry these data are made in one place,
 * {@code LocalGeometry.spawnRay} (and {@code spawnLightRay}); a ray made with
 * {@link #Ray(Point3D, Vector3D)} starts on no surface.
 */
public class Ray {
    private final Point3D origin;
    private final double dx;
    private final double dy;
    private final double dz;
    // built when first asked for: the tracer reads the components (a Vector3D is immutable,
    // so a race builds two equal ones at worst)
    private Vector3D direction;
    private final Surface originSurface;
    private final double originDot;

    /**
     * Creates a ray that starts on no surface.
     *
     * @param origin where the ray starts
     * @param direction its direction, of any non-zero finite length
     * @throws IllegalArgumentException when the origin is not finite or the direction
     *         is zero or not finite
     */
    public Ray(Point3D origin, Vector3D direction) {
        this(origin, direction, null, null);
    }

    /**
     * The ray from {@code origin} towards {@code target}, starting on no surface, the
     * original's two-point constructor.
     *
     * @param origin where the ray starts
     * @param target a point the ray passes through, other than {@code origin}
     * @throws IllegalArgumentException when a point is not finite or the points coincide
     */
    public Ray(Point3D origin, Point3D target) {
        this(origin, target.subtract(origin));
    }

    /**
     * Creates a ray that starts on a surface, for the acne correction of that surface.
     *
     * @param origin where the ray starts, a point of {@code surface}
     * @param direction its direction, of any non-zero finite length
     * @param surface the surface the origin lies on, or null for none
     * @param surfaceNormal the surface's own outer normal at the origin (ignored when
     *        {@code surface} is null)
     * @throws IllegalArgumentException when the origin is not finite or the direction
     *         is zero or not finite
     */
    public Ray(Point3D origin, Vector3D direction, Surface surface, Vector3D surfaceNormal) {
        this(origin, direction.getX(), direction.getY(), direction.getZ(), surface, surfaceNormal);
    }

    /**
     * {@link #Ray(Point3D, Vector3D, Surface, Vector3D)} with the direction's components,
     * normalised here as {@link Vector3D#normalize()} normalises them.
     *
     * @param origin where the ray starts, a point of {@code surface}
     * @param dx direction x
     * @param dy direction y
     * @param dz direction z, the direction of any non-zero finite length
     * @param surface the surface the origin lies on, or null for none
     * @param surfaceNormal the surface's own outer normal at the origin (ignored when
     *        {@code surface} is null)
     * @throws IllegalArgumentException when the origin is not finite or the direction
     *         is zero or not finite
     */
    public Ray(Point3D origin, double dx, double dy, double dz, Surface surface, Vector3D surfaceNormal) {
        if (!origin.isFinite()) {
            throw new IllegalArgumentException("ray origin " + origin + " is not finite");
        }
        this.origin = origin;
        double n2 = dx * dx + dy * dy + dz * dz;
        if (n2 > 1e-300 && n2 < 1e300) {
            // Vector3D.normalize's common case, without the vector
            double l = Math.sqrt(n2);
            this.dx = dx / l;
            this.dy = dy / l;
            this.dz = dz / l;
        } else {
            Vector3D u = new Vector3D(dx, dy, dz).normalize();
            this.dx = u.getX();
            this.dy = u.getY();
            this.dz = u.getZ();
            this.direction = u;
        }
        this.originSurface = surface;
        this.originDot = surface == null ? 0
                : surfaceNormal.getX() * this.dx + surfaceNormal.getY() * this.dy + surfaceNormal.getZ() * this.dz;
    }

    /** @return where the ray starts */
    public final Point3D getOrigin() {
        return origin;
    }

    /** @return the unit direction */
    public final Vector3D getDirection() {
        Vector3D d = direction;
        if (d == null) {
            d = new Vector3D(dx, dy, dz);
            direction = d;
        }
        return d;
    }

    /** @return the x component of the unit direction */
    public final double getDirectionX() {
        return dx;
    }

    /** @return the y component of the unit direction */
    public final double getDirectionY() {
        return dy;
    }

    /** @return the z component of the unit direction */
    public final double getDirectionZ() {
        return dz;
    }

    /**
     * @return the surface the origin lies on, or null when the ray does not start on one
     */
    public final Surface getOriginSurface() {
        return originSurface;
    }

    /**
     * @return the dot product of the origin surface's own outer normal at the origin with
     *         the direction (0 when there is no origin surface)
     */
    public final double getOriginDot() {
        return originDot;
    }

    /**
     * @param t a distance along the ray
     * @return the point {@code origin + t direction}
     */
    public final Point3D pointAt(double t) {
        return new Point3D(origin.getX() + t * dx, origin.getY() + t * dy, origin.getZ() + t * dz);
    }

    @Override
    public String toString() {
        return "Ray[" + origin + " -> " + getDirection() + "]";
    }
}
