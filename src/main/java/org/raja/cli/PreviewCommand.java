package org.raja.cli;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import org.raja.cli.preview.PreviewServer;
import org.raja.cli.preview.PreviewSettings;
import org.raja.io.SceneReader;
import org.raja.io.SceneRegistry;
import org.raja.renderer.AdaptiveSampler;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Samplers;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code raja preview SCENE}: a live preview in the browser ({@link PreviewServer}). The scene
 * is read as {@code raja render} reads it, its errors are the lines {@code raja render} prints,
 * and Save runs {@code raja render} itself, in this JVM, with the page's settings.
 */
@Command(versionProvider = RajaCommand.Version.class, name = "preview", mixinStandardHelpOptions = true,
        description = {"Shows a scene file's render in the browser as it refines, and renders it again when the file "
                + "is saved or a setting is changed. Prints a URL (127.0.0.1, with a secret token) to open; "
                + "Ctrl-C stops.", "docs/preview.md tells more."})
final class PreviewCommand implements Callable<Integer> {
    @Parameters(index = "0", paramLabel = "SCENE", description = "the scene file")
    private Path scene;

    @Option(names = "--port", paramLabel = "PORT", defaultValue = "0",
            description = "the port on 127.0.0.1 (default: 0, a free one)")
    private int port;

    @Option(names = {"-r", "--resolution"}, paramLabel = "WxH", defaultValue = "256x192",
            description = "image size in pixels (default: ${DEFAULT-VALUE})")
    private String resolution;

    @Option(names = {"-d", "--depth"}, paramLabel = "DEPTH", defaultValue = "" + RenderOptions.RECOMMENDED_DEPTH,
            description = "maximum depth (default: ${DEFAULT-VALUE})")
    private int depth;

    @Option(names = "--sampler", paramLabel = "basic|grid|diadic|adaptive|sobol", defaultValue = "adaptive",
            description = "the sampler of the final pass (default: ${DEFAULT-VALUE})")
    private String sampler;

    @Option(names = {"-a", "--antialias"}, paramLabel = "LEVEL", defaultValue = "0",
            description = "the sampler's level, as for raja render (default: 0, the sampler's own: "
                    + Samplers.DEFAULT_ADAPTIVE_LEVEL + " for adaptive)")
    private int level;

    @Option(names = "--threshold", paramLabel = "T", defaultValue = "" + AdaptiveSampler.DEFAULT_THRESHOLD,
            description = "the adaptive sampler's threshold (default: ${DEFAULT-VALUE})")
    private double threshold;

    @Option(names = "--accuracy", paramLabel = "X", defaultValue = "1",
            description = "cut-level factor, 0 for exact (default: ${DEFAULT-VALUE})")
    private double accuracy;

    @Option(names = "--threads", paramLabel = "N", description = "render threads (default: the available processors)")
    private Integer threads;

    @Option(names = {"-v", "--debug"}, description = "show stack traces of errors")
    private boolean debug;

    @Override
    public Integer call() throws InterruptedException {
        PreviewServer server = open(scene, settings(), port);
        Runtime.getRuntime().addShutdownHook(new Thread(server::close, "raja-preview-stop"));
        System.out.println("raja preview: open " + server.getUrl() + " in a browser (Ctrl-C stops)");
        System.out.flush();
        server.awaitClose();
        return Main.OK;
    }

    private PreviewSettings settings() {
        int[] size = RenderCommand.parseResolution(resolution);
        try {
            return new PreviewSettings(sampler, level, threshold, depth, accuracy, size[0], size[1],
                    threads != null ? threads : Runtime.getRuntime().availableProcessors());
        } catch (IllegalArgumentException e) {
            throw new UsageException("invalid settings: " + e.getMessage());
        }
    }

    /**
     * Starts the preview of a scene file: read as {@code raja render} reads it, errors as it
     * prints them, and Save through {@link #render}.
     *
     * @param scene the scene file, as named on the command line
     * @param settings the first settings
     * @param port the port, 0 for a free one
     * @return the running server
     * @throws UsageException when the file is not a regular file
     */
    static PreviewServer open(Path scene, PreviewSettings settings, int port) {
        if (!Files.isRegularFile(scene)) {
            throw new UsageException("cannot preview " + scene + ": " + (Files.exists(scene) ? "not a regular file"
                    : "no such file"));
        }
        SceneReader reader = new SceneReader(SceneRegistry.withInstalledExtensions(PreviewCommand.class.getClassLoader()));
        return PreviewServer.builder(scene, reader::read).sceneName(scene.toString()).settings(settings).port(port)
                .describe(PreviewCommand::describe).saver(PreviewCommand::render).start();
    }

    /**
     * @param e an error of reading or rendering
     * @return the text {@code raja render} prints for it ({@link ErrorHandler#report})
     */
    static String describe(RuntimeException e) {
        StringWriter text = new StringWriter();
        ErrorHandler.report(e, new PrintWriter(text), false);
        return text.toString().trim();
    }

    /**
     * Runs {@code raja render} in this JVM, quietly: the same checks and output-file rules
     * (a temporary file moved into place, never over the scene file).
     *
     * @param renderArguments the arguments after {@code render}
     * @return {@code wrote FILE}
     * @throws IllegalStateException with what {@code raja render} printed, when it failed
     */
    static String render(List<String> renderArguments) {
        List<String> args = new ArrayList<>();
        args.add("render");
        args.addAll(renderArguments);
        args.add("-q");
        StringWriter err = new StringWriter();
        picocli.CommandLine cl = Main.commandLine("render");
        cl.setErr(new PrintWriter(err, true));
        cl.setOut(new PrintWriter(new StringWriter(), true));
        int code = cl.execute(args.toArray(new String[0]));
        if (code != Main.OK) {
            throw new IllegalStateException(err.toString().trim() + " (exit " + code + ")");
        }
        int o = renderArguments.indexOf("-o");
        return "wrote " + (o >= 0 ? renderArguments.get(o + 1) : "the image");
    }
}
