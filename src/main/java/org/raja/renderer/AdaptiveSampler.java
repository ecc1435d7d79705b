package org.raja.renderer;

/**
 * Adaptive supersampling like POV-Ray's {@code +AM2}: a pixel's four corners and centre are
 * traced; a square whose five samples differ by more than the threshold (largest channel
 * difference, on values clamped to [0, 1]) is cut into four, down to {@code maxLevel}
 * levels. A square that is not cut is worth its centre with weight ½ plus its corners with
 * weight ⅛ each; a cut square is the mean of its four quarters.
 *
 * <p>Level 1 traces the pixel square only (5 rays); level L cuts the pixel into at most
 * 2^(L−1) × 2^(L−1) squares. A cut square traces its four edge midpoints and its quarters'
 * centres (8 rays); the midpoint of an edge between two cut siblings is traced by both
 * (5 + 8·(4^(L−1) − 1)/3 rays at most, 173 at level 4). Corners on a pixel's border are traced again by its
 * neighbours: nothing is shared, so a pixel depends on its position alone (regions and
 * tiles render identically).
 */
public final class AdaptiveSampler implements Sampler {
    /** The largest maximum level accepted (squares of 1/512 pixel). */
    public static final int MAX_LEVEL = 10;
    /** The default threshold, chosen from the measurements of docs/tradeoff.md. */
    public static final double DEFAULT_THRESHOLD = 0.1;

    private final int maxLevel;
    private final double threshold;

    /**
     * @param maxLevel the largest number of levels, from 1 (the pixel square only) to
     *        {@link #MAX_LEVEL}
     * @param threshold the largest channel difference (of clamped values, in [0, 1]) left
     *        uncut; negative cuts every square down to {@code maxLevel}
     * @throws IllegalArgumentException on a level out of range or a NaN threshold
     */
    public AdaptiveSampler(int maxLevel, double threshold) {
        if (maxLevel < 1 || maxLevel > MAX_LEVEL) {
            throw new IllegalArgumentException("adaptive level must lie in 1.." + MAX_LEVEL + ", was " + maxLevel);
        }
        if (Double.isNaN(threshold)) {
            throw new IllegalArgumentException("threshold must be a number");
        }
        this.maxLevel = maxLevel;
        this.threshold = threshold;
    }

    /** @return the largest number of levels */
    public int getMaxLevel() {
        return maxLevel;
    }

    /** @return the threshold */
    public double getThreshold() {
        return threshold;
    }

    @Override
    public void pixel(int i, int j, int width, int height, SampleTracer tracer, double[] out) {
        double x0 = (double) i / width;
        double y0 = (double) j / height;
        double dx = 1.0 / width;
        double dy = 1.0 / height;
        double[] c00 = sample(tracer, x0, y0);
        double[] c10 = sample(tracer, (double) (i + 1) / width, y0);
        double[] c01 = sample(tracer, x0, (double) (j + 1) / height);
        double[] c11 = sample(tracer, (double) (i + 1) / width, (double) (j + 1) / height);
        square(tracer, x0, y0, dx, dy, c00, c10, c01, c11, 1, out);
    }

    /**
     * The value of a square of corner (x, y) and sides (sx, sy) whose corners are known,
     * written into {@code out}.
     */
    private void square(SampleTracer tracer, double x, double y, double sx, double sy, double[] c00,
            double[] c10, double[] c01, double[] c11, int level, double[] out) {
        double hx = sx / 2;
        double hy = sy / 2;
        double[] cc = sample(tracer, x + hx, y + hy);
        if (level >= maxLevel || !differ(c00, c10, c01, c11, cc)) {
            for (int k = 0; k < 3; k++) {
                out[k] = (c00[k] + c10[k] + c01[k] + c11[k]) / 8 + cc[k] / 2;
            }
            return;
        }
        double[] top = sample(tracer, x + hx, y);
        double[] bottom = sample(tracer, x + hx, y + sy);
        double[] left = sample(tracer, x, y + hy);
        double[] right = sample(tracer, x + sx, y + hy);
        double[] q = new double[3];
        double[] sum = new double[3];
        square(tracer, x, y, hx, hy, c00, top, left, cc, level + 1, q);
        add(sum, q);
        square(tracer, x + hx, y, hx, hy, top, c10, cc, right, level + 1, q);
        add(sum, q);
        square(tracer, x, y + hy, hx, hy, left, cc, c01, bottom, level + 1, q);
        add(sum, q);
        square(tracer, x + hx, y + hy, hx, hy, cc, right, bottom, c11, level + 1, q);
        add(sum, q);
        for (int k = 0; k < 3; k++) {
            out[k] = sum[k] / 4;
        }
    }

    private static void add(double[] sum, double[] q) {
        sum[0] += q[0];
        sum[1] += q[1];
        sum[2] += q[2];
    }

    private boolean differ(double[] a, double[] b, double[] c, double[] d, double[] e) {
        for (int k = 0; k < 3; k++) {
            double lo = Math.min(Math.min(Math.min(clamp(a[k]), clamp(b[k])), Math.min(clamp(c[k]), clamp(d[k]))),
                    clamp(e[k]));
            double hi = Math.max(Math.max(Math.max(clamp(a[k]), clamp(b[k])), Math.max(clamp(c[k]), clamp(d[k]))),
                    clamp(e[k]));
            if (!(hi - lo <= threshold)) {
                return true;
            }
        }
        return false;
    }

    private static double clamp(double v) {
        return v > 0 ? Math.min(v, 1.0) : 0;
    }

    private static double[] sample(SampleTracer tracer, double x, double y) {
        double[] c = new double[3];
        tracer.trace(x, y, c);
        return c;
    }

    @Override
    public String toString() {
        return "adaptive " + maxLevel + " threshold " + threshold;
    }
}
