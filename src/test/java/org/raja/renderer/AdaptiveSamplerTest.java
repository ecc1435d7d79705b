package org.raja.renderer;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.HashSet;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.raja.golden.CsgScene;

class AdaptiveSamplerTest {

    /** A colour varying everywhere, so that every square differs from its neighbours. */
    private static final Sampler.SampleTracer RAMP = (x, y, acc) -> {
        acc[0] += 0.9 * x; // differs on clamped values
        acc[1] += 5 * y; // unclamped, averaged as such
        acc[2] += 0.5;
    };

    @Test
    void rejectsBadArguments() {
        assertThrows(IllegalArgumentException.class, () -> new AdaptiveSampler(0, 0.1));
        assertThrows(IllegalArgumentException.class, () -> new AdaptiveSampler(AdaptiveSampler.MAX_LEVEL + 1, 0.1));
        assertThrows(IllegalArgumentException.class, () -> new AdaptiveSampler(2, Double.NaN));
        AdaptiveSampler s = new AdaptiveSampler(3, 0.25);
        assertEquals(3, s.getMaxLevel());
        assertEquals(0.25, s.getThreshold());
    }

    @Test
    void flatPixelTracesCornersAndCentreOnly() {
        Set<String> points = new HashSet<>();
        int[] calls = {0};
        double[] out = new double[3];
        new AdaptiveSampler(4, 0.1).pixel(3, 2, 10, 8, (x, y, acc) -> {
            calls[0]++;
            points.add(x + "," + y);
            acc[0] += 0.3;
            acc[1] += 2; // unclamped, averaged as such
            acc[2] += 0;
        }, out);
        assertEquals(5, calls[0]);
        assertTrue(points.contains(0.3 + "," + 0.25));
        assertTrue(points.contains(0.4 + "," + 0.375));
        assertTrue(points.contains(0.35 + "," + 0.3125));
        assertArrayEquals(new double[] {0.3, 2, 0}, out, 1e-15);
    }

    @Test
    void thresholdZeroOnAVaryingImageEqualsTheUniformSubdivision() {
        for (int level = 1; level <= 4; level++) {
            int n = 1 << (level - 1); // squares per side
            for (int i = 0; i < 5; i++) {
                int j = 2 * i % 3;
                int[] calls = {0};
                double[] out = new double[3];
                new AdaptiveSampler(level, 0).pixel(i, j, 5, 3, (x, y, acc) -> {
                    calls[0]++;
                    RAMP.trace(x, y, acc);
                }, out);
                double[] expected = new double[3];
                for (int a = 0; a < n; a++) {
                    for (int b = 0; b < n; b++) {
                        double x0 = (i + (double) a / n) / 5;
                        double x1 = (i + (a + 1.0) / n) / 5;
                        double y0 = (j + (double) b / n) / 3;
                        double y1 = (j + (b + 1.0) / n) / 3;
                        double[] c = new double[3];
                        RAMP.trace(x0, y0, c);
                        RAMP.trace(x1, y0, c);
                        RAMP.trace(x0, y1, c);
                        RAMP.trace(x1, y1, c);
                        double[] m = new double[3];
                        RAMP.trace((x0 + x1) / 2, (y0 + y1) / 2, m);
                        for (int k = 0; k < 3; k++) {
                            expected[k] += (c[k] / 8 + m[k] / 2) / (n * n);
                        }
                    }
                }
                assertArrayEquals(expected, out, 1e-12, "level " + level);
                assertArrayEquals(value(new AdaptiveSampler(level, -1), i, j, 5, 3, RAMP), out, 1e-12);
                // 5 rays, then 8 (4 edge midpoints, 4 centres) per cut square; the midpoint of
                // an edge between two cut siblings is traced by both (nothing is cached)
                assertEquals(5 + 8 * (n * n - 1) / 3, calls[0], "level " + level);
                assertTrue(calls[0] >= (n + 1) * (n + 1) + n * n);
                // and the mean is the pixel centre's colour on a linear image
                assertEquals(0.9 * (i + 0.5) / 5, out[0], 1e-12);
            }
        }
    }

    @Test
    void subdividesOnlyWhereTheImageChanges() {
        // an edge at x = 0.5 inside pixel 0 of a 1-pixel-wide image: level 3 cuts along it
        int[] calls = {0};
        double[] out = new double[3];
        new AdaptiveSampler(3, 0.1).pixel(0, 0, 1, 1, (x, y, acc) -> {
            calls[0]++;
            acc[0] += x < 0.3 ? 1 : 0;
        }, out);
        // level 1: 5; level 2: 8 more; level 3: only the two left quarters straddle the edge
        assertEquals(5 + 8 + 2 * 8, calls[0]);
        assertEquals(0.3, out[0], 0.07);
    }

    @Test
    void isDeterministicAndRegionIndependent() {
        Scene scene = CsgScene.build();
        AdaptiveSampler s = new AdaptiveSampler(3, 0.1);
        RenderOptions o = RenderOptions.builder().size(40, 30).sampler(s).threads(3).build();
        BufferedImage a = new Renderer(o).render(scene);
        BufferedImage b = new Renderer(o.toBuilder().threads(1).build()).render(scene);
        assertImagesEqual(a, b);
        AdvancedRayTracer tracer = new AdvancedRayTracer(scene.getWorld(), o.getDepth(), o.getAccuracy());
        TraceContext ctx = new TraceContext();
        for (int j = 0; j < 30; j += 7) {
            for (int i = 0; i < 40; i += 3) {
                double[] c = value(s, i, j, 40, 30, (x, y, acc) -> tracer.trace(scene.getCamera().ray(x, y), ctx, acc));
                assertEquals(a.getRGB(i, j) & 0xffffff, Renderer.toPixel(c), "pixel " + i + ", " + j);
            }
        }
    }

    @Test
    void tracesBetweenFiveAndTheFullSubdivisionPerPixel() {
        for (int level = 1; level <= 3; level++) {
            int n = 1 << (level - 1);
            TraceStatistics st = new TraceStatistics();
            new Renderer(RenderOptions.builder().size(20, 15).sampler(new AdaptiveSampler(level, 0.1)).threads(2).build())
                    .render(CsgScene.build(), st);
            long pixels = 20L * 15;
            assertTrue(st.getPrimary() <= pixels * (5 + 8 * (n * n - 1) / 3), "level " + level);
            if (level == 1) {
                assertTrue(st.getPrimary() <= 5 * pixels);
            } else {
                assertTrue(st.getPrimary() > 5 * pixels * 0.5, "level " + level); // some primary rays miss the cut
            }
        }
    }

    static double[] value(Sampler s, int i, int j, int w, int h, Sampler.SampleTracer t) {
        double[] out = new double[3];
        s.pixel(i, j, w, h, t, out);
        return out;
    }

    static void assertImagesEqual(BufferedImage a, BufferedImage b) {
        assertEquals(a.getWidth(), b.getWidth());
        assertEquals(a.getHeight(), b.getHeight());
        for (int y = 0; y < a.getHeight(); y++) {
            for (int x = 0; x < a.getWidth(); x++) {
                assertEquals(a.getRGB(x, y), b.getRGB(x, y), "pixel " + x + ", " + y);
            }
        }
    }
}
