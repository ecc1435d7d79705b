/**
 * Local geometries: what is known of a surface at a hit point, computed on demand.
 *
 * <p>{@link org.raja.geometry.LocalGeometry} is a {@link org.raja.Point3D} (the hit point)
 * that remembers the basic form it lies on and knows the outer unit normal there;
 * {@link org.raja.geometry.TexturedLocalGeometry} adds the local textures of the inner and
 * outer sides; {@link org.raja.geometry.SolidLocalGeometry} adds the refractive indices of
 * the inner and outer volumes, either of which may be undefined.
 *
 * <p>Normals and textures are computed when first asked for and then kept: a hit that is
 * never shaded never computes them. A ray built from a local geometry takes part in the
 * exact acne correction (see {@link org.raja.form}).
 */
package org.raja.geometry;

