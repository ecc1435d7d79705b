package org.raja.texture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.RGB;

class HamierTextureTest {

    /** The original's formula, written again: offsets swapped, truncating remainder. */
    static boolean hamier(double px, double py, double step, double x, double y) {
        double qi = (px - y) / step;
        double qj = (py - x) / step;
        if (!Double.isFinite(qi) || !Double.isFinite(qj)) {
            return false; // a step of 0 (or a NaN): kdDeux
        }
        long k = (long) Math.floor(qi) - (long) Math.floor(qj);
        return k % 3 == 1;
    }

    /** Negative control: the offsets not swapped. */
    static boolean unswapped(double px, double py, double step, double x, double y) {
        return hamier(px, py, step, y, x);
    }

    /** Negative control: the mathematical modulo instead of the truncating remainder. */
    static boolean modulo(double px, double py, double step, double x, double y) {
        double qi = (px - y) / step;
        double qj = (py - x) / step;
        if (!Double.isFinite(qi) || !Double.isFinite(qj)) {
            return false;
        }
        return Math.floorMod((long) Math.floor(qi) - (long) Math.floor(qj), 3) == 1;
    }

    @Test
    void theOriginalsTestVectors() {
        CellTextureCases.assertVectors(HamierTexture::new, "UDDUUDDDDDUD");
        assertEquals("UDDUUDDDDDUD", CellTextureCases.vectors(HamierTextureTest::hamier));
        // (0.2, 0.1) tells the swapped offsets from the unswapped ones, (-2.2, 0.6) the
        // truncating remainder from the modulo
        assertEquals('D', CellTextureCases.vectors(HamierTextureTest::unswapped).charAt(0));
        assertEquals('U', CellTextureCases.vectors(HamierTextureTest::modulo).charAt(5));
    }

    @Test
    void theOriginalsTable() {
        assertEquals("""
                ........#
                .......#.
                ......#..
                .....#..#
                ....#..#.
                ...#..#..
                ..#..#..#
                """, CellTextureCases.table(HamierTexture::new));
    }

    @Test
    void matchesTheFormulaEverywhere() {
        assertEquals(0, CellTextureCases.mismatches(HamierTexture::new, HamierTextureTest::hamier, 1601, 4000, true,
                false));
    }

    @Test
    void theUnswappedOrModuloReadingsWouldDiffer() {
        long n = 60 * 4000L;
        long unswapped = CellTextureCases.mismatches(HamierTexture::new, HamierTextureTest::unswapped, 1601, 4000,
                false, false);
        long modulo = CellTextureCases.mismatches(HamierTexture::new, HamierTextureTest::modulo, 1601, 4000, false,
                false);
        assertTrue(unswapped > n / 10, "unswapped: " + unswapped + " of " + n);
        assertTrue(modulo > n / 20, "modulo: " + modulo + " of " + n);
    }

    @Test
    void pixelByPixelOnARenderedPlane() {
        int[] faithful = CellTextureCases.pixelMismatches(HamierTexture::new, HamierTextureTest::hamier);
        int pixels = 160 * 120;
        assertTrue(faithful[1] > 300, "the formula predicts colour changes: " + faithful[1]);
        assertTrue(faithful[0] <= pixels / 1000, "pixels off: " + faithful[0]);
        int unswapped = CellTextureCases.pixelMismatches(HamierTexture::new, HamierTextureTest::unswapped)[0];
        int modulo = CellTextureCases.pixelMismatches(HamierTexture::new, HamierTextureTest::modulo)[0];
        assertTrue(unswapped > pixels / 10, "unswapped: " + unswapped);
        assertTrue(modulo > pixels / 20, "modulo: " + modulo);
    }

    @Test
    void stepZeroOrNaNGivesKdDeux() {
        HamierTexture zero = new HamierTexture(CellTextureCases.UN, CellTextureCases.DEUX, RGB.BLACK, RGB.BLACK, 1, 1,
                0, 0.5, -0.25);
        HamierTexture one = new HamierTexture(CellTextureCases.UN, CellTextureCases.DEUX, RGB.BLACK, RGB.BLACK, 1, 1,
                1, 0, 0);
        for (double[] p : new double[][] {{0, 0}, {-0.25, 0.5}, {3.5, 0.5}, {-7, 2}, {1e9, -1e9}}) {
            assertSame(CellTextureCases.DEUX, zero.getLocalTexture(new Point3D(p[0], p[1], 0)).getKd());
        }
        assertSame(CellTextureCases.UN, one.getLocalTexture(new Point3D(1.5, 0.5, 0)).getKd());
        assertSame(CellTextureCases.DEUX, one.getLocalTexture(new Point3D(Double.NaN, 0.5, 0)).getKd());
    }

    @Test
    void negativeStepKeepsTheFormula() {
        // i = floor(1.5 / -1) = -2, j = floor(0.5 / -1) = -1: i - j = -1, kdDeux; mirrored: 1, kdUn
        HamierTexture t = new HamierTexture(CellTextureCases.UN, CellTextureCases.DEUX, RGB.BLACK, RGB.BLACK, 1, 1,
                -1, 0, 0);
        assertSame(CellTextureCases.DEUX, t.getLocalTexture(new Point3D(1.5, 0.5, 0)).getKd());
        assertSame(CellTextureCases.UN, t.getLocalTexture(new Point3D(0.5, 1.5, 0)).getKd());
        assertNotEquals(CellTextureCases.table(HamierTexture::new),
                CellTextureCases.table((a, b, c, d, e, f, s, x, y) -> new HamierTexture(a, b, c, d, e, f, -s, x, y)));
    }

    @Test
    void keepsItsFieldsAndRefusesNonFiniteNumbers() {
        HamierTexture t = new HamierTexture(CellTextureCases.UN, CellTextureCases.DEUX, CellTextureCases.KR,
                CellTextureCases.KT, 7, 2, -0.5, 0.25, -4);
        assertSame(CellTextureCases.UN, t.getKdUn());
        assertSame(CellTextureCases.DEUX, t.getKdDeux());
        assertSame(CellTextureCases.KR, t.getKr());
        assertSame(CellTextureCases.KT, t.getKt());
        assertEquals(7, t.getNs());
        assertEquals(2, t.getNt());
        assertEquals(-0.5, t.getStep());
        assertEquals(0.25, t.getX());
        assertEquals(-4, t.getY());
        RGB u = CellTextureCases.UN;
        for (double bad : new double[] {Double.NaN, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY}) {
            assertThrows(IllegalArgumentException.class, () -> new HamierTexture(u, u, u, u, 1, 1, bad, 0, 0));
            assertThrows(IllegalArgumentException.class, () -> new HamierTexture(u, u, u, u, 1, 1, 1, bad, 0));
            assertThrows(IllegalArgumentException.class, () -> new HamierTexture(u, u, u, u, 1, 1, 1, 0, bad));
        }
        assertThrows(IllegalArgumentException.class, () -> new HamierTexture(u, u, u, u, -1, 1, 1, 0, 0));
        assertThrows(IllegalArgumentException.class, () -> new HamierTexture(u, new RGB(-1, 0, 0), u, u, 1, 1, 1, 0, 0));
        assertThrows(NullPointerException.class, () -> new HamierTexture(u, u, null, u, 1, 1, 1, 0, 0));
    }
}
