package org.raja.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.raja.io.SceneReader;
import org.raja.io.SceneRegistry;
import org.raja.scene.Scene;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code raja check}: parses and validates a scene file, summarises it, and prints what can be
 * told of it without rendering ({@link org.raja.io.SceneAnalysis}: the depth of its graph, copies
 * of one form that show acne, overlaps without a priority, cycles of priorities).
 */
@Command(versionProvider = RajaCommand.Version.class, name = "check", mixinStandardHelpOptions = true,
        description = "Parses and validates a scene file and prints a short summary, then what can be told without"
                + " rendering: the depth of its graph, copies of one form that show acne, solids that overlap"
                + " without a priority, cycles of priorities (exit 0, or 2 if the file is bad).")
final class CheckCommand implements Callable<Integer> {
    @Parameters(index = "0", paramLabel = "SCENE", description = "the scene file")
    private Path scene;

    @Option(names = {"-v", "--debug"}, description = "show stack traces of errors")
    private boolean debug;

    @Override
    public Integer call() {
        SceneReader reader = new SceneReader(SceneRegistry.withInstalledExtensions(CheckCommand.class.getClassLoader()));
        Scene s = reader.read(scene);
        System.out.println(scene + ": OK");
        System.out.print(SceneSummary.of(s).describe());
        return Main.OK;
    }
}
