package org.raja;

/**
 * A piece of boundary with an outer unit normal: what a hit point lies on, and what a ray
 * spawned from a hit point starts on.
 *
 * <p>A surface is compared by identity. The exact acne correction rests on it: a ray that
 * starts on a surface (see {@link Ray#getOriginSurface()}) rejects a candidate hit on that
 * same surface whose normal faces the direction the same way as at the start, because that
 * candidate is the starting point found again. Every basic form is a surface; a form of
 * another kind takes part in the correction by being one.
 */
public interface Surface {
    /**
     * The outer normal at a point of the surface.
     *
     * @param x point x
     * @param y point y
     * @param z point z
     * @return the outer unit normal there
     */
    Vector3D normal(double x, double y, double z);
}
