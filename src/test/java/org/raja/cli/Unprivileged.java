package org.raja.cli;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.URISyntaxException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.Assumptions;
import org.raja.cli.MainTest.Run;

/**
 * Runs the command line as a user without privileges, for the tests of permissions (root may
 * write anything): in this JVM when the tests do not run as root; as {@code nobody} (uid
 * 65534, through {@code setpriv}) in a new JVM when they do, on a copy of the command line's
 * class path that nobody can read. Skips the test (an assumption) when neither is possible.
 */
final class Unprivileged {
    private static String classPath;

    private Unprivileged() {
    }

    /** @return whether the tests run as root */
    static boolean root() {
        return "root".equals(System.getProperty("user.name"));
    }

    /**
     * Lets nobody into a directory of the test (a {@code @TempDir} is its owner's only).
     *
     * @param dir the directory
     * @param perms its new permissions, e.g. {@code rwxrwxrwx}
     * @return the directory
     */
    static Path open(Path dir, String perms) throws IOException {
        return Files.setPosixFilePermissions(dir, PosixFilePermissions.fromString(perms));
    }

    /**
     * @param dir the working directory (for a new JVM)
     * @param args the arguments, with absolute paths
     * @return what the run did
     */
    static Run run(Path dir, String... args) throws Exception {
        if (!root()) {
            return MainTest.run(args);
        }
        Path setpriv = Stream.of("/usr/bin/setpriv", "/bin/setpriv").map(Path::of).filter(Files::isExecutable)
                .findFirst().orElse(null);
        Assumptions.assumeTrue(setpriv != null, "running as root without setpriv: cannot test as another user");
        List<String> cmd = new ArrayList<>(List.of(setpriv.toString(), "--reuid=65534", "--regid=65534",
                "--clear-groups", Path.of(System.getProperty("java.home"), "bin", "java").toString(), "-Xmx256m",
                "-XX:-UsePerfData", "-cp", classPath(), Main.class.getName()));
        cmd.addAll(List.of(args));
        Process p = new ProcessBuilder(cmd).directory(dir.toFile()).start();
        CompletableFuture<byte[]> out = CompletableFuture.supplyAsync(() -> readAll(p.getInputStream()));
        byte[] err = p.getErrorStream().readAllBytes();
        Assumptions.assumeTrue(p.waitFor(120, TimeUnit.SECONDS), "the unprivileged JVM did not end");
        String e = new String(err, StandardCharsets.UTF_8);
        Assumptions.assumeFalse(e.contains("setpriv:"), () -> "setpriv failed: " + e);
        return new Run(p.exitValue(), new String(out.get(), StandardCharsets.UTF_8), e);
    }

    private static byte[] readAll(java.io.InputStream in) {
        try {
            return in.readAllBytes();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** The command line's classes and libraries, copied where nobody can read them (once per JVM). */
    private static synchronized String classPath() throws IOException, URISyntaxException {
        if (classPath == null) {
            Path dir = Files.createTempDirectory("raja-unprivileged");
            open(dir, "rwxr-xr-x");
            Runtime.getRuntime().addShutdownHook(new Thread(() -> deleteTree(dir)));
            for (Class<?> c : new Class<?>[] {Main.class, picocli.CommandLine.class,
                org.apache.commons.math3.util.FastMath.class, me.tongfei.progressbar.ProgressBar.class,
                org.jline.terminal.Terminal.class}) {
                Path from = Path.of(c.getProtectionDomain().getCodeSource().getLocation().toURI());
                Path to = dir.resolve(from.getFileName().toString());
                try (Stream<Path> all = Files.walk(from)) {
                    for (Path f : (Iterable<Path>) all::iterator) {
                        Path t = to.resolve(from.relativize(f).toString());
                        if (Files.isDirectory(f)) {
                            Files.createDirectories(t);
                            open(t, "rwxr-xr-x");
                        } else {
                            Files.copy(f, t, StandardCopyOption.REPLACE_EXISTING);
                            open(t, "rw-r--r--");
                        }
                    }
                }
            }
            try (Stream<Path> s = Files.list(dir)) {
                classPath = String.join(":", s.map(Path::toString).toList());
            }
        }
        return classPath;
    }

    private static void deleteTree(Path dir) {
        try (Stream<Path> s = Files.walk(dir)) {
            s.sorted(Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
        } catch (IOException e) {
            // a temporary directory
        }
    }
}
