package org.raja.renderer;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.raja.InvalidArgumentException;

/** The option texts both front ends parse: each refusal names its option. */
class RenderArgumentsTest {

    private static void refused(String option, String start, Runnable parse) {
        InvalidArgumentException e = assertThrows(InvalidArgumentException.class, parse::run);
        assertEquals(option, e.getArgument());
        assertTrue(e.getMessage().startsWith(start), e.getMessage());
    }

    @Test
    void sizesAndFrames() {
        assertArrayEquals(new int[] {64, 48}, RenderArguments.resolution(" 64 X 48 "));
        refused("-r", "invalid value for -r: expected WxH", () -> RenderArguments.resolution("64x0"));
        refused("-r", "invalid value for -r: expected WxH", () -> RenderArguments.resolution("64"));
        assertArrayEquals(new int[] {3, 7}, RenderArguments.frames("3..7"));
        assertArrayEquals(new int[] {5, 5}, RenderArguments.frames("5"));
        refused("--frames", "invalid value for --frames: expected A..B", () -> RenderArguments.frames("7..3"));
        assertEquals("f-0012.png", RenderArguments.frameName("f-%04d.png", 12));
        refused("-o", "invalid value for -o: 'f-%s-%d.png' is not a pattern",
                () -> RenderArguments.frameName("f-%s-%d.png", 1));
    }

    @Test
    void theSamplerTheOptionsChoose() {
        assertEquals("adaptive", RenderArguments.samplerName(null, false, null, false));
        assertEquals("basic", RenderArguments.samplerName(null, false, 1, false));
        assertEquals("grid", RenderArguments.samplerName(null, false, 4, false));
        assertEquals("diadic", RenderArguments.samplerName(null, true, 4, false));
        assertEquals("sobol", RenderArguments.samplerName(" Sobol ", false, 4, false));
        refused("--threshold", "--threshold applies to --sampler adaptive only (-a N alone",
                () -> RenderArguments.samplerName(null, false, 4, true));
        refused("-D", "-D (diadic) cannot be combined with --sampler grid",
                () -> RenderArguments.samplerName("grid", true, null, false));
        refused("-a", "--sampler basic traces one ray per pixel: drop -a 4",
                () -> RenderArguments.samplerName("basic", false, 4, false));
    }
}
