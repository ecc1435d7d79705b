package org.raja.renderer;

/**
 * How far a render has got: tiles and pixels done, time elapsed, and an estimate of the
 * time left. Immutable snapshot, given to a {@link RenderListener} and kept by a
 * {@link RenderJob}.
 */
public final class RenderProgress {
    private final int tilesDone;
    private final int tilesTotal;
    private final long pixelsDone;
    private final long pixelsTotal;
    private final long elapsedNanos;

    /**
     * @param tilesDone tiles finished (counting each pass of a progressive sampler)
     * @param tilesTotal tiles in all
     * @param pixelsDone pixels computed
     * @param pixelsTotal pixels to compute in all
     * @param elapsedNanos time since the render started
     */
    public RenderProgress(int tilesDone, int tilesTotal, long pixelsDone, long pixelsTotal, long elapsedNanos) {
        this.tilesDone = tilesDone;
        this.tilesTotal = tilesTotal;
        this.pixelsDone = pixelsDone;
        this.pixelsTotal = pixelsTotal;
        this.elapsedNanos = elapsedNanos;
    }

    /** @return tiles finished */
    public int getTilesDone() {
        return tilesDone;
    }

    /** @return tiles in all */
    public int getTilesTotal() {
        return tilesTotal;
    }

    /** @return pixels computed */
    public long getPixelsDone() {
        return pixelsDone;
    }

    /** @return pixels to compute in all */
    public long getPixelsTotal() {
        return pixelsTotal;
    }

    /** @return time since the render started, in nanoseconds */
    public long getElapsedNanos() {
        return elapsedNanos;
    }

    /** @return the fraction done, in [0, 1] */
    public double getFraction() {
        return pixelsTotal == 0 ? 1 : (double) pixelsDone / pixelsTotal;
    }

    /**
     * @return the estimated time left, the elapsed time scaled by the pixels left; empty
     *     (unknown) before any pixel is done
     */
    public java.util.Optional<java.time.Duration> getEta() {
        long eta = getEtaNanos();
        return eta < 0 ? java.util.Optional.empty() : java.util.Optional.of(java.time.Duration.ofNanos(eta));
    }

    /**
     * @return the estimated time left in nanoseconds (elapsed time scaled by the pixels
     *     left), or -1 before anything is done (see {@link #getEta()}, which says unknown)
     */
    public long getEtaNanos() {
        if (pixelsDone == 0) {
            return -1;
        }
        return (long) (elapsedNanos * ((double) (pixelsTotal - pixelsDone) / pixelsDone));
    }

    @Override
    public String toString() {
        long eta = getEtaNanos();
        return String.format(java.util.Locale.ROOT, "%d/%d tiles, %.1f%%, ETA %s", tilesDone, tilesTotal, 100 * getFraction(),
                eta < 0 ? "unknown" : String.format(java.util.Locale.ROOT, "%.1f s", eta / 1e9));
    }
}
