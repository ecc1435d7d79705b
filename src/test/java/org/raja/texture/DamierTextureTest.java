package org.raja.texture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.raja.RGB;

class DamierTextureTest {

    /** The original's checkerboard, written again: i - j even gives kdUn. */
    static boolean damier(double px, double py, double step, double x, double y) {
        long i = (long) Math.floor((px - x) / step);
        long j = (long) Math.floor((py - y) / step);
        return Math.floorMod(i - j, 2) == 0;
    }

    @Test
    void theOriginalsTestVectors() {
        CellTextureCases.assertVectors(DamierTexture::new, "DDDUUDUUUDUU");
        assertEquals("DDDUUDUUUDUU", CellTextureCases.vectors(DamierTextureTest::damier));
    }

    @Test
    void matchesTheFormulaEverywhere() {
        assertEquals(0, CellTextureCases.mismatches(DamierTexture::new, DamierTextureTest::damier, 1603, 4000, true,
                true));
    }

    @Test
    void pixelByPixelOnARenderedPlane() {
        int[] faithful = CellTextureCases.pixelMismatches(DamierTexture::new, DamierTextureTest::damier);
        assertTrue(faithful[1] > 300, "the formula predicts colour changes: " + faithful[1]);
        assertTrue(faithful[0] <= 160 * 120 / 1000, "pixels off: " + faithful[0]);
    }

    @Test
    void stepMustBePositiveAndFinite() {
        RGB u = CellTextureCases.UN;
        for (double bad : new double[] {0, -1, Double.NaN, Double.POSITIVE_INFINITY}) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                    () -> new DamierTexture(u, u, u, u, 1, 1, bad, 0, 0));
            assertEquals("step must be positive and finite, was " + bad, e.getMessage());
        }
        assertThrows(IllegalArgumentException.class, () -> new DamierTexture(u, u, u, u, 1, 1, 1, Double.NaN, 0));
    }
}
