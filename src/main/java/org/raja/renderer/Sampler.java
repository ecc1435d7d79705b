package org.raja.renderer;

/**
 * How a pixel's colour is made from camera rays. Implementations are immutable and
 * deterministic: a pixel's colour depends on nothing but its position.
 */
public interface Sampler {
    /** Traces the camera ray through an image point. */
    @FunctionalInterface
    interface SampleTracer {
        /**
         * @param x horizontal image coordinate in [0, 1]
         * @param y vertical image coordinate in [0, 1]
         * @param acc three accumulators the unclamped colour is added to
         */
        void trace(double x, double y, double[] acc);
    }

    /** Traces the camera ray through an image point and tells whether it hit a solid. */
    @FunctionalInterface
    interface CoverageTracer {
        /**
         * @param x horizontal image coordinate in [0, 1]
         * @param y vertical image coordinate in [0, 1]
         * @param acc three accumulators the unclamped colour is added to
         * @return whether the camera ray hit a solid (the pixel's coverage, for alpha)
         */
        boolean trace(double x, double y, double[] acc);
    }

    /** Receives the pixels of a block. */
    @FunctionalInterface
    interface PixelSink {
        /**
         * @param i column of the pixel in the full image
         * @param j row of the pixel in the full image
         * @param colour the three unclamped channels (read during the call only)
         * @param alpha the share of the pixel's camera rays that hit a solid
         */
        void set(int i, int j, double[] colour, float alpha);
    }

    /**
     * The unclamped colour of pixel (i, j).
     *
     * @param i column, from 0 at the left
     * @param j row, from 0 at the top
     * @param width image width
     * @param height image height
     * @param tracer traces camera rays
     * @param out receives the three channels
     */
    void pixel(int i, int j, int width, int height, SampleTracer tracer, double[] out);

    /**
     * The pixels of the block [i0, i1) × [j0, j1), in any order. A sampler may share rays
     * between the pixels of a block, but a pixel's colour must still depend on its position
     * alone, whatever the block it is computed in (so that tiles, regions and thread counts
     * give the same image). The default computes each pixel with
     * {@link #pixel(int, int, int, int, SampleTracer, double[])}, row by row.
     *
     * @param i0 first column
     * @param j0 first row
     * @param i1 column after the last
     * @param j1 row after the last
     * @param width image width
     * @param height image height
     * @param tracer traces camera rays
     * @param sink receives each pixel of the block once
     */
    default void block(int i0, int j0, int i1, int j1, int width, int height, CoverageTracer tracer,
            PixelSink sink) {
        long[] count = new long[2];
        SampleTracer counting = (x, y, acc) -> {
            count[0]++;
            if (tracer.trace(x, y, acc)) {
                count[1]++;
            }
        };
        double[] c = new double[3];
        for (int j = j0; j < j1; j++) {
            for (int i = i0; i < i1; i++) {
                count[0] = 0;
                count[1] = 0;
                pixel(i, j, width, height, counting, c);
                sink.set(i, j, c, count[0] == 0 ? 0f : (float) ((double) count[1] / count[0]));
            }
        }
    }

    /** @return whether the renderer should fill the image coarse to fine (for previews) */
    default boolean isProgressive() {
        return false;
    }

}
