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
    private final SobolPoints points;

    /**
     * @param level rays per pixel side (L² rays per pixel), from 1 to {@link #MAX_LEVEL}
     * @throws IllegalArgumentException outside that range
     */
    public SobolSampler(int level) {
        if (level < 1 || level > MAX_LEVEL) {
            throw new IllegalArgumentException("sobol level must lie in 1.." + MAX_LEVEL + ", was " + level);
        }
        this.level = level;
        points = new SobolPoints(level * level);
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
        double[] shift = new double[2];
        SobolPoints.shift(i, j, shift);
        int n = points.size();
        points.trace(0, n, i, j, width, height, shift, tracer, out);
        out[0] /= n;
        out[1] /= n;
        out[2] /= n;
    }

    @Override
    public String toString() {
        return "sobol " + level + "x" + level;
    }

}
