package org.raja.cli;

import java.io.PrintWriter;
import java.io.UncheckedIOException;
import org.raja.io.SceneException;
import picocli.CommandLine;

/** Maps the exceptions of a command to exit codes and one-line messages. */
final class ErrorHandler implements CommandLine.IExecutionExceptionHandler {

    @Override
    public int handleExecutionException(Exception ex, CommandLine cl, CommandLine.ParseResult parsed) {
        boolean debug = parsed.hasMatchedOption("--debug")
                || (parsed.subcommand() != null && parsed.subcommand().hasMatchedOption("--debug"));
        return report(ex, cl.getErr(), debug);
    }

    /**
     * Reports an exception as a command's error: its message on one line, a stack trace only
     * with {@code --debug}.
     *
     * @param ex the exception
     * @param err where to print
     * @param debug whether to print the stack trace too
     * @return the exit code it means: {@link Main#USAGE} for a bad scene or a usage error,
     *     {@link Main#FAILURE} otherwise
     */
    static int report(Exception ex, PrintWriter err, boolean debug) {
        int code;
        if (ex instanceof SceneException) {
            err.println(ex.getMessage());
            code = Main.USAGE;
        } else if (ex instanceof UsageException) {
            err.println("raja: " + ex.getMessage());
            code = Main.USAGE;
        } else if (ex instanceof UncheckedIOException) {
            err.println("raja: " + ex.getMessage());
            code = Main.FAILURE;
        } else {
            err.println("raja: render failed: " + ex.getMessage());
            code = Main.FAILURE;
        }
        if (debug) {
            ex.printStackTrace(err);
        }
        err.flush();
        return code;
    }
}
