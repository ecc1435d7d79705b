package org.raja.cli;

import picocli.CommandLine;

/** The entry point of the executable jar. */
public final class Main {
    /** Success. */
    public static final int OK = 0;
    /** A failure while rendering or writing. */
    public static final int FAILURE = 1;
    /** A usage error or a bad scene. */
    public static final int USAGE = 2;

    private Main() {
    }

    /**
     * Runs the command line and exits with its code.
     *
     * @param args the arguments
     */
    public static void main(String[] args) {
        System.exit(run(args));
    }

    /**
     * Runs the command line without exiting (for tests and embedding).
     *
     * @param args the arguments
     * @return the exit code
     */
    public static int run(String... args) {
        try {
            return commandLine().execute(args);
        } catch (OutOfMemoryError e) {
            // Errors bypass picocli's handlers: report this one plainly, without a trace.
            System.err.println("raja: out of memory (the JVM's heap is " + (Runtime.getRuntime().maxMemory() >> 20)
                    + " MB; raise it with -Xmx, e.g. RAJA_JAVA_OPTS=-Xmx8g ./raja ..., or use a smaller scene or image)");
            return FAILURE;
        }
    }

    /** @return the configured picocli command line */
    public static CommandLine commandLine() {
        CommandLine cl = new CommandLine(new RajaCommand());
        cl.setExecutionExceptionHandler(new ErrorHandler());
        cl.setParameterExceptionHandler((ex, a) -> {
            ex.getCommandLine().getErr().println("raja: " + ex.getMessage());
            ex.getCommandLine().getErr().println("Try 'raja " + subcommandName(ex.getCommandLine()) + "--help' for more.");
            return USAGE;
        });
        cl.setExitCodeExceptionMapper(ex -> USAGE);
        return cl;
    }

    private static String subcommandName(CommandLine cl) {
        String n = cl.getCommandName();
        return cl.getParent() == null ? "" : n + " ";
    }
}
