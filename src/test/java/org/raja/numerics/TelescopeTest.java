package org.raja.numerics;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * Telescope: a unit sphere at distance D = 10^k, k = 5..12, through a matching narrow
 * camera, against the render at k = 5 (filtered PSNR). The original: exact to 1e6, 36 dB at
 * 1e7, 17 dB at 1e8, 10 dB at 1e10 and beyond.
 */
class TelescopeTest {
    private static final Map<Integer, Double> PSNR = new TreeMap<>();
    private static BufferedImage reference;

    @BeforeAll
    static void renderAll() {
        reference = Numerics.render(TelescopeScene.build(5));
        StringBuilder table = new StringBuilder("Telescope (").append(Numerics.WIDTH).append('x')
                .append(Numerics.HEIGHT).append("), filtered PSNR against k = 5:\n");
        for (int k = 5; k <= 15; k++) {
            BufferedImage image = k == 5 ? reference : Numerics.render(TelescopeScene.build(k));
            double p = Numerics.psnr(reference, image);
            PSNR.put(k, p);
            table.append(String.format(Locale.ROOT, "  k = %2d  D = 1e%-2d  %s%s%n", k, k, Numerics.db(p),
                    k > 12 ? "  (beyond the goals, not asserted)" : ""));
        }
        System.out.print(table);
    }

    @Test
    void referenceShowsTheSphereFillingTwoThirdsOfTheWidth() {
        double covered = Numerics.shareNot(reference, Numerics.pixel(TelescopeScene.BACKGROUND));
        // A disc of radius W/3 pixels: pi/9 * W/H ~ 46.5% of the image.
        assertTrue(covered > 0.42 && covered < 0.51, "share of the image covered by the sphere: " + covered);
    }

    @Test
    void atOneE8AtLeast50dB() {
        assertTrue(PSNR.get(8) >= 50, "k = 8: " + Numerics.db(PSNR.get(8)));
    }

    @Test
    void atOneE10AtLeast40dB() {
        assertTrue(PSNR.get(10) >= 40, "k = 10: " + Numerics.db(PSNR.get(10)));
    }

    @Test
    void atOneE12AtLeast35dB() {
        assertTrue(PSNR.get(12) >= 35, "k = 12: " + Numerics.db(PSNR.get(12)));
    }
}
