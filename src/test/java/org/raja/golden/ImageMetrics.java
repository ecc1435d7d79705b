package org.raja.golden;

import java.awt.image.BufferedImage;

/**
 * The two measures of faithfulness to the original's images, implemented once for every golden
 * test: at most {@value #MAX_NEIGHBOURHOOD_MISMATCH} of the pixels with some channel more than
 * {@value #NEIGHBOURHOOD_TOLERANCE}/255 from every pixel of the reference's 3x3 neighbourhood,
 * and a filtered PSNR (after a 2x2 box filter) of at least {@value #MIN_FILTERED_PSNR} dB.
 */
public final class ImageMetrics {
    /** Largest share of pixels allowed off their reference neighbourhood. */
    public static final double MAX_NEIGHBOURHOOD_MISMATCH = 0.003;
    /** Channel difference (in 1/255) beyond which a pixel is off its neighbourhood. */
    public static final int NEIGHBOURHOOD_TOLERANCE = 4;
    /** Smallest filtered PSNR allowed, in dB. */
    public static final double MIN_FILTERED_PSNR = 40.0;

    private ImageMetrics() {
    }

    /**
     * The share of pixels of {@code image} that have some channel off by more than
     * {@code tolerance} from every pixel of the 3x3 neighbourhood of {@code reference} at
     * the same position (the neighbourhood is cut at the image border).
     *
     * @param reference the reference image
     * @param image the image under test, of the same size
     * @param tolerance the allowed channel difference, in 1/255
     * @return the share of mismatching pixels, in [0, 1]
     */
    public static double neighbourhoodMismatch(BufferedImage reference, BufferedImage image, int tolerance) {
        checkSize(reference, image);
        int w = reference.getWidth();
        int h = reference.getHeight();
        long bad = 0;
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int p = image.getRGB(x, y);
                boolean matched = false;
                for (int dy = -1; dy <= 1 && !matched; dy++) {
                    for (int dx = -1; dx <= 1 && !matched; dx++) {
                        int rx = x + dx;
                        int ry = y + dy;
                        if (rx >= 0 && ry >= 0 && rx < w && ry < h) {
                            matched = maxChannelDifference(p, reference.getRGB(rx, ry)) <= tolerance;
                        }
                    }
                }
                if (!matched) {
                    bad++;
                }
            }
        }
        return (double) bad / ((double) w * h);
    }

    /**
     * The PSNR between two images after a 2x2 box filter (each 2x2 block averaged per
     * channel; an odd last row or column is dropped).
     *
     * @param reference the reference image
     * @param image the image under test, of the same size
     * @return the PSNR in dB, infinite when the filtered images are equal
     */
    public static double filteredPsnr(BufferedImage reference, BufferedImage image) {
        checkSize(reference, image);
        int w = reference.getWidth() / 2;
        int h = reference.getHeight() / 2;
        double sum = 0;
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                for (int shift = 0; shift <= 16; shift += 8) {
                    double a = block(reference, 2 * x, 2 * y, shift);
                    double b = block(image, 2 * x, 2 * y, shift);
                    sum += (a - b) * (a - b);
                }
            }
        }
        double mse = sum / (3.0 * w * h);
        return mse == 0 ? Double.POSITIVE_INFINITY : 10 * Math.log10(255.0 * 255.0 / mse);
    }

    /**
     * @param reference the reference image
     * @param image the image under test
     * @return the largest channel difference over all pixels, in 1/255
     */
    public static int maxDifference(BufferedImage reference, BufferedImage image) {
        checkSize(reference, image);
        int max = 0;
        for (int y = 0; y < reference.getHeight(); y++) {
            for (int x = 0; x < reference.getWidth(); x++) {
                max = Math.max(max, maxChannelDifference(reference.getRGB(x, y), image.getRGB(x, y)));
            }
        }
        return max;
    }

    private static double block(BufferedImage img, int x, int y, int shift) {
        return (channel(img.getRGB(x, y), shift) + channel(img.getRGB(x + 1, y), shift)
                + channel(img.getRGB(x, y + 1), shift) + channel(img.getRGB(x + 1, y + 1), shift)) / 4.0;
    }

    private static int channel(int rgb, int shift) {
        return (rgb >> shift) & 0xff;
    }

    static int maxChannelDifference(int a, int b) {
        int m = 0;
        for (int shift = 0; shift <= 16; shift += 8) {
            m = Math.max(m, Math.abs(channel(a, shift) - channel(b, shift)));
        }
        return m;
    }

    private static void checkSize(BufferedImage a, BufferedImage b) {
        if (a.getWidth() != b.getWidth() || a.getHeight() != b.getHeight()) {
            throw new AssertionError("image sizes differ: " + a.getWidth() + "x" + a.getHeight() + " and "
                    + b.getWidth() + "x" + b.getHeight());
        }
    }
}
