package org.raja.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.raja.io.SceneReader;
import org.raja.io.SceneRegistry;
import org.raja.scene.Scene;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code raja check}: parses and validates a scene file and summarises it. */
@Command(versionProvider = RajaCommand.Version.class, name = "check", mixinStandardHelpOptions = true,
        description = "Parses and validates a scene file and prints a short summary (exit 0, or 2 if it is bad).")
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
