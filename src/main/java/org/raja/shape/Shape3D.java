package org.raja.shape;

import org.raja.LightRay;
import org.raja.Point3D;

/**
 * A closed region of space with a boundary, as in the original Raja: every shape can
 * tell whether its boundary lies on a light ray before the light, and whether it
 * contains a point (closed set) or contains it strictly (interior).
 *
 * <p>For a point that is a hit point of a basic form F (a
 * {@code org.raja.geometry.LocalGeometry} remembering F), F contains it and does not
 * contain it strictly, whatever rounding says.
 */
public interface Shape3D {
    /**
     * @param ray a ray towards a light
     * @return true when a boundary of this shape lies on the ray strictly before the light
     */
    boolean intersects(LightRay ray);

    /**
     * @param p a point
     * @return true when {@code p} belongs to the closed region
     */
    boolean contains(Point3D p);

    /**
     * @param p a point
     * @return true when {@code p} belongs to the interior of the region
     */
    boolean strictlyContains(Point3D p);
}
