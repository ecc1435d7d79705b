package org.raja.numerics;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.raja.golden.ImageMetrics;

/**
 * Scale invariance: csg.raj scaled by s about the origin (every coordinate, radius, step, focal
 * and screen size), against s = 1. The original rendered its scenes identically from 1e-6 to
 * 1e9 thanks to the exact acne correction. Goal: at least 50 dB (identical ideally).
 */
class ScalingTest {
    static final double[] SCALES = {1e-6, 1e-3, 1e3, 1e6, 1e9};
    private static final Map<Double, Double> PSNR = new LinkedHashMap<>();
    private static BufferedImage reference;

    @BeforeAll
    static void renderAll() {
        reference = Numerics.render(CsgScenes.build(1, 0));
        StringBuilder table = new StringBuilder("Scaling of csg.raj by s (").append(Numerics.WIDTH).append('x')
                .append(Numerics.HEIGHT).append("), filtered PSNR against s = 1:\n");
        for (double s : SCALES) {
            BufferedImage image = Numerics.render(CsgScenes.build(s, 0));
            double p = Numerics.psnr(reference, image);
            PSNR.put(s, p);
            table.append(String.format(Locale.ROOT, "  s = %-6s %-10s max difference %d/255%n",
                    "1e" + Math.round(Math.log10(s)), Numerics.db(p),
                    ImageMetrics.maxDifference(reference, image)));
        }
        System.out.print(table);
    }

    @ParameterizedTest(name = "s = {0}")
    @ValueSource(doubles = {1e-6, 1e-3, 1e3, 1e6, 1e9})
    void atLeast50dB(double s) {
        double p = PSNR.get(s);
        assertTrue(p >= 50, "s = " + s + ": " + Numerics.db(p));
    }
}
