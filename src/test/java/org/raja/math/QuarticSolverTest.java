package org.raja.math;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.math.BigDecimal;
import java.util.Arrays;
import java.util.Locale;
import java.util.Random;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.raja.form.TorusReference;

/**
 * The two solvers on polynomials alone, against the 100-digit reference of
 * {@link TorusReference#polynomialRoots} (Laguerre, then Newton in BigDecimal) for the very
 * double coefficients the solvers get.
 */
@Tag("slow")
class QuarticSolverTest {

    private static double[] quartic(QuarticSolver s, double b, double c, double d, double e) {
        double[] out = new double[4];
        return Arrays.copyOf(out, s.solveQuartic(b, c, d, e, out));
    }

    private static double[] cubic(QuarticSolver s, double b, double c, double d) {
        double[] out = new double[3];
        return Arrays.copyOf(out, s.solveCubic(b, c, d, out));
    }

    private static TorusReference.Roots reference(double... ascending) {
        BigDecimal[] c = new BigDecimal[ascending.length];
        for (int i = 0; i < c.length; i++) {
            c[i] = new BigDecimal(ascending[i]);
        }
        return TorusReference.polynomialRoots(c);
    }

    /** @return the coefficients (b, c, d, e) of the monic quartic with these roots, rounded */
    private static double[] fromRoots(double r1, double r2, double r3, double r4) {
        double b = -(r1 + r2 + r3 + r4);
        double c = r1 * r2 + r1 * r3 + r1 * r4 + r2 * r3 + r2 * r4 + r3 * r4;
        double d = -(r1 * r2 * r3 + r1 * r2 * r4 + r1 * r3 * r4 + r2 * r3 * r4);
        double e = r1 * r2 * r3 * r4;
        return new double[] {b, c, d, e};
    }

    @Test
    void namesAndCodes() {
        assertSame(QuarticSolver.FAST, QuarticSolver.ofCode(0));
        assertSame(QuarticSolver.ROBUST, QuarticSolver.ofCode(1));
        assertThrows(IllegalArgumentException.class, () -> QuarticSolver.ofCode(2));
        assertThrows(IllegalArgumentException.class, () -> QuarticSolver.ofCode(0.5));
        assertSame(QuarticSolver.FAST, QuarticSolver.ofId("fast"));
        assertSame(QuarticSolver.ROBUST, QuarticSolver.ofId("ROBUST"));
        assertThrows(IllegalArgumentException.class, () -> QuarticSolver.ofId("ferrari"));
        assertThrows(IllegalArgumentException.class, () -> QuarticSolver.ofId(null));
        for (QuarticSolver s : QuarticSolver.values()) {
            assertSame(s, QuarticSolver.ofCode(s.code()));
            assertSame(s, QuarticSolver.ofId(s.id()));
        }
    }

    @ParameterizedTest
    @EnumSource(QuarticSolver.class)
    void simpleQuarticsAndCubics(QuarticSolver s) {
        assertArrayEquals(new double[] {1, 2, 3, 4}, quartic(s, -10, 35, -50, 24), 1e-13);
        assertArrayEquals(new double[] {-2, -1, 1, 2}, quartic(s, 0, -5, 0, 4), 1e-14, "biquadratic");
        assertArrayEquals(new double[] {}, quartic(s, 0, 1, 0, 1), 0, "x⁴ + x² + 1: no real root");
        assertArrayEquals(new double[] {-1, 1}, quartic(s, 0, 0, 0, -1), 1e-15, "x⁴ - 1");
        assertArrayEquals(new double[] {1, 2, 3}, cubic(s, -6, 11, -6), 1e-14);
        assertArrayEquals(new double[] {2}, cubic(s, -2, 1, -2), 1e-15, "(x - 2)(x² + 1)");
        double[] tiny = quartic(s, fromRoots(-1e-10, 1e-10, -1, 1));
        assertEquals(4, tiny.length);
        assertEquals(-1, tiny[0], 1e-15);
        assertEquals(-1e-10, tiny[1], 1e-24, "tiny roots keep their relative precision");
        assertEquals(1e-10, tiny[2], 1e-24);
        assertEquals(1, tiny[3], 1e-15);
    }

    private static double[] quartic(QuarticSolver s, double[] bcde) {
        return quartic(s, bcde[0], bcde[1], bcde[2], bcde[3]);
    }

    @ParameterizedTest
    @EnumSource(QuarticSolver.class)
    void randomQuarticsMatchTheReference(QuarticSolver s) {
        Random rnd = new Random(29);
        double worst = 0;
        int compared = 0;
        for (int i = 0; i < 3000; i++) {
            double[] q;
            if (i % 2 == 0) {
                q = fromRoots(3 * rnd.nextGaussian(), 3 * rnd.nextGaussian(), 3 * rnd.nextGaussian(),
                        3 * rnd.nextGaussian());
            } else {
                q = new double[] {4 * rnd.nextGaussian(), 4 * rnd.nextGaussian(), 4 * rnd.nextGaussian(),
                    4 * rnd.nextGaussian()};
            }
            TorusReference.Roots ref = reference(q[3], q[2], q[1], q[0], 1);
            if (ref.touching.length > 0 || ref.separation() < 1e-4) {
                continue;
            }
            double[] got = quartic(s, q);
            assertEquals(ref.simple.length, got.length, () -> s + " " + Arrays.toString(q) + ": expected "
                    + Arrays.toString(ref.simple) + ", got " + Arrays.toString(got));
            for (int k = 0; k < got.length; k++) {
                double err = Math.abs(got[k] - ref.simple[k]) / (1 + Math.abs(ref.simple[k]));
                worst = Math.max(worst, err);
                compared++;
                assertTrue(err < 1e-9, s + " " + Arrays.toString(q) + ": expected " + Arrays.toString(ref.simple)
                        + ", got " + Arrays.toString(got));
            }
        }
        System.out.printf(Locale.ROOT, "quartic %s: %d roots, max relative error %.2e%n", s, compared, worst);
        assertTrue(compared > 4000);
    }

    @ParameterizedTest
    @EnumSource(QuarticSolver.class)
    void randomCubicsMatchTheReference(QuarticSolver s) {
        Random rnd = new Random(31);
        for (int i = 0; i < 2000; i++) {
            double b = 3 * rnd.nextGaussian();
            double c = 3 * rnd.nextGaussian();
            double d = 3 * rnd.nextGaussian();
            TorusReference.Roots ref = reference(d, c, b, 1);
            if (ref.touching.length > 0 || ref.separation() < 1e-4) {
                continue;
            }
            double[] got = cubic(s, b, c, d);
            assertArrayEquals(ref.simple, got, 1e-10 * (1 + Math.abs(b) + Math.abs(c) + Math.abs(d)),
                    s + " x³ + " + b + " x² + " + c + " x + " + d);
        }
    }

    /** Near-double roots: each root of the pair (or a tangent contact, or nothing) — never 1 or 3. */
    @ParameterizedTest
    @EnumSource(QuarticSolver.class)
    void closePairsComeOutAsPairs(QuarticSolver s) {
        for (int k = 1; k <= 15; k++) {
            double h = Math.pow(10, -k);
            double[] got = quartic(s, fromRoots(1 - h, 1 + h, -2, 3));
            assertTrue(got.length == 4 || got.length == 2, s + " h=" + h + ": " + Arrays.toString(got));
            if (got.length == 4) {
                assertEquals(-2, got[0], 1e-12);
                assertEquals(3, got[3], 1e-12);
                assertEquals(1, got[1], 2 * h + 1e-7);
                assertEquals(1, got[2], 2 * h + 1e-7);
            }
            if (k <= 6) {
                assertEquals(4, got.length, s + " h=" + h + ": " + Arrays.toString(got));
                assertEquals(1 - h, got[1], 1e-9 * Math.max(1, 1e-6 / h));
            }
        }
    }

    @ParameterizedTest
    @EnumSource(QuarticSolver.class)
    void nonFiniteCoefficientsGiveNoRoot(QuarticSolver s) {
        assertEquals(0, quartic(s, Double.NaN, 0, 0, -1).length);
        assertEquals(0, cubic(s, 0, Double.POSITIVE_INFINITY, 1).length);
    }
}
