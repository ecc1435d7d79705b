package org.raja;

/**
 * A ray from a surface point towards a light source: it carries the light's colour and
 * the distance to the light ({@link Double#POSITIVE_INFINITY} for a directional light).
 * Shadow tests ask whether any boundary lies on the ray strictly before the light.
 */
public final class LightRay extends Ray {
    private final RGB light;
    private final double distance;

    /**
     * Creates a light ray.
     *
     * @param origin the lit point
     * @param direction the direction towards the light
     * @param light the colour of the light
     * @param distance the distance to the light, positive, possibly infinite
     * @throws IllegalArgumentException when the distance is not positive or NaN
     */
    public LightRay(Point3D origin, Vector3D direction, RGB light, double distance) {
        this(origin, direction, light, distance, null, null);
    }

    /**
     * The light ray from {@code origin} to a light at {@code lightPosition}, starting on no
     * surface, the original's two-point constructor: the direction is towards the light and
     * the distance is the distance between the two points (as a point light source computes
     * them).
     *
     * @param origin the lit point
     * @param lightPosition the position of the light, other than {@code origin}
     * @param light the colour of the light
     * @throws IllegalArgumentException when a point is not finite or the points coincide
     */
    public LightRay(Point3D origin, Point3D lightPosition, RGB light) {
        this(origin, lightPosition.subtract(origin), light, lightPosition.subtract(origin).norm());
    }

    /**
     * Creates a light ray that starts on a surface, for the acne correction of that surface
     * (see {@link Ray#Ray(Point3D, Vector3D, Surface, Vector3D)}).
     *
     * @param origin the lit point, a point of {@code surface}
     * @param direction the direction towards the light
     * @param light the colour of the light
     * @param distance the distance to the light, positive, possibly infinite
     * @param surface the surface the origin lies on, or null for none
     * @param surfaceNormal the surface's own outer normal at the origin
     * @throws IllegalArgumentException when the distance is not positive or NaN
     */
    public LightRay(Point3D origin, Vector3D direction, RGB light, double distance, Surface surface,
            Vector3D surfaceNormal) {
        super(origin, direction, surface, surfaceNormal);
        if (!(distance > 0)) {
            throw new IllegalArgumentException("light distance must be positive, was " + distance);
        }
        this.light = light;
        this.distance = distance;
    }

    /**
     * {@link #LightRay(Point3D, Vector3D, RGB, double, Surface, Vector3D)} with the
     * direction's components.
     *
     * @param origin the shaded point, a point of {@code surface}
     * @param dx direction x
     * @param dy direction y
     * @param dz direction z, towards the light, of any non-zero finite length
     * @param light the light arriving if nothing is in the way
     * @param distance the distance to the light, positive (infinite for a directional light)
     * @param surface the surface the origin lies on, or null for none
     * @param surfaceNormal the surface's own outer normal at the origin
     * @throws IllegalArgumentException on a zero direction or a distance that is not positive
     */
    public LightRay(Point3D origin, double dx, double dy, double dz, RGB light, double distance, Surface surface,
            Vector3D surfaceNormal) {
        super(origin, dx, dy, dz, surface, surfaceNormal);
        if (!(distance > 0)) {
            throw new IllegalArgumentException("light distance must be positive, was " + distance);
        }
        this.light = light;
        this.distance = distance;
    }

    /** @return the colour of the light */
    public RGB getLight() {
        return light;
    }

    /** @return the distance to the light, infinite for a directional light */
    public double getDistance() {
        return distance;
    }
}
