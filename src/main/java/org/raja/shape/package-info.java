/**
 * The root of the shape hierarchy: {@link org.raja.shape.Shape3D} (intersection with
 * light rays, closed and open containment), and {@link org.raja.shape.Bounds}, the
 * axis-aligned box every shape can report so that acceleration structures skip it.
 *
 * <p>This package sits below every family: it knows the root values and nothing else.
 * The per-thread state of the two-phase intersection lives in {@code org.raja.intersection}.
 */
package org.raja.shape;
