package org.raja.volume;

import org.raja.Point3D;

/** A volume of matter: its refractive index at each point. */
public interface Volume {
    /**
     * @param p a point
     * @return the refractive index there, or NaN where the volume leaves it undefined
     *         (an aggregate at a point none of its members holds)
     */
    double refractiveIndex(Point3D p);
}
