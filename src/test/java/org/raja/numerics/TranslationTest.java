package org.raja.numerics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.raja.golden.Conformance;
import org.raja.golden.ImageMetrics;

/**
 * Translation invariance: the whole of csg.raj moved by (T, T, T), against T = 0. The original:
 * unchanged to 1e6, 10 dB at 1e12, exceptions at 1e15. Goal: at least 30 dB at 1e12.
 */
@Conformance
class TranslationTest {
    static final double[] OFFSETS = {1e3, 1e6, 1e9, 1e12, 1e15};
    private static final Map<Double, Double> PSNR = new LinkedHashMap<>();
    private static final Map<Double, String> FAILURE = new LinkedHashMap<>();
    private static BufferedImage reference;

    @BeforeAll
    static void renderAll() {
        reference = Numerics.render(CsgScenes.fromFile(1, 0));
        StringBuilder table = new StringBuilder("Translation of csg.raj by (T, T, T) (").append(Numerics.WIDTH)
                .append('x').append(Numerics.HEIGHT).append("), filtered PSNR against T = 0:\n");
        for (double t : OFFSETS) {
            String result;
            try {
                double p = Numerics.psnr(reference, Numerics.render(CsgScenes.fromFile(1, t)));
                PSNR.put(t, p);
                result = Numerics.db(p);
            } catch (RuntimeException e) {
                FAILURE.put(t, e.toString());
                result = "throws " + e;
            }
            table.append(String.format(Locale.ROOT, "  T = %-6s %s%n", label(t), result));
        }
        System.out.print(table);
    }

    static String label(double t) {
        return "1e" + Math.round(Math.log10(t));
    }

    private static double psnr(double t) {
        assertTrue(!FAILURE.containsKey(t), "T = " + label(t) + ": " + FAILURE.get(t));
        return PSNR.get(t);
    }

    @Test
    void javaApiAndRewrittenFileAreTheSameScene() {
        assertEquals(0, ImageMetrics.maxDifference(reference, Numerics.render(CsgScenes.build(1, 0))));
        assertEquals(0, ImageMetrics.maxDifference(Numerics.render(CsgScenes.fromFile(1, 1e9)),
                Numerics.render(CsgScenes.build(1, 1e9))));
    }

    @Test
    void unchangedUpToOneE6() {
        assertTrue(psnr(1e3) >= 50, "T = 1e3: " + Numerics.db(psnr(1e3)));
        assertTrue(psnr(1e6) >= 50, "T = 1e6: " + Numerics.db(psnr(1e6)));
    }

    @Test
    void atOneE9AtLeast40dB() {
        assertTrue(psnr(1e9) >= 40, "T = 1e9: " + Numerics.db(psnr(1e9)));
    }

    @Test
    void atOneE12AtLeast30dB() {
        assertTrue(psnr(1e12) >= 30, "T = 1e12: " + Numerics.db(psnr(1e12)));
    }

    @Test
    void atOneE15NoException() {
        // The original threw at 1e15. The image is not expected to match (ulp(1e15) = 0.125).
        assertTrue(!FAILURE.containsKey(1e15), "T = 1e15: " + FAILURE.get(1e15));
    }
}
