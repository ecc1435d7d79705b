package org.raja.geometry;

import org.raja.LightRay;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Surface;
import org.raja.Vector3D;

/**
 * A hit point: a {@link Point3D} that remembers the {@link Surface} (the basic form) it
 * lies on and knows the outer unit normal of the shape there (the surface's own normal,
 * reversed when an odd number of complements lie between the form and the shape that was
 * hit). The normal is computed when first asked for.
 *
 * <p>Rays leaving a hit point are made here, by {@link #spawnRay} and
 * {@link #spawnLightRay}: they carry the surface and the dot product of its normal with
 * their direction, the data of the exact acne correction.
 */
public abstract class LocalGeometry extends Point3D {
    private final Surface surface;
    private final boolean flipped;
    private Vector3D formNormal;

    /**
     * @param x hit point x
     * @param y hit point y
     * @param z hit point z
     * @param surface the surface (basic form) the point lies on
     * @param flipped whether the shape's outer normal is the reverse of the form's
     */
    protected LocalGeometry(double x, double y, double z, Surface surface, boolean flipped) {
        super(x, y, z);
        if (surface == null) {
            throw new IllegalArgumentException("a local geometry needs the surface it lies on");
        }
        this.surface = surface;
        this.flipped = flipped;
    }

    /**
     * A local geometry of a bare form.
     *
     * @param x hit point x
     * @param y hit point y
     * @param z hit point z
     * @param surface the surface (basic form) the point lies on
     * @param flipped whether the outer normal is the reverse of the form's
     * @return the local geometry
     */
    public static LocalGeometry of(double x, double y, double z, Surface surface, boolean flipped) {
        return new LocalGeometry(x, y, z, surface, flipped) {
        };
    }

    /** @return the surface (basic form) this point lies on */
    public final Surface getSurface() {
        return surface;
    }

    /**
     * A ray leaving this point, corrected for acne on the surface the point lies on.
     *
     * @param direction its direction, of any non-zero finite length
     * @return the ray
     */
    public final Ray spawnRay(Vector3D direction) {
        return new Ray(this, direction, surface, getFormNormal());
    }

    /**
     * A ray from this point towards a light, corrected for acne on the surface the point
     * lies on.
     *
     * @param direction the direction towards the light
     * @param light the colour of the light
     * @param distance the distance to the light, positive, possibly infinite
     * @return the light ray
     */
    public final LightRay spawnLightRay(Vector3D direction, RGB light, double distance) {
        return new LightRay(this, direction, light, distance, surface, getFormNormal());
    }

    /**
     * {@link #spawnRay(Vector3D)} with the direction's components.
     *
     * @param dx direction x
     * @param dy direction y
     * @param dz direction z, of any non-zero finite length
     * @return the ray, starting on this point's surface
     */
    public final Ray spawnRay(double dx, double dy, double dz) {
        return new Ray(this, dx, dy, dz, surface, getFormNormal());
    }

    /**
     * {@link #spawnLightRay(Vector3D, RGB, double)} with the direction's components.
     *
     * @param dx direction x
     * @param dy direction y
     * @param dz direction z, towards the light, of any non-zero finite length
     * @param light the light arriving if nothing is in the way
     * @param distance the distance to the light
     * @return the light ray, starting on this point's surface
     */
    public final LightRay spawnLightRay(double dx, double dy, double dz, RGB light, double distance) {
        return new LightRay(this, dx, dy, dz, light, distance, surface, getFormNormal());
    }

    /** @return whether the outer normal is the reverse of the basic form's own */
    public final boolean isFlipped() {
        return flipped;
    }

    /** @return the basic form's own outer unit normal at this point */
    public final Vector3D getFormNormal() {
        Vector3D n = formNormal;
        if (n == null) {
            n = surface.normal(getX(), getY(), getZ());
            formNormal = n;
        }
        return n;
    }

    /** @return the outer unit normal of the shape that was hit, at this point */
    public final Vector3D getNormal() {
        return flipped ? getFormNormal().negate() : getFormNormal();
    }

    @Override
    public String toString() {
        return getClass().getSimpleName() + super.toString() + " on " + surface;
    }
}
