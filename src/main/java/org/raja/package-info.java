/**
 * Raja: a ray-tracing library faithful to the 2001 Raja ray tracer.
 *
 * <p>This package holds the immutable values every other package uses:
 * {@link org.raja.Point3D points}, {@link org.raja.Vector3D vectors},
 * {@link org.raja.RGB colours}, {@link org.raja.Ray rays} and
 * {@link org.raja.LightRay light rays}. The shape families live in their own
 * packages, named after the interfaces of the original:
 * {@link org.raja.shape} ({@code Shape3D}), {@link org.raja.form}
 * ({@code Form}), {@link org.raja.texturedform} ({@code TexturedForm}),
 * {@link org.raja.solid} ({@code Solid}), {@link org.raja.volume}
 * ({@code Volume}), {@link org.raja.geometry} ({@code LocalGeometry}),
 * {@link org.raja.texture} ({@code Texture}), {@link org.raja.light} and
 * {@link org.raja.renderer}.
 *
 * <p>All values are immutable and thread-safe. Invalid arguments (NaN or
 * infinite coordinates, zero-length directions) raise
 * {@link java.lang.IllegalArgumentException}.
 */
package org.raja;
