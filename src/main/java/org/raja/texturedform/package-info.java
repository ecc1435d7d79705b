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
 * <h2>Boxes and the compiled path</h2>
 * A composite skips the members whose box a ray misses, and an intersection its whole tree.
 * A box only culls: it must hold every point the forms' own containment tests accept, and
 * then a looser one changes no answer. An intersection's box is that of its members' boxes,
 * tightened where a cylinder or a cone lies between planes across its axis (the box of its
 * end disks, widened by a billionth of the coordinates' size: far more than those tests'
 * rounding). A small tree of the built-in forms is compiled, when first asked, to flat arrays
 * that give the same answers by the same calls on the same forms, without a virtual call per
 * node or candidate; other trees, forms of the user's, and rays through a point of several
 * leaves take the object path described above.
 *
 * <p>All textured forms are immutable and thread-safe; the scratch space of the search is
 * the caller's {@link org.raja.intersection.IntersectionState}.
 */
package org.raja.texturedform;

