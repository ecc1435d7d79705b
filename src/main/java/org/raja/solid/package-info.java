/**
 * Solids: textured forms filled with a {@link org.raja.volume.Volume}, and aggregates of
 * solids.
 *
 * <p>A {@link org.raja.solid.BasicSolid} reports, at each hit, its own volume on the inner
 * side and an undefined outer volume. An {@link org.raja.solid.Aggregate} resolves what
 * the ray meets where solids overlap through a {@link org.raja.solid.DirectedGraph} of
 * priorities ({@code major >> minor}): where solids overlap, the region belongs to the one
 * that has priority over every other solid containing it. Priority is not transitive; it
 * must be stated for each pair that overlaps.
 *
 * <h2>Resolution of a hit (the original's rule)</h2>
 * <ol>
 * <li>Take each member's nearest hit and order them by distance; H is the nearest.</li>
 * <li>S is the set of members that strictly contain H, plus the member hit at H if the ray
 *     leaves it there.</li>
 * <li>If S is empty, H is the answer (outer volume undefined).</li>
 * <li>Otherwise M is the member of S with priority over all others in S (when there is
 *     none, an {@link org.raja.solid.AmbiguousPriorityException} if a priority is stated
 *     for every pair of S, which happens exactly where all the solids of a cycle of
 *     priorities overlap, else an {@link org.raja.solid.UnknownPriorityException}), and the hits are
 *     walked in order: a hit on M is the answer (leaving M, its outer volume is the main
 *     member still strictly containing the point, undefined if none); a hit on a member
 *     with priority over M is the answer with outer volume M; a hit on a member M has
 *     priority over is hidden inside M and skipped; any other hit is an
 *     {@link org.raja.solid.UnknownPriorityException}.</li>
 * </ol>
 * The graph is checked when built: self-edges and opposite edges are rejected with a
 * message naming the solids. Cycles are accepted, as in the original: priority is pairwise,
 * so a cycle {@code a >> b >> c >> a} decides every point that not all three contain. Shadows use the resolved hit, so a boundary hidden inside a
 * solid of higher priority casts no shadow.
 *
 * <h2>Solids that touch</h2>
 * Two members whose boundaries share a face (forms that are the same surface: see
 * {@code org.raja.form}, "Coincident surfaces") share no volume, and need no priority: a point
 * of the face is strictly inside neither. Two hits at exactly the same distance on such a face
 * are ordered as a closing gap orders them: the member left before the member entered. Leaving
 * the main member there with no member around it, the ray crosses into the member beyond
 * through one interface when that member may let light through (it becomes the outer volume,
 * and its form the hit's far form, from which the transmitted ray starts); when it is opaque,
 * the outer index is the ambient one and the ray meets the opaque member's face at once.
 */
package org.raja.solid;

