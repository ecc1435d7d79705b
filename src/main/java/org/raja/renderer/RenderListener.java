package org.raja.renderer;

/**
 * Told how far a render has got, for blocking renders ({@link Renderer#render},
 * {@link Renderer#renderRaster}) and {@link RenderJob}s alike: once with nothing done when
 * the tracing starts, then after every tile. Called from the render threads one at a time,
 * in order: the counts of tiles and pixels of successive reports never decrease. A render
 * thread waits while another reports, so an implementation must be quick.
 */
@FunctionalInterface
public interface RenderListener {
    /** A listener that ignores everything. */
    RenderListener NONE = p -> { };

    /** @param progress a snapshot of the progress so far */
    void progress(RenderProgress progress);
}
