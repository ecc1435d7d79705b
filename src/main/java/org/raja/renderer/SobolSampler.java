package org.raja.renderer;

import org.apache.commons.math3.random.SobolSequenceGenerator;

/**
 * Quasi-random supersampling: L×L rays per pixel at the first L² points of the 2D Sobol
 * sequence (Commons Math's {@link SobolSequenceGenerator}), shifted modulo 1 by a
 * Cranley–Patterson rotation drawn from a hash of the pixel position, so that neighbouring
 * pixels do not repeat one pattern. The unclamped colours are averaged, like the grid's. A
 * pixel's colour depends on its position alone.
 */
public final class SobolSampler implements Sampler {
    /** The largest level accepted (4096 rays per pixel). */
    public static final int MAX_LEVEL = 64;

    private final int level;
    private final double[] xs;
    private final double[] ys;

    /**
     * @param level rays per pixel side (L² rays per pixel), from 1 to {@link #MAX_LEVEL}
     * @throws IllegalArgumentException outside that range
     */
    public SobolSampler(int level) {
        if (level < 1 || level > MAX_LEVEL) {
            throw new IllegalArgumentException("sobol level must lie in 1.." + MAX_LEVEL + ", was " + level);
        }
        this.level = level;
        int n = level * level;
        xs = new double[n];
        ys = new double[n];
        SobolSequenceGenerator g = new SobolSequenceGenerator(2);
        for (int k = 0; k < n; k++) {
            double[] p = g.nextVector();
            xs[k] = p[0];
            ys[k] = p[1];
        }
    }

    /** @return rays per pixel side */
    public int getLevel() {
        return level;
    }

    @Override
    public void pixel(int i, int j, int width, int height, SampleTracer tracer, double[] out) {
        out[0] = 0;
        out[1] = 0;
        out[2] = 0;
        long h = mix(((long) i << 32) ^ (j & 0xffffffffL));
        double ox = (h >>> 11) * 0x1.0p-53;
        double oy = (mix(h) >>> 11) * 0x1.0p-53;
        for (int k = 0; k < xs.length; k++) {
            double u = xs[k] + ox;
            double v = ys[k] + oy;
            if (u >= 1) {
                u -= 1;
            }
            if (v >= 1) {
                v -= 1;
            }
            tracer.trace((i + u) / width, (j + v) / height, out);
        }
        double n = xs.length;
        out[0] /= n;
        out[1] /= n;
        out[2] /= n;
    }

    /** SplitMix64's finaliser. */
    private static long mix(long z) {
        z += 0x9e3779b97f4a7c15L;
        z = (z ^ (z >>> 30)) * 0xbf58476d1ce4e5b9L;
        z = (z ^ (z >>> 27)) * 0x94d049bb133111ebL;
        return z ^ (z >>> 31);
    }

    @Override
    public String toString() {
        return "sobol " + level + "x" + level;
    }
}
