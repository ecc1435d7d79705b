/**
 * Forms: closed point sets with an outer unit normal on their boundary.
 * {@link org.raja.form.BasicForm} is the base of the elementary forms
 * ({@link org.raja.form.Plane}, {@link org.raja.form.Sphere},
 * {@link org.raja.form.Cylinder}, {@link org.raja.form.Cone}, and the quartic
 * {@link org.raja.form.Torus} with its {@link org.raja.math.QuarticSolver}) and of users' own
 * ({@code docs/extending.md} walks through one).
 *
 * <h2>Contract of a basic form</h2>
 * An implementation supplies these, all on primitive coordinates so that the hot path
 * allocates nothing:
 * <ol>
 * <li>{@link org.raja.form.BasicForm#roots roots}: every parameter t at which the line
 *     {@code o + t d} (d a unit vector) crosses the boundary, in ascending order, at most
 *     {@link org.raja.form.BasicForm#maxRoots()} of them, negative ones included; a
 *     tangent contact may be reported as a double root or omitted;</li>
 * <li>{@link org.raja.form.BasicForm#normal normal}: the outer unit normal at a boundary
 *     point;</li>
 * <li>{@link org.raja.form.BasicForm#closedContains closedContains} and
 *     {@link org.raja.form.BasicForm#openContains openContains}: membership of the closed
 *     set and of its interior, which must agree with the roots: between two consecutive
 *     roots the line is either inside or outside;</li>
 * <li>{@link org.raja.form.BasicForm#bounds bounds}: a box holding the whole form, finite
 *     when the form is bounded, so that the acceleration structures can skip it
 *     ({@link org.raja.shape.Bounds#INFINITE}, the default, is always correct);</li>
 * <li>for a form that a line may cross more than twice,
 *     {@link org.raja.form.BasicForm#rootsFromOwnSurface rootsFromOwnSurface}: see below.</li>
 * </ol>
 *
 * <h2>Exact acne correction</h2>
 * There is no epsilon. {@link org.raja.form.BasicForm#intersections} keeps the roots with
 * {@code 0 < t < tMax}. When the ray starts on a hit point of this very form (the same
 * object), the roots come from {@link org.raja.form.BasicForm#rootsFromOwnSurface}, whose
 * job is to remove the starting point. Its default is the original rule: reject a root whose
 * outer normal faces the same way as the normal at the start, relative to the direction
 * (the product of the two dot products is positive): that root is the starting point found
 * again. A ray starting on a plane never hits that plane.
 *
 * <h2>The rule generalised</h2>
 * The orientation rule is exact only for forms that a line crosses at most twice, with
 * opposite orientations (planes and quadrics): there the only other crossing faces the other
 * way. A line may cross a quartic four times, and orientations alternate along it (in, out,
 * in, out), so a genuine crossing further along may face the same way as the start: a ray
 * leaving a torus's tube into the hole enters the far side and leaves it again, and that
 * last crossing faces like the start. What holds for every form is this:
 * <ol>
 * <li>t = 0 is a root of the line's equation written from the ray's own origin. Remove it
 *     exactly: for a polynomial, set the constant coefficient to zero and divide by t
 *     (deflation); the remaining roots are the other crossings, whatever their
 *     orientation;</li>
 * <li>since crossings alternate, the first crossing ahead cannot face the way the start does.
 *     If it does, it is the other half of a near-double root at a start where the ray
 *     leaves almost tangentially: reject it, and only it.</li>
 * </ol>
 * For a quadric the two steps give the original rule. {@link org.raja.form.Torus} overrides
 * {@code rootsFromOwnSurface} with them; a user's form that a line may cross more than twice
 * should do the same (or otherwise make sure the start is removed and nothing else).
 *
 * <p>Containment of a form's own hit points is decided by identity, not arithmetic:
 * {@code contains} is true and {@code strictlyContains} false for a
 * {@link org.raja.geometry.LocalGeometry} that lies on this form.
 *
 * <h2>Coincident surfaces</h2>
 * Two forms that are the same surface ({@link org.raja.form.BasicForm#isSameSurface}) are one
 * boundary, as one form shared through a label is: a point found on either is on both
 * ({@code contains} true, {@code strictlyContains} false, whatever rounding says), and a ray
 * that starts on one has that start removed from the other's roots by the acne rule, with the
 * other form's own normal. Where the two face each other at the start (normals opposite: a
 * block standing on the floor, its bottom face's normal down, the floor's up), a ray going
 * into the other form's region meets it at once, at the smallest positive distance
 * ({@link java.lang.Double#MIN_VALUE}), and a ray turning back does not: the limit of a gap
 * between the two closing to nothing, which a scene renders the same, pixel for pixel, as
 * with the gap at 1e-9 or 1e-12 (the aggregate orders two hits at exactly the same distance on
 * one shared surface the same way: the solid left before the solid entered). Detected exactly,
 * from the forms' fields, without any tolerance:
 * <ul>
 * <li>{@link org.raja.form.Plane}: unit normals equal or opposite, and the same offset
 *     {@code n · origin} (after turning the normal so that its first non-zero component is
 *     positive). Always detected for planes along the axes, and for planes given by the
 *     same origin; two descriptions of one tilted plane whose normals or offsets round
 *     differently are two planes, as before;</li>
 * <li>{@link org.raja.form.Sphere}: the same centre and radius;</li>
 * <li>{@link org.raja.form.Cylinder}: the same radius, unit axes equal or opposite, and the
 *     same point of the axis nearest the origin of coordinates;</li>
 * <li>not {@link org.raja.form.Cone} or {@link org.raja.form.Torus}, nor a user's form unless
 *     it overrides {@code isSameSurface} (the default is the form itself). A sphere resting
 *     on a plane touches it at a point, not along a surface: nothing to detect, and it
 *     renders.</li>
 * </ul>
 * Where the two forms' normals agree (the same region on the same side: two solids sharing
 * a volume, or a solid filling a hole that a complement cuts), only the start is removed.
 * Between two transparent solids, the aggregate ({@code org.raja.solid.Aggregate}) makes such a
 * face one interface instead: the solid beyond is the hit's outer volume, and the transmitted
 * ray starts on that solid's own form, where this rule adds nothing.
 *
 * <h2>Contract of a general form</h2>
 * A {@link org.raja.form.Form} need not be a basic form (a gaseous, fractal or mesh form, say).
 * {@code BasicTexturedForm(Form, Texture[, Texture])} takes any form, on these terms:
 * <ol>
 * <li>{@link org.raja.form.Form#intersection intersection(ray)} returns the nearest point
 *     of the boundary with t &gt; 0, as a {@link org.raja.geometry.LocalGeometry} naming the
 *     {@link org.raja.Surface} it lies on (whose {@code normal} is the outer unit normal
 *     there, reversed when the geometry is flipped), or null;</li>
 * <li>the acne rule: when {@link org.raja.Ray#getOriginSurface()} is that surface, the ray
 *     starts on a hit point of this form, and {@code intersection} must not return that
 *     starting point again (for a form a line crosses at most twice, the orientation rule
 *     above does it: reject a candidate whose normal dotted with the direction has the sign
 *     of {@link org.raja.Ray#getOriginDot()}). Reflected, refracted and shadow rays from the
 *     form's hits carry its surface, made by {@code LocalGeometry.spawnRay};</li>
 * <li>{@code contains} and {@code strictlyContains} are membership of the closed set and of
 *     its interior, consistent with the boundary; for a {@code LocalGeometry} on the form
 *     they should be true and false by identity (they are given the point itself when
 *     asked through {@code BasicTexturedForm.contains(Point3D)}; the tests on coordinates
 *     used inside an aggregate give them a plain point with the same coordinates);</li>
 * <li>{@code intersects(lightRay)}: whether a boundary point lies on the ray strictly before
 *     the light (the tracer's shadows do not call it: they use {@code intersection});</li>
 * <li>it is immutable and thread-safe, like every form.</li>
 * </ol>
 * Such a form takes part in shading (its textures, normal and volumes), in shadows and
 * reflections (through the acne rule), in a {@code BasicSolid}, under a
 * {@code Complement}, and in an {@code Aggregate} with its priorities. Its bounds are
 * unknown, so it is visited by every ray (it counts as unbounded). It cannot be a member
 * of a {@code Union} or an {@code Intersection}: those need every crossing of each leaf
 * along the ray, with primitive-coordinate roots and containment of the candidate points
 * by identity ({@link org.raja.form.FormSet}), which only a basic form gives; they refuse
 * it with an {@link IllegalArgumentException} when built. A form that should take part in
 * constructive geometry extends {@link org.raja.form.BasicForm}. Phase one asks a general
 * form's {@code intersection}, which may allocate; basic forms keep their allocation-free
 * path.
 *
 * <p>All forms are immutable and thread-safe.
 */
package org.raja.form;

