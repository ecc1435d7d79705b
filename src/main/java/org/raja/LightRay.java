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
     * @param origin the lit point (usually a hit point, for the acne correction)
     * @param direction the direction towards the light
     * @param light the colour of the light
     * @param distance the distance to the light, positive, possibly infinite
     * @throws IllegalArgumentException when the distance is not positive or NaN
     */
    public LightRay(Point3D origin, Vector3D direction, RGB light, double distance) {
        super(origin, direction);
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
