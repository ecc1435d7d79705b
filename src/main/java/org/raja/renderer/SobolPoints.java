package org.raja.renderer;

import org.apache.commons.math3.random.SobolSequenceGenerator;

/**
 * The first points of the 2D Sobol sequence (Commons Math's {@link SobolSequenceGenerator})
 * and the per-pixel Cranley–Patterson rotation that keeps neighbouring pixels from repeating
 * one pattern. Every prefix of 4^k points has one point in each of the 2^k × 2^k squares of
 * the unit square, so a pixel sampled with the first n points and then with the next ones
 * stays stratified.
 */
final class SobolPoints {
    private final double[] xs;
    private final double[] ys;

    /** @param n how many points, at least 1 */
    SobolPoints(int n) {
        xs = new double[n];
        ys = new double[n];
        SobolSequenceGenerator g = new SobolSequenceGenerator(2);
        for (int k = 0; k < n; k++) {
            double[] p = g.nextVector();
            xs[k] = p[0];
            ys[k] = p[1];
        }
    }

    /** @return how many points */
    int size() {
        return xs.length;
    }

    /** @return the horizontal position of point k in a pixel of rotation {@code shift}, in [0, 1) */
    double u(int k, double[] shift) {
        double u = xs[k] + shift[0];
        return u >= 1 ? u - 1 : u;
    }

    /** @return the vertical position of point k in a pixel of rotation {@code shift}, in [0, 1) */
    double v(int k, double[] shift) {
        double v = ys[k] + shift[1];
        return v >= 1 ? v - 1 : v;
    }

    /**
     * Traces points [from, to) of pixel (i, j), rotated by the pixel's shift.
     *
     * @param shift the pixel's shift, from {@link #shift(int, int, double[])}
     */
    void trace(int from, int to, int i, int j, int width, int height, double[] shift, Sampler.SampleTracer tracer,
            double[] acc) {
        for (int k = from; k < to; k++) {
            tracer.trace((i + u(k, shift)) / width, (j + v(k, shift)) / height, acc);
        }
    }

    /** Writes the rotation of pixel (i, j), two numbers in [0, 1), into {@code shift}. */
    static void shift(int i, int j, double[] shift) {
        long h = mix(((long) i << 32) ^ (j & 0xffffffffL));
        shift[0] = (h >>> 11) * 0x1.0p-53;
        shift[1] = (mix(h) >>> 11) * 0x1.0p-53;
    }

    /** SplitMix64's finaliser. */
    private static long mix(long z) {
        z += 0x9e3779b97f4a7c15L;
        z = (z ^ (z >>> 30)) * 0xbf58476d1ce4e5b9L;
        z = (z ^ (z >>> 27)) * 0x94d049bb133111ebL;
        return z ^ (z >>> 31);
    }
}
