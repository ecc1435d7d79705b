package org.raja.image;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;

public class QuantizationTest {

    /**
     * The original's 8-bit quantisation, written step by step: clamp to 1; v rounded to a
     * float; times 255 as a float (the product of two floats is exact in a double, so rounding
     * it once to a float is the float product); plus 0.5 as a float (likewise exact in a double
     * first); floor.
     */
    public static int singlePrecision(double v) {
        if (Double.isNaN(v) || v <= 0) {
            return 0;
        }
        float f = (float) Math.min(v, 1.0);
        float p = (float) ((double) f * 255.0);
        float s = (float) ((double) p + 0.5);
        return (int) Math.floor(s);
    }

    @Test
    void toChannelFollowsTheSinglePrecisionRule() {
        Random rnd = new Random(12001);
        int floatDiffersFromDouble = 0;
        for (int i = 0; i < 600_000; i++) {
            double v;
            if (i % 2 == 0) {
                v = rnd.nextDouble();
            } else {
                // near a rounding boundary (k + 0.5)/255, where float and double may part
                int k = rnd.nextInt(255);
                v = (k + 0.5) / 255 + (rnd.nextDouble() - 0.5) * 2e-7;
            }
            int c = Quantization.toChannel(v);
            assertEquals(singlePrecision(v), c, () -> "v = " + v);
            int dbl = (int) Math.floor(v * 255 + 0.5);
            assertTrue(Math.abs(c - dbl) <= 1);
            if (c != dbl) {
                floatDiffersFromDouble++;
            }
        }
        // the rule is not the double one: near the boundaries they part now and then
        assertTrue(floatDiffersFromDouble > 30, "" + floatDiffersFromDouble);
    }

    @Test
    void toChannelClampsAndMapsNaNToZero() {
        assertEquals(0, Quantization.toChannel(0));
        assertEquals(0, Quantization.toChannel(-0.0));
        assertEquals(0, Quantization.toChannel(-5));
        assertEquals(0, Quantization.toChannel(Double.NaN));
        assertEquals(0, Quantization.toChannel(Double.NEGATIVE_INFINITY));
        assertEquals(255, Quantization.toChannel(1));
        assertEquals(255, Quantization.toChannel(1.7));
        assertEquals(255, Quantization.toChannel(Double.POSITIVE_INFINITY));
        assertEquals(0, Quantization.toChannel(0.49 / 255));
        assertEquals(1, Quantization.toChannel(0.51 / 255));
        assertEquals(128, Quantization.toChannel(0.5)); // 127.5 + 0.5
        assertEquals(254, Quantization.toChannel(254.4 / 255));
        assertEquals(0x01807F, Quantization.toPixel(new double[] {1.0 / 255, 0.5, 127.0 / 255}));
        assertEquals(0xFF0000, Quantization.toPixel(new double[] {3, Double.NaN, -1}));
    }

    @Test
    void toPixelOfThreeValuesEqualsThatOfAnArray() {
        Random rnd = new Random(5);
        for (int i = 0; i < 1000; i++) {
            double[] c = {rnd.nextDouble() * 1.2 - 0.1, rnd.nextDouble(), rnd.nextDouble()};
            assertEquals(Quantization.toPixel(c), Quantization.toPixel(c[0], c[1], c[2]));
        }
    }

    @Test
    void toChannel16ClampsRoundsAndMapsNaNToZero() {
        assertEquals(0, Quantization.toChannel16(Double.NaN));
        assertEquals(0, Quantization.toChannel16(-1));
        assertEquals(65535, Quantization.toChannel16(1));
        assertEquals(65535, Quantization.toChannel16(2));
        assertEquals(32768, Quantization.toChannel16(0.5)); // 32767.5 rounds up
        assertEquals(1, Quantization.toChannel16(0.6 / 65535));
    }
}
