package org.raja.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.raja.cli.MainTest.run;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.raja.cli.MainTest.Run;

/** {@code raja render --solver fast|robust}: the quartic solver of every torus of the scene. */
class TorusSolverOptionTest {
    static final Path SCENE = Path.of(System.getProperty("basedir", ".")).resolve("scenes").resolve("torus.raj");

    @TempDir
    Path dir;

    @Test
    void rendersWithEitherSolver() throws IOException {
        for (String s : new String[] {"fast", "robust", "ROBUST"}) {
            Path out = dir.resolve(s + ".png");
            Run r = run("render", SCENE.toString(), "-r", "40x30", "-q", "--solver", s, "-o", out.toString());
            assertEquals(0, r.code(), r::toString);
            assertTrue(Files.size(out) > 0);
        }
        Path out = dir.resolve("default.png");
        Run r = run("render", "-r", "8x6", "-q", "--solver", "robust", "-o", out.toString());
        assertEquals(0, r.code(), "the embedded scene, which has no torus: " + r);
    }

    @Test
    void anUnknownSolverIsAUsageError() {
        Run r = run("render", SCENE.toString(), "-r", "8x6", "-q", "--solver", "ferrari", "-o",
                dir.resolve("x.png").toString());
        assertEquals(Main.USAGE, r.code(), r::toString);
        assertTrue(r.err().contains("invalid value for --solver: expected fast or robust, found 'ferrari'"), r::toString);
        r.assertNoStackTrace();
        assertTrue(run("render", "--help").out().contains("--solver"), "documented in the help");
    }
}
