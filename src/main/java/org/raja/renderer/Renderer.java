package org.raja.renderer;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicReference;
import javax.imageio.ImageIO;

/**
 * Renders scenes to images with the {@link AdvancedRayTracer}, in parallel. The pixels do
 * not depend on the number of threads: each pixel is computed from its position alone.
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
     * @return the image, 8-bit RGB
     */
    public BufferedImage render(Scene scene) {
        return render(scene, new TraceStatistics());
    }

    /**
     * @param scene the scene
     * @param statistics receives the counts of rays traced
     * @return the image, 8-bit RGB
     */
    public BufferedImage render(Scene scene, TraceStatistics statistics) {
        return render(scene, statistics, ProgressListener.NONE);
    }

    /**
     * @param scene the scene
     * @param statistics receives the counts of rays traced
     * @param listener told of the progress, from the render threads
     * @return the image, 8-bit RGB
     */
    public BufferedImage render(Scene scene, TraceStatistics statistics, ProgressListener listener) {
        checkMemory(options);
        int w = options.getWidth();
        int h = options.getHeight();
        int[] rgb = renderPixels(scene, statistics, listener);
        BufferedImage image = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        image.setRGB(0, 0, w, h, rgb, 0, w);
        return image;
    }

    /**
     * Checks that the heap can hold the image of a render: its pixels are held twice (the
     * packed pixels and the image).
     *
     * @param options the settings
     * @throws IllegalArgumentException when the image would not fit in the free heap
     */
    public static void checkMemory(RenderOptions options) {
        long pixels = (long) options.getWidth() * options.getHeight();
        long need = pixels * 8 + (16L << 20);
        Runtime rt = Runtime.getRuntime();
        long free = rt.maxMemory() - (rt.totalMemory() - rt.freeMemory());
        if (need > free) {
            throw new IllegalArgumentException("image size " + options.getWidth() + "x" + options.getHeight()
                    + " needs about " + (need >> 20) + " MB, more than the " + (free >> 20)
                    + " MB the heap has free (raise -Xmx or render a smaller image)");
        }
    }

    /**
     * The prefix of the temporary files this process writes beside a target: a hidden name
     * with the target's name and the process id, so that a shutdown hook can remove them.
     *
     * @param target the file to be written
     * @return the prefix
     */
    public static String temporaryPrefix(Path target) {
        return "." + target.getFileName() + "." + ProcessHandle.current().pid() + ".";
    }

    /**
     * Renders to a PNG file: the image is written to a temporary file beside the target and
     * moved into place, so that the target is never half-written.
     *
     * @param scene the scene
     * @param file the PNG file to write
     * @return the counts of rays traced
     * @throws UncheckedIOException when the file cannot be written
     */
    public TraceStatistics renderToPng(Scene scene, Path file) {
        TraceStatistics stats = new TraceStatistics();
        BufferedImage image = render(scene, stats);
        writePng(image, file);
        return stats;
    }

    /**
     * Writes an image as PNG through a temporary file beside the target.
     *
     * @param image the image
     * @param file the target
     * @throws UncheckedIOException when the file cannot be written
     */
    public static void writePng(BufferedImage image, Path file) {
        Path target = file.toAbsolutePath();
        Path dir = target.getParent();
        Path tmp = null;
        try {
            if (dir != null && !Files.isDirectory(dir)) {
                throw new IOException("directory " + dir + " does not exist");
            }
            tmp = Files.createTempFile(dir, temporaryPrefix(target), ".tmp");
            if (!ImageIO.write(image, "png", tmp.toFile())) {
                throw new IOException("no PNG writer available");
            }
            try {
                Files.move(tmp, target, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
            } catch (java.nio.file.AtomicMoveNotSupportedException e) {
                Files.move(tmp, target, StandardCopyOption.REPLACE_EXISTING);
            }
            tmp = null;
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write " + file + ": " + e.getMessage(), e);
        } finally {
            if (tmp != null) {
                try {
                    Files.deleteIfExists(tmp);
                } catch (IOException ignored) {
                    // best effort: the temporary file is hidden and named after the target
                }
            }
        }
    }

    /**
     * The 8-bit value of a channel as the original computed it: clamped to [0, 1], then
     * {@code floor(v·255 + 0.5)} in single precision. NaN gives 0.
     *
     * @param v the channel value
     * @return the 8-bit value
     */
    public static int toChannel(double v) {
        if (!(v > 0)) {
            return 0;
        }
        float f = (float) Math.min(v, 1.0);
        return (int) (f * 255f + 0.5f);
    }

    /**
     * @param c three channel values
     * @return the packed 0xRRGGBB pixel
     */
    public static int toPixel(double[] c) {
        return toChannel(c[0]) << 16 | toChannel(c[1]) << 8 | toChannel(c[2]);
    }

    private int[] renderPixels(Scene scene, TraceStatistics statistics, ProgressListener listener) {
        int w = options.getWidth();
        int h = options.getHeight();
        AdvancedRayTracer tracer = new AdvancedRayTracer(scene.getWorld(), options.getDepth(), options.getAccuracy());
        Camera camera = scene.getCamera();
        Sampler sampler = options.getSampler();
        int[] rgb = new int[w * h];
        List<TraceContext> contexts = new ArrayList<>();
        int threads = Math.max(1, Math.min(options.getThreads(), (w * h + TILE * TILE - 1) / (TILE * TILE)));
        for (int t = 0; t < threads; t++) {
            contexts.add(new TraceContext());
        }
        int top = 1;
        if (sampler.isProgressive()) {
            while (top * 2 < Math.max(w, h)) {
                top *= 2;
            }
        }
        long total = 0;
        for (int step = top; step >= 1; step /= 2) {
            total += (long) ((w + step - 1) / step) * ((h + step - 1) / step);
        }
        long all = total;
        java.util.concurrent.atomic.AtomicLong done = new java.util.concurrent.atomic.AtomicLong();
        for (int step = top; step >= 1; step /= 2) {
            int pass = step;
            boolean first = pass == top;
            // Tiles of TILE x TILE points of this pass's grid, claimed by the threads in a
            // fixed order; every pixel depends only on its position.
            int gw = (w + pass - 1) / pass;
            int gh = (h + pass - 1) / pass;
            int tilesX = (gw + TILE - 1) / TILE;
            int tilesY = (gh + TILE - 1) / TILE;
            runTiles(contexts, tilesX * tilesY, (ctx, tile) -> {
                Sampler.SampleTracer st = (x, y, acc) -> tracer.trace(camera.ray(x, y), ctx, acc);
                double[] c = new double[3];
                int gx0 = (tile % tilesX) * TILE;
                int gy0 = (tile / tilesX) * TILE;
                int gx1 = Math.min(gw, gx0 + TILE);
                int gy1 = Math.min(gh, gy0 + TILE);
                long count = 0;
                for (int gy = gy0; gy < gy1; gy++) {
                    int j = gy * pass;
                    for (int gx = gx0; gx < gx1; gx++) {
                        int i = gx * pass;
                        count++;
                        if (!first && i % (2 * pass) == 0 && j % (2 * pass) == 0) {
                            continue; // computed in a coarser pass
                        }
                        sampler.pixel(i, j, w, h, st, c);
                        int p = toPixel(c);
                        for (int bj = j; bj < Math.min(h, j + pass); bj++) {
                            for (int bi = i; bi < Math.min(w, i + pass); bi++) {
                                rgb[bj * w + bi] = p;
                            }
                        }
                    }
                }
                listener.progress(done.addAndGet(count), all);
            });
        }
        for (TraceContext ctx : contexts) {
            statistics.add(ctx.getStatistics());
        }
        return rgb;
    }

    /** The side of a tile, in points of a pass's grid. */
    private static final int TILE = 32;

    @FunctionalInterface
    private interface TileJob {
        void run(TraceContext ctx, int tile);
    }

    private static void runTiles(List<TraceContext> contexts, int columns, TileJob job) {
        AtomicInteger next = new AtomicInteger();
        AtomicReference<Throwable> failure = new AtomicReference<>();
        Runnable[] workers = new Runnable[contexts.size()];
        for (int t = 0; t < workers.length; t++) {
            TraceContext ctx = contexts.get(t);
            workers[t] = () -> {
                try {
                    for (int c = next.getAndIncrement(); c < columns && failure.get() == null; c = next.getAndIncrement()) {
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
        if (f instanceof RuntimeException) {
            throw (RuntimeException) f;
        } else if (f instanceof Error) {
            throw (Error) f;
        } else if (f != null) {
            throw new IllegalStateException("render interrupted", f);
        }
    }
}
