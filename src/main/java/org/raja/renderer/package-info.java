/**
 * Rendering a {@link org.raja.scene.Scene} (a {@link org.raja.scene.World} and a
 * {@link org.raja.scene.Camera}): the original's
 * {@link org.raja.renderer.AdvancedRayTracer}, the samplers
 * ({@link org.raja.renderer.BasicSampler}, {@link org.raja.renderer.GridSampler} for the
 * original's naive supersampling, {@link org.raja.renderer.DiadicSampler}, and beyond the
 * original {@link org.raja.renderer.AdaptiveSampler} and {@link org.raja.renderer.SobolSampler})
 * and the {@link org.raja.renderer.Renderer}, which renders in parallel into a
 * {@link java.awt.image.BufferedImage}, a {@link org.raja.image.FloatRaster} or a PNG file. The renderer hands each tile to its
 * sampler as a block ({@link org.raja.renderer.Sampler#block}), so that a sampler may share
 * rays between neighbouring pixels; a pixel's colour still depends on its position alone.
 * {@link org.raja.renderer.Samplers} names the samplers, and
 * {@link org.raja.renderer.RenderOptions#recommended()} gives the settings of
 * {@code raja render}. A render reports its progress to one
 * {@link org.raja.renderer.RenderListener} and its figures (rays by kind, times, memory) in
 * one {@link org.raja.renderer.RenderStatistics}.
 *
 * <p>A pixel's colour is clamped to 1 per channel and quantised as
 * {@code floor(v·255 + 0.5)} in single precision, without gamma, as in the original
 * ({@link org.raja.image.Quantization}); files are written by {@link org.raja.image.ImageEncoder}.
 * The pixels do not depend on the number of threads.
 *
 * <p>Scenes are immutable and may be rendered by several threads and renderers at once;
 * each render thread has its own {@link org.raja.renderer.TraceContext}.
 */
package org.raja.renderer;

