package org.raja.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.nio.file.attribute.PosixFilePermissions;
import java.time.Instant;
import java.time.temporal.ChronoUnit;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * When the launcher builds the jar (issue 24, item 8; repro 08-launcher-concurrent-build):
 * once for launches started together, never again for a source dated in the future, again
 * for any change of the sources whatever its date. Run on a copy of the launcher with a
 * stand-in {@code mvn} on the PATH that records its calls, takes a second and writes the jar
 * (or fails), and a stand-in java ({@code RAJA_JAVA}) that prints its arguments.
 */
@Tag("slow")
class LauncherBuildTest {
    @TempDir
    Path dir;

    private Path home;
    private Path source;
    private Path calls;
    private Path fail;
    private Path bin;

    /** What one launch did. */
    private record Launch(int code, String out, String err) {
    }

    @BeforeEach
    void setUp() throws IOException {
        home = Files.createDirectories(dir.resolve("raja"));
        Files.copy(Path.of("raja"), home.resolve("raja"));
        source = Files.writeString(Files.createDirectories(home.resolve("src/main/java")).resolve("A.java"), "class A {}");
        Files.writeString(home.resolve("pom.xml"), "<project/>");
        calls = dir.resolve("mvn-calls");
        fail = dir.resolve("fail");
        bin = Files.createDirectories(dir.resolve("bin"));
        script(bin.resolve("mvn"), "echo \"mvn $*\" >> '" + calls + "'\nsleep 1\n"
                + "if [ -f '" + fail + "' ]; then echo 'BUILD FAILURE (stand-in)'; exit 1; fi\n"
                + "mkdir -p target && echo jar > target/raja-0-cli.jar\n");
        script(bin.resolve("java"), "echo \"java $*\"\n");
    }

    private static void script(Path p, String body) throws IOException {
        Files.writeString(p, "#!/bin/sh\n" + body);
        Files.setPosixFilePermissions(p, PosixFilePermissions.fromString("rwxr-xr-x"));
    }

    private Process start() throws IOException {
        ProcessBuilder pb = new ProcessBuilder("bash", home.resolve("raja").toString(), "--version");
        pb.environment().put("PATH", bin + ":" + System.getenv("PATH"));
        pb.environment().put("RAJA_JAVA", bin.resolve("java").toString());
        return pb.start();
    }

    private static Launch end(Process p) {
        try {
            CompletableFuture<String> err = CompletableFuture.supplyAsync(() -> read(p.getErrorStream()));
            String out = read(p.getInputStream());
            assertTrue(p.waitFor(60, TimeUnit.SECONDS), "the launcher did not end");
            return new Launch(p.exitValue(), out, err.get());
        } catch (Exception e) {
            throw new AssertionError(e);
        }
    }

    private static String read(java.io.InputStream in) {
        try {
            return new String(in.readAllBytes(), StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }

    /** Starts n launches at once and waits for them all. */
    private List<Launch> together(int n) throws IOException {
        List<Process> ps = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            ps.add(start());
        }
        return ps.stream().map(LauncherBuildTest::end).toList();
    }

    private Launch once() throws IOException {
        return end(start());
    }

    private int builds() throws IOException {
        return Files.exists(calls) ? Files.readAllLines(calls).size() : 0;
    }

    private void assertRan(Launch l) {
        assertEquals(0, l.code(), l::toString);
        assertEquals("java -jar " + home.resolve("target/raja-0-cli.jar") + " --version", l.out().strip(), l::toString);
    }

    /** Before: each of four launches ran mvn in the same target/, and three failed. */
    @Test
    void launchesStartedTogetherBuildOnceAndAllRunTheJar() throws IOException {
        List<Launch> first = together(4);
        first.forEach(this::assertRan);
        assertEquals(1, builds(), "one build");
        assertEquals(3, first.stream().filter(l -> l.err().contains("waiting for another launch's build")).count(),
                first::toString);
        assertFalse(Files.exists(home.resolve("target-build.log")));
        // a source change (as git pull makes), then four at once again
        Files.writeString(source, "class A { int x; }");
        together(4).forEach(this::assertRan);
        assertEquals(2, builds());
        assertFalse(Files.exists(home.resolve("target").resolve(".raja-build.lock")), "the lock is released");
    }

    /** Before: every launch rebuilt (19 s each), the source being newer than any jar. */
    @Test
    void aSourceDatedInTheFutureIsBuiltOnce() throws IOException {
        Files.setLastModifiedTime(source, FileTime.from(Instant.now().plus(1, ChronoUnit.DAYS)));
        assertRan(once());
        assertRan(once());
        assertRan(once());
        assertEquals(1, builds());
    }

    /** A change is a change, whatever its time: older than the jar (a clock set back), or a file deleted. */
    @Test
    void aSourceEditedWithAnOlderTimeOrDeletedIsRebuilt() throws IOException {
        assertRan(once());
        assertEquals(1, builds());
        Files.writeString(source, "class A { int y; }");
        Files.setLastModifiedTime(source, FileTime.from(Instant.now().minus(2, ChronoUnit.DAYS)));
        assertRan(once());
        assertEquals(2, builds(), "edited, dated before the jar");
        Path other = Files.writeString(source.resolveSibling("B.java"), "class B {}");
        assertRan(once());
        Files.delete(other);
        assertRan(once());
        assertEquals(4, builds(), "added, then deleted");
        assertRan(once());
        assertEquals(4, builds(), "nothing changed");
    }

    /**
     * Before: the launches that failed named a log the last one had deleted. Now the launches
     * that waited for a failed build of the same sources report it, with its log, which is
     * there; a later launch tries again.
     */
    @Test
    void aFailedBuildIsReportedByEveryLaunchThatWaitedWithItsLog() throws IOException {
        Files.writeString(fail, "");
        List<Launch> failed = together(3);
        Path log = home.resolve("target-build.log");
        for (Launch l : failed) {
            assertEquals(1, l.code(), l::toString);
            assertTrue(l.err().endsWith("raja: the build failed; see " + log + "\n"), l::toString);
            assertEquals("", l.out());
        }
        assertEquals(1, builds(), "the launches that waited did not build again");
        assertEquals("BUILD FAILURE (stand-in)", Files.readString(log).strip());
        Files.delete(fail);
        assertRan(once());
        assertEquals(2, builds());
        assertFalse(Files.exists(log), "removed after a build that succeeds");
    }

    /** A lock left by a launch that was killed (its process gone) is taken over. */
    @Test
    void aLockLeftByAKilledLaunchIsTakenOver() throws Exception {
        Process gone = new ProcessBuilder("true").start();
        assertTrue(gone.waitFor(30, TimeUnit.SECONDS));
        Path lock = Files.createDirectories(home.resolve("target").resolve(".raja-build.lock"));
        Files.createFile(lock.resolve(Long.toString(gone.pid())));
        assertRan(once());
        assertEquals(1, builds());
        assertFalse(Files.exists(lock));
    }

    /** A jar built by hand (mvn package) is taken as it is when no source is newer, and recorded. */
    @Test
    void aJarBuiltByHandIsTakenWhenTheSourcesAreOlder() throws IOException {
        Files.setLastModifiedTime(source, FileTime.from(Instant.now().minus(1, ChronoUnit.HOURS)));
        Files.setLastModifiedTime(home.resolve("pom.xml"), FileTime.from(Instant.now().minus(1, ChronoUnit.HOURS)));
        Files.writeString(Files.createDirectories(home.resolve("target")).resolve("raja-0-cli.jar"), "jar");
        assertRan(once());
        assertEquals(0, builds());
        assertTrue(Files.readString(home.resolve("target").resolve(".raja-sources")).contains("src/main/java/A.java 10 "));
    }
}
