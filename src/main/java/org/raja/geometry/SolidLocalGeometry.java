package org.raja.geometry;

import org.raja.Surface;
import org.raja.texture.Texture;

/**
 * A hit point of a solid: adds the refractive indices of the inner and outer volumes.
 * Either may be undefined (reported as NaN by the getters, and true by
 * {@link #inVolumeUndefined()} / {@link #outVolumeUndefined()}); the world replaces
 * undefined indices by its ambient index.
 */
public final class SolidLocalGeometry extends TexturedLocalGeometry {
    private final double innerIndex;
    private final double outerIndex;

    /**
     * @param x hit point x
     * @param y hit point y
     * @param z hit point z
     * @param surface the surface (basic form) the point lies on
     * @param flipped whether the outer normal is the reverse of the form's
     * @param innerTexture the texture of the inner side
     * @param outerTexture the texture of the outer side
     * @param innerIndex the inner refractive index, NaN when undefined
     * @param outerIndex the outer refractive index, NaN when undefined
     */
    public SolidLocalGeometry(double x, double y, double z, Surface surface, boolean flipped,
            Texture innerTexture, Texture outerTexture, double innerIndex, double outerIndex) {
        super(x, y, z, surface, flipped, innerTexture, outerTexture);
        this.innerIndex = innerIndex;
        this.outerIndex = outerIndex;
    }

    /** @return the refractive index of the inner volume, NaN when undefined (the original's name) */
    public double getInRefractiveIndex() {
        return innerIndex;
    }

    /** @return the refractive index of the outer volume, NaN when undefined (the original's name) */
    public double getOutRefractiveIndex() {
        return outerIndex;
    }

    /** @return whether the inner index is undefined (the original's name) */
    public boolean inVolumeUndefined() {
        return Double.isNaN(innerIndex);
    }

    /** @return whether the outer index is undefined (the original's name) */
    public boolean outVolumeUndefined() {
        return Double.isNaN(outerIndex);
    }

    /**
     * @return the refractive index of the inner volume, NaN when undefined
     * @deprecated the original's name is {@link #getInRefractiveIndex()}
     */
    @Deprecated
    public double getInnerIndex() {
        return getInRefractiveIndex();
    }

    /**
     * @return the refractive index of the outer volume, NaN when undefined
     * @deprecated the original's name is {@link #getOutRefractiveIndex()}
     */
    @Deprecated
    public double getOuterIndex() {
        return getOutRefractiveIndex();
    }
}
