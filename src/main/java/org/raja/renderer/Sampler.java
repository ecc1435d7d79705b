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

    /** @return whether the renderer should fill the image coarse to fine (for previews) */
    default boolean isProgressive() {
        return false;
    }
}
