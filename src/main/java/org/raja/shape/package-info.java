/**
 * The root of the shape hierarchy: {@link org.raja.shape.Shape3D} (intersection with
 * light rays, closed and open containment), and the per-thread state of the tracer's
 * first phase ({@link org.raja.intersection.IntersectionState}, {@link org.raja.intersection.Hit}).
 *
 * <h2>Two-phase intersection</h2>
 * Phase one finds the nearest distance along a ray and what was hit there (the basic
 * form, the textured leaf that supplies the piece of boundary, whether an odd number of
 * complements flips it, the solid and the volumes on each side) and records it in a
 * mutable {@link org.raja.intersection.Hit} owned by the calling thread. It allocates nothing
 * per ray. Phase two, only for the hit that is shaded, turns that record into a
 * {@link org.raja.geometry.SolidLocalGeometry}, whose normal and textures are computed
 * when first asked for. Shadow rays never leave phase one.
 *
 * <p>The low-level methods that take an {@code IntersectionState} are public because the
 * families live in separate packages; they are the tracer's hot path, not a convenience
 * API. Users call {@code intersection(Ray)} and {@code intersects(LightRay)}.
 */
package org.raja.shape;

