package org.raja.cli;

import picocli.CommandLine.Command;
import picocli.CommandLine;

/** {@code raja}: the top-level command. */
@Command(name = "raja", mixinStandardHelpOptions = true, versionProvider = RajaCommand.Version.class,
        description = "Raja: a ray tracer faithful to the 2001 Raja, for the Raja object notation (.raj).",
        subcommands = {RenderCommand.class, CheckCommand.class, MergeCommand.class, TradeoffCommand.class,
            CommandLine.HelpCommand.class},
        footer = {"", "Exit codes: 0 success, 2 usage error or bad scene, 1 failure while rendering or writing."})
final class RajaCommand implements Runnable {
    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public void run() {
        throw new CommandLine.ParameterException(spec.commandLine(), "a command is required: render, check, merge or tradeoff");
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
