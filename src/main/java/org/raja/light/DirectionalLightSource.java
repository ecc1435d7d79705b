package org.raja.light;

import org.raja.InvalidArgumentException;
import org.raja.LightRay;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Vector3D;
import org.raja.geometry.LocalGeometry;

/** A light infinitely far away, whose light travels along {@code direction}. */
public final class DirectionalLightSource implements LightSource {
    private final Vector3D direction;
    private final Vector3D given;
    private final Vector3D towards;
    private final RGB light;

    /**
     * @param direction the direction light travels in, non-zero
     * @param light its colour
     * @throws IllegalArgumentException on a zero or non-finite direction or an invalid colour
     */
    public DirectionalLightSource(Vector3D direction, RGB light) {
        if (direction == null || !direction.isFinite() || direction.norm() == 0) {
            throw new InvalidArgumentException("direction", direction,
                    "direction must be a finite, non-zero vector, was " + direction);
        }
        RGB.requireValid(light, "light");
        this.direction = direction.normalize();
        this.given = direction;
        this.towards = this.direction.negate();
        this.light = light;
    }

    /** @return the unit direction light travels in */
    public Vector3D getDirection() {
        return direction;
    }

    /** @return the direction as given at construction (of any length), which scene files keep */
    public Vector3D getGivenDirection() {
        return given;
    }

    @Override
    public LightRay getLightRay(Point3D p) {
        return new LightRay(p, towards, light, Double.POSITIVE_INFINITY);
    }

    @Override
    public LightRay lightRayFrom(LocalGeometry from) {
        return from.spawnLightRay(towards, light, Double.POSITIVE_INFINITY);
    }

    @Override
    public RGB getMax() {
        return light;
    }
}
