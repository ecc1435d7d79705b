package org.raja.volume;

import org.raja.Point3D;

/** A volume with the same refractive index everywhere. */
public final class IsotropicVolume implements Volume {
    /** The vacuum (index 1), the default volume of a solid and of a world. */
    public static final IsotropicVolume VACUUM = new IsotropicVolume(1.0);

    private final double n;

    /**
     * @param n the refractive index; the original accepted any number (its scenes use 0
     *        for opaque solids), so only NaN and infinities are rejected here
     * @throws IllegalArgumentException when {@code n} is not finite
     */
    public IsotropicVolume(double n) {
        if (!Double.isFinite(n)) {
            throw new IllegalArgumentException("refractive index must be finite, was " + n);
        }
        this.n = n;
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
