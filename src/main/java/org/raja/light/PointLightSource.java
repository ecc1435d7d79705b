package org.raja.light;

import java.util.Objects;
import org.raja.LightRay;
import org.raja.Limits;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Vector3D;
import org.raja.geometry.LocalGeometry;

/** A light at a point, of the same intensity at every distance. */
public final class PointLightSource implements LightSource {
    private final Point3D origin;
    private final RGB light;

    /**
     * @param origin the position of the light
     * @param light its colour
     * @throws IllegalArgumentException on a non-finite position, one beyond
     *     {@link Limits#MAX_MAGNITUDE}, or an invalid colour
     */
    public PointLightSource(Point3D origin, RGB light) {
        Limits.requirePoint(origin, "origin");
        RGB.requireValid(light, "light");
        this.origin = origin;
        this.light = light;
    }

    /** @return the position of the light */
    public Point3D getOrigin() {
        return origin;
    }

    @Override
    public LightRay getLightRay(Point3D p) {
        return towards(p, null);
    }

    @Override
    public LightRay lightRayFrom(LocalGeometry from) {
        return towards(from, from);
    }

    /**
     * The ray from {@code p} to the light: spawned from the hit point {@code from} (which is
     * {@code p}) when there is one, else a plain ray; null when {@code p} is the light's
     * position.
     */
    private LightRay towards(Point3D p, LocalGeometry from) {
        Vector3D v = origin.subtract(p);
        double distance = v.norm();
        if (distance == 0) {
            return null;
        }
        return from == null ? new LightRay(p, v, light, distance) : from.spawnLightRay(v, light, distance);
    }

    @Override
    public RGB getMax() {
        return light;
    }
}
