package org.raja.volume;

import org.raja.Limits;
import org.raja.Point3D;

/** A volume with the same refractive index everywhere. */
public final class IsotropicVolume implements Volume {
    /** The vacuum (index 1), the default volume of a solid and of a world. */
    public static final IsotropicVolume VACUUM = new IsotropicVolume(1.0);

    private final double n;

    /**
     * @param n the refractive index; the original accepted any number (its scenes use 0
     *        for opaque solids), so only NaN, infinities and magnitudes beyond
     *        {@link Limits#MAX_MAGNITUDE} (which a scene file cannot hold) are rejected here
     * @throws IllegalArgumentException when {@code n} is not finite or beyond the bound
     */
    public IsotropicVolume(double n) {
        this.n = Limits.requireWithin(n, "refractive index");
    }

    /** @return the refractive index */
    public double getIndex() {
        return n;
    }

    @Override
    public double refractiveIndex(Point3D p) {
        return n;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof IsotropicVolume && Double.compare(((IsotropicVolume) o).n, n) == 0;
    }

    @Override
    public int hashCode() {
        return Double.hashCode(n);
    }

    @Override
    public String toString() {
        return "IsotropicVolume[" + n + "]";
    }
}
