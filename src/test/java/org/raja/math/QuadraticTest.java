package org.raja.math;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class QuadraticTest {

    @Test
    void halfBGivesBothRootsInAscendingOrder() {
        double[] out = new double[2];
        // 2 (t - 1)(t + 3) = 2 t² + 4 t - 6: a = 2, b = 2, c = -6
        assertEquals(2, Quadratic.halfB(2, 2, -6, out));
        assertEquals(-3, out[0], 1e-15);
        assertEquals(1, out[1], 1e-15);
        assertEquals(2, Quadratic.halfB(-2, -2, 6, out)); // the same, negated
        assertEquals(-3, out[0], 1e-15);
        assertEquals(1, out[1], 1e-15);
    }

    @Test
    void halfBKeepsTheSmallRootWhereTheTextbookFormulaCancels() {
        // t² + 2e8 t + 1 = 0: roots -5e-9 (to 1e-24) and -2e8; -b + sqrt(b² - c) gives 0
        double[] out = new double[2];
        assertEquals(2, Quadratic.halfB(1, 1e8, 1, out));
        assertEquals(-2e8, out[0], 1e-7);
        assertEquals(-5e-9, out[1], 1e-22);
        double naive = -1e8 + Math.sqrt(1e16 - 1);
        assertEquals(true, Math.abs(naive - -5e-9) > 1e-9, "the naive formula loses the root: " + naive);
    }

    @Test
    void halfBHandlesLinesNoRootsAndADoubleRootAtZero() {
        double[] out = new double[2];
        assertEquals(1, Quadratic.halfB(0, 2, -8, out)); // 4 t - 8
        assertEquals(2, out[0]);
        assertEquals(0, Quadratic.halfB(0, 0, 1, out));
        assertEquals(0, Quadratic.halfB(1, 0, 1, out)); // t² + 1
        assertEquals(0, Quadratic.halfB(1, 0, Double.NaN, out));
        assertEquals(2, Quadratic.halfB(3, 0, 0, out)); // 3 t²: the acne rule sees two roots 0
        assertEquals(0, out[0]);
        assertEquals(0, out[1]);
    }

    @Test
    void rootsTakesTheFullLinearCoefficient() {
        double[] out = new double[2];
        // 2 (t - 1)(t + 3) = 2 t² + 4 t - 6: the original's solve2ndOrder(2, 4, -6)
        assertEquals(2, Quadratic.roots(2, 4, -6, out));
        assertEquals(-3, out[0], 1e-15);
        assertEquals(1, out[1], 1e-15);
        assertEquals(1, Quadratic.roots(0, 4, -8, out)); // 4 t - 8
        assertEquals(2, out[0]);
        assertEquals(0, Quadratic.roots(1, 0, 1, out));
        // the same roots as halfB with half the coefficient, bit for bit
        double[] half = new double[2];
        java.util.Random rnd = new java.util.Random(7);
        for (int i = 0; i < 1000; i++) {
            double a = rnd.nextGaussian();
            double b = rnd.nextGaussian() * 10;
            double c = rnd.nextGaussian();
            int n = Quadratic.roots(a, b, c, out);
            assertEquals(Quadratic.halfB(a, b / 2, c, half), n);
            for (int k = 0; k < n; k++) {
                assertEquals(half[k], out[k], 0.0);
            }
        }
    }

    @Test
    void monicUsesTheCallersDiscriminantAndScale() {
        double[] out = new double[2];
        // t² - 2 t - 3 = (t - 3)(t + 1): b = -1, c = -3, disc = 4; scale 2 halves the roots
        assertEquals(2, Quadratic.monic(-1, -3, 4, 2, out));
        assertEquals(-0.5, out[0], 1e-15);
        assertEquals(1.5, out[1], 1e-15);
        assertEquals(0, Quadratic.monic(0, 1, -1, 1, out));
        assertEquals(0, Quadratic.monic(0, 0, 0, 1, out)); // a tangent contact at t = 0
    }
}
