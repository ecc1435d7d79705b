package org.raja.cli;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.concurrent.Callable;
import org.raja.io.SceneReader;
import org.raja.io.SceneRegistry;
import org.raja.renderer.BasicSampler;
import org.raja.renderer.DiadicSampler;
import org.raja.renderer.GridSampler;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.renderer.Sampler;
import org.raja.renderer.Scene;
import org.raja.renderer.TraceStatistics;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code raja render}: renders a scene file to a PNG. */
@Command(versionProvider = RajaCommand.Version.class, name = "render", mixinStandardHelpOptions = true,
        description = {"Renders a scene file (.raj) to a PNG image.",
            "Without SCENE, renders the embedded default scene."})
final class RenderCommand implements Callable<Integer> {
    static final String DEFAULT_SCENE = "default.raj";

    @Parameters(index = "0", arity = "0..1", paramLabel = "SCENE", description = "the scene file")
    private Path scene;

    @Option(names = {"-o", "--output"}, paramLabel = "FILE",
            description = "the PNG to write (default: the scene's base name with .png, in the current directory)")
    private Path output;

    @Option(names = {"-r", "--resolution"}, paramLabel = "WxH", defaultValue = "256x192",
            description = "image size in pixels (default: ${DEFAULT-VALUE})")
    private String resolution;

    @Option(names = {"-d", "--depth"}, paramLabel = "DEPTH", defaultValue = "5",
            description = "maximum depth of the ray tree (default: ${DEFAULT-VALUE})")
    private int depth;

    @Option(names = {"-a", "--antialias"}, paramLabel = "LEVEL", defaultValue = "0",
            description = "naive supersampling: LEVEL x LEVEL rays per pixel; 0 is one ray (default: ${DEFAULT-VALUE})")
    private int level;

    @Option(names = {"-D", "--diadic"}, description = "diadic sampler: coarse-to-fine order, same image as -a 0 (overrides -a)")
    private boolean diadic;

    @Option(names = {"-e", "--exact"}, description = "exact mode: no cut level (accuracy 0)")
    private boolean exact;

    @Option(names = "--accuracy", paramLabel = "X", defaultValue = "1",
            description = "cut-level factor: rays weighing less than X/255 of the light are not traced (default: ${DEFAULT-VALUE})")
    private double accuracy;

    @Option(names = "--threads", paramLabel = "N", description = "render threads (default: the available processors)")
    private Integer threads;

    @Option(names = {"-q", "--quiet"}, description = "no progress bar and no summary")
    private boolean quiet;

    @Option(names = {"-v", "--debug"}, description = "show stack traces of errors")
    private boolean debug;

    @Override
    public Integer call() {
        int[] size = parseResolution(resolution);
        RenderOptions options = options(size);
        String sceneName = scene != null ? scene.getFileName().toString() : DEFAULT_SCENE;
        Path out = output != null ? output : Paths.get(baseName(sceneName) + ".png");
        if (scene != null && Files.exists(out) && Files.exists(scene) && sameFile(scene, out)) {
            throw new UsageException("refusing to write the image over the scene file " + scene);
        }
        long t0 = System.nanoTime();
        Scene s = readScene();
        TraceStatistics stats = new TraceStatistics();
        long t1 = System.nanoTime();
        Thread cleanup = new Thread(() -> removeTemporaryFiles(out), "raja-cleanup");
        Runtime.getRuntime().addShutdownHook(cleanup);
        try (ConsoleProgress progress = ConsoleProgress.start(!quiet, "rendering " + sceneName)) {
            Renderer renderer = new Renderer(options);
            Renderer.writePng(renderer.render(s, stats, progress), out);
        } finally {
            try {
                Runtime.getRuntime().removeShutdownHook(cleanup);
            } catch (IllegalStateException shuttingDown) {
                // the hook is running or has run
            }
        }
        long t2 = System.nanoTime();
        if (!quiet) {
            System.err.printf("%s: %dx%d, %s, depth %d, %s in %.2f s (read %.2f s) -> %s%n", sceneName,
                    size[0], size[1], options.getSampler(), options.getDepth(),
                    options.getAccuracy() == 0 ? "exact" : "accuracy " + options.getAccuracy(),
                    (t2 - t1) / 1e9, (t1 - t0) / 1e9, out);
        }
        return Main.OK;
    }

    private RenderOptions options(int[] size) {
        if (level < 0) {
            throw new UsageException("invalid value for -a: the supersampling level must be 0 or more, was " + level);
        }
        if (level > GridSampler.MAX_LEVEL) {
            throw new UsageException("invalid value for -a: the supersampling level must be at most "
                    + GridSampler.MAX_LEVEL + ", was " + level);
        }
        Sampler sampler = diadic ? DiadicSampler.INSTANCE : level == 0 ? BasicSampler.INSTANCE : new GridSampler(level);
        try {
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

    private Scene readScene() {
        SceneReader reader = new SceneReader(SceneRegistry.withInstalledExtensions(RenderCommand.class.getClassLoader()));
        if (scene != null) {
            return reader.read(scene);
        }
        return reader.read(defaultSceneText(), DEFAULT_SCENE);
    }

    /**
     * Removes the temporary files this process left beside the target (on Ctrl-C during the
     * write): the target itself is either the old file or the complete new one.
     */
    static void removeTemporaryFiles(Path out) {
        Path target = out.toAbsolutePath();
        Path dir = target.getParent();
        String prefix = Renderer.temporaryPrefix(target);
        try (java.nio.file.DirectoryStream<Path> ds = Files.newDirectoryStream(dir, p ->
                p.getFileName().toString().startsWith(prefix))) {
            for (Path p : ds) {
                Files.deleteIfExists(p);
            }
        } catch (IOException | RuntimeException e) {
            // best effort while the JVM stops
        }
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

    private static boolean sameFile(Path a, Path b) {
        try {
            return Files.isSameFile(a, b);
        } catch (IOException e) {
            return false;
        }
    }
}
