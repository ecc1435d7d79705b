package org.raja.light;

import org.raja.LightRay;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.geometry.LocalGeometry;

/** A source of light. Immutable and thread-safe. */
public interface LightSource {
    /**
     * @param p a lit point
     * @return the ray from {@code p} towards the light, starting on no surface, or null when
     *         {@code p} is the light's own position
     */
    LightRay getLightRay(Point3D p);

    /**
     * The shadow ray of a hit point: the ray towards the light, made by
     * {@link LocalGeometry#spawnLightRay} so that it is corrected for acne on the surface
     * the point lies on.
     *
     * @param from a lit hit point
     * @return the ray from {@code from} towards the light, or null when {@code from} is the
     *         light's own position
     * @implSpec the default takes the direction and distance of {@link #getLightRay(Point3D)};
     *           the built-in sources compute them directly.
     */
    default LightRay lightRayFrom(LocalGeometry from) {
        LightRay r = getLightRay(from);
        return r == null ? null : from.spawnLightRay(r.getDirection(), r.getLight(), r.getDistance());
    }

    /** @return the colour of the light, its greatest contribution to any point */
    RGB getMax();
}
