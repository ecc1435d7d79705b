/**
 * Textures: {@link org.raja.texture.Texture} gives the
 * {@link org.raja.texture.LocalTexture} (the reflection and transmission coefficients) at
 * a point. {@link org.raja.texture.PlainTexture} is the same everywhere;
 * {@link org.raja.texture.DamierTexture} is the original's checkerboard of the x–y plane,
 * {@link org.raja.texture.HamierTexture} and {@link org.raja.texture.MamierTexture} its two
 * other patterns of square cells (diagonal chains on one side of a diagonal, and diagonal
 * bands).
 * All are immutable and thread-safe.
 */
package org.raja.texture;
