package org.raja.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.opentest4j.TestAbortedException;

/**
 * The tests that run the command line as nobody do not depend on where the checkout is (issue
 * 24, item 10): a clone in root's home (mode 700) made
 * {@code OutputFilesCliTest.aWritableFileInAnUnwritableDirectoryIsWrittenInPlaceAsTheShellWould}
 * fail with "cannot read file: permission denied", nobody being unable to reach the shipped
 * scene. Here a "checkout" is a private directory outside the test's own.
 */
class UnprivilegedTest {
    private static final Path SCENE = Path.of("scenes", "nested-glass.raj").toAbsolutePath();

    @TempDir
    Path dir;

    private Path home;
    private Path scene;

    @BeforeEach
    void setUp() throws IOException {
        Assumptions.assumeTrue(Unprivileged.root(), "not root: the command line runs in this JVM, as this user");
        home = Files.createTempDirectory("raja-private-home"); // mode 700, as root's home
        scene = Files.copy(SCENE, Files.createDirectories(home.resolve("raja").resolve("scenes")).resolve("s.raj"));
        Unprivileged.open(home.resolve("raja"), "rwxr-xr-x");
        Unprivileged.open(home.resolve("raja").resolve("scenes"), "rwxr-xr-x");
        Unprivileged.open(dir, "rwxr-xr-x");
    }

    @AfterEach
    void tearDown() throws IOException {
        if (home != null) {
            try (Stream<Path> s = Files.walk(home)) {
                s.sorted(Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
            }
        }
    }

    @Test
    void aPrivateDirectoryAboveAFileIsFound() {
        assertEquals(home, Unprivileged.barring(scene));
        assertNull(Unprivileged.barring(dir.resolve("x.png")), "the temporary directory is open to all");
    }

    /** Before: the run went ahead and failed ("cannot read file: permission denied"), failing the test. */
    @Test
    void anArgumentNobodyCannotReachSkipsTheTestSayingWhy() {
        TestAbortedException e = assertThrows(TestAbortedException.class,
                () -> Unprivileged.run(dir, "check", scene.toString()));
        assertTrue(e.getMessage().contains("nobody (uid 65534) cannot reach the argument " + scene + ", " + scene
                + ": it may not enter " + home + " (mode 700)"), e.getMessage());
    }

    @Test
    void aCopyIsReadableByNobody() throws Exception {
        Path copy = Unprivileged.readable(scene);
        assertEquals(scene.getFileName(), copy.getFileName());
        assertNull(Unprivileged.barring(copy));
        MainTest.Run r = Unprivileged.run(dir, "check", copy.toString());
        assertEquals(0, r.code(), r::toString);
        assertTrue(r.out().startsWith(copy + ": OK"), r::toString);
    }
}
