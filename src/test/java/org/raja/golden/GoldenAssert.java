package org.raja.golden;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.File;
import java.io.IOException;
import javax.imageio.ImageIO;

/** Asserts that an image is faithful to a reference, by the two shared measures. */
public final class GoldenAssert {
    private GoldenAssert() {
    }

    /**
     * @param reference the reference image
     * @param image the rendered image
     * @param name names the comparison in messages and in the saved image
     */
    public static void assertFaithful(BufferedImage reference, BufferedImage image, String name) {
        double mismatch = ImageMetrics.neighbourhoodMismatch(reference, image, ImageMetrics.NEIGHBOURHOOD_TOLERANCE);
        double psnr = ImageMetrics.filteredPsnr(reference, image);
        String summary = String.format("%s: neighbourhood mismatch %.4f%% (max %.1f%%), filtered PSNR %.2f dB (min %.0f)",
                name, 100 * mismatch, 100 * ImageMetrics.MAX_NEIGHBOURHOOD_MISMATCH, psnr, ImageMetrics.MIN_FILTERED_PSNR);
        System.out.println(summary);
        boolean ok = mismatch <= ImageMetrics.MAX_NEIGHBOURHOOD_MISMATCH && psnr >= ImageMetrics.MIN_FILTERED_PSNR;
        if (!ok) {
            try {
                File dir = new File("target/golden");
                dir.mkdirs();
                ImageIO.write(image, "png", new File(dir, name + ".png"));
            } catch (IOException ignored) {
                // the assertion below says what failed
            }
        }
        assertTrue(ok, summary);
    }
}
