package org.raja.cli;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.raja.Numbers;
import org.raja.file.TargetFile;
import org.raja.io.SceneReader;
import org.raja.io.SceneRegistry;
import org.raja.math.QuarticSolver;
import org.raja.renderer.AdaptiveSampler;
import org.raja.renderer.RenderListener;
import org.raja.renderer.CostGuard;
import org.raja.renderer.RenderArguments;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.RenderStatistics;
import org.raja.renderer.Renderer;
import org.raja.renderer.Sampler;
import org.raja.renderer.SamplerSettingException;
import org.raja.renderer.Samplers;
import org.raja.scene.Scene;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code raja render}: renders a scene file to an image, in the format of {@code --format} or
 * else of the output's suffix ({@link #outputFormat}). Without options it renders with
 * {@link RenderOptions#recommended()}; the samplers are {@link Samplers#parse}'s.
 */
@Command(versionProvider = RajaCommand.Version.class, name = "render", mixinStandardHelpOptions = true,
        description = {"Renders a scene file (.raj) to an image: PNG, 16-bit PNG, PFM or JPEG.",
            "Without SCENE, renders the embedded default scene."})
final class RenderCommand implements Callable<Integer> {
    static final String DEFAULT_SCENE = "default.raj";

    @Parameters(index = "0", arity = "0..1", paramLabel = "SCENE", description = "the scene file")
    private Path scene;

    @Option(names = {"-o", "--output"}, paramLabel = "FILE",
            description = "the image to write, or - for standard output (default: the scene's base name with the "
                    + "format's suffix, .png unless --format says otherwise, in the current directory); its suffix "
                    + "chooses the format without --format: .png, .pfm, .jpg or .jpeg (any case), none: png; "
                    + "another suffix is an error")
    private String output;

    @Option(names = {"-r", "--resolution"}, paramLabel = "WxH", defaultValue = "256x192",
            description = "image size in pixels (default: ${DEFAULT-VALUE})")
    private String resolution;

    @Option(names = {"-d", "--depth"}, paramLabel = "DEPTH", defaultValue = "" + RenderOptions.RECOMMENDED_DEPTH,
            description = "maximum depth of the ray tree (default: ${DEFAULT-VALUE}; the original's was 5)")
    private int depth;

    @Option(names = {"-a", "--antialias"}, paramLabel = "LEVEL",
            description = "supersampling level: LEVEL x LEVEL rays per pixel (the most, for adaptive); alone, the "
                    + "original's naive grid (0 or 1: one ray); without -a or --sampler: --sampler adaptive -a "
                    + Samplers.DEFAULT_ADAPTIVE_LEVEL)
    private Integer level;

    @Option(names = {"-D", "--diadic"}, description = "diadic sampler: coarse-to-fine order, same image as -a 0 (overrides -a)")
    private boolean diadic;

    // --sampler and --threshold; -a alone stays the grid, -D diadic
    @Option(names = "--sampler", paramLabel = "basic|grid|diadic|adaptive|sobol",
            description = "how pixels are sampled: basic (1 ray, the original's default), grid (-a x -a rays), "
                    + "diadic (basic, coarse to fine), adaptive (1 jittered ray per pixel, up to -a x -a Sobol rays "
                    + "where neighbouring samples differ by more than --threshold; -a 0 means "
                    + Samplers.DEFAULT_ADAPTIVE_LEVEL + ") or sobol (-a x -a quasi-random rays, rotated per pixel; -a 0 means "
                    + Samplers.DEFAULT_SOBOL_LEVEL + ") "
                    + "(default: grid with -a, else adaptive)")
    private String samplerName;

    @Option(names = "--threshold", paramLabel = "T",
            description = "adaptive sampler: the largest channel difference (0 to 1) between samples that needs no "
                    + "more rays (default: " + AdaptiveSampler.DEFAULT_THRESHOLD + ")")
    private Double threshold;

    /** @return the -a level, 0 when -a is not given */
    private int level() {
        return level == null ? 0 : level;
    }

    private Sampler selectSampler() {
        String name = usage(() -> RenderArguments.samplerName(samplerName, diadic, level, threshold != null));
        try {
            return Samplers.parse(samplerName != null ? samplerName : name, level(),
                    threshold != null ? threshold : AdaptiveSampler.DEFAULT_THRESHOLD);
        } catch (SamplerSettingException e) {
            throw new UsageException(RenderArguments.message(e));
        }
    }

    /**
     * @param parse a parse of {@link RenderArguments}
     * @return its value
     * @throws UsageException with its message when it refuses the text
     */
    static <T> T usage(java.util.function.Supplier<T> parse) {
        try {
            return parse.get();
        } catch (org.raja.InvalidArgumentException e) {
            throw new UsageException(e.getMessage());
        }
    }

    @Option(names = {"-e", "--exact"}, description = "exact mode: no cut level (accuracy 0)")
    private boolean exact;

    @Option(names = "--budget", paramLabel = "SECONDS", defaultValue = "" + CostGuard.DEFAULT_BUDGET,
            description = "probes estimate the render's time before it starts (whatever makes it long: depth, "
                    + "accuracy, textures, sampler level, size), and a render estimated over these seconds is refused, "
                    + "with the estimate and the settings that fit; 0 renders anyway (default: ${DEFAULT-VALUE})")
    private double exactBudget;

    /** The old name of --budget, kept for scripts; hidden so that messages name --budget. */
    @Option(names = "--exact-budget", paramLabel = "SECONDS", hidden = true)
    private Double exactBudgetAlias;

    @Option(names = "--accuracy", paramLabel = "X", defaultValue = "1",
            description = "cut-level factor: rays weighing less than X/255 of the light are not traced (default: ${DEFAULT-VALUE})")
    private double accuracy;

    @Option(names = "--threads", paramLabel = "N", description = "render threads (default: the available processors)")
    private Integer threads;

    @Option(names = "--solver", paramLabel = "fast|robust",
            description = "the quartic solver of every Torus, whatever the scene says (default: the scene's own)")
    private String solver;

    // production output: regions, tiles, formats, statistics
    @Option(names = "--region", paramLabel = "X,Y,W,H",
            description = "render only this window of the image (pixels exactly as in the full render); writes a WxH image")
    private String region;

    @Option(names = "--tile", paramLabel = "I/N",
            description = "render band I (0..N-1) of N horizontal bands of the image, for `raja merge`")
    private String tile;

    @Option(names = "--format", paramLabel = "png|png16|pfm|jpeg",
            description = "output format, whatever the suffix of -o: 8-bit PNG, 16-bit PNG (clamped), PFM (linear "
                    + "floats) or JPEG (jpg too: the 8-bit PNG's pixels, no alpha, quality "
                    + org.raja.image.ImageEncoder.JPEG_QUALITY + ", lossy) (default: by the suffix of -o, png without one)")
    private String format;

    @Option(names = "--alpha", description = "add an alpha channel: the fraction of a pixel's camera rays that hit a solid")
    private boolean alpha;

    @Option(names = "--gamma", paramLabel = "linear|srgb", defaultValue = "linear",
            description = "transfer function of PNG outputs (default: ${DEFAULT-VALUE}, the original's)")
    private String gamma;

    @Option(names = "--stats", description = "print parse, build and render times, rays by kind, rays/s and peak memory on stderr")
    private boolean printStats;

    /**
     * The output format: {@code --format} when given, else that of the output's suffix
     * ({@link org.raja.image.ImageEncoder.Format#ofOutput}: PNG without a suffix, for standard
     * output and without {@code -o}).
     *
     * @throws UsageException for an unknown --format or an unknown suffix, naming the formats
     */
    private org.raja.image.ImageEncoder.Format outputFormat() {
        if (format == null) {
            return output != null ? formatOfOutput(output, inputs(), "scene file") : org.raja.image.ImageEncoder.Format.PNG;
        }
        try {
            return org.raja.image.ImageEncoder.Format.ofName(format);
        } catch (IllegalArgumentException e) {
            throw new UsageException("invalid value for --format: " + e.getMessage());
        }
    }

    /** @return the files the command reads, which it must not write over */
    private java.util.List<Path> inputs() {
        return scene != null ? java.util.List.of(scene) : java.util.List.of();
    }

    /**
     * @param name an output's name, or {@code -}
     * @param inputs the files the command reads
     * @param role what an input is, for the message ({@link Output#of})
     * @return the format its suffix names (PNG without one)
     * @throws UsageException for an unknown suffix, naming the formats and --format, or for an
     *     output that cannot be written at all ({@link Output#of}'s errors, which say more)
     */
    static org.raja.image.ImageEncoder.Format formatOfOutput(String name, java.util.List<Path> inputs, String role) {
        if (ImageDestination.STANDARD_OUTPUT.equals(name)) {
            return org.raja.image.ImageEncoder.Format.PNG;
        }
        try {
            return org.raja.image.ImageEncoder.Format.ofOutput(Main.path(name));
        } catch (IllegalArgumentException e) {
            if (e instanceof UsageException) {
                throw e;
            }
            ImageDestination.of(name, inputs, role); // "refusing to write the image over the scene file", "is a directory"...
            throw new UsageException("cannot write " + name + ": " + e.getMessage()
                    + "; or choose the format with --format png|png16|pfm|jpeg");
        }
    }

    private org.raja.image.ImageEncoder.Gamma outputGamma() {
        try {
            return org.raja.image.ImageEncoder.Gamma.ofName(gamma);
        } catch (IllegalArgumentException e) {
            throw new UsageException("invalid value for --gamma: " + e.getMessage());
        }
    }

    /** The options with the window of --region or --tile, checked against the image. */
    private RenderOptions withWindow(RenderOptions o) {
        if (region != null && tile != null) {
            throw new UsageException("--region and --tile cannot be combined");
        }
        org.raja.image.ImageEncoder.Format f = outputFormat();
        org.raja.image.ImageEncoder.Gamma g = outputGamma();
        if (f == org.raja.image.ImageEncoder.Format.PFM && (alpha || g != org.raja.image.ImageEncoder.Gamma.LINEAR)) {
            throw new UsageException("PFM holds linear RGB only: --alpha and --gamma srgb need a PNG format");
        }
        if (f == org.raja.image.ImageEncoder.Format.JPEG && alpha) {
            throw new UsageException("JPEG has no alpha channel: --alpha needs a PNG format (png or png16)");
        }
        org.raja.image.Region r = null;
        try {
            if (region != null) {
                r = org.raja.image.Region.parse(region);
            } else if (tile != null) {
                String[] p = tile.split("/", -1);
                if (p.length != 2) {
                    throw new IllegalArgumentException("expected I/N, found '" + tile + "'");
                }
                int i;
                int n;
                try {
                    i = Integer.parseInt(p[0].trim());
                    n = Integer.parseInt(p[1].trim());
                } catch (NumberFormatException e) {
                    throw new IllegalArgumentException("expected I/N with integers, found '" + tile + "'");
                }
                r = org.raja.image.Region.band(i, n, o.getWidth(), o.getHeight());
            }
        } catch (IllegalArgumentException e) {
            throw new UsageException("invalid value for " + (region != null ? "--region" : "--tile") + ": " + e.getMessage());
        }
        if (r == null) {
            return o;
        }
        try {
            return o.toBuilder().region(r).build();
        } catch (IllegalArgumentException e) {
            throw new UsageException("invalid value for " + (region != null ? "--region" : "--tile") + ": " + e.getMessage());
        }
    }

    /** Renders and writes the output in its format, with PNG text entries, filling the statistics. */
    private void renderOutput(Renderer renderer, Scene s, RenderStatistics rs, RunTimes times, RenderListener progress,
            ImageDestination out, java.util.Map<String, String> text) {
        org.raja.image.ImageEncoder.Format f = outputFormat();
        org.raja.image.ImageEncoder.Gamma g = outputGamma();
        RenderOptions o = renderer.getOptions();
        boolean eightBit = f == org.raja.image.ImageEncoder.Format.PNG || f == org.raja.image.ImageEncoder.Format.JPEG;
        if (eightBit && !alpha && g == org.raja.image.ImageEncoder.Gamma.LINEAR) {
            // the original's 8-bit output, with no float raster in memory
            java.awt.image.BufferedImage image = renderer.render(s, rs, progress);
            long e0 = System.nanoTime();
            byte[] encoded = f == org.raja.image.ImageEncoder.Format.JPEG ? org.raja.image.ImageEncoder.encodeJpeg(image)
                    : org.raja.image.ImageEncoder.encodePng(image, text);
            long e1 = System.nanoTime();
            out.write(stream -> stream.write(encoded));
            times.encodeNanos = e1 - e0;
            times.writeNanos = System.nanoTime() - e1;
        } else {
            try {
                Renderer.checkMemory(o, 24);
            } catch (IllegalArgumentException e) {
                throw new UsageException(e.getMessage());
            }
            org.raja.image.FloatRaster raster = renderer.renderRaster(s, rs, progress);
            long e0 = System.nanoTime();
            out.write(stream -> org.raja.image.ImageEncoder.write(raster, stream, f, alpha, g, text));
            times.encodeNanos = System.nanoTime() - e0; // encoded while written
            times.writeNanos = 0;
        }
    }

    @Option(names = "--frames", paramLabel = "A..B",
            description = "render frames A to B (or one frame, A) of the scene's camera path (a CameraPath: "
                    + "docs/scene-format.md), frame F with the camera of time F, each to its own file: -o is a pattern "
                    + "with one %%d conversion, e.g. -o frame-%%04d.png (default: the scene's base name, -%%04d and "
                    + "the format's suffix)")
    private String frames;

    @Option(names = {"-q", "--quiet"}, description = "no progress bar and no summary")
    private boolean quiet;

    @Option(names = {"-v", "--debug"}, description = "show stack traces of errors")
    private boolean debug;

    @Override
    public Integer call() {
        if (frames != null) {
            return renderFrames();
        }
        int[] size = parseResolution(resolution);
        RenderOptions options = withWindow(options(size));
        checkBudget();
        String sceneName = scene != null ? scene.getFileName().toString() : DEFAULT_SCENE;
        // checked before the scene is read and rendered, so that a render does not fail at its end
        ImageDestination out = ImageDestination.of(output != null ? output : baseName(sceneName) + outputFormat().suffix(), inputs(),
                "scene file");
        long t0 = System.nanoTime();
        long setup = Main.sinceRunMillis();
        RenderStatistics renderStats = new RenderStatistics();
        RunTimes times = new RunTimes();
        // one read of the scene's bytes: parsed, bound and, for a tile, digested as they are read
        java.security.MessageDigest digest = tile != null || region != null ? TileFingerprint.newDigest() : null;
        Scene s = readScene(digest);
        long t1 = System.nanoTime();
        times.readNanos = t1 - t0;
        checkCost(s, options);
        java.util.Map<String, String> text = tile != null || region != null
                ? TileFingerprint.of(digest, options, outputFormat(), alpha, outputGamma(), solver) : java.util.Map.of();
        // a stop (Ctrl-C) during the write leaves the old file or the new one, and no temporary file (TargetFile)
        try (ConsoleProgress progress = ConsoleProgress.start(!quiet, "rendering " + sceneName)) {
            Renderer renderer = new Renderer(options);
            renderOutput(renderer, s, renderStats, times, progress, out, text);
        }
        long t2 = System.nanoTime();
        if (printStats) {
            long start = Main.processStartMillis();
            long main = Main.startToMainMillis();
            if (main >= 0) {
                times.startToMainNanos = main * 1_000_000L;
                times.classesAtMain = Main.classesAtEntry();
            }
            if (setup >= 0) {
                times.setupNanos = setup * 1_000_000L;
            }
            times.processNanos = (System.currentTimeMillis() - start) * 1_000_000L;
            times.classesAtEnd = java.lang.management.ManagementFactory.getClassLoadingMXBean().getTotalLoadedClassCount();
            System.err.println(times.report(renderStats));
        }
        if (!quiet) {
            System.err.printf("%s: %dx%d, %s, depth %d, %s in %.2f s (read %.2f s) -> %s%n", sceneName,
                    size[0], size[1], options.getSampler(), options.getDepth(),
                    options.getAccuracy() == 0 ? "exact" : "accuracy " + options.getAccuracy(),
                    (t2 - t1) / 1e9, (t1 - t0) / 1e9, out);
        }
        return Main.OK;
    }

    private void checkBudget() {
        if (exactBudgetAlias != null) {
            exactBudget = exactBudgetAlias;
        }
        if (!(exactBudget >= 0) || Double.isInfinite(exactBudget)) {
            throw new UsageException("invalid value for --budget: must be a finite number of seconds, at least 0 "
                    + "(0: no limit), was " + Numbers.plain(exactBudget));
        }
    }

    /**
     * {@code --frames A..B}: frame by frame, each rendered with the camera of its time on the
     * scene's {@link org.raja.scene.CameraPath} and written as one image is (progress, summary,
     * statistics and output-file rules), to the name -o's pattern gives it. Every frame's
     * output is checked before the scene is read; a frame that fails stops the run (exit 1),
     * the frames before it written, its own file untouched.
     */
    private Integer renderFrames() {
        int[] range = parseFrames(frames);
        int[] size = parseResolution(resolution);
        RenderOptions options = withWindow(options(size));
        checkBudget();
        if (ImageDestination.STANDARD_OUTPUT.equals(output)) {
            throw new UsageException("--frames writes one file a frame: give -o a pattern such as frame-%04d.png, not -");
        }
        String sceneName = scene != null ? scene.getFileName().toString() : DEFAULT_SCENE;
        String pattern = output != null ? output : baseName(sceneName) + "-%04d" + outputFormat().suffix();
        java.util.List<ImageDestination> outs = new java.util.ArrayList<>();
        java.util.Set<String> names = new java.util.HashSet<>();
        for (int f = range[0]; f <= range[1]; f++) {
            String name = frameName(pattern, f);
            if (!names.add(name)) {
                throw new UsageException("-o " + pattern + " gives frame " + f + " the name of another frame, " + name
                        + ": give a pattern with one %d conversion, e.g. frame-%04d.png");
            }
            outs.add(ImageDestination.of(name, inputs(), "scene file"));
        }
        long t0 = System.nanoTime();
        java.security.MessageDigest digest = tile != null || region != null ? TileFingerprint.newDigest() : null;
        Scene s = readScene(digest);
        long t1 = System.nanoTime();
        if (!(s.getCamera() instanceof org.raja.scene.CameraPath)) {
            throw new UsageException("--frames needs a scene whose camera is a CameraPath (docs/scene-format.md, "
                    + "\"Camera paths\"); the camera of " + sceneName + " is a " + s.getCamera().getClass().getSimpleName());
        }
        org.raja.scene.CameraPath path = (org.raja.scene.CameraPath) s.getCamera();
        checkCost(new Scene(s.getWorld(), path.at(range[0])), options);
        Renderer renderer = new Renderer(options);
        for (int f = range[0]; f <= range[1]; f++) {
            ImageDestination out = outs.get(f - range[0]);
            Scene frame = new Scene(s.getWorld(), path.at(f));
            RenderStatistics stats = new RenderStatistics();
            RunTimes times = new RunTimes();
            times.readNanos = f == range[0] ? t1 - t0 : 0;
            java.util.Map<String, String> text = java.util.Map.of();
            if (tile != null || region != null) {
                // merge must not mix the tiles of two frames: the frame is one of the options
                text = new java.util.LinkedHashMap<>(TileFingerprint.of(copy(digest), options, outputFormat(), alpha,
                        outputGamma(), solver));
                text.put(org.raja.tile.Tile.OPTIONS_KEY, text.get(org.raja.tile.Tile.OPTIONS_KEY)
                        + ", frame " + f);
            }
            long f0 = System.nanoTime();
            try (ConsoleProgress progress = ConsoleProgress.start(!quiet, "rendering " + sceneName + " frame " + f)) {
                renderOutput(renderer, frame, stats, times, progress, out, text);
            }
            long f1 = System.nanoTime();
            if (printStats) {
                System.err.println("frame " + f + ":");
                System.err.println(times.report(stats));
            }
            if (!quiet) {
                System.err.printf("%s frame %d of %d..%d: %dx%d, %s, depth %d, %s in %.2f s -> %s%n", sceneName, f,
                        range[0], range[1], size[0], size[1], options.getSampler(), options.getDepth(),
                        options.getAccuracy() == 0 ? "exact" : "accuracy " + options.getAccuracy(), (f1 - f0) / 1e9, out);
            }
        }
        return Main.OK;
    }
    /** A copy of a digest, so that each frame's fingerprint finishes its own. */
    private static java.security.MessageDigest copy(java.security.MessageDigest d) {
        try {
            return (java.security.MessageDigest) d.clone();
        } catch (CloneNotSupportedException e) {
            throw new IllegalStateException("SHA-256 digests can be copied", e);
        }
    }


    /**
     * @param text {@code A..B} with 0 &lt;= A &lt;= B, or {@code A} alone
     * @return {A, B}
     * @throws UsageException otherwise
     */
    static int[] parseFrames(String text) {
        return usage(() -> RenderArguments.frames(text));
    }

    /**
     * @param pattern an output pattern, e.g. {@code frame-%04d.png}
     * @param frame a frame
     * @return the frame's file name
     * @throws UsageException when the pattern is not one integer conversion
     */
    static String frameName(String pattern, int frame) {
        return usage(() -> RenderArguments.frameName(pattern, frame));
    }

    /**
     * The cost guard: the render is estimated by {@link CostGuard}'s probes, and one
     * estimated over --budget is refused (exit 2) with the estimate and the options that
     * fit. A render within the budget is not announced: its estimate comes from a cold JVM's
     * probes, which run many times slower than the render.
     */
    private void checkCost(Scene s, RenderOptions options) {
        if (exactBudget == 0) {
            return;
        }
        CostGuard.Estimate e = CostGuard.estimate(s, options, exactBudget);
        if (!e.fits()) {
            java.util.List<String> ways = new java.util.ArrayList<>();
            if (e.getFittingDepth() > 0) {
                ways.add("-d " + e.getFittingDepth() + " fits the budget");
            }
            if (e.getFittingAccuracy() > 0) {
                ways.add((options.getAccuracy() == 0 ? "without -e, " : "") + "--accuracy "
                        + Numbers.plain(e.getFittingAccuracy()) + " fits the budget (rays that weigh less than "
                        + Numbers.plain(e.getFittingAccuracy()) + "/255 of the light are not traced)");
            }
            if (e.getSamplesPerPixel() > 1) {
                ways.add("a lower -a level (" + CostGuard.count(e.getSamplesPerPixel()) + " rays per pixel now)");
            }
            if (e.getOverBudget() < 1e6) {
                ways.add("a smaller -r (about " + CostGuard.count(Math.ceil(e.getOverBudget())) + " times fewer pixels)");
            }
            ways.add("--budget 0 renders anyway");
            throw new UsageException(e.describe() + ", over --budget " + Numbers.plain(exactBudget) + " s. "
                    + "Ways on: " + String.join("; ", ways));
        }
    }

    private RenderOptions options(int[] size) {
        int level = level();
        try {
            Samplers.checkLevel(level);
        } catch (SamplerSettingException e) {
            throw new UsageException(RenderArguments.message(e));
        }
        Sampler sampler = selectSampler();
        try {
            // builder(), not recommended().toBuilder(): the depth and the sampler are set here, and
            // the recommended adaptive sampler would be built for nothing (its Sobol table loads
            // Commons Math's generator: ~30 ms of a process that renders with -a 1)
            RenderOptions.Builder b = RenderOptions.builder().size(size[0], size[1]).depth(depth)
                    .accuracy(exact ? 0 : accuracy).sampler(sampler);
            if (threads != null) {
                b.threads(threads);
            }
            RenderOptions o = b.build();
            Renderer.checkMemory(o);
            return o;
        } catch (IllegalArgumentException e) {
            throw new UsageException(e.getMessage());
        }
    }

    /** Reads the scene once; {@code digest}, when given, sees its bytes as they are read. */
    private Scene readScene(java.security.MessageDigest digest) {
        SceneRegistry registry = SceneRegistry.withInstalledExtensions(RenderCommand.class.getClassLoader());
        if (solver != null) {
            try {
                registry = registry.withTorusSolver(QuarticSolver.ofId(solver));
            } catch (IllegalArgumentException e) {
                throw new UsageException("invalid value for --solver: expected fast or robust, found '" + solver + "'");
            }
        }
        SceneReader reader = new SceneReader(registry);
        if (scene != null) {
            return reader.read(scene, Scene.class, digest);
        }
        String text = defaultSceneText();
        if (digest != null) {
            digest.update(text.getBytes(StandardCharsets.UTF_8));
        }
        return reader.read(text, DEFAULT_SCENE);
    }

    static String defaultSceneText() {
        try (InputStream in = RenderCommand.class.getResourceAsStream(DEFAULT_SCENE)) {
            if (in == null) {
                throw new IllegalStateException("the embedded default scene is missing from the jar");
            }
            return new String(in.readAllBytes(), StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    static int[] parseResolution(String r) {
        return usage(() -> RenderArguments.resolution(r));
    }

    static String baseName(String fileName) {
        int dot = fileName.lastIndexOf('.');
        return dot > 0 ? fileName.substring(0, dot) : fileName;
    }
}
