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
    // the process's phases outside the renderer, set by the caller (-1: not measured)
    private long startToMainNanos = -1;
    private long setupNanos = -1;
    private long classesAtMain = -1;
    private long bindNanos = -1;
    private long encodeNanos = -1;
    private long writeNanos = -1;
    private long processNanos = -1;
    private long classesAtEnd = -1;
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

    /** @param nanos the time spent parsing and binding the scene, measured by the caller */
    public void setParseNanos(long nanos) {
        this.parseNanos = nanos;
    }

    /** @return the time spent parsing the scene (0 unless the caller set it) */
    public long getParseNanos() {
        return parseNanos;
    }

    /**
     * @param nanos the part of {@link #getParseNanos()} spent binding the parsed tree to
     *     objects, measured by the caller
     */
    public void setBindNanos(long nanos) {
        this.bindNanos = nanos;
    }

    /** @return the part of the parse time spent binding, or -1 when not measured */
    public long getBindNanos() {
        return bindNanos;
    }

    /**
     * @param nanos the time from the start of the process to the entry of {@code main}
     *     (the JVM's own start, class loading of the launcher), measured by the caller
     * @param classes the classes loaded by then, or -1 when unknown
     */
    public void setStartToMain(long nanos, long classes) {
        this.startToMainNanos = nanos;
        this.classesAtMain = classes;
    }

    /** @return the time from the start of the process to {@code main}, or -1 when not measured */
    public long getStartToMainNanos() {
        return startToMainNanos;
    }

    /**
     * @param nanos the time from the entry of {@code main} to the start of the read (the
     *     command line parsed, options and output checked), measured by the caller
     */
    public void setSetupNanos(long nanos) {
        this.setupNanos = nanos;
    }

    /** @return the time from {@code main} to the start of the read, or -1 when not measured */
    public long getSetupNanos() {
        return setupNanos;
    }

    /**
     * @param encode the time spent encoding the image (PNG: filtering and deflating)
     * @param write the time spent writing the encoded bytes to the file (temporary file and move)
     */
    public void setOutputNanos(long encode, long write) {
        this.encodeNanos = encode;
        this.writeNanos = write;
    }

    /** @return the time spent encoding the image, or -1 when not measured */
    public long getEncodeNanos() {
        return encodeNanos;
    }

    /** @return the time spent writing the encoded image, or -1 when not measured */
    public long getWriteNanos() {
        return writeNanos;
    }

    /**
     * @param nanos the time from the start of the process to the end of the output
     * @param classes the classes loaded by then, or -1 when unknown
     */
    public void setProcess(long nanos, long classes) {
        this.processNanos = nanos;
        this.classesAtEnd = classes;
    }

    /** @return the time from the start of the process to the end of the output, or -1 */
    public long getProcessNanos() {
        return processNanos;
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
        java.util.Locale r = java.util.Locale.ROOT;
        StringBuilder b = new StringBuilder();
        if (startToMainNanos >= 0) {
            b.append(String.format(r, "jvm start  %10.3f s  (process start to main%s)%n", startToMainNanos / 1e9,
                    classesAtMain < 0 ? "" : String.format(r, ", %,d classes loaded", classesAtMain)));
        }
        if (setupNanos >= 0) {
            b.append(String.format(r, "setup      %10.3f s  (main to the read: arguments, options, output checked)%n",
                    setupNanos / 1e9));
        }
        if (bindNanos >= 0) {
            // the parse time split: reading the text into the tree, then binding it
            b.append(String.format(r, "parse      %10.3f s  (the text to a tree)%n", (parseNanos - bindNanos) / 1e9));
            b.append(String.format(r, "bind       %10.3f s  (the tree to objects)%n", bindNanos / 1e9));
        } else {
            b.append(String.format(r, "read       %10.3f s  (parsed and bound in one pass, indexes built)%n",
                    parseNanos / 1e9));
        }
        b.append(String.format(r, "build      %10.3f s%n", buildNanos / 1e9));
        b.append(String.format(r, "render     %10.3f s  (%d pixels, %d threads)%n", renderNanos / 1e9, pixels, threads));
        if (firstTileNanos > 0) {
            b.append(String.format(r, "warm-up    %,12.0f rays/s per thread in the first tiles, %,.0f later"
                    + " (%,.0f and %,.0f pixels/s)%n", getFirstTileRaysPerSecond(), getLaterTileRaysPerSecond(),
                    getFirstTilePixelsPerSecond(), getLaterTilePixelsPerSecond()));
        }
        if (encodeNanos >= 0) {
            b.append(String.format(r, "encode     %10.3f s%n", encodeNanos / 1e9));
        }
        if (writeNanos >= 0) {
            b.append(String.format(r, "write      %10.3f s%n", writeNanos / 1e9));
        }
        if (processNanos >= 0) {
            b.append(String.format(r, "total      %10.3f s  (process start to the file written%s)%n", processNanos / 1e9,
                    classesAtEnd < 0 ? "" : String.format(r, "; %,d classes loaded", classesAtEnd)));
        }
        b.append(String.format(r, "rays       %,12d  primary %,d, shadow %,d, reflected %,d, refracted %,d%n",
                getTotal(), primary, shadow, reflected, refracted));
        b.append(String.format(r, "rays/s     %,12.0f%n", getRaysPerSecond()));
        b.append(String.format(r, "peak heap  %10.1f MB%n", peakHeapBytes / 1048576.0));
        b.append(peakRssBytes < 0 ? "peak RSS   unknown" : String.format(r, "peak RSS   %10.1f MB", peakRssBytes / 1048576.0));
        return b.toString();
    }

    /** @return the ray counts by kind, on one line */
    public String raysToString() {
        return "rays: primary " + primary + ", shadow " + shadow + ", reflected " + reflected
                + ", refracted " + refracted;
    }
}
