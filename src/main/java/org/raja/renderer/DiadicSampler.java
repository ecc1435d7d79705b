package org.raja.renderer;

/**
 * The original's diadic sampler: the rays of the {@link BasicSampler}, computed coarse to
 * fine (every 2^k-th pixel first, each filling its block) so that a partial image is a
 * usable preview. Its final image equals the basic one.
 */
public final class DiadicSampler implements Sampler {
    /** The shared instance. */
    public static final DiadicSampler INSTANCE = new DiadicSampler();

    private DiadicSampler() {
    }

    @Override
    public void pixel(int i, int j, int width, int height, SampleTracer tracer, double[] out) {
        BasicSampler.INSTANCE.pixel(i, j, width, height, tracer, out);
    }

    @Override
    public boolean isProgressive() {
        return true;
    }

    @Override
    public String toString() {
        return "diadic";
    }
}
