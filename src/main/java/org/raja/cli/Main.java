package org.raja.cli;

import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.nio.file.Paths;
import org.raja.io.EditDistance;
import picocli.CommandLine;

/** The entry point of the executable jar. */
public final class Main {
    /** Success. */
    public static final int OK = 0;
    /** A failure while rendering or writing. */
    public static final int FAILURE = 1;
    /** A usage error or a bad scene. */
    public static final int USAGE = 2;

    /** When {@code main} (or the first {@link #run}) was entered, epoch milliseconds; 0 before. */
    private static volatile long entryMillis;
    /** The classes loaded by then (taken only for {@code --stats}), or -1. */
    private static volatile long classesAtEntry = -1;
    /** When {@link #run} was last entered (the start of a command's setup). */
    private static volatile long runMillis;

    private Main() {
    }

    /** Records the entry of main, once per JVM, for {@code render --stats}. */
    private static void stampEntry(String[] args) {
        if (entryMillis != 0) {
            return;
        }
        entryMillis = System.currentTimeMillis();
        if (java.util.Arrays.asList(args).contains("--stats")) {
            classesAtEntry = java.lang.management.ManagementFactory.getClassLoadingMXBean().getTotalLoadedClassCount();
        }
    }

    /**
     * @return the milliseconds from the start of the process (as the OS saw it; the JVM's
     *     start when the OS does not say) to the entry of main, or -1 when unknown
     */
    static long startToMainMillis() {
        return entryMillis == 0 ? -1 : entryMillis - processStartMillis();
    }

    /** @return milliseconds since the latest entry of {@link #run}, or -1 when not stamped */
    static long sinceRunMillis() {
        long r = runMillis;
        return r == 0 ? -1 : System.currentTimeMillis() - r;
    }

    /** @return the classes loaded when main was entered, or -1 when not taken */
    static long classesAtEntry() {
        return classesAtEntry;
    }

    /**
     * The start of the process, epoch milliseconds. On Linux it is read from {@code /proc}: the
     * process's start in clock ticks since boot ({@code /proc/self/stat}) against the time since
     * boot ({@code /proc/uptime}, to 10 ms), because {@link ProcessHandle.Info#startInstant()}
     * adds the boot time of {@code /proc/stat}, which is rounded to the second (it put up to a
     * second before main that was not there). Elsewhere the JDK's answer, or the JVM's start.
     *
     * @return the start of the process, epoch milliseconds
     */
    static long processStartMillis() {
        try {
            long now = System.currentTimeMillis();
            String uptime = java.nio.file.Files.readString(java.nio.file.Path.of("/proc/uptime"));
            String stat = java.nio.file.Files.readString(java.nio.file.Path.of("/proc/self/stat"));
            // fields after the command name, which is in parentheses and may hold spaces
            String[] f = stat.substring(stat.lastIndexOf(')') + 2).trim().split(" ");
            long startTicks = Long.parseLong(f[19]); // field 22 of the line, 20th after the name
            double sinceBoot = Double.parseDouble(uptime.substring(0, uptime.indexOf(' ')));
            return now - Math.round(sinceBoot * 1000) + startTicks * 1000 / CLOCK_TICKS_PER_SECOND;
        } catch (java.io.IOException | RuntimeException e) {
            return ProcessHandle.current().info().startInstant().map(java.time.Instant::toEpochMilli)
                    .orElseGet(() -> java.lang.management.ManagementFactory.getRuntimeMXBean().getStartTime());
        }
    }

    /** Linux's USER_HZ, the unit of {@code /proc/self/stat}'s times, on every architecture it runs on. */
    private static final long CLOCK_TICKS_PER_SECOND = 100;

    /**
     * Runs the command line and exits with its code.
     *
     * @param args the arguments
     */
    public static void main(String[] args) {
        stampEntry(args);
        System.exit(run(args));
    }

    /**
     * Runs the command line without exiting (for tests and embedding).
     *
     * @param args the arguments
     * @return the exit code
     */
    public static int run(String... args) {
        stampEntry(args);
        runMillis = System.currentTimeMillis();
        try {
            return commandLine(args.length > 0 ? args[0] : null).execute(args);
        } catch (OutOfMemoryError e) {
            // Errors bypass picocli's handlers: report this one plainly, without a trace.
            System.err.println("raja: out of memory (the JVM's heap is " + (Runtime.getRuntime().maxMemory() >> 20)
                    + " MB; raise it with -Xmx, e.g. RAJA_JAVA_OPTS=-Xmx8g ./raja ..., or use a smaller scene or image)");
            return FAILURE;
        }
    }

    /**
     * The configured picocli command line. {@code @file} arguments are not expanded ({@code raja
     * check @scene.raj} names a file called {@code @scene.raj}, it does not read scene.raj as
     * a list of arguments), and file names Java cannot represent are usage errors that say why.
     *
     * @return the command line
     */
    public static CommandLine commandLine() {
        return commandLine(null);
    }

    /**
     * The command line for arguments whose first is {@code first}: when it names a
     * subcommand other than {@code help}, only that one is registered (picocli builds each subcommand's model by
     * reflection, tens of milliseconds of a process), else all of them.
     *
     * @param first the first argument, or null
     * @return the command line
     */
    static CommandLine commandLine(String first) {
        CommandLine cl = new CommandLine(new RajaCommand());
        // "help NAME", an unknown name and no name need every subcommand
        Class<?> only = RajaCommand.SUBCOMMANDS.stream()
                .filter(c -> c != CommandLine.HelpCommand.class && RajaCommand.nameOf(c).equals(first))
                .findFirst().orElse(null);
        for (Class<?> c : RajaCommand.SUBCOMMANDS) {
            if (only == null || c == only) {
                cl.addSubcommand(c);
            }
        }
        cl.setExpandAtFiles(false);
        cl.registerConverter(Path.class, name -> {
            try {
                return path(name);
            } catch (UsageException e) {
                throw new CommandLine.TypeConversionException(e.getMessage());
            }
        });
        cl.setExecutionExceptionHandler(new ErrorHandler());
        cl.setExecutionStrategy(parsed -> {
            // picocli prints the help of "raja preview --help" and leaves 'preview' unmatched
            if (parsed.subcommand() == null && unknownCommand(parsed.unmatched()) != null) {
                throw new CommandLine.UnmatchedArgumentException(cl, parsed.unmatched());
            }
            // and "help preview" says "Unknown subcommand 'preview'." without the commands
            if (parsed.subcommand() != null
                    && parsed.subcommand().commandSpec().userObject() instanceof CommandLine.HelpCommand) {
                java.util.List<String> args = parsed.subcommand().originalArgs();
                int at = args.indexOf(RajaCommand.nameOf(CommandLine.HelpCommand.class)) + 1;
                String name = at > 0 && at < args.size() && !args.get(at).startsWith("-") ? args.get(at) : null;
                if (name != null && !cl.getSubcommands().containsKey(name)) {
                    throw new CommandLine.UnmatchedArgumentException(cl, java.util.List.of(name));
                }
            }
            return new CommandLine.RunLast().execute(parsed);
        });
        cl.setParameterExceptionHandler((ex, a) -> {
            java.io.PrintWriter err = ex.getCommandLine().getErr();
            String unknown = ex instanceof CommandLine.UnmatchedArgumentException && ex.getCommandLine().getParent() == null
                    ? unknownCommand(((CommandLine.UnmatchedArgumentException) ex).getUnmatched()) : null;
            if (unknown != null) {
                err.println("raja: " + unknownCommandMessage(unknown, ex.getCommandLine().getSubcommands().keySet()));
            } else {
                err.println("raja: " + ex.getMessage());
            }
            err.println("Try 'raja " + subcommandName(ex.getCommandLine()) + "--help' for more.");
            return USAGE;
        });
        cl.setExitCodeExceptionMapper(ex -> USAGE);
        return cl;
    }

    /**
     * A file name of the command line as a path.
     *
     * @param name the name
     * @return the path
     * @throws UsageException when Java cannot represent the name: under {@code LC_ALL=C}, Java 17
     *     decodes the arguments and encodes file names in ASCII ({@code sun.jnu.encoding}, taken
     *     from the locale; {@code -Dsun.jnu.encoding} is ignored), so {@code scène.raj} cannot be
     *     named at all
     */
    static Path path(String name) {
        try {
            return Paths.get(name);
        } catch (InvalidPathException e) {
            String encoding = System.getProperty("sun.jnu.encoding", "");
            boolean unmappable = !name.isEmpty() && name.chars().anyMatch(c -> c == 0xFFFD || c > 0x7F)
                    && !encoding.toUpperCase(java.util.Locale.ROOT).contains("UTF");
            throw new UsageException("cannot use the file name '" + name + "': " + (unmappable
                    ? "it has characters that the file name encoding of this Java, " + encoding
                            + " (from the locale), cannot represent; run under a UTF-8 locale, e.g. LC_ALL=C.UTF-8 "
                            + "(the ./raja launcher does so when the locale is C or POSIX)"
                    : e.getReason()));
        }
    }

    /**
     * @param unmatched the arguments the top-level command did not match
     * @return the first, when it is not an option: a name that is no command; else null
     */
    private static String unknownCommand(java.util.List<String> unmatched) {
        return unmatched.isEmpty() || unmatched.get(0).startsWith("-") ? null : unmatched.get(0);
    }

    /**
     * @param name a name that is no command
     * @param commands the commands
     * @return {@code Unknown command 'NAME'; the commands are ...}, with the command meant when
     *     one is close (a prefix, or within two edits)
     */
    static String unknownCommandMessage(String name, java.util.Collection<String> commands) {
        String close = commands.stream().filter(c -> c.startsWith(name) || EditDistance.between(name, c) <= 2)
                .min(java.util.Comparator.comparingInt(c -> EditDistance.between(name, c))).orElse(null);
        return "Unknown command '" + name + "'" + (close != null ? " (did you mean '" + close + "'?)" : "")
                + "; the commands are " + String.join(", ", commands);
    }

    private static String subcommandName(CommandLine cl) {
        String n = cl.getCommandName();
        return cl.getParent() == null ? "" : n + " ";
    }
}
