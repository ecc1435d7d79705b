/**
 * Textures: {@link org.raja.texture.Texture} gives the
 * {@link org.raja.texture.LocalTexture} (the reflection and transmission coefficients) at
 * a point. {@link org.raja.texture.PlainTexture} is the same everywhere;
 * {@link org.raja.texture.DamierTexture} is the original's checkerboard of the x–y plane.
 * All are immutable and thread-safe.
 */
package org.raja.texture;
