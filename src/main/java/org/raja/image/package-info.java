/**
 * Images: the float raster of a render and its window, quantisation, the PNG, PFM and JPEG
 * codecs ({@link org.raja.image.ImageEncoder}) and image comparison; knows nothing of scenes or rendering.
 */
package org.raja.image;
