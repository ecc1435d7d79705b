package org.raja.image;

import java.awt.image.BufferedImage;

/**
 * Measures of how far an image is from a reference of the same size, in 8-bit RGB: the
 * filtered PSNR, the largest channel difference and the share of pixels off by more than a
 * tolerance. Immutable.
 *
 * <p>Filtered PSNR: both images are box-filtered 2x2 (each 2x2 block of pixels averaged per
 * channel, an odd last row or column dropped), and {@code 10 log10(255^2 / MSE)} is taken of
 * the mean squared difference of the filtered channels, infinite when they are equal. The
 * filter forgives a chaotic pixel (a checker edge on a pixel centre flips with the last bits of
 * a ray) that a per-pixel measure would count in full.
 */
public final class ImageComparison {
    private final double filteredPsnr;
    private final int maxDifference;
    private final double shareOff;

    private ImageComparison(double filteredPsnr, int maxDifference, double shareOff) {
        this.filteredPsnr = filteredPsnr;
        this.maxDifference = maxDifference;
        this.shareOff = shareOff;
    }

    /**
     * Compares two images.
     *
     * @param reference the reference image
     * @param image the image to measure, of the same size
     * @param tolerance a channel difference (in 1/255) beyond which a pixel counts as off
     * @return the measures
     * @throws IllegalArgumentException when the sizes differ
     */
    public static ImageComparison compare(BufferedImage reference, BufferedImage image, int tolerance) {
        int w = reference.getWidth();
        int h = reference.getHeight();
        if (image.getWidth() != w || image.getHeight() != h) {
            throw new IllegalArgumentException("image sizes differ: " + w + "x" + h + " and "
                    + image.getWidth() + "x" + image.getHeight());
        }
        int[] a = reference.getRGB(0, 0, w, h, null, 0, w);
        int[] b = image.getRGB(0, 0, w, h, null, 0, w);
        int max = 0;
        long off = 0;
        for (int k = 0; k < a.length; k++) {
            int d = maxChannelDifference(a[k], b[k]);
            max = Math.max(max, d);
            if (d > tolerance) {
                off++;
            }
        }
        return new ImageComparison(filteredPsnr(a, b, w, h), max, a.length == 0 ? 0 : (double) off / a.length);
    }

    /**
     * Measures recorded earlier (read back from a report, for instance).
     *
     * @param filteredPsnr the PSNR after a 2x2 box filter, in dB
     * @param maxDifference the largest channel difference, in 1/255
     * @param shareOff the share of pixels off by more than the tolerance
     * @return the measures
     */
    public static ImageComparison of(double filteredPsnr, int maxDifference, double shareOff) {
        return new ImageComparison(filteredPsnr, maxDifference, shareOff);
    }

    /**
     * The PSNR between two images after a 2x2 box filter (each 2x2 block averaged per
     * channel; an odd last row or column is dropped).
     *
     * @param reference the reference image
     * @param image the image to measure, of the same size
     * @return the PSNR in dB, infinite when the filtered images are equal
     */
    public static double filteredPsnr(BufferedImage reference, BufferedImage image) {
        return compare(reference, image, 255).getFilteredPsnr();
    }

    private static double filteredPsnr(int[] a, int[] b, int w, int h) {
        int fw = w / 2;
        int fh = h / 2;
        if (fw == 0 || fh == 0) {
            return Double.POSITIVE_INFINITY;
        }
        double sum = 0;
        for (int y = 0; y < fh; y++) {
            for (int x = 0; x < fw; x++) {
                int p = 2 * y * w + 2 * x;
                for (int shift = 0; shift <= 16; shift += 8) {
                    double d = (block(a, p, w, shift) - block(b, p, w, shift)) / 4.0;
                    sum += d * d;
                }
            }
        }
        double mse = sum / (3.0 * fw * fh);
        return mse == 0 ? Double.POSITIVE_INFINITY : 10 * Math.log10(255.0 * 255.0 / mse);
    }

    private static int block(int[] px, int p, int w, int shift) {
        return channel(px[p], shift) + channel(px[p + 1], shift) + channel(px[p + w], shift)
                + channel(px[p + w + 1], shift);
    }

    private static int channel(int rgb, int shift) {
        return (rgb >> shift) & 0xff;
    }

    private static int maxChannelDifference(int a, int b) {
        int m = 0;
        for (int shift = 0; shift <= 16; shift += 8) {
            m = Math.max(m, Math.abs(channel(a, shift) - channel(b, shift)));
        }
        return m;
    }

    /** @return the PSNR after a 2x2 box filter, in dB (infinite for equal images) */
    public double getFilteredPsnr() {
        return filteredPsnr;
    }

    /** @return the largest channel difference, in 1/255 */
    public int getMaxDifference() {
        return maxDifference;
    }

    /** @return the share of pixels with some channel off by more than the tolerance, in [0, 1] */
    public double getShareOff() {
        return shareOff;
    }

    @Override
    public String toString() {
        return String.format(java.util.Locale.ROOT, "filtered PSNR %.2f dB, max difference %d, %.3f%% off",
                filteredPsnr, maxDifference, 100 * shareOff);
    }
}
