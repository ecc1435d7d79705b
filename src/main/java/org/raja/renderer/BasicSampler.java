package org.raja.renderer;

/** One ray per pixel, through its centre ((i + 0.5)/W, (j + 0.5)/H). */
public final class BasicSampler implements Sampler {
    /** The shared instance. */
    public static final BasicSampler INSTANCE = new BasicSampler();

    private BasicSampler() {
    }

    @Override
    public void pixel(int i, int j, int width, int height, SampleTracer tracer, double[] out) {
        out[0] = 0;
        out[1] = 0;
        out[2] = 0;
        tracer.trace((i + 0.5) / width, (j + 0.5) / height, out);
    }

    @Override
    public String toString() {
        return "basic";
    }
}
