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

    /**
     * Whether light may travel through a volume, as far as can be told when it is built: false
     * for an {@link IsotropicVolume} of index 0 or less (refraction needs a positive index on
     * both sides; the original's opaque solids use 0, which is allowed where no light enters),
     * true for any other volume. The world's ambient volume, and the volume of a solid that lets
     * light through, must be such a volume: the one rule the constructors of {@code World} and
     * {@code BasicSolid} and, through them, the scene reader apply.
     *
     * @param v a volume
     * @return whether light may travel through it
     */
    static boolean mayCarryLight(Volume v) {
        return !(v instanceof IsotropicVolume) || ((IsotropicVolume) v).getIndex() > 0;
    }
}
