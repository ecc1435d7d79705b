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
 *
 * <p>Nobody must reach what it is given, wherever the checkout is: a clone in root's home
 * (mode 700), or below any directory others cannot enter, holds files nobody cannot read,
 * such as the shipped scenes. A test gives nobody a copy ({@link #readable}), in a directory
 * of its own that nobody can read; and {@link #run} skips the test, saying which directory
 * bars the way, when the JVM, the class path, the working directory or an argument outside
 * the test's own directory lies beyond a directory nobody cannot enter.
 */
final class Unprivileged {
    /** The user and group the command line runs as, when the tests run as root. */
    static final int NOBODY = 65534;

    private static String classPath;
    /** Where the copies for nobody are made (once per JVM), readable by all. */
    private static Path base;
    private static int copies;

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
        Path java = Path.of(System.getProperty("java.home"), "bin", "java");
        String cp = classPath();
        assumeReachable(java, "the JVM");
        for (String entry : cp.split(":")) {
            assumeReachable(Path.of(entry), "the class path");
        }
        assumeReachable(dir.resolve("."), "the working directory");
        for (String a : args) {
            Path p = a.startsWith("/") ? Path.of(a).normalize() : null;
            if (p != null && !p.startsWith(dir.toAbsolutePath().normalize())) {
                // the test's own directory is its business (it may bar nobody on purpose); the rest is not
                assumeReachable(p, "the argument " + a);
            }
        }
        List<String> cmd = new ArrayList<>(List.of(setpriv.toString(), "--reuid=" + NOBODY, "--regid=" + NOBODY,
                "--clear-groups", java.toString(), "-Xmx256m", "-XX:-UsePerfData", "-cp", cp, Main.class.getName()));
        cmd.addAll(List.of(args));
        Process p = new ProcessBuilder(cmd).directory(dir.toFile()).start();
        CompletableFuture<byte[]> out = CompletableFuture.supplyAsync(() -> readAll(p.getInputStream()));
        byte[] err = p.getErrorStream().readAllBytes();
        Assumptions.assumeTrue(p.waitFor(120, TimeUnit.SECONDS), "the unprivileged JVM did not end");
        String e = new String(err, StandardCharsets.UTF_8);
        Assumptions.assumeFalse(e.contains("setpriv:"), () -> "setpriv failed: " + e);
        return new Run(p.exitValue(), new String(out.get(), StandardCharsets.UTF_8), e);
    }

    /**
     * A copy of a file that nobody can read, in a directory of its own that nobody can reach
     * (the file itself when the tests do not run as root: this JVM reads it).
     *
     * @param file a file of the checkout, e.g. a shipped scene
     * @return the copy, with the same file name
     */
    static synchronized Path readable(Path file) throws IOException {
        if (!root()) {
            return file;
        }
        Path d = Files.createDirectory(base().resolve("files-" + copies++));
        open(d, "rwxr-xr-x");
        Path copy = Files.copy(file, d.resolve(file.getFileName().toString()));
        open(copy, "rw-r--r--");
        return copy;
    }

    /**
     * Skips the test unless nobody can reach a path: every directory above it must let nobody
     * search it (the permission bits of the owner, the group or others, as they apply to uid and
     * gid 65534; ACLs are not read).
     *
     * @param p an absolute path
     * @param what what it is, for the reason
     */
    static void assumeReachable(Path p, String what) {
        Path barred = barring(p.toAbsolutePath().normalize());
        Assumptions.assumeTrue(barred == null, () -> "nobody (uid " + NOBODY + ") cannot reach " + what + ", " + p
                + ": it may not enter " + barred + " (mode " + mode(barred) + "), as in a checkout below a home "
                + "of mode 700; give it a copy (Unprivileged.readable) or run the tests from elsewhere");
    }

    /** The first directory above p that nobody may not search, or null. */
    static Path barring(Path p) {
        for (Path d = p.getParent(); d != null; d = d.getParent()) {
            if (!searchable(d)) {
                return d;
            }
        }
        return null;
    }

    private static boolean searchable(Path d) {
        try {
            java.util.Map<String, Object> a = Files.readAttributes(d, "unix:mode,uid,gid");
            int mode = (Integer) a.get("mode");
            int bit = (Integer) a.get("uid") == NOBODY ? 0100 : (Integer) a.get("gid") == NOBODY ? 0010 : 0001;
            return (mode & bit) != 0;
        } catch (IOException | UnsupportedOperationException e) {
            return true; // not known: let the run say
        }
    }

    private static String mode(Path d) {
        try {
            return Integer.toOctalString((Integer) Files.getAttribute(d, "unix:mode") & 07777);
        } catch (IOException | RuntimeException e) {
            return "?";
        }
    }

    /** The directory of the copies for nobody, readable by all, removed when the JVM ends. */
    private static synchronized Path base() throws IOException {
        if (base == null) {
            Path d = Files.createTempDirectory("raja-unprivileged");
            open(d, "rwxr-xr-x");
            Runtime.getRuntime().addShutdownHook(new Thread(() -> deleteTree(d)));
            base = d;
        }
        return base;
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
            Path dir = Files.createDirectory(base().resolve("classes"));
            open(dir, "rwxr-xr-x");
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
