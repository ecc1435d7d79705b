package org.raja.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/** The top-level command: help, version, exit codes, and the picocli wiring of {@link Main}. */
class MainTest {

    /** What one run of the command line did. */
    record Run(int code, String out, String err) {
        /** Fails unless the run printed no stack trace. */
        void assertNoStackTrace() {
            assertFalse(err.contains("\tat ") || err.contains("at org.") || err.contains("at java.")
                    || err.contains("at picocli."), () -> "unexpected stack trace in:\n" + err);
            assertFalse(err.contains("Exception"), () -> "a Java exception name in:\n" + err);
        }

        @Override
        public String toString() {
            return "exit " + code + "\n--- stdout\n" + out + "--- stderr\n" + err;
        }
    }

    private static final Object CONSOLE = new Object();

    /** Runs {@link Main#run} with System.out and System.err captured (and restored afterwards). */
    static Run run(String... args) {
        RawRun r = runRaw(args);
        return new Run(r.code(), new String(r.out(), StandardCharsets.UTF_8), r.err());
    }

    /** What one run of the command line did, with its standard output as bytes (an image, for {@code -o -}). */
    record RawRun(int code, byte[] out, String err) {
    }

    /** As {@link #run}, keeping the bytes of standard output. */
    static RawRun runRaw(String... args) {
        synchronized (CONSOLE) {
            PrintStream oldOut = System.out;
            PrintStream oldErr = System.err;
            ByteArrayOutputStream out = new ByteArrayOutputStream();
            ByteArrayOutputStream err = new ByteArrayOutputStream();
            int code;
            try (PrintStream o = new PrintStream(out, true, StandardCharsets.UTF_8);
                    PrintStream e = new PrintStream(err, true, StandardCharsets.UTF_8)) {
                System.setOut(o);
                System.setErr(e);
                code = Main.run(args);
                o.flush();
                e.flush();
            } finally {
                System.setOut(oldOut);
                System.setErr(oldErr);
            }
            return new RawRun(code, out.toByteArray(), err.toString(StandardCharsets.UTF_8));
        }
    }

    static Path original(String name) {
        return Path.of(System.getProperty("raja.shared", "../shared")).resolve("scenes").resolve("original")
                .resolve(name);
    }

    @Test
    void exitCodes() {
        assertEquals(0, Main.OK);
        assertEquals(1, Main.FAILURE);
        assertEquals(2, Main.USAGE);
    }

    @Test
    void helpPrintsUsageAndExitsZero() {
        for (String flag : new String[] {"--help", "-h"}) {
            Run r = run(flag);
            assertEquals(0, r.code(), r::toString);
            assertTrue(r.out().contains("Usage: raja"), r::toString);
            assertTrue(r.out().contains("render"), r::toString);
            assertTrue(r.out().contains("check"), r::toString);
            assertTrue(r.out().contains("Exit codes: 0 success, 2 usage error or bad scene, 1 failure"), r::toString);
            assertEquals("", r.err(), r::toString);
        }
    }

    @Test
    void versionPrintsTheVersionAndExitsZero() {
        for (String flag : new String[] {"--version", "-V"}) {
            Run r = run(flag);
            assertEquals(0, r.code(), r::toString);
            assertTrue(r.out().startsWith("raja "), r::toString);
            assertTrue(r.out().contains("Java " + System.getProperty("java.version")), r::toString);
            assertEquals("", r.err(), r::toString);
        }
    }

    @Test
    void subcommandVersionToo() {
        for (String command : new String[] {"render", "check"}) {
            Run r = run(command, "--version");
            assertEquals(0, r.code(), r::toString);
            assertTrue(r.out().startsWith("raja "), r::toString);
        }
    }

    @Test
    void subcommandVersionExitsZeroWithoutError() {
        for (String command : new String[] {"render", "check"}) {
            Run r = run(command, "--version");
            assertEquals(0, r.code(), r::toString);
            assertEquals("", r.err(), r::toString);
        }
    }

    @Test
    void helpSubcommandShowsTheCommandsUsage() {
        Run r = run("help", "render");
        assertEquals(0, r.code(), r::toString);
        assertTrue(r.out().contains("Usage: raja render"), r::toString);
        Run c = run("help", "check");
        assertEquals(0, c.code(), c::toString);
        assertTrue(c.out().contains("Usage: raja check"), c::toString);
    }

    @Test
    void noCommandIsAUsageError() {
        Run r = run();
        assertEquals(2, r.code(), r::toString);
        assertTrue(r.err().contains("a command is required: render, check, merge, tradeoff or preview"), r::toString);
        assertTrue(r.err().contains("--help"), r::toString);
        r.assertNoStackTrace();
    }

    @Test
    void unknownCommandIsAUsageError() {
        Run r = run("paint", "scene.raj");
        assertEquals(2, r.code(), r::toString);
        assertTrue(r.err().startsWith("raja: "), r::toString);
        assertTrue(r.err().contains("paint"), r::toString);
        r.assertNoStackTrace();
    }

    @Test
    void anUnknownCommandFollowedByHelpIsAUsageErrorNotTheHelp() {
        // "raja paint --help" printed the top-level help and exited 0, hiding the typo (the
        // name was 'preview' before raja preview was a command)
        String expected = "raja: Unknown command 'paint'; the commands are render, check, merge, tradeoff, preview, help"
                + System.lineSeparator() + "Try 'raja --help' for more." + System.lineSeparator();
        for (String[] args : new String[][] {{"paint", "--help"}, {"paint", "-h"}, {"paint", "-V"},
            {"--help", "paint"}, {"paint"}, {"paint", "scene.raj", "--help"}, {"help", "paint"}}) {
            Run r = run(args);
            String what = String.join(" ", args) + ": " + r;
            assertEquals(2, r.code(), what);
            assertEquals("", r.out(), what);
            assertEquals(expected, r.err(), what);
            r.assertNoStackTrace();
        }
    }

    @Test
    void anUnknownCommandCloseToOneNamesIt() {
        String[][] cases = {{"rendre", "render"}, {"chek", "check"}, {"merg", "merge"}, {"trade", "tradeoff"}};
        for (String[] c : cases) {
            Run r = run(c[0], "--help");
            assertEquals(2, r.code(), r::toString);
            assertTrue(r.err().startsWith("raja: Unknown command '" + c[0] + "' (did you mean '" + c[1] + "'?); the commands"
                    + " are render, check, merge, tradeoff, preview, help"), r::toString);
        }
        assertTrue(run("previe", "--help").err().contains("did you mean 'preview'"));
        assertFalse(run("paint").err().contains("did you mean"), "nothing is close to paint");
    }

    @Test
    void knownCommandsStillHelpAndASubcommandsArgumentIsNoCommand() {
        for (String[] args : new String[][] {{"render", "--help"}, {"check", "-h"}, {"help", "merge"}, {"help"}}) {
            Run r = run(args);
            assertEquals(0, r.code(), r::toString);
            assertTrue(r.out().startsWith("Usage: raja"), r::toString);
        }
        Run c = run("check", "paint", "--help");
        assertEquals(0, c.code(), "a subcommand's argument is no command: " + c);
        assertTrue(c.out().startsWith("Usage: raja check"), c::toString);
    }

    @Test
    void unknownTopLevelOptionIsAUsageError() {
        Run r = run("--frobnicate");
        assertEquals(2, r.code(), r::toString);
        assertTrue(r.err().contains("Unknown option: '--frobnicate'"), r::toString);
        assertTrue(r.err().contains("Try 'raja --help' for more."), r::toString);
        r.assertNoStackTrace();
    }

    @Test
    void commandLineWritesToItsOwnWriters(@TempDir Path dir) {
        CommandLine cl = Main.commandLine();
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        assertEquals(0, cl.execute("render", "--help"));
        assertTrue(out.toString().contains("Usage: raja render"), out.toString());
        assertTrue(out.toString().contains("-r, --resolution=WxH"), out.toString());

        CommandLine bad = Main.commandLine();
        StringWriter err2 = new StringWriter();
        bad.setErr(new PrintWriter(err2, true));
        assertEquals(2, bad.execute("render", "--nope"));
        assertTrue(err2.toString().contains("raja: Unknown option: '--nope'"), err2.toString());
        assertTrue(err2.toString().contains("Try 'raja render --help' for more."), err2.toString());

        CommandLine missing = Main.commandLine();
        StringWriter err3 = new StringWriter();
        missing.setErr(new PrintWriter(err3, true));
        Path scene = dir.resolve("missing.raj");
        assertEquals(2, missing.execute("check", scene.toString()));
        assertTrue(err3.toString().startsWith(scene + ": cannot read file"), err3.toString());
        assertEquals("", err.toString());
    }

    @Test
    void aCommandLineForOneSubcommandHasOnlyItAndHelpsAsTheFullOne() {
        // the process builds only the subcommand it runs (picocli's model costs tens of ms each)
        assertEquals(java.util.Set.of("render", "check", "merge", "tradeoff", "preview", "help"),
                Main.commandLine().getSubcommands().keySet());
        assertEquals(java.util.Set.of("render"), Main.commandLine("render").getSubcommands().keySet());
        assertEquals(Main.commandLine().getSubcommands().keySet(), Main.commandLine("help").getSubcommands().keySet(),
                "help NAME needs them all");
        assertEquals(Main.commandLine().getSubcommands().keySet(), Main.commandLine("rendre").getSubcommands().keySet());
        for (String name : new String[] {"render", "check", "merge", "tradeoff", "preview"}) {
            assertEquals(Main.commandLine().getSubcommands().get(name).getUsageMessage(),
                    Main.commandLine(name).getSubcommands().get(name).getUsageMessage(), name);
        }
    }

    @Test
    void runDoesNotExit() {
        // reaching the second call proves the first did not call System.exit
        assertEquals(2, run().code());
        assertEquals(0, run("--version").code());
    }
}
