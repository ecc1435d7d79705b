package org.raja.renderer;

/**
 * Adaptive supersampling, in the spirit of POV-Ray's {@code +AM1} with jitter: rays are spent
 * where neighbouring samples differ by more than a threshold, up to L×L rays per pixel.
 *
 * <ol>
 * <li>Every pixel traces one ray, at a point drawn from a hash of its position (the first
 * point of its rotated Sobol pattern, below). A regular first pass (pixel corners or
 * centres) would alias: far checkers beat with the pixel grid, and whole areas of corners
 * fall on one colour by chance and look flat.</li>
 * <li>A pixel whose first sample and those of its eight neighbours agree within the threshold
 * (largest channel difference, on values clamped to [0, 1]) keeps that sample.</li>
 * <li>Any other pixel is sampled at the points of the 2D Sobol sequence, rotated per pixel as
 * by {@link SobolSampler}: min(16, L²) points (its first sample among them), then 4 times
 * more at each stage, up to L², while its own samples differ by more than the threshold. A
 * prefix of 4^k points has one point in each square of the 2^k × 2^k grid, so every stage
 * stays stratified (but a last stage of L² points when L is not a power of 2). The pixel is
 * worth the mean of its points; a NaN sample makes it NaN, as with every sampler.</li>
 * </ol>
 *
 * <p>{@code -a 4} spends the 16 rays per pixel of a 4x4 grid only where the image varies, at
 * low-discrepancy points, and one ray elsewhere. Looking at the neighbours catches detail
 * between the samples of a pixel when it shows in the pixels around.
 *
 * <p>Within a {@link #block block} the first samples are shared between neighbours; the ring
 * of neighbours around a block is traced again by the next block, so a pixel depends on its
 * position alone (regions, tiles and thread counts give the same image).
 */
public final class AdaptiveSampler implements Sampler {
    /** The largest maximum level accepted (4096 rays per pixel). */
    public static final int MAX_LEVEL = SobolSampler.MAX_LEVEL;
    /** The default threshold, chosen from the measurements of docs/tradeoff.md. */
    public static final double DEFAULT_THRESHOLD = 0.1;

    /**
     * The points a pixel gets when it is sampled more. Four random points of a pixel cut in
     * two by an edge all fall on one side once in eight pixels, sixteen once in 2^15: stopping
     * after four agreeing points left the checkers at the horizon of csg.raj 3.8 dB noisier
     * than going on to sixteen.
     */
    private static final int FIRST_STAGE = 16;

    private final int maxLevel;
    private final double threshold;
    private final SobolPoints points;

    /**
     * @param maxLevel the largest number of rays per pixel side (L² rays in a pixel at most),
     *        from 1 (one jittered ray per pixel) to {@link #MAX_LEVEL}
     * @param threshold the largest channel difference (of clamped values, in [0, 1]) between
     *        the samples of a pixel that is left as it is; negative samples every pixel with
     *        L² points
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
        this.points = new SobolPoints(maxLevel * maxLevel);
    }

    /** @return the largest number of rays per pixel side */
    public int getMaxLevel() {
        return maxLevel;
    }

    /** @return the threshold */
    public double getThreshold() {
        return threshold;
    }

    @Override
    public void pixel(int i, int j, int width, int height, SampleTracer tracer, double[] out) {
        block(i, j, i + 1, j + 1, width, height, (x, y, acc) -> {
            tracer.trace(x, y, acc);
            return true;
        }, (pi, pj, colour, alpha) -> System.arraycopy(colour, 0, out, 0, 3));
    }

    @Override
    public void block(int i0, int j0, int i1, int j1, int width, int height, CoverageTracer tracer,
            PixelSink sink) {
        // first samples of the pixels (p, q), p in [pa0, pa1), q in [pb0, pb1): the block's
        // and one ring more
        int pa0 = Math.max(0, i0 - 1);
        int pa1 = Math.min(width, i1 + 1);
        int pb0 = Math.max(0, j0 - 1);
        int pb1 = Math.min(height, j1 + 1);
        int fw = pa1 - pa0;
        int fh = pb1 - pb0;
        double[] first = new double[3 * fw * fh];
        boolean[] firstHit = new boolean[fw * fh];
        double[] shift = new double[2];
        double[] c = new double[3];
        for (int q = pb0; q < pb1; q++) {
            for (int p = pa0; p < pa1; p++) {
                SobolPoints.shift(p, q, shift);
                c[0] = 0;
                c[1] = 0;
                c[2] = 0;
                int k = (q - pb0) * fw + p - pa0;
                firstHit[k] = tracer.trace((p + points.u(0, shift)) / width, (q + points.v(0, shift)) / height, c);
                System.arraycopy(c, 0, first, 3 * k, 3);
            }
        }
        double[] lo = new double[3];
        double[] hi = new double[3];
        int[] hits = new int[1];
        SampleTracer inside = (x, y, acc) -> {
            c[0] = 0;
            c[1] = 0;
            c[2] = 0;
            if (tracer.trace(x, y, c)) {
                hits[0]++;
            }
            for (int ch = 0; ch < 3; ch++) {
                acc[ch] += c[ch];
                lo[ch] = Math.min(lo[ch], clamp(c[ch]));
                hi[ch] = Math.max(hi[ch], clamp(c[ch]));
            }
        };
        double[] sum = new double[3];
        int last = points.size();
        for (int j = j0; j < j1; j++) {
            for (int i = i0; i < i1; i++) {
                int k = (j - pb0) * fw + i - pa0;
                for (int ch = 0; ch < 3; ch++) {
                    sum[ch] = first[3 * k + ch];
                    lo[ch] = clamp(sum[ch]);
                    hi[ch] = lo[ch];
                }
                hits[0] = firstHit[k] ? 1 : 0;
                int n = 1;
                if (last > 1 && !neighboursAgree(first, fw, i - pa0, j - pb0, fh)) {
                    SobolPoints.shift(i, j, shift);
                    for (int to = Math.min(last, FIRST_STAGE); ; to = Math.min(last, to * 4)) {
                        points.trace(n, to, i, j, width, height, shift, inside, sum);
                        n = to;
                        if (n >= last || agree(lo, hi)) {
                            break;
                        }
                    }
                    for (int ch = 0; ch < 3; ch++) {
                        sum[ch] /= n;
                    }
                }
                sink.set(i, j, sum, (float) ((double) hits[0] / n));
            }
        }
    }

    /** Whether the first samples of pixel (p, q) and of its neighbours agree within the threshold. */
    private boolean neighboursAgree(double[] first, int fw, int p, int q, int fh) {
        for (int ch = 0; ch < 3; ch++) {
            double lo = Double.POSITIVE_INFINITY;
            double hi = Double.NEGATIVE_INFINITY;
            for (int b = Math.max(0, q - 1); b <= Math.min(fh - 1, q + 1); b++) {
                for (int a = Math.max(0, p - 1); a <= Math.min(fw - 1, p + 1); a++) {
                    double v = clamp(first[3 * (b * fw + a) + ch]);
                    lo = Math.min(lo, v);
                    hi = Math.max(hi, v);
                }
            }
            if (!(hi - lo <= threshold)) {
                return false;
            }
        }
        return true;
    }

    private boolean agree(double[] lo, double[] hi) {
        for (int ch = 0; ch < 3; ch++) {
            if (!(hi[ch] - lo[ch] <= threshold)) {
                return false;
            }
        }
        return true;
    }

    private static double clamp(double v) {
        return v > 0 ? Math.min(v, 1.0) : 0;
    }

    @Override
    public String toString() {
        return "adaptive " + maxLevel + " threshold " + threshold;
    }

}
