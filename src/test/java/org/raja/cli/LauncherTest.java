package org.raja.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The launcher's start-up cache (a Java 17 archive, a Java 25 AOT cache), run on a copy of the launcher with a
 * stand-in JDK whose {@code java} logs its arguments (and writes the archive it is asked for).
 */
class LauncherTest {

    @TempDir
    Path dir;

    private Path home;
    private Path log;
    private Path jdk;

    private void setUp() throws Exception {
        setUp("17.0.15", "17.0.15+6");
    }

    private void setUp(String version, String runtime) throws Exception {
        home = Files.createDirectories(dir.resolve("raja"));
        Files.copy(Path.of("raja"), home.resolve("raja"));
        Files.createDirectories(home.resolve("target"));
        Files.writeString(home.resolve("target").resolve("raja-0-cli.jar"), ""); // no sources: not stale
        jdk = Files.createDirectories(dir.resolve("jdk" + version).resolve("bin")).getParent();
        Files.writeString(jdk.resolve("release"), "JAVA_VERSION=\"" + version + "\"\nJAVA_RUNTIME_VERSION=\"" + runtime
                + "\"\n");
        log = dir.resolve("java.log");
        Path java = Files.writeString(jdk.resolve("bin").resolve("java"), "#!/bin/sh\n"
                + "echo \"$*\" >> '" + log + "'\n"
                + "for a in \"$@\"; do case \"$a\" in -XX:ArchiveClassesAtExit=*|-XX:AOTCacheOutput=*) echo archive > \"${a#*=}\";; esac;"
                + " done\n");
        Files.setPosixFilePermissions(java, PosixFilePermissions.fromString("rwxr-xr-x"));
    }

    private void run() throws Exception {
        run(Map.of());
    }

    /** Runs the launcher with these variables set; returns its standard error. */
    private String run(Map<String, String> env) throws Exception {
        ProcessBuilder pb = new ProcessBuilder("bash", home.resolve("raja").toString(), "--version");
        pb.environment().put("RAJA_JDKS", "none");
        pb.environment().remove("JAVA_HOME");
        pb.environment().remove("RAJA_JAVA");
        pb.environment().remove("RAJA_AOT");
        pb.environment().put("PATH", jdk.resolve("bin") + ":" + System.getenv("PATH"));
        pb.environment().putAll(env);
        pb.redirectOutput(ProcessBuilder.Redirect.DISCARD);
        Process p = pb.start();
        String err = new String(p.getErrorStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(p.waitFor(60, TimeUnit.SECONDS));
        assertEquals(0, p.exitValue(), err);
        return err;
    }

    /** Whether this machine's kernel gives huge pages on request, when the launcher asks for them. */
    private static boolean hugePagesOnRequest() throws Exception {
        Path thp = Path.of("/sys/kernel/mm/transparent_hugepage/enabled");
        return Files.isReadable(thp) && Files.readString(thp).contains("[madvise]");
    }

    /**
     * JDK 17's dynamic dump keeps a method's "queued for compilation" flag (JDK-8306460): an
     * archive trained with the JIT on leaves the methods queued at exit interpreted for ever.
     * The launcher trains interpreted, and then uses that archive.
     */
    @Test
    void onJava17TheArchiveIsTrainedInterpretedAndThenUsed() throws Exception {
        setUp();
        run();
        List<String> calls = Files.readAllLines(log);
        assertEquals(2, calls.size(), calls::toString);
        String training = calls.get(0);
        assertTrue(training.matches("-Xint -XX:ArchiveClassesAtExit=\\S+ .*-jar \\S+raja-0-cli\\.jar render .*"),
                training);
        String use = calls.get(1);
        assertTrue(use.matches("-XX:SharedArchiveFile=\\S+\\.int\\.jsa .*-jar \\S+raja-0-cli\\.jar --version"), use);
        run(); // the archive is built once
        assertEquals(3, Files.readAllLines(log).size());
    }

    /**
     * On Java 25 the AOT cache is trained by {@link TrainCache}: a big generated read, then the
     * README's render, from the class path of the jar that later runs with the cache.
     */
    @Test
    void onJava25TheCacheIsTrainedOnABigReadThenTheRender() throws Exception {
        setUp("25.0.3", "25.0.3+9-LTS");
        run();
        List<String> calls = Files.readAllLines(log);
        assertEquals(2, calls.size(), calls::toString);
        assertTrue(calls.get(0).matches("-XX:AOTCacheOutput=\\S+ .*-cp \\S+raja-0-cli\\.jar org\\.raja\\.cli\\.TrainCache"
                + " render \\S+nested-glass\\.raj .*"), calls.get(0));
        assertTrue(calls.get(1).matches("-XX:AOTCache=\\S+\\.aot .*-jar \\S+raja-0-cli\\.jar --version"), calls.get(1));
    }

    /** An archive of the same jar trained by an earlier launcher (with the JIT on) is deleted, never read. */
    @Test
    void aJitTrainedArchiveOfAnEarlierLauncherIsDeleted() throws Exception {
        setUp();
        Path jar = home.resolve("target").resolve("raja-0-cli.jar");
        long size = Files.size(jar);
        long mtime = Files.getLastModifiedTime(jar).toMillis() / 1000;
        Path old = Files.writeString(home.resolve("target").resolve(
                "raja-0-cli-" + size + "-" + mtime + "-17.0.15_6.jsa"), "old");
        run();
        assertFalse(Files.exists(old), "the JIT-trained archive is gone");
        String use = Files.readAllLines(log).get(1);
        assertFalse(use.contains(old.getFileName().toString()), use);
    }

    /** Performance flags: {@code RAJA_AOT=0} drops the archive, not the JIT, heap and huge-page flags. */
    @Test
    void withoutTheCacheThePerformanceFlagsStay() throws Exception {
        setUp();
        String err = run(Map.of("RAJA_AOT", "0"));
        assertEquals("", err);
        List<String> calls = Files.readAllLines(log);
        assertEquals(1, calls.size(), calls::toString);
        String use = calls.get(0);
        assertFalse(use.contains("SharedArchiveFile") || use.contains("AOTCache"), use);
        assertTrue(use.contains("-XX:CompileCommand=quiet -XX:CompileCommand=dontinline,"), use);
        assertEquals(hugePagesOnRequest(), use.contains("-XX:+UseTransparentHugePages"), use);
        assertTrue(use.contains(" -XX:NewSize=256m "), use);
        run(); // with the cache: the same flags, after the archive's
        String cached = Files.readAllLines(log).get(2);
        assertTrue(cached.matches("-XX:SharedArchiveFile=\\S+ .*-XX:CompileCommand=dontinline,\\S+ -jar .*"), cached);
        assertEquals(hugePagesOnRequest(), cached.contains("-XX:+UseTransparentHugePages"), cached);
        assertTrue(cached.contains(" -XX:NewSize=256m "), cached);
    }

    /** The first run trains the cache and says so in one line on stderr; later runs say nothing. */
    @Test
    void theFirstTrainingIsAnnouncedInOneLine() throws Exception {
        setUp();
        String first = run(Map.of());
        assertEquals(1, first.lines().count(), first);
        assertTrue(first.startsWith("raja: ") && first.contains("training the start-up cache"), first);
        assertEquals("", run(Map.of()));
    }
}
