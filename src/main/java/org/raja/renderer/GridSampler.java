package org.raja.renderer;

/**
 * The original's naive supersampling of level L: L×L rays per pixel at
 * {@code x = i/W + (kx + 0.5)/(L W)}, {@code y} likewise; the unclamped colours are summed
 * and divided by L² (the pixel is clamped only afterwards).
 */
public final class GridSampler implements Sampler {
    /** The largest level accepted (4096 rays per pixel). */
    public static final int MAX_LEVEL = 64;

    private final int level;

    /**
     * @param level rays per pixel side, from 1 to {@link #MAX_LEVEL}
     * @throws IllegalArgumentException outside that range
     */
    public GridSampler(int level) {
        if (level < 1 || level > MAX_LEVEL) {
            throw new IllegalArgumentException("supersampling level must lie in 1.." + MAX_LEVEL + ", was " + level);
        }
        this.level = level;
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
        double lw = (double) level * width;
        double lh = (double) level * height;
        for (int kx = 0; kx < level; kx++) {
            double x = (double) i / width + (kx + 0.5) / lw;
            for (int ky = 0; ky < level; ky++) {
                tracer.trace(x, (double) j / height + (ky + 0.5) / lh, out);
            }
        }
        double n = (double) level * level;
        out[0] /= n;
        out[1] /= n;
        out[2] /= n;
    }

    @Override
    public String toString() {
        return "grid " + level + "x" + level;
    }

}
