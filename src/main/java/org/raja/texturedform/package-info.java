/**
 * Textured forms and constructive solid geometry.
 *
 * <p>{@link org.raja.texturedform.BasicTexturedForm} dresses a basic form with an inner and
 * an outer texture; {@link org.raja.texturedform.Complement} is the closure of the outside
 * of a textured form (normal reversed, textures swapped);
 * {@link org.raja.texturedform.Union} and {@link org.raja.texturedform.Intersection}
 * (both {@link org.raja.texturedform.CompositeForm}s) are the set union and intersection
 * of their members. The boundary of a result keeps the textures and normal of the member
 * that supplies that piece of boundary.
 *
 * <h2>How the nearest boundary point is found</h2>
 * A composite collects every crossing of every leaf along the ray (each already
 * acne-corrected by its basic form), sorts them, and returns the first that lies on the
 * boundary of the whole: for a union, a point on a member's boundary that no other member
 * strictly contains; for an intersection, a point on a member's boundary that every other
 * member contains (the original's non-regularised rule). Containment of a candidate by
 * the form it lies on is decided by identity, so a coincident surface reused through a
 * label is never lost to rounding. Any method returning the nearest true boundary point
 * is faithful to the original's walk from boundary to boundary; this one does no
 * restarting and keeps every distance measured from the ray's own origin.
 *
 * <p>All textured forms are immutable and thread-safe; the scratch space of the search is
 * the caller's {@link org.raja.intersection.IntersectionState}.
 */
package org.raja.texturedform;

