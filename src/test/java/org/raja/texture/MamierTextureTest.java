package org.raja.texture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.RGB;

class MamierTextureTest {

    /** The original's formula, written again: i - j a multiple of 3, whatever its sign. */
    static boolean mamier(double px, double py, double step, double x, double y) {
        double qi = (px - x) / step;
        double qj = (py - y) / step;
        if (!Double.isFinite(qi) || !Double.isFinite(qj)) {
            return false; // a step of 0 (or a NaN): kdDeux
        }
        return ((long) Math.floor(qj) - (long) Math.floor(qi)) % 3 == 0;
    }

    /** Negative control: the offsets swapped, as HamierTexture has them. */
    static boolean swapped(double px, double py, double step, double x, double y) {
        return mamier(px, py, step, y, x);
    }

    @Test
    void theOriginalsTestVectors() {
        CellTextureCases.assertVectors(MamierTexture::new, "DDUDDDUDUUDD");
        assertEquals("DDUDDDUDUUDD", CellTextureCases.vectors(MamierTextureTest::mamier));
    }

    @Test
    void theOriginalsTable() {
        assertEquals("""
                .#..#..#.
                #..#..#..
                ..#..#..#
                .#..#..#.
                #..#..#..
                ..#..#..#
                .#..#..#.
                """, CellTextureCases.table(MamierTexture::new));
    }

    @Test
    void matchesTheFormulaEverywhere() {
        assertEquals(0, CellTextureCases.mismatches(MamierTexture::new, MamierTextureTest::mamier, 1602, 4000, true,
                false));
    }

    @Test
    void swappedOffsetsWouldDiffer() {
        long n = 60 * 4000L;
        long swapped = CellTextureCases.mismatches(MamierTexture::new, MamierTextureTest::swapped, 1602, 4000, false,
                false);
        assertTrue(swapped > n / 10, "swapped: " + swapped + " of " + n);
    }

    @Test
    void pixelByPixelOnARenderedPlane() {
        int[] faithful = CellTextureCases.pixelMismatches(MamierTexture::new, MamierTextureTest::mamier);
        int pixels = 160 * 120;
        assertTrue(faithful[1] > 300, "the formula predicts colour changes: " + faithful[1]);
        assertTrue(faithful[0] <= pixels / 1000, "pixels off: " + faithful[0]);
        int swapped = CellTextureCases.pixelMismatches(MamierTexture::new, MamierTextureTest::swapped)[0];
        assertTrue(swapped > pixels / 10, "swapped: " + swapped);
    }

    @Test
    void stepZeroOrNaNGivesKdDeux() {
        MamierTexture zero = new MamierTexture(CellTextureCases.UN, CellTextureCases.DEUX, RGB.BLACK, RGB.BLACK, 1, 1,
                0, 0.5, -0.25);
        for (double[] p : new double[][] {{0, 0}, {0.5, -0.25}, {3.5, 0.5}, {-7, 2}, {1e9, 1e9}}) {
            assertSame(CellTextureCases.DEUX, zero.getLocalTexture(new Point3D(p[0], p[1], 0)).getKd());
        }
        MamierTexture one = new MamierTexture(CellTextureCases.UN, CellTextureCases.DEUX, RGB.BLACK, RGB.BLACK, 1, 1,
                1, 0, 0);
        assertSame(CellTextureCases.UN, one.getLocalTexture(new Point3D(0.5, 0.5, 0)).getKd());
        assertSame(CellTextureCases.DEUX, one.getLocalTexture(new Point3D(0.5, Double.NaN, 0)).getKd());
    }

    @Test
    void negativeStepAndNegativeDifferences() {
        MamierTexture t = new MamierTexture(CellTextureCases.UN, CellTextureCases.DEUX, RGB.BLACK, RGB.BLACK, 1, 1,
                -1, 0, 0);
        // i = floor(-3.5) = -4, j = floor(-0.5) = -1: j - i = 3
        assertSame(CellTextureCases.UN, t.getLocalTexture(new Point3D(3.5, 0.5, 0)).getKd());
        // i = -1, j = -4: j - i = -3, a multiple of 3 too
        assertSame(CellTextureCases.UN, t.getLocalTexture(new Point3D(0.5, 3.5, 0)).getKd());
        assertSame(CellTextureCases.DEUX, t.getLocalTexture(new Point3D(1.5, 0.5, 0)).getKd());
    }

    @Test
    void keepsItsFieldsAndRefusesNonFiniteNumbers() {
        MamierTexture t = new MamierTexture(CellTextureCases.UN, CellTextureCases.DEUX, CellTextureCases.KR,
                CellTextureCases.KT, 7, 2, 0.75, 0.25, -4);
        assertSame(CellTextureCases.UN, t.getKdUn());
        assertSame(CellTextureCases.DEUX, t.getKdDeux());
        assertSame(CellTextureCases.KR, t.getKr());
        assertSame(CellTextureCases.KT, t.getKt());
        assertEquals(7, t.getNs());
        assertEquals(2, t.getNt());
        assertEquals(0.75, t.getStep());
        assertEquals(0.25, t.getX());
        assertEquals(-4, t.getY());
        RGB u = CellTextureCases.UN;
        for (double bad : new double[] {Double.NaN, Double.POSITIVE_INFINITY}) {
            assertThrows(IllegalArgumentException.class, () -> new MamierTexture(u, u, u, u, 1, 1, bad, 0, 0));
            assertThrows(IllegalArgumentException.class, () -> new MamierTexture(u, u, u, u, 1, 1, 1, bad, 0));
            assertThrows(IllegalArgumentException.class, () -> new MamierTexture(u, u, u, u, 1, 1, 1, 0, bad));
        }
        assertThrows(IllegalArgumentException.class, () -> new MamierTexture(u, u, u, u, 1, -2, 1, 0, 0));
    }
}
