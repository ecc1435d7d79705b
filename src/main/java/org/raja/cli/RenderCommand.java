package org.raja.cli;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.raja.io.SceneReader;
import org.raja.io.SceneRegistry;
import org.raja.math.QuarticSolver;
import org.raja.renderer.AdaptiveSampler;
import org.raja.renderer.RenderListener;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.RenderStatistics;
import org.raja.renderer.Renderer;
import org.raja.renderer.Sampler;
import org.raja.renderer.SamplerSettingException;
import org.raja.renderer.Samplers;
import org.raja.scene.Scene;
import org.raja.tradeoff.ExactModeGuard;
import org.raja.tradeoff.TradeoffStudy;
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
        int level = level();
        String name = samplerName != null ? samplerName.trim().toLowerCase(java.util.Locale.ROOT)
                : diadic ? "diadic" : this.level == null ? "adaptive" : level <= 1 ? "basic" : "grid";
        if (threshold != null && !name.equals("adaptive")) {
            throw new UsageException("--threshold applies to --sampler adaptive only"
                    + (samplerName == null ? " (-a N alone is the original's grid: add --sampler adaptive)" : ""));
        }
        if (diadic && !name.equals("diadic")) {
            throw new UsageException("-D (diadic) cannot be combined with --sampler " + name);
        }
        if (name.equals("basic") && level > 1) {
            throw new UsageException("--sampler basic traces one ray per pixel: drop -a " + level);
        }
        try {
            return Samplers.parse(samplerName != null ? samplerName : name, level,
                    threshold != null ? threshold : AdaptiveSampler.DEFAULT_THRESHOLD);
        } catch (SamplerSettingException e) {
            throw usage(e);
        }
    }

    /** The usage error of an invalid sampler setting, named by its option. */
    private static UsageException usage(SamplerSettingException e) {
        String option;
        switch (e.getSetting()) {
            case NAME:
                option = "--sampler";
                break;
            case THRESHOLD:
                option = "--threshold";
                break;
            default:
                option = "-a";
                break;
        }
        return new UsageException("invalid value for " + option + ": " + e.getMessage());
    }

    @Option(names = {"-e", "--exact"}, description = "exact mode: no cut level (accuracy 0)")
    private boolean exact;

    @Option(names = "--exact-budget", paramLabel = "SECONDS", defaultValue = "" + ExactModeGuard.DEFAULT_BUDGET,
            description = "exact mode (-e or --accuracy 0): probes estimate the render's time, and a render estimated "
                    + "over these seconds is refused, with the estimate and the deepest -d that fits; 0 renders "
                    + "anyway (default: ${DEFAULT-VALUE})")
    private double exactBudget;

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
                    + org.raja.image.ImageOutput.JPEG_QUALITY + ", lossy) (default: by the suffix of -o, png without one)")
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
     * ({@link org.raja.image.ImageOutput.Format#ofOutput}: PNG without a suffix, for standard
     * output and without {@code -o}).
     *
     * @throws UsageException for an unknown --format or an unknown suffix, naming the formats
     */
    private org.raja.image.ImageOutput.Format outputFormat() {
        if (format == null) {
            return output != null ? formatOfOutput(output, inputs(), "scene file") : org.raja.image.ImageOutput.Format.PNG;
        }
        try {
            return org.raja.image.ImageOutput.Format.ofName(format);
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
    static org.raja.image.ImageOutput.Format formatOfOutput(String name, java.util.List<Path> inputs, String role) {
        if (Output.STANDARD_OUTPUT.equals(name)) {
            return org.raja.image.ImageOutput.Format.PNG;
        }
        try {
            return org.raja.image.ImageOutput.Format.ofOutput(Main.path(name));
        } catch (IllegalArgumentException e) {
            if (e instanceof UsageException) {
                throw e;
            }
            Output.of(name, inputs, role); // "refusing to write the image over the scene file", "is a directory"...
            throw new UsageException("cannot write " + name + ": " + e.getMessage()
                    + "; or choose the format with --format png|png16|pfm|jpeg");
        }
    }

    private org.raja.image.ImageOutput.Gamma outputGamma() {
        try {
            return org.raja.image.ImageOutput.Gamma.ofName(gamma);
        } catch (IllegalArgumentException e) {
            throw new UsageException("invalid value for --gamma: " + e.getMessage());
        }
    }

    /** The options with the window of --region or --tile, checked against the image. */
    private RenderOptions withWindow(RenderOptions o) {
        if (region != null && tile != null) {
            throw new UsageException("--region and --tile cannot be combined");
        }
        org.raja.image.ImageOutput.Format f = outputFormat();
        org.raja.image.ImageOutput.Gamma g = outputGamma();
        if (f == org.raja.image.ImageOutput.Format.PFM && (alpha || g != org.raja.image.ImageOutput.Gamma.LINEAR)) {
            throw new UsageException("PFM holds linear RGB only: --alpha and --gamma srgb need a PNG format");
        }
        if (f == org.raja.image.ImageOutput.Format.JPEG && alpha) {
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
    private void renderOutput(Renderer renderer, Scene s, RenderStatistics rs, RenderListener progress, Output out,
            java.util.Map<String, String> text) {
        org.raja.image.ImageOutput.Format f = outputFormat();
        org.raja.image.ImageOutput.Gamma g = outputGamma();
        RenderOptions o = renderer.getOptions();
        boolean eightBit = f == org.raja.image.ImageOutput.Format.PNG || f == org.raja.image.ImageOutput.Format.JPEG;
        if (eightBit && !alpha && g == org.raja.image.ImageOutput.Gamma.LINEAR) {
            // the original's 8-bit output, with no float raster in memory
            java.awt.image.BufferedImage image = renderer.render(s, rs, progress);
            long e0 = System.nanoTime();
            byte[] encoded = f == org.raja.image.ImageOutput.Format.JPEG ? org.raja.image.ImageOutput.encodeJpeg(image)
                    : org.raja.image.ImageOutput.encodePng(image, text);
            long e1 = System.nanoTime();
            out.write(stream -> stream.write(encoded));
            rs.setOutputNanos(e1 - e0, System.nanoTime() - e1);
        } else {
            try {
                Renderer.checkMemory(o, 24);
            } catch (IllegalArgumentException e) {
                throw new UsageException(e.getMessage());
            }
            org.raja.image.FloatRaster raster = renderer.renderRaster(s, rs, progress);
            long e0 = System.nanoTime();
            out.write(stream -> org.raja.image.ImageOutput.write(raster, stream, f, alpha, g, text));
            rs.setOutputNanos(System.nanoTime() - e0, 0); // encoded while written
        }
    }

    @Option(names = {"-q", "--quiet"}, description = "no progress bar and no summary")
    private boolean quiet;

    @Option(names = {"-v", "--debug"}, description = "show stack traces of errors")
    private boolean debug;

    @Override
    public Integer call() {
        int[] size = parseResolution(resolution);
        RenderOptions options = withWindow(options(size));
        if (!(exactBudget >= 0) || Double.isInfinite(exactBudget)) {
            throw new UsageException("invalid value for --exact-budget: must be a finite number of seconds, at least 0 "
                    + "(0: no limit), was " + TradeoffStudy.plain(exactBudget));
        }
        String sceneName = scene != null ? scene.getFileName().toString() : DEFAULT_SCENE;
        // checked before the scene is read and rendered, so that a render does not fail at its end
        Output out = Output.of(output != null ? output : baseName(sceneName) + outputFormat().suffix(), inputs(),
                "scene file");
        long t0 = System.nanoTime();
        long setup = Main.sinceRunMillis();
        RenderStatistics renderStats = new RenderStatistics();
        // one read of the scene's bytes: parsed, bound and, for a tile, digested as they are read
        java.security.MessageDigest digest = tile != null || region != null ? TileFingerprint.newDigest() : null;
        Scene s = readScene(digest);
        long t1 = System.nanoTime();
        renderStats.setParseNanos(t1 - t0);
        checkExactCost(s, options);
        java.util.Map<String, String> text = tile != null || region != null
                ? TileFingerprint.of(digest, options, outputFormat(), alpha, outputGamma(), solver) : java.util.Map.of();
        // a stop (Ctrl-C) during the write leaves the old file or the new one, and no temporary file (OutputFile)
        try (ConsoleProgress progress = ConsoleProgress.start(!quiet, "rendering " + sceneName)) {
            Renderer renderer = new Renderer(options);
            renderOutput(renderer, s, renderStats, progress, out, text);
        }
        long t2 = System.nanoTime();
        if (printStats) {
            long start = Main.processStartMillis();
            long main = Main.startToMainMillis();
            if (main >= 0) {
                renderStats.setStartToMain(main * 1_000_000L, Main.classesAtEntry());
            }
            if (setup >= 0) {
                renderStats.setSetupNanos(setup * 1_000_000L);
            }
            renderStats.setProcess((System.currentTimeMillis() - start) * 1_000_000L,
                    java.lang.management.ManagementFactory.getClassLoadingMXBean().getTotalLoadedClassCount());
            System.err.println(renderStats);
        }
        if (!quiet) {
            System.err.printf("%s: %dx%d, %s, depth %d, %s in %.2f s (read %.2f s) -> %s%n", sceneName,
                    size[0], size[1], options.getSampler(), options.getDepth(),
                    options.getAccuracy() == 0 ? "exact" : "accuracy " + options.getAccuracy(),
                    (t2 - t1) / 1e9, (t1 - t0) / 1e9, out);
        }
        return Main.OK;
    }

    /**
     * Exact mode (accuracy 0) with a deep ray tree can take days: its cost is estimated by
     * {@link ExactModeGuard}, and a render estimated over --exact-budget is refused (exit 2)
     * with the estimate and the ways on; one estimated at 10 s or more is announced.
     */
    private void checkExactCost(Scene s, RenderOptions options) {
        if (options.getAccuracy() != 0 || exactBudget == 0) {
            return;
        }
        ExactModeGuard.Estimate e = ExactModeGuard.estimate(s, options, exactBudget);
        if (!e.fits()) {
            throw new UsageException(e.describe() + ", over --exact-budget " + TradeoffStudy.plain(exactBudget) + " s. "
                    + (e.getFittingDepth() > 0 ? "Lower the depth (-d " + e.getFittingDepth() + " fits the budget), "
                            + "leave" : "Leave")
                    + " exact mode (without -e, rays that weigh less than 1/255 of the light are not traced), "
                    + "or give --exact-budget 0 to render anyway");
        }
        if (!quiet && e.getSeconds() >= 10) {
            System.err.println("raja: " + e.describe());
        }
    }

    private RenderOptions options(int[] size) {
        int level = level();
        try {
            Samplers.checkLevel(level);
        } catch (SamplerSettingException e) {
            throw usage(e);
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
        String[] parts = r.split("[xX]", -1);
        try {
            if (parts.length == 2) {
                int w = Integer.parseInt(parts[0].trim());
                int h = Integer.parseInt(parts[1].trim());
                if (w >= 1 && h >= 1) {
                    return new int[] {w, h};
                }
            }
        } catch (NumberFormatException e) {
            // reported below
        }
        throw new UsageException("invalid value for -r: expected WxH with positive integers, e.g. 640x480, found '" + r + "'");
    }

    static String baseName(String fileName) {
        int dot = fileName.lastIndexOf('.');
        return dot > 0 ? fileName.substring(0, dot) : fileName;
    }
}
