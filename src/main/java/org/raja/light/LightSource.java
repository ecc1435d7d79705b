package org.raja.light;

import org.raja.LightRay;
import org.raja.Point3D;
import org.raja.RGB;

/** A source of light. Immutable and thread-safe. */
public interface LightSource {
    /**
     * @param p a lit point (a hit point, for the acne correction of the shadow ray)
     * @return the ray from {@code p} towards the light, or null when {@code p} is the light's
     *         own position
     */
    LightRay lightRay(Point3D p);

    /** @return the colour of the light, its greatest contribution to any point */
    RGB getMax();
}
