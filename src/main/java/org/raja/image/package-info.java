/**
 * Images and their output: the linear floating-point {@link org.raja.image.FloatRaster} a
 * render fills, the {@link org.raja.image.Region} of the image it covers, the 8- and 16-bit
 * encodings, PNG and PFM writing with tile metadata and merging
 * ({@link org.raja.image.ImageOutput}), and {@link org.raja.image.ImageComparison}, the
 * measures of how close two images are. Knows nothing of scenes or rendering.
 */
package org.raja.image;
