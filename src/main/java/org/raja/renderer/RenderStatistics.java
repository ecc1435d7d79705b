package org.raja.renderer;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.nio.file.Files;
import java.nio.file.Paths;

/**
 * The figures of a render: the rays traced by kind, the times of its stages, rays per
 * second and peak memory. Filled by the {@link Renderer} (build and render times, rays,
 * memory) and by the caller for the stages before it (parsing); a tracer counts its rays
 * in the statistics of its {@link TraceContext}, and {@link #addRays} merges the counts of
 * several. Mutable; not thread-safe (a render thread counts into its own, and the renderer
 * fills the caller's once, when the render ends).
 */
public final class RenderStatistics {
    private long parseNanos;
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

    /** Creates empty figures. */
    public RenderStatistics() {
        // all zero
    }

    /** @param nanos the time spent parsing and binding the scene, measured by the caller */
    public void setParseNanos(long nanos) {
        this.parseNanos = nanos;
    }

    /** @return the time spent parsing the scene (0 unless the caller set it) */
    public long getParseNanos() {
        return parseNanos;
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
    public void addRays(RenderStatistics s) {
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
     * @return the figures, one per line, as {@code raja render --stats} prints them (the
     *     ray counts alone are {@link #raysToString()})
     */
    @Override
    public String toString() {
        StringBuilder b = new StringBuilder();
        b.append(String.format(java.util.Locale.ROOT, "parse      %10.3f s%n", parseNanos / 1e9));
        b.append(String.format(java.util.Locale.ROOT, "build      %10.3f s%n", buildNanos / 1e9));
        b.append(String.format(java.util.Locale.ROOT, "render     %10.3f s  (%d pixels, %d threads)%n", renderNanos / 1e9, pixels, threads));
        b.append(String.format(java.util.Locale.ROOT, "rays       %,12d  primary %,d, shadow %,d, reflected %,d, refracted %,d%n",
                getTotal(), primary, shadow, reflected, refracted));
        b.append(String.format(java.util.Locale.ROOT, "rays/s     %,12.0f%n", getRaysPerSecond()));
        b.append(String.format(java.util.Locale.ROOT, "peak heap  %10.1f MB%n", peakHeapBytes / 1048576.0));
        b.append(peakRssBytes < 0 ? "peak RSS   unknown" : String.format(java.util.Locale.ROOT, "peak RSS   %10.1f MB", peakRssBytes / 1048576.0));
        return b.toString();
    }

    /** @return the ray counts by kind, on one line */
    public String raysToString() {
        return "rays: primary " + primary + ", shadow " + shadow + ", reflected " + reflected
                + ", refracted " + refracted;
    }
}
