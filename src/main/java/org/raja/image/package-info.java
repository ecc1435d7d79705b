/**
 * Images and their files: the linear float raster of a render ({@link org.raja.image.FloatRaster})
 * and the window of an image it covers ({@link org.raja.image.Region}); quantisation to 8 and
 * 16 bits ({@link org.raja.image.Quantization}); PNG and PFM writing, reading back and merging
 * tiles ({@link org.raja.image.ImageOutput}) through one way of writing files, checked before
 * the work and atomic where it can be ({@link org.raja.image.OutputFile},
 * {@link org.raja.image.AtomicFiles}); and image comparison ({@link org.raja.image.ImageComparison}).
 * Knows nothing of scenes or rendering.
 */
package org.raja.image;
