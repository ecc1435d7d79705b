package org.raja.cli;

import picocli.CommandLine.Command;
import picocli.CommandLine;

/** {@code raja}: the top-level command. */
@Command(name = "raja", mixinStandardHelpOptions = true, versionProvider = RajaCommand.Version.class,
        description = "Raja: a ray tracer faithful to the 2001 Raja, for the Raja object notation (.raj).",
        footer = {"", "Exit codes: 0 success, 2 usage error or bad scene, 1 failure while rendering or writing."})
final class RajaCommand implements Runnable {
    /** The subcommands, in the order of the help (registered by {@link Main#commandLine}). */
    static final java.util.List<Class<?>> SUBCOMMANDS = java.util.List.of(RenderCommand.class, CheckCommand.class,
            MergeCommand.class, TradeoffCommand.class, PreviewCommand.class, CommandLine.HelpCommand.class);

    /**
     * @param cls a subcommand class
     * @return its name
     */
    static String nameOf(Class<?> cls) {
        return cls.getAnnotation(CommandLine.Command.class).name();
    }

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public void run() {
        throw new CommandLine.ParameterException(spec.commandLine(), "a command is required: render, check, merge, tradeoff or preview");
    }

    /** @return the version from the jar's manifest, or "(development build)" without one */
    static String version() {
        String v = RajaCommand.class.getPackage().getImplementationVersion();
        return v != null ? v : "(development build)";
    }

    /** The version from the jar's manifest. */
    static final class Version implements CommandLine.IVersionProvider {
        @Override
        public String[] getVersion() {
            return new String[] {"raja " + version(),
                "Java " + System.getProperty("java.version") + ", " + System.getProperty("os.name")};
        }
    }
}
