/**
 * Phase one of the two-phase intersection: the per-thread, allocation-free state of the
 * search for the nearest hit ({@link org.raja.intersection.IntersectionState},
 * {@link org.raja.intersection.Hit}, {@link org.raja.intersection.CoincidentForms}) and the
 * bounding-volume hierarchies that prune it ({@link org.raja.intersection.Bvh},
 * {@link org.raja.intersection.MemberIndex}).
 *
 * <h2>Two-phase intersection</h2>
 * Phase one finds the nearest distance along a ray and what was hit there (the basic
 * form, the textures of the textured leaf that supplies the piece of boundary, whether an
 * odd number of complements flips it, the member and the volumes on each side) and records
 * it in a mutable {@link org.raja.intersection.Hit} owned by the calling thread. It
 * allocates nothing per ray. Phase two, only for the hit that is shaded, turns that record
 * into a {@link org.raja.geometry.SolidLocalGeometry}
 * ({@link org.raja.intersection.Hit#toSolidLocalGeometry}), whose normal and textures are
 * computed when first asked for. Shadow rays never leave phase one.
 *
 * <p>The families above (textured forms, solids) take an {@code IntersectionState} in their
 * low-level methods; those are public because the families live in separate packages. They
 * are the tracer's hot path, not a convenience API: users call {@code intersection(Ray)} and
 * {@code intersects(LightRay)}.
 */
package org.raja.intersection;
