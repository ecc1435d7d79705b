package org.raja.renderer;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.nio.file.Files;
import java.nio.file.Paths;

/**
 * The figures of a render: the rays traced by kind, its build and render times, rays per
 * second, the JIT's warm-up and peak memory. Read-only for its users: the {@link Renderer}
 * fills the statistics a caller passes once, when the render ends (a tracer counts its rays
 * in the statistics of its {@link TraceContext}, which the renderer adds up). Not
 * thread-safe; read them after the render.
 */
public final class RenderStatistics {
    private long buildNanos;
    private long renderNanos;
    private long pixels;
    private int threads;
    private long peakHeapBytes;
    private long peakRssBytes = -1;
    private long primary;
    private long shadow;
    private long reflected;
    private long refracted;
    // the JIT's warm-up: the first tile of each render thread against the later tiles
    private long firstTileNanos;
    private long firstTileRays;
    private long firstTilePixels;
    private long laterTileNanos;
    private long laterTileRays;
    private long laterTilePixels;

    /** Creates empty figures. */
    public RenderStatistics() {
        // all zero
    }

    /**
     * @return rays per second of one render thread over the first tile each thread
     *     rendered (while the JIT compiles the tracer), 0 when there was none
     */
    public double getFirstTileRaysPerSecond() {
        return firstTileNanos == 0 ? 0 : firstTileRays / (firstTileNanos / 1e9);
    }

    /** @return rays per second of one render thread over the later tiles, 0 when there were none */
    public double getLaterTileRaysPerSecond() {
        return laterTileNanos == 0 ? 0 : laterTileRays / (laterTileNanos / 1e9);
    }

    /** @return pixels per second of one render thread over the first tile of each thread */
    public double getFirstTilePixelsPerSecond() {
        return firstTileNanos == 0 ? 0 : firstTilePixels / (firstTileNanos / 1e9);
    }

    /** @return pixels per second of one render thread over the later tiles */
    public double getLaterTilePixelsPerSecond() {
        return laterTileNanos == 0 ? 0 : laterTilePixels / (laterTileNanos / 1e9);
    }

    /** Adds a tile's figures to the warm-up figures (called once per tile, by the renderer). */
    synchronized void addTile(boolean firstOfThread, long nanos, long rays, long tilePixels) {
        if (firstOfThread) {
            firstTileNanos += nanos;
            firstTileRays += rays;
            firstTilePixels += tilePixels;
        } else {
            laterTileNanos += nanos;
            laterTileRays += rays;
            laterTilePixels += tilePixels;
        }
    }

    /** Replaces the warm-up figures by those of another (the renderer's, at the end of a render). */
    void setWarmUp(RenderStatistics w) {
        firstTileNanos = w.firstTileNanos;
        firstTileRays = w.firstTileRays;
        firstTilePixels = w.firstTilePixels;
        laterTileNanos = w.laterTileNanos;
        laterTileRays = w.laterTileRays;
        laterTilePixels = w.laterTilePixels;
    }

    /** @return the time spent building the tracer (lights, cut level, threads) */
    public long getBuildNanos() {
        return buildNanos;
    }

    /** @return the time spent tracing */
    public long getRenderNanos() {
        return renderNanos;
    }

    /** @return the pixels rendered (of the region, when there is one) */
    public long getPixels() {
        return pixels;
    }

    /** @return the render threads used */
    public int getThreads() {
        return threads;
    }

    void countPrimary() {
        primary++;
    }

    void countShadow() {
        shadow++;
    }

    void countReflected() {
        reflected++;
    }

    void countRefracted() {
        refracted++;
    }

    /** @return primary rays traced (camera rays that passed the cut level) */
    public long getPrimary() {
        return primary;
    }

    /** @return shadow rays cast towards lights */
    public long getShadow() {
        return shadow;
    }

    /** @return mirror rays traced */
    public long getReflected() {
        return reflected;
    }

    /** @return refracted rays traced */
    public long getRefracted() {
        return refracted;
    }

    /** @return every ray of every kind */
    public long getTotal() {
        return primary + shadow + reflected + refracted;
    }

    /**
     * Adds the ray counts of other statistics to these (the times, pixels, threads and
     * memory stay as they are).
     *
     * @param s the statistics whose rays to add
     */
    void addRays(RenderStatistics s) {
        primary += s.primary;
        shadow += s.shadow;
        reflected += s.reflected;
        refracted += s.refracted;
    }

    /** @return rays of every kind per second of render time */
    public double getRaysPerSecond() {
        return renderNanos == 0 ? 0 : getTotal() / (renderNanos / 1e9);
    }

    /**
     * @return the largest heap use seen: the sum of the peak usages of the JVM's heap
     *     pools since it started (or since they were last reset), and the heap use sampled
     *     after every tile
     */
    public long getPeakHeapBytes() {
        return peakHeapBytes;
    }

    /** @return the process's peak resident set size (VmHWM of /proc/self/status), or -1 when unknown */
    public long getPeakRssBytes() {
        return peakRssBytes;
    }

    void record(long build, long render, long pixelCount, int threadCount, RenderStatistics traced, long sampledHeap) {
        buildNanos = build;
        renderNanos = render;
        pixels = pixelCount;
        threads = threadCount;
        addRays(traced);
        long pools = 0;
        for (MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans()) {
            if (pool.getType() == MemoryType.HEAP && pool.getPeakUsage() != null) {
                pools += pool.getPeakUsage().getUsed();
            }
        }
        peakHeapBytes = Math.max(sampledHeap, pools);
        peakRssBytes = readVmHwm();
    }

    private static long readVmHwm() {
        try {
            for (String line : Files.readAllLines(Paths.get("/proc/self/status"))) {
                if (line.startsWith("VmHWM:")) {
                    String[] p = line.substring(6).trim().split("\\s+");
                    return Long.parseLong(p[0]) * 1024;
                }
            }
        } catch (IOException | RuntimeException e) {
            // not Linux, or no procfs
        }
        return -1;
    }

    /**
     * @return the figures of the render, one per line: its time and pixels, the rays by kind,
     *     the rays per second and the peak memory
     */
    @Override
    public String toString() {
        java.util.Locale r = java.util.Locale.ROOT;
        StringBuilder b = new StringBuilder();
        b.append(String.format(r, "render %.3f s (build %.3f s), %d pixels, %d threads%n", renderNanos / 1e9,
                buildNanos / 1e9, pixels, threads));
        b.append(String.format(r, "rays %,d: primary %,d, shadow %,d, reflected %,d, refracted %,d; %,.0f rays/s%n",
                getTotal(), primary, shadow, reflected, refracted, getRaysPerSecond()));
        b.append(String.format(r, "peak heap %.1f MB, peak RSS %s", peakHeapBytes / 1048576.0,
                peakRssBytes < 0 ? "unknown" : String.format(r, "%.1f MB", peakRssBytes / 1048576.0)));
        return b.toString();
    }

    /** @return the ray counts by kind, on one line */
    public String raysToString() {
        return "rays: primary " + primary + ", shadow " + shadow + ", reflected " + reflected
                + ", refracted " + refracted;
    }
}
