package org.raja.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.raja.cli.MainTest.original;
import static org.raja.cli.MainTest.run;

import java.nio.file.Path;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.raja.golden.Conformance;
import org.raja.io.SceneReader;
import org.raja.renderer.AdaptiveSampler;
import org.raja.renderer.DiadicSampler;
import org.raja.renderer.GridSampler;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.SobolSampler;
import org.raja.scene.Scene;

/** {@code raja render --sampler ... -a ... --threshold ...}: the sampler options of the command line. */
@Conformance
class SamplerOptionsTest {
    private static final Path CSG = original("csg.raj");
    private static Scene csg;

    @TempDir
    Path dir;

    @BeforeAll
    static void readScene() {
        csg = SceneReader.standard().read(CSG);
    }

    private int[] rendered(String... extra) throws Exception {
        Path out = dir.resolve("out" + System.nanoTime() + ".png");
        String[] args = new String[extra.length + 6];
        args[0] = "render";
        args[1] = CSG.toString();
        args[2] = "-r";
        args[3] = "24x18";
        args[4] = "-q";
        args[5] = "-o" + out;
        System.arraycopy(extra, 0, args, 6, extra.length);
        MainTest.Run r = run(args);
        assertEquals(0, r.code(), r::toString);
        return RenderCommandTest.pixels(RenderCommandTest.readPng(out));
    }

    private static int[] expected(org.raja.renderer.Sampler s) {
        return RenderCommandTest.expected(csg, RenderOptions.builder().size(24, 18).sampler(s));
    }

    @Test
    void eachSamplerGivesTheLibrarysPixels() throws Exception {
        assertArrayEquals(expected(new GridSampler(3)), rendered("-a", "3"));
        assertArrayEquals(expected(new GridSampler(3)), rendered("--sampler", "grid", "-a", "3"));
        assertArrayEquals(expected(DiadicSampler.INSTANCE), rendered("--sampler", "diadic"));
        assertArrayEquals(expected(new AdaptiveSampler(3, 0.25)),
                rendered("--sampler", "adaptive", "-a", "3", "--threshold", "0.25"));
        assertArrayEquals(expected(new AdaptiveSampler(2, AdaptiveSampler.DEFAULT_THRESHOLD)),
                rendered("--sampler", "ADAPTIVE", "-a", "2"));
        assertArrayEquals(expected(new SobolSampler(2)), rendered("--sampler", "sobol", "-a", "2"));
        assertArrayEquals(expected(new SobolSampler(2)), rendered("--sampler", "sobol"));
    }

    @Test
    void badCombinationsExitTwo() {
        String[][] bad = {
            {"--sampler", "nope"}, {"--sampler", "adaptive", "--threshold", "-1"},
            {"--sampler", "grid", "--threshold", "0.1"}, {"--sampler", "basic", "-a", "3"},
            {"--sampler", "sobol", "-D"}, {"--sampler", "adaptive", "-a", "99"}, {"-a", "4", "--threshold", "0.2"},
        };
        for (String[] b : bad) {
            String[] args = new String[b.length + 5];
            args[0] = "render";
            args[1] = CSG.toString();
            args[2] = "-q";
            args[3] = "-o";
            args[4] = dir.resolve("bad.png").toString();
            System.arraycopy(b, 0, args, 5, b.length);
            MainTest.Run r = run(args);
            assertEquals(2, r.code(), r::toString);
            r.assertNoStackTrace();
            assertTrue(r.err().startsWith("raja: "), r::toString);
            if (b[0].equals("-a")) { // -a alone is the grid, even though the default is adaptive
                assertTrue(r.err().contains("add --sampler adaptive"), r::toString);
            }
        }
    }
}
