package org.raja.cli.preview;

import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Base64;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.CancellationException;
import java.util.concurrent.CompletionException;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.Function;
import javax.imageio.ImageIO;
import org.raja.renderer.BasicSampler;
import org.raja.renderer.RenderJob;
import org.raja.renderer.RenderListener;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.RenderStatistics;
import org.raja.renderer.Renderer;
import org.raja.renderer.Samplers;
import org.raja.scene.Scene;

/**
 * One scene file and its settings, rendered in passes on one worker thread: a coarse pass
 * (1/8 of the size, basic sampler), the full size with the basic sampler, then the
 * sampler's levels up to the settings' (adaptive 2, 4, ... up to the level asked). Every
 * pass is pushed to the page as a PNG frame, with partial frames of a pass that lasts (its
 * tiles drawn over the previous pass), and the difference from the previous pass as the
 * estimate of the error left. A new scene or new settings cancel the running render and
 * start again from the coarse pass; a scene that does not read keeps the last image.
 */
final class PreviewSession implements AutoCloseable {
    /** The coarse pass is this many times smaller on each side. */
    static final int COARSE = 8;
    /** How often a running pass shows its progress, in milliseconds. */
    static final long PARTIAL_MS = 250;

    /** Where the session's events go: the page's event stream. */
    interface Events {
        /**
         * @param name the event's name
         * @param json its data, a JSON object
         */
        void send(String name, String json);
    }

    private final Path file;
    private final PreviewServer.SceneLoader loader;
    private final Function<RuntimeException, String> describe;
    private final Events events;
    private final ExecutorService worker = Executors.newSingleThreadExecutor(r -> {
        Thread t = new Thread(r, "raja-preview-render");
        t.setDaemon(true);
        return t;
    });
    private final AtomicLong generation = new AtomicLong();
    private volatile Scene scene;
    private volatile PreviewSettings settings;
    private volatile RenderJob<BufferedImage> current;
    /** The latest final image and its generation, for tests and the page's replay. */
    private volatile long finalGeneration = -1;

    PreviewSession(Path file, PreviewServer.SceneLoader loader, Function<RuntimeException, String> describe,
            PreviewSettings settings, Events events) {
        this.file = file;
        this.loader = loader;
        this.describe = describe;
        this.settings = settings;
        this.events = events;
    }

    /** @return the settings */
    PreviewSettings getSettings() {
        return settings;
    }

    /** @return the scene file */
    Path getFile() {
        return file;
    }

    /** @return the generation of the latest render started (0 before any) */
    long getGeneration() {
        return generation.get();
    }

    /** @return the generation whose final pass was shown last, or -1 */
    long getFinalGeneration() {
        return finalGeneration;
    }

    /**
     * Reads the scene file again and, when it reads, renders it from the coarse pass; when it
     * does not, sends the error as {@code raja render} prints it and keeps the image.
     *
     * @param cause why: {@code start} or {@code file}
     * @param seenNanos when the change was seen ({@link System#nanoTime()})
     */
    synchronized void reload(String cause, long seenNanos) {
        long t0 = System.nanoTime();
        Scene s;
        try {
            s = loader.load(file);
        } catch (RuntimeException e) {
            events.send("scene", "{\"ok\":false,\"cause\":" + Json.quote(cause) + ",\"message\":"
                    + Json.quote(describe.apply(e)) + "}");
            return;
        }
        long readMs = (System.nanoTime() - t0) / 1_000_000;
        scene = s;
        events.send("scene", "{\"ok\":true,\"cause\":" + Json.quote(cause) + ",\"readMs\":" + readMs + "}");
        restart(cause, seenNanos);
    }

    /**
     * Renders with new settings, from the coarse pass (the scene as last read).
     *
     * @param s the settings
     */
    synchronized void update(PreviewSettings s) {
        settings = s;
        events.send("settings", settingsJson());
        if (scene != null) {
            restart("settings", System.nanoTime());
        }
    }

    /** @return the settings as the page shows them, with the equivalent command line */
    String settingsJson() {
        return "{\"settings\":" + settings.toJson() + "}";
    }

    private void restart(String cause, long seenNanos) {
        long g = generation.incrementAndGet();
        RenderJob<BufferedImage> j = current;
        if (j != null) {
            j.cancel();
        }
        Scene s = scene;
        PreviewSettings st = settings;
        worker.submit(() -> {
            try {
                run(g, s, st, cause, seenNanos);
            } catch (RuntimeException | Error e) {
                if (g == generation.get()) {
                    events.send("scene", "{\"ok\":false,\"cause\":\"render\",\"message\":"
                            + Json.quote(e instanceof RuntimeException ? describe.apply((RuntimeException) e)
                                    : "raja: render failed: " + e) + "}");
                }
            }
        });
    }

    /** One pass of a render: its name and options. */
    static final class Pass {
        final String name;
        final RenderOptions options;

        Pass(String name, RenderOptions options) {
            this.name = name;
            this.options = options;
        }
    }

    /**
     * The passes for some settings: coarse, full size basic, then the sampler's levels up to
     * the settings' (doubling from 2), the last pass being the settings' own render.
     *
     * @param s the settings
     * @return the passes, the last one {@link PreviewSettings#toOptions()}
     */
    static List<Pass> plan(PreviewSettings s) {
        RenderOptions fin = s.toOptions();
        List<Pass> passes = new ArrayList<>();
        int cw = Math.max(1, (s.getWidth() + COARSE - 1) / COARSE);
        int ch = Math.max(1, (s.getHeight() + COARSE - 1) / COARSE);
        RenderOptions.Builder basic = fin.toBuilder().sampler(BasicSampler.INSTANCE);
        passes.add(new Pass("coarse 1/" + COARSE + " (" + cw + "x" + ch + ", basic)", basic.size(cw, ch).build()));
        String name = s.getSampler();
        if (name.equals("basic") || name.equals("diadic")) {
            passes.add(new Pass(name, fin));
            return passes;
        }
        passes.add(new Pass("basic", fin.toBuilder().sampler(BasicSampler.INSTANCE).build()));
        int level = effectiveLevel(s);
        for (int l = 2; l < level; l *= 2) {
            passes.add(new Pass(name + " " + l, fin.toBuilder()
                    .sampler(Samplers.parse(name, l, s.getThreshold())).build()));
        }
        if (level > 1) {
            passes.add(new Pass(name + " " + level, fin));
        } else if (name.equals("adaptive")) {
            passes.add(new Pass(name + " 1", fin)); // one jittered ray: not the basic image
        }
        return passes;
    }

    private static int effectiveLevel(PreviewSettings s) {
        int l = s.getLevel();
        switch (s.getSampler()) {
            case "adaptive":
                return l == 0 ? Samplers.DEFAULT_ADAPTIVE_LEVEL : l;
            case "sobol":
                return l == 0 ? Samplers.DEFAULT_SOBOL_LEVEL : l;
            default:
                return l;
        }
    }

    private void run(long g, Scene s, PreviewSettings st, String cause, long seenNanos) {
        List<Pass> passes = plan(st);
        int w = st.getWidth();
        int h = st.getHeight();
        BufferedImage previous = null;
        long rays = 0;
        for (int k = 0; k < passes.size(); k++) {
            if (g != generation.get()) {
                return;
            }
            Pass pass = passes.get(k);
            int pw = pass.options.getWidth();
            int ph = pass.options.getHeight();
            BufferedImage canvas = new BufferedImage(pw, ph, BufferedImage.TYPE_INT_RGB);
            if (previous != null && pw == w && ph == h) {
                canvas.setRGB(0, 0, w, h, previous.getRGB(0, 0, w, h, null, 0, w), 0, w);
            }
            long p0 = System.nanoTime();
            RenderJob<BufferedImage> job = new Renderer(pass.options).startInto(s, canvas, RenderListener.NONE);
            current = job;
            if (g != generation.get()) {
                job.cancel();
            }
            BufferedImage image;
            while (true) {
                try {
                    image = job.getResult().get(PARTIAL_MS, TimeUnit.MILLISECONDS);
                    break;
                } catch (TimeoutException e) {
                    if (g != generation.get()) {
                        job.cancel();
                    } else {
                        events.send("frame", frame(g, k, passes.size(), pass, snapshot(canvas), true, null, p0,
                                seenNanos, rays, cause, job.getProgress().getFraction(), null));
                    }
                } catch (CancellationException e) {
                    return;
                } catch (InterruptedException e) {
                    job.cancel();
                    Thread.currentThread().interrupt();
                    return;
                } catch (ExecutionException e) {
                    Throwable c = e.getCause();
                    if (c instanceof CancellationException) {
                        return;
                    }
                    throw c instanceof RuntimeException ? (RuntimeException) c : new CompletionException(c);
                }
            }
            RenderStatistics stats = job.getStatistics();
            rays += stats.getTotal();
            BufferedImage full = pw == w && ph == h ? image : upscale(image, w, h);
            double rms = previous == null ? Double.NaN : rms(previous, full);
            boolean last = k == passes.size() - 1;
            if (g != generation.get()) {
                return;
            }
            events.send("frame", frame(g, k, passes.size(), pass, image, false, stats, p0, seenNanos, rays, cause, 1,
                    rms));
            if (last) {
                finalGeneration = g;
            }
            previous = full;
        }
    }

    private static BufferedImage snapshot(BufferedImage canvas) {
        synchronized (canvas) {
            int w = canvas.getWidth();
            int h = canvas.getHeight();
            BufferedImage copy = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
            copy.setRGB(0, 0, w, h, canvas.getRGB(0, 0, w, h, null, 0, w), 0, w);
            return copy;
        }
    }

    /** Nearest-neighbour enlargement of a coarse pass, to compare it and draw over it. */
    static BufferedImage upscale(BufferedImage small, int w, int h) {
        BufferedImage big = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = big.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_NEAREST_NEIGHBOR);
        g.drawImage(small, 0, 0, w, h, null);
        g.dispose();
        return big;
    }

    /**
     * @param a an image
     * @param b another of the same size
     * @return the root mean square of the differences of their 8-bit channels
     */
    static double rms(BufferedImage a, BufferedImage b) {
        int w = a.getWidth();
        int h = a.getHeight();
        int[] pa = a.getRGB(0, 0, w, h, null, 0, w);
        int[] pb = b.getRGB(0, 0, w, h, null, 0, w);
        long sum = 0;
        for (int i = 0; i < pa.length; i++) {
            for (int shift = 0; shift <= 16; shift += 8) {
                int d = ((pa[i] >> shift) & 0xff) - ((pb[i] >> shift) & 0xff);
                sum += (long) d * d;
            }
        }
        return Math.sqrt((double) sum / (3.0 * pa.length));
    }

    private String frame(long g, int k, int count, Pass pass, BufferedImage image, boolean partial,
            RenderStatistics stats, long passStart, long seenNanos, long rays, String cause, double fraction,
            Double rms) {
        long now = System.nanoTime();
        StringBuilder b = new StringBuilder(256);
        b.append("{\"generation\":").append(g).append(",\"pass\":").append(k).append(",\"passes\":").append(count)
                .append(",\"name\":").append(Json.quote(pass.name)).append(",\"cause\":").append(Json.quote(cause))
                .append(",\"partial\":").append(partial).append(",\"final\":").append(!partial && k == count - 1)
                .append(",\"width\":").append(image.getWidth()).append(",\"height\":").append(image.getHeight())
                .append(",\"fraction\":").append(String.format(Locale.ROOT, "%.3f", fraction))
                .append(",\"passMs\":").append((now - passStart) / 1_000_000)
                .append(",\"sinceChangeMs\":").append((now - seenNanos) / 1_000_000);
        if (stats != null) {
            long passRays = stats.getTotal();
            double seconds = stats.getRenderNanos() / 1e9;
            b.append(",\"passRays\":").append(passRays).append(",\"rays\":").append(rays)
                    .append(",\"raysPerSecond\":").append(seconds > 0 ? Math.round(passRays / seconds) : 0);
        }
        if (rms != null && !rms.isNaN()) {
            b.append(",\"rms\":").append(String.format(Locale.ROOT, "%.3f", rms));
            if (rms > 0) {
                b.append(",\"psnr\":").append(String.format(Locale.ROOT, "%.2f", 20 * Math.log10(255 / rms)));
            }
        }
        b.append(",\"image\":\"data:image/png;base64,").append(Base64.getEncoder().encodeToString(png(image)))
                .append("\"}");
        return b.toString();
    }

    /**
     * @param image an image
     * @return its PNG encoding
     */
    static byte[] png(BufferedImage image) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try {
            ImageIO.write(image, "png", out);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return out.toByteArray();
    }

    @Override
    public void close() {
        generation.incrementAndGet();
        RenderJob<BufferedImage> j = current;
        if (j != null) {
            j.cancel();
        }
        worker.shutdownNow();
    }
}
