package org.raja.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import org.raja.io.SceneReader;
import org.raja.io.SceneRegistry;
import org.raja.scene.Scene;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code raja check SCENE...}: parses and validates scene files, summarises each, and prints
 * what can be told of it without rendering ({@link org.raja.check.SceneCheck}: the depth of its
 * graph, copies of one form that show acne, overlaps without a priority, cycles of priorities).
 * Each file gets its report, or its error, in the order given; the exit code is the worst of
 * theirs ({@link #worse}).
 */
@Command(versionProvider = RajaCommand.Version.class, name = "check", mixinStandardHelpOptions = true,
        description = "Parses and validates scene files and prints a short summary of each, then what can be told"
                + " without rendering: the depth of its graph, copies of one form that show acne, solids that overlap"
                + " without a priority, cycles of priorities. Every file is checked, in order; exit 0 if all are"
                + " good, 2 if one is bad, 1 if one could not be checked.")
final class CheckCommand implements Callable<Integer> {
    @Parameters(arity = "1..*", paramLabel = "SCENE", description = "the scene files")
    private List<Path> scenes;

    @Option(names = {"-v", "--debug"}, description = "show stack traces of errors")
    private boolean debug;

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() {
        SceneReader reader = new SceneReader(SceneRegistry.withInstalledExtensions(CheckCommand.class.getClassLoader()));
        PrintWriter err = spec.commandLine().getErr();
        int code = Main.OK;
        for (Path scene : scenes) {
            try {
                Scene s = reader.read(scene);
                System.out.println(scene + ": OK");
                System.out.print(SceneSummary.of(s).describe());
                System.out.flush();
            } catch (RuntimeException e) {
                // a bad file (exit 2) or a failure (1) ends its report, not the others': as ErrorHandler says it
                code = worse(code, ErrorHandler.report(e, err, debug));
            }
        }
        return code;
    }

    /**
     * @param a an exit code
     * @param b another
     * @return the worse of the two: a failure ({@link Main#FAILURE}, a file that could not be
     *     checked) over a bad file ({@link Main#USAGE}) over success
     */
    static int worse(int a, int b) {
        return a == Main.FAILURE || b == Main.FAILURE ? Main.FAILURE : Math.max(a, b);
    }
}
