package org.raja.renderer;

/**
 * Told how far a render has got. Called from render threads, possibly concurrently: an
 * implementation must be thread-safe and quick.
 */
@FunctionalInterface
public interface ProgressListener {
    /** A listener that ignores everything. */
    ProgressListener NONE = (done, total) -> { };

    /**
     * @param done pixels computed so far (counting each pass of a progressive sampler)
     * @param total pixels to compute in all
     */
    void progress(long done, long total);
}
