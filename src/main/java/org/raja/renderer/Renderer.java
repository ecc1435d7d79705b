package org.raja.renderer;

import java.awt.image.BufferedImage;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.concurrent.CancellationException;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.atomic.AtomicReference;
import org.raja.image.FloatRaster;
import org.raja.image.ImageEncoder;
import org.raja.image.Quantization;
import org.raja.image.Region;
import org.raja.scene.Camera;
import org.raja.scene.Scene;

/**
 * Renders scenes to images with the {@link AdvancedRayTracer}, in parallel. The pixels do
 * not depend on the number of threads: each pixel is computed from its position alone
 * (so a {@linkplain RenderOptions#getRegion() region} renders exactly the same pixels as
 * the full image). Renders block ({@link #render}, {@link #renderRaster} for linear
 * floats with coverage) or run as a {@link RenderJob} ({@link #start}, {@link #startInto})
 * that can be watched and cancelled. No global state: renders may run concurrently.
 * Immutable and thread-safe.
 *
 * <pre>{@code
 * BufferedImage image = new Renderer(RenderOptions.builder().size(640, 480).build()).render(scene);
 * }</pre>
 */
public final class Renderer {
    private final RenderOptions options;

    /** @param options the settings of every render */
    public Renderer(RenderOptions options) {
        this.options = Objects.requireNonNull(options, "options");
    }

    /** @return the settings of every render */
    public RenderOptions getOptions() {
        return options;
    }

    /**
     * @param scene the scene
     * @return the image, 8-bit RGB, of the region's size when there is one
     */
    public BufferedImage render(Scene scene) {
        return render(scene, new RenderStatistics());
    }

    /**
     * @param scene the scene
     * @param statistics receives the rays traced, the times and peak memory
     * @return the image, 8-bit RGB, of the region's size when there is one
     */
    public BufferedImage render(Scene scene, RenderStatistics statistics) {
        return render(scene, statistics, RenderListener.NONE);
    }

    /**
     * Renders to an 8-bit image and fills in the figures of the render.
     *
     * @param scene the scene
     * @param statistics receives the rays traced, the times and peak memory
     * @param listener told of the progress, from the render threads
     * @return the image, 8-bit RGB, of the region's size when there is one
     */
    public BufferedImage render(Scene scene, RenderStatistics statistics, RenderListener listener) {
        checkMemory(options);
        Region win = options.getWindow();
        int[] rgb = new int[win.getWidth() * win.getHeight()];
        renderCore(scene, (p, c, a) -> rgb[p] = Quantization.toPixel(c), null, listener, new AtomicBoolean(),
                statistics);
        BufferedImage image = new BufferedImage(win.getWidth(), win.getHeight(), BufferedImage.TYPE_INT_RGB);
        image.setRGB(0, 0, win.getWidth(), win.getHeight(), rgb, 0, win.getWidth());
        return image;
    }

    /**
     * Renders to linear, unclamped floats with coverage. {@link FloatRaster#toImage()} of
     * the result equals {@link #render(Scene)}.
     *
     * @param scene the scene
     * @return the raster, of the region's size when there is one
     */
    public FloatRaster renderRaster(Scene scene) {
        return renderRaster(scene, new RenderStatistics(), RenderListener.NONE);
    }

    /**
     * @param scene the scene
     * @param statistics receives the times, rays and peak memory
     * @param listener told of the progress, from the render threads
     * @return the raster, of the region's size when there is one
     */
    public FloatRaster renderRaster(Scene scene, RenderStatistics statistics, RenderListener listener) {
        checkMemory(options, RASTER_BYTES);
        FloatRaster raster = newRaster();
        renderCore(scene, rasterSink(raster), null, listener, new AtomicBoolean(), statistics);
        return raster;
    }

    /**
     * Starts a render to a {@link FloatRaster} on its own threads.
     *
     * @param scene the scene
     * @param listener told of the progress after every tile
     * @return the job
     */
    public RenderJob<FloatRaster> start(Scene scene, RenderListener listener) {
        checkMemory(options, RASTER_BYTES);
        FloatRaster raster = newRaster();
        return launch(scene, rasterSink(raster), null, listener, () -> raster);
    }

    /**
     * Starts a render to a {@link FloatRaster} on its own threads, with no listener.
     *
     * @param scene the scene
     * @return the job
     */
    public RenderJob<FloatRaster> start(Scene scene) {
        return start(scene, RenderListener.NONE);
    }

    /**
     * Starts a render into a caller-supplied image on its own threads: each tile is
     * written into the image (under a lock on it) as soon as it is done, so the image can
     * be shown while it fills. The pixels are those of {@link #render(Scene)}.
     *
     * @param scene the scene
     * @param target an image of the size of the render (the region's, when there is one),
     *     of any type {@link BufferedImage#setRGB} can write
     * @param listener told of the progress after every tile
     * @return the job, whose result is {@code target}
     * @throws IllegalArgumentException when the image has the wrong size
     */
    public RenderJob<BufferedImage> startInto(Scene scene, BufferedImage target, RenderListener listener) {
        Region win = options.getWindow();
        if (target.getWidth() != win.getWidth() || target.getHeight() != win.getHeight()) {
            throw new IllegalArgumentException("the target image is " + target.getWidth() + "x" + target.getHeight()
                    + ", the render " + win.getWidth() + "x" + win.getHeight());
        }
        checkMemory(options);
        int[] rgb = new int[win.getWidth() * win.getHeight()];
        int w = win.getWidth();
        TileSink copy = (x0, y0, x1, y1) -> {
            synchronized (target) {
                target.setRGB(x0, y0, x1 - x0, y1 - y0, rgb, y0 * w + x0, w);
            }
        };
        return launch(scene, (p, c, a) -> rgb[p] = 0xff000000 | Quantization.toPixel(c), copy, listener, () -> target);
    }

    private <T> RenderJob<T> launch(Scene scene, PixelSink sink, TileSink tiles, RenderListener listener,
            java.util.function.Supplier<T> value) {
        Objects.requireNonNull(scene, "scene");
        Objects.requireNonNull(listener, "listener");
        RenderJob<T> job = new RenderJob<>();
        RenderListener both = p -> {
            job.setProgress(p);
            listener.progress(p);
        };
        Thread t = new Thread(null, () -> {
            T v = null;
            Throwable failure = null;
            try {
                renderCore(scene, sink, tiles, both, job.cancelFlag(), job.getStatistics());
                v = value.get();
            } catch (RuntimeException | Error e) {
                failure = e;
            }
            job.finish(v, failure);
        }, "raja-job", 1L << 20);
        t.start();
        return job;
    }

    private FloatRaster newRaster() {
        return new FloatRaster(options.getWindow(), options.getWidth(), options.getHeight());
    }

    private static PixelSink rasterSink(FloatRaster raster) {
        float[] f = raster.getRgb();
        float[] al = raster.getAlpha();
        return (p, c, a) -> {
            f[3 * p] = toFloat(c[0]);
            f[3 * p + 1] = toFloat(c[1]);
            f[3 * p + 2] = toFloat(c[2]);
            al[p] = a;
        };
    }

    /**
     * A colour channel as a float of the raster: saturated at the largest float, which only a
     * scene whose textures amplify light over many bounces can exceed (the float raster and
     * the PFM never hold an infinity; docs/reliability.md, "Limits").
     */
    static float toFloat(double v) {
        return (float) Math.min(v, Float.MAX_VALUE);
    }

    /** Bytes per pixel of a raster render: 3 colour floats and an alpha float, and an 8-bit image. */
    private static final int RASTER_BYTES = 24;

    /** Receives the pixels of a render, by index in the window. */
    @FunctionalInterface
    private interface PixelSink {
        void set(int index, double[] colour, float alpha);
    }

    /** Told of the window-relative pixel rectangle [x0, x1) × [y0, y1) a tile has filled. */
    @FunctionalInterface
    private interface TileSink {
        void done(int x0, int y0, int x1, int y1);
    }

    /**
     * Checks that the heap can hold the image of a render: its pixels are held twice (the
     * packed pixels and the image).
     *
     * @param options the settings
     * @throws IllegalArgumentException when the image would not fit in the free heap
     */
    public static void checkMemory(RenderOptions options) {
        checkMemory(options, 8);
    }

    /**
     * Checks that the heap can hold a render of the given bytes per pixel (of the region,
     * when there is one).
     *
     * @param options the settings
     * @param bytesPerPixel the bytes each pixel needs
     * @throws IllegalArgumentException when the image would not fit in the free heap
     */
    public static void checkMemory(RenderOptions options, int bytesPerPixel) {
        Region win = options.getWindow();
        long pixels = (long) win.getWidth() * win.getHeight();
        long need = pixels * bytesPerPixel + (16L << 20);
        Runtime rt = Runtime.getRuntime();
        long free = rt.maxMemory() - (rt.totalMemory() - rt.freeMemory());
        if (need > free) {
            throw new IllegalArgumentException("image size " + win.getWidth() + "x" + win.getHeight()
                    + " needs about " + (need >> 20) + " MB, more than the " + (free >> 20)
                    + " MB the heap has free (raise -Xmx or render a smaller image)");
        }
    }

    /**
     * Renders to a PNG file with {@link ImageEncoder#writePng(BufferedImage, Path)}: the target
     * is never half-written.
     *
     * @param scene the scene
     * @param file the PNG file to write
     * @return the figures of the render (rays traced, times, peak memory)
     * @throws UncheckedIOException when the file cannot be written
     */
    public RenderStatistics renderToPng(Scene scene, Path file) {
        RenderStatistics stats = new RenderStatistics();
        ImageEncoder.writePng(render(scene, stats), file);
        return stats;
    }

    private void renderCore(Scene scene, PixelSink sink, TileSink tiles, RenderListener listener, AtomicBoolean cancel,
            RenderStatistics rs) {
        CostGuard.check(scene, options); // only with a budget (RenderOptions.Builder.budget)
        long t0 = System.nanoTime();
        int fw = options.getWidth();
        int fh = options.getHeight();
        Region win = options.getWindow();
        int ox = win.getX();
        int oy = win.getY();
        int w = win.getWidth();
        int h = win.getHeight();
        AdvancedRayTracer tracer = new AdvancedRayTracer(scene.getWorld(), options.getDepth(), options.getAccuracy());
        Camera camera = scene.getCamera();
        Sampler sampler = options.getSampler();
        List<TraceContext> contexts = new ArrayList<>();
        int threads = Math.max(1, Math.min(options.getThreads(), (w * h + TILE * TILE - 1) / (TILE * TILE)));
        for (int t = 0; t < threads; t++) {
            contexts.add(null); // each render thread allocates its own (see runTiles)
        }
        // A progressive sampler fills the window coarse to fine, on grids of the window;
        // every pixel is still computed from its position in the full image alone.
        int top = 1;
        if (sampler.isProgressive()) {
            while (top * 2 < Math.max(w, h)) {
                top *= 2;
            }
        }
        long total = 0;
        int allTiles = 0;
        for (int step = top; step >= 1; step /= 2) {
            int gw = (w + step - 1) / step;
            int gh = (h + step - 1) / step;
            total += (long) gw * gh;
            allTiles += ((gw + TILE - 1) / TILE) * ((gh + TILE - 1) / TILE);
        }
        long all = total;
        int tileCount = allTiles;
        boolean blocks = top == 1;
        AtomicLong done = new AtomicLong();
        AtomicInteger tilesDone = new AtomicInteger();
        AtomicLong heapPeak = new AtomicLong();
        java.lang.management.MemoryMXBean memory = java.lang.management.ManagementFactory.getMemoryMXBean();
        // the JIT's warm-up: each thread's first tile against its later ones
        RenderStatistics warm = new RenderStatistics();
        java.util.Set<TraceContext> warmed = java.util.concurrent.ConcurrentHashMap.newKeySet();
        long t1 = System.nanoTime();
        listener.progress(new RenderProgress(0, tileCount, 0, all, 0));
        for (int step = top; step >= 1; step /= 2) {
            int pass = step;
            boolean first = pass == top;
            // Tiles of TILE x TILE points of this pass's grid, claimed by the threads in a
            // fixed order; every pixel depends only on its position.
            int gw = (w + pass - 1) / pass;
            int gh = (h + pass - 1) / pass;
            int tilesX = (gw + TILE - 1) / TILE;
            int tilesY = (gh + TILE - 1) / TILE;
            runTiles(contexts, tilesX * tilesY, cancel, (ctx, tile) -> {
                long tileStart = System.nanoTime();
                long tileRays = ctx.getStatistics().getTotal();
                int gx0 = (tile % tilesX) * TILE;
                int gy0 = (tile / tilesX) * TILE;
                int gx1 = Math.min(gw, gx0 + TILE);
                int gy1 = Math.min(gh, gy0 + TILE);
                long count = 0;
                Sampler.CoverageTracer ct = (x, y, acc) -> {
                    if (cancel.get()) {
                        throw new CancellationException("render cancelled");
                    }
                    long h0 = ctx.getPrimaryHits();
                    tracer.trace(camera.ray(x, y), ctx, acc);
                    return ctx.getPrimaryHits() != h0;
                };
                if (blocks) {
                    // One pass: the sampler fills the tile as a block, and may share rays
                    // between its pixels.
                    sampler.block(ox + gx0, oy + gy0, ox + gx1, oy + gy1, fw, fh, ct,
                            (i, j, colour, alpha) -> sink.set((j - oy) * w + (i - ox), colour, alpha));
                    count = (long) (gx1 - gx0) * (gy1 - gy0);
                } else {
                    // A progressive pass: one pixel of the pass's grid at a time, painted over
                    // the pass × pass square it stands for until a finer pass replaces it.
                    for (int gy = gy0; gy < gy1; gy++) {
                        int j = gy * pass;
                        for (int gx = gx0; gx < gx1; gx++) {
                            int i = gx * pass;
                            count++;
                            if (!first && i % (2 * pass) == 0 && j % (2 * pass) == 0) {
                                continue; // computed in a coarser pass
                            }
                            sampler.block(ox + i, oy + j, ox + i + 1, oy + j + 1, fw, fh, ct,
                                    (pi, pj, colour, alpha) -> {
                                        for (int bj = j; bj < Math.min(h, j + pass); bj++) {
                                            for (int bi = i; bi < Math.min(w, i + pass); bi++) {
                                                sink.set(bj * w + bi, colour, alpha);
                                            }
                                        }
                                    });
                        }
                    }
                }
                if (tiles != null) {
                    tiles.done(gx0 * pass, gy0 * pass, Math.min(w, gx1 * pass), Math.min(h, gy1 * pass));
                }
                warm.addTile(warmed.add(ctx), System.nanoTime() - tileStart, ctx.getStatistics().getTotal() - tileRays,
                        count);
                heapPeak.accumulateAndGet(memory.getHeapMemoryUsage().getUsed(), Math::max);
                // counted and reported under one lock: the listener sees the counts in order
                synchronized (tilesDone) {
                    long d = done.addAndGet(count);
                    int td = tilesDone.incrementAndGet();
                    listener.progress(new RenderProgress(td, tileCount, d, all, System.nanoTime() - t1));
                }
            });
        }
        long t2 = System.nanoTime();
        RenderStatistics traced = new RenderStatistics();
        for (TraceContext ctx : contexts) {
            if (ctx != null) {
                traced.addRays(ctx.getStatistics());
            }
        }
        rs.record(t1 - t0, t2 - t1, (long) w * h, threads, traced, heapPeak.get());
        rs.setWarmUp(warm);
    }

    /** The side of a tile, in points of a pass's grid. */
    private static final int TILE = 32;

    @FunctionalInterface
    private interface TileJob {
        void run(TraceContext ctx, int tile);
    }

    private static void runTiles(List<TraceContext> contexts, int columns, AtomicBoolean cancel, TileJob job) {
        AtomicInteger next = new AtomicInteger();
        AtomicReference<Throwable> failure = new AtomicReference<>();
        Runnable[] workers = new Runnable[contexts.size()];
        for (int t = 0; t < workers.length; t++) {
            int slot = t;
            workers[t] = () -> {
                try {
                    // The per-thread state is allocated by the thread that uses it, in its own
                    // allocation buffer: contexts allocated side by side by one thread shared
                    // cache lines, and the threads' counters and stack tops wrote over each
                    // other's lines on every ray (false sharing).
                    TraceContext ctx = contexts.get(slot);
                    if (ctx == null) {
                        ctx = new TraceContext();
                        contexts.set(slot, ctx);
                    }
                    for (int c = next.getAndIncrement(); c < columns && failure.get() == null && !cancel.get();
                            c = next.getAndIncrement()) {
                        job.run(ctx, c);
                    }
                } catch (RuntimeException | Error e) {
                    failure.compareAndSet(null, e);
                }
            };
        }
        {
            // Render threads get a deep stack: the tracer recurses to the maximum depth and
            // through nested shapes (the calling thread's stack may be small).
            Thread[] th = new Thread[workers.length];
            for (int t = 0; t < th.length; t++) {
                th[t] = new Thread(null, workers[t], "raja-render-" + t, 64L << 20);
                th[t].start();
            }
            try {
                for (Thread t : th) {
                    t.join();
                }
            } catch (InterruptedException e) {
                failure.compareAndSet(null, e);
                for (Thread t : th) {
                    t.interrupt();
                }
                Thread.currentThread().interrupt();
            }
        }
        Throwable f = failure.get();
        if (f == null && cancel.get()) {
            f = new CancellationException("render cancelled");
        }
        if (f instanceof RuntimeException) {
            throw (RuntimeException) f;
        } else if (f instanceof Error) {
            throw (Error) f;
        } else if (f != null) {
            throw new IllegalStateException("render interrupted", f);
        }
    }
}
