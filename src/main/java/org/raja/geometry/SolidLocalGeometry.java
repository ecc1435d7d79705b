package org.raja.geometry;

import org.raja.Ray;
import org.raja.Surface;
import org.raja.Vector3D;
import org.raja.texture.Texture;
import org.raja.volume.Volume;

/**
 * A hit point of a solid: adds the refractive indices of the inner and outer volumes.
 * Either may be undefined (reported as NaN by the getters, and true by
 * {@link #inVolumeUndefined()} / {@link #outVolumeUndefined()}); the world replaces
 * undefined indices by its ambient index.
 *
 * <p>The indices are those of the volumes at this very point: a volume is asked with this
 * geometry (a {@link org.raja.Point3D} that knows the surface it lies on, so that a solid
 * used as a volume decides its containment of the point exactly), as the original did.
 */
public final class SolidLocalGeometry extends TexturedLocalGeometry {
    private final double innerIndex;
    private final double outerIndex;
    private final Surface farSurface;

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
        this(x, y, z, surface, flipped, innerTexture, outerTexture, innerIndex, outerIndex, null);
    }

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
     * @param farSurface the surface of the solid on the far side of a shared face crossed
     *        through one interface (see {@link #spawnTransmittedRay}), or null
     */
    public SolidLocalGeometry(double x, double y, double z, Surface surface, boolean flipped,
            Texture innerTexture, Texture outerTexture, double innerIndex, double outerIndex, Surface farSurface) {
        super(x, y, z, surface, flipped, innerTexture, outerTexture);
        this.innerIndex = innerIndex;
        this.outerIndex = outerIndex;
        this.farSurface = farSurface;
    }

    /**
     * A hit point whose indices are those of its volumes at this very point: each volume is
     * asked with this geometry itself, here, and a side whose volume is undefined (null, or
     * answering NaN) takes the ambient volume's index there.
     *
     * @param x hit point x
     * @param y hit point y
     * @param z hit point z
     * @param surface the surface the point lies on
     * @param flipped whether the outer normal is the reverse of the surface's
     * @param innerTexture the texture of the inner side
     * @param outerTexture the texture of the outer side
     * @param innerVolume the volume of the inner side, or null when undefined
     * @param outerVolume the volume of the outer side, or null when undefined
     * @param ambient the volume that fills what no solid defines
     */
    public SolidLocalGeometry(double x, double y, double z, Surface surface, boolean flipped,
            Texture innerTexture, Texture outerTexture, Volume innerVolume, Volume outerVolume, Volume ambient) {
        this(x, y, z, surface, flipped, innerTexture, outerTexture, innerVolume, outerVolume, ambient, null);
    }

    /**
     * A hit point as {@link #SolidLocalGeometry(double, double, double, Surface, boolean,
     * Texture, Texture, Volume, Volume, Volume)}, on a face that two touching solids share and
     * that the ray crosses through one interface (see {@link #spawnTransmittedRay}).
     *
     * @param x hit point x
     * @param y hit point y
     * @param z hit point z
     * @param surface the surface the point lies on
     * @param flipped whether the outer normal is the reverse of the surface's
     * @param innerTexture the texture of the inner side
     * @param outerTexture the texture of the outer side
     * @param innerVolume the volume of the inner side, or null when undefined
     * @param outerVolume the volume of the outer side, or null when undefined
     * @param ambient the volume that fills what no solid defines
     * @param farSurface the surface of the solid on the far side, which is the same surface as
     *        {@code surface}, or null for a face no solid shares
     */
    public SolidLocalGeometry(double x, double y, double z, Surface surface, boolean flipped,
            Texture innerTexture, Texture outerTexture, Volume innerVolume, Volume outerVolume, Volume ambient,
            Surface farSurface) {
        super(x, y, z, surface, flipped, innerTexture, outerTexture);
        this.innerIndex = indexHere(innerVolume, ambient);
        this.outerIndex = indexHere(outerVolume, ambient);
        this.farSurface = farSurface;
    }

    /**
     * The ray that the refraction sends through the boundary. On a face that two touching
     * transparent solids share, it starts on the far solid's own form, as if it came from
     * inside that solid, so that the face is one interface between the two indices (not two
     * with a gap of the ambient index between them); elsewhere it is {@link #spawnRay}.
     *
     * @param direction its direction, of any non-zero finite length
     * @return the ray
     */
    public Ray spawnTransmittedRay(Vector3D direction) {
        if (farSurface == null) {
            return spawnRay(direction);
        }
        return new Ray(this, direction, farSurface, farSurface.normal(getX(), getY(), getZ()));
    }

    /**
     * {@link #spawnTransmittedRay(Vector3D)} with the direction's components.
     *
     * @param dx direction x
     * @param dy direction y
     * @param dz direction z, of any non-zero finite length
     * @return the transmitted ray
     */
    public Ray spawnTransmittedRay(double dx, double dy, double dz) {
        if (farSurface == null) {
            return spawnRay(dx, dy, dz);
        }
        return new Ray(this, dx, dy, dz, farSurface, farSurface.normal(getX(), getY(), getZ()));
    }

    /** @return the far solid's surface of a shared face crossed through one interface, or null */
    public Surface getFarSurface() {
        return farSurface;
    }

    private double indexHere(Volume v, Volume ambient) {
        double n = v == null ? Double.NaN : v.refractiveIndex(this);
        return Double.isNaN(n) ? ambient.refractiveIndex(this) : n;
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


}
