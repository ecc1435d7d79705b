package org.raja.image;

import java.awt.image.BufferedImage;
import java.util.Objects;

/**
 * The linear, unclamped colours of a render, in single precision, with a coverage
 * (alpha) channel: the fraction of a pixel's camera rays that hit a solid (0 where the
 * primary rays miss everything, 1 where they all hit). Rows run top to bottom.
 *
 * <p>A raster may be a window (a {@link Region}) of a larger image: {@link #getX()},
 * {@link #getY()}, {@link #getFullWidth()} and {@link #getFullHeight()} tell where it lies.
 * The arrays are the raster's own and are mutable: the raster is not thread-safe.
 */
public final class FloatRaster {
    /**
     * The most pixels of an image Raja renders, reads as a tile or merges (2^28: a 16384x16384
     * image), so that its rasters stay within Java's arrays and a crafted size is refused
     * before anything is allocated.
     */
    public static final long MAX_PIXELS = 1L << 28;

    private final int width;
    private final int height;
    private final int x;
    private final int y;
    private final int fullWidth;
    private final int fullHeight;
    private final float[] rgb;
    private final float[] alpha;

    /**
     * A black, transparent raster covering a whole image.
     *
     * @param width columns
     * @param height rows
     */
    public FloatRaster(int width, int height) {
        this(new Region(0, 0, width, height), width, height);
    }

    /**
     * A black, transparent raster for a window of an image.
     *
     * @param window the window
     * @param fullWidth width of the full image
     * @param fullHeight height of the full image
     * @throws IllegalArgumentException when the window does not lie inside the image
     */
    public FloatRaster(Region window, int fullWidth, int fullHeight) {
        Objects.requireNonNull(window, "window");
        if (!window.fitsIn(fullWidth, fullHeight)) {
            throw new IllegalArgumentException("window " + window + " outside the " + fullWidth + "x" + fullHeight + " image");
        }
        this.width = window.getWidth();
        this.height = window.getHeight();
        this.x = window.getX();
        this.y = window.getY();
        this.fullWidth = fullWidth;
        this.fullHeight = fullHeight;
        this.rgb = new float[Math.multiplyExact(3, Math.multiplyExact(width, height))];
        this.alpha = new float[width * height];
    }

    /** @return columns */
    public int getWidth() {
        return width;
    }

    /** @return rows */
    public int getHeight() {
        return height;
    }

    /** @return the column of the full image where this raster starts */
    public int getX() {
        return x;
    }

    /** @return the row of the full image where this raster starts */
    public int getY() {
        return y;
    }

    /** @return width of the full image */
    public int getFullWidth() {
        return fullWidth;
    }

    /** @return height of the full image */
    public int getFullHeight() {
        return fullHeight;
    }

    /** @return the window of the full image this raster holds */
    public Region getWindow() {
        return new Region(x, y, width, height);
    }

    /** @return whether this raster is only part of the image */
    public boolean isPartial() {
        return x != 0 || y != 0 || width != fullWidth || height != fullHeight;
    }

    /** @return red, green, blue of each pixel, row by row from the top: {@code 3·(j·W + i) + c} */
    public float[] getRgb() {
        return rgb;
    }

    /** @return the coverage of each pixel, {@code j·W + i} */
    public float[] getAlpha() {
        return alpha;
    }

    /**
     * @param i column
     * @param j row
     * @param c channel: 0 red, 1 green, 2 blue
     * @return the linear, unclamped value
     */
    public float get(int i, int j, int c) {
        return rgb[3 * (j * width + i) + c];
    }

    /**
     * @param i column
     * @param j row
     * @return the coverage
     */
    public float getAlpha(int i, int j) {
        return alpha[j * width + i];
    }

    /**
     * The 8-bit image of these colours by the original's rule ({@link Quantization#toChannel}):
     * identical to the 8-bit render of the same pixels.
     *
     * @return an 8-bit RGB image
     */
    public BufferedImage toImage() {
        int[] px = new int[width * height];
        for (int p = 0; p < px.length; p++) {
            px[p] = Quantization.toPixel(rgb[3 * p], rgb[3 * p + 1], rgb[3 * p + 2]);
        }
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        image.setRGB(0, 0, width, height, px, 0, width);
        return image;
    }
}
