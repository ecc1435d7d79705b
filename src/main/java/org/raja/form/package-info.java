/**
 * Forms: closed point sets with an outer unit normal on their boundary.
 * {@link org.raja.form.BasicForm} is the base of the elementary forms
 * ({@link org.raja.form.Plane}, {@link org.raja.form.Sphere},
 * {@link org.raja.form.Cylinder}, {@link org.raja.form.Cone}) and of users' own.
 *
 * <h2>Contract of a basic form</h2>
 * An implementation supplies four things, all on primitive coordinates so that the hot
 * path allocates nothing:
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
 *     roots the line is either inside or outside.</li>
 * </ol>
 *
 * <h2>Exact acne correction</h2>
 * There is no epsilon. {@link org.raja.form.BasicForm#intersections} keeps the roots with
 * {@code 0 < t < tMax}; when the ray starts on a hit point of this very form (the same
 * object) it also rejects a root whose outer normal faces the same way as the normal at
 * the start, relative to the direction (the product of the two dot products is positive):
 * that root is the starting point found again. The rule is exact for forms that a line
 * crosses at most twice with opposite orientations (planes and quadrics); a form that a
 * line may cross more often must make sure the crossing it starts from is the only one
 * near t = 0 with that orientation, or override the filtering. A ray starting on a plane
 * never hits that plane.
 *
 * <p>Containment of a form's own hit points is decided by identity, not arithmetic:
 * {@code contains} is true and {@code strictlyContains} false for a
 * {@link org.raja.geometry.LocalGeometry} that lies on this form.
 *
 * <p>All forms are immutable and thread-safe.
 */
package org.raja.form;
