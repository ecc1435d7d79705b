package org.raja.numerics;

import java.awt.image.BufferedImage;
import java.util.Locale;
import org.raja.RGB;
import org.raja.golden.ImageMetrics;
import org.raja.image.Quantization;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.scene.Scene;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;

/** Helpers shared by the numerical-stability suite: small renders and the filtered PSNR. */
final class Numerics {
    /** Width of the suite's renders (the CLI measurement uses the same size). */
    static final int WIDTH = 200;
    /** Height of the suite's renders. */
    static final int HEIGHT = 150;

    private Numerics() {
    }

    static BufferedImage render(Scene scene) {
        return render(scene, WIDTH, HEIGHT);
    }

    static BufferedImage render(Scene scene, int w, int h) {
        RenderOptions options = RenderOptions.builder().size(w, h).threads(2).build();
        return new Renderer(options).render(scene);
    }

    /** @return the filtered PSNR of the golden tests (2x2 box filter), infinite when equal */
    static double psnr(BufferedImage reference, BufferedImage image) {
        return ImageMetrics.filteredPsnr(reference, image);
    }

    static String db(double psnr) {
        return Double.isInfinite(psnr) ? "identical" : String.format(Locale.ROOT, "%.1f dB", psnr);
    }

    static PlainTexture plain(RGB kd, double krl, double krg, int ns) {
        return new PlainTexture(new LocalTexture(kd, RGB.grey(krl), RGB.grey(krg), RGB.BLACK, RGB.BLACK, ns, 0));
    }

    static PlainTexture matt(RGB kd) {
        return new PlainTexture(LocalTexture.diffuse(kd));
    }

    /** @return the share of pixels of {@code image} that differ from {@code colour} by more than 1/255 */
    static double shareNot(BufferedImage image, int colour) {
        long bad = 0;
        for (int y = 0; y < image.getHeight(); y++) {
            for (int x = 0; x < image.getWidth(); x++) {
                if (channelDistance(image.getRGB(x, y), colour) > 1) {
                    bad++;
                }
            }
        }
        return (double) bad / ((double) image.getWidth() * image.getHeight());
    }

    static int channelDistance(int a, int b) {
        int m = 0;
        for (int shift = 0; shift <= 16; shift += 8) {
            m = Math.max(m, Math.abs(((a >> shift) & 0xff) - ((b >> shift) & 0xff)));
        }
        return m;
    }

    /** @return the 0xRRGGBB pixel of a colour, as the renderer rounds it */
    static int pixel(RGB c) {
        return Quantization.toPixel(new double[] {c.getRed(), c.getGreen(), c.getBlue()});
    }
}
