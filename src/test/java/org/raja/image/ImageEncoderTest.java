package org.raja.image;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import java.util.Random;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ImageEncoderTest {
    @TempDir
    Path dir;

    private static FloatRaster raster(int w, int h, long seed) {
        FloatRaster r = new FloatRaster(new Region(0, 0, w, h), w, h);
        Random rnd = new Random(seed);
        float[] f = r.getRgb();
        for (int k = 0; k < f.length; k++) {
            f[k] = (float) (rnd.nextDouble() * 1.2 - 0.1);
        }
        float[] a = r.getAlpha();
        for (int k = 0; k < a.length; k++) {
            a[k] = rnd.nextFloat();
        }
        return r;
    }

    /**
     * The one PNG writer (an ImageWriter with no metadata when there is no text) writes the
     * bytes {@code ImageIO.write} writes, which the renderer's own PNG writer used to call.
     */
    @Test
    void pngBytesAreThoseOfImageIoWrite() throws Exception {
        FloatRaster r = raster(37, 23, 3);
        BufferedImage[] images = {r.toImage(), ImageEncoder.toImage8(r, true, ImageEncoder.Gamma.SRGB),
            ImageEncoder.toImage16(r, false, ImageEncoder.Gamma.LINEAR), ImageEncoder.toImage16(r, true, ImageEncoder.Gamma.LINEAR)};
        for (int k = 0; k < images.length; k++) {
            Path viaImageIo = dir.resolve("imageio-" + k + ".png");
            ImageIO.write(images[k], "png", viaImageIo.toFile());
            Path viaOutput = dir.resolve("output-" + k + ".png");
            ImageEncoder.writePng(images[k], viaOutput);
            Path viaText = dir.resolve("text-" + k + ".png");
            ImageEncoder.writePng(images[k], viaText, Map.of());
            byte[] expected = Files.readAllBytes(viaImageIo);
            assertArrayEquals(expected, Files.readAllBytes(viaOutput), "image " + k);
            assertArrayEquals(expected, Files.readAllBytes(viaText), "image " + k);
        }
    }
}
