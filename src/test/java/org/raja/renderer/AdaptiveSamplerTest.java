package org.raja.renderer;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.raja.golden.CsgScene;
import org.raja.image.ImageComparison;
import org.raja.scene.Scene;

@Tag("slow")
class AdaptiveSamplerTest {

    /** Black and white checkers of 0.37 pixel on a 10x8 image: detail finer than a pixel. */
    private static final Sampler.CoverageTracer FINE = (x, y, acc) -> {
        boolean white = ((int) Math.floor(x * 10 / 0.37) + (int) Math.floor(y * 8 / 0.37) & 1) == 0;
        acc[0] += white ? 1 : 0;
        acc[1] += white ? 3 : -1; // unclamped, averaged as such
        acc[2] += 0.5;
        return white;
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

    /** Renders a whole image as blocks of bw x bh pixels. */
    private static double[][] image(AdaptiveSampler s, int w, int h, int bw, int bh, Sampler.CoverageTracer t,
            int[] calls, float[] alpha) {
        double[][] img = new double[w * h][];
        Sampler.CoverageTracer counted = (x, y, acc) -> {
            calls[0]++;
            assertTrue(x >= 0 && x <= 1 && y >= 0 && y <= 1, "inside the image");
            return t.trace(x, y, acc);
        };
        for (int j0 = 0; j0 < h; j0 += bh) {
            for (int i0 = 0; i0 < w; i0 += bw) {
                s.block(i0, j0, Math.min(w, i0 + bw), Math.min(h, j0 + bh), w, h, counted, (i, j, c, a) -> {
                    assertEquals(null, img[j * w + i], "each pixel once");
                    img[j * w + i] = c.clone();
                    alpha[j * w + i] = a;
                });
            }
        }
        return img;
    }

    @Test
    void aFlatImageCostsOneRayPerPixel() {
        int[] calls = {0};
        float[] alpha = new float[80];
        double[][] img = image(new AdaptiveSampler(4, 0.1), 10, 8, 10, 8, (x, y, acc) -> {
            acc[0] += 0.3;
            acc[1] += 2 + 0.05 * x; // varies by less than the threshold
            return x < 2; // always
        }, calls, alpha);
        assertEquals(80, calls[0]);
        for (int k = 0; k < 80; k++) {
            assertEquals(0.3, img[k][0], 0);
            assertEquals(2.025, img[k][1], 0.025);
            assertEquals(1f, alpha[k]);
        }
    }

    @Test
    void theFirstSampleIsTheSobolPatternsFirstPoint() {
        // the same point as SobolSampler(1), hence inside the pixel and different per pixel
        List<double[]> seen = new ArrayList<>();
        for (int i = 0; i < 4; i++) {
            List<double[]> adaptive = new ArrayList<>();
            new AdaptiveSampler(1, 0.1).block(i, 2, i + 1, 3, 4, 5, (x, y, acc) -> {
                adaptive.add(new double[] {x, y});
                return true;
            }, (p, q, c, a) -> { });
            // the pixel and its ring of neighbours, within the image
            assertEquals(3 * (Math.min(3, i + 1) - Math.max(0, i - 1) + 1), adaptive.size());
            List<double[]> sobol = new ArrayList<>();
            new SobolSampler(1).pixel(i, 2, 4, 5, (x, y, acc) -> sobol.add(new double[] {x, y}), new double[3]);
            double[] own = adaptive.stream().filter(p -> Math.abs(p[0] - sobol.get(0)[0]) == 0
                    && Math.abs(p[1] - sobol.get(0)[1]) == 0).findFirst().orElse(null);
            assertTrue(own != null, "pixel " + i);
            assertTrue(own[0] * 4 >= i && own[0] * 4 < i + 1 && own[1] * 5 >= 2 && own[1] * 5 < 3);
            for (double[] p : seen) {
                assertTrue(p[0] != own[0] || p[1] != own[1]);
            }
            seen.add(own);
        }
    }

    @Test
    void aNegativeThresholdIsTheSobolSamplerExactly() {
        for (int level : new int[] {1, 2, 3, 4}) {
            AdaptiveSampler s = new AdaptiveSampler(level, -1);
            int[] calls = {0};
            double[][] img = image(s, 10, 8, 10, 8, FINE, calls, new float[80]);
            assertEquals(80 * level * level, calls[0], "level " + level);
            for (int j = 0; j < 8; j++) {
                for (int i = 0; i < 10; i++) {
                    double[] out = new double[3];
                    new SobolSampler(level).pixel(i, j, 10, 8, (x, y, acc) -> FINE.trace(x, y, acc), out);
                    assertArrayEquals(out, img[j * 10 + i], 0, "level " + level + ", pixel " + i + ", " + j);
                }
            }
        }
    }

    @Test
    void refinesThePixelsAroundAnEdgeOnly() {
        // a vertical edge at x = 0.45, through the middle of column 4 of a 10x4 image
        for (int level : new int[] {4, 8}) {
            int[] perPixel = new int[40];
            Sampler.CoverageTracer edge = (x, y, acc) -> {
                perPixel[(int) (y * 4) * 10 + (int) (x * 10)]++;
                acc[0] += x < 0.45 ? 1 : 0;
                return x < 0.45;
            };
            float[] alpha = new float[40];
            double[][] img = image(new AdaptiveSampler(level, 0.1), 10, 4, 10, 4, edge, new int[1], alpha);
            for (int j = 0; j < 4; j++) {
                // column 4 straddles the edge: 16 points that disagree, then level² at level 8
                assertEquals(level * level, perPixel[j * 10 + 4], "level " + level + ", row " + j);
                // columns 3 and 5 are refined when a neighbour's first sample lies across the
                // edge (at least one of them is): 16 points that agree; the others keep one ray
                int c3 = perPixel[j * 10 + 3];
                int c5 = perPixel[j * 10 + 5];
                assertTrue((c3 == 1 || c3 == 16) && (c5 == 1 || c5 == 16) && c3 + c5 > 2, c3 + ", " + c5);
                for (int i = 0; i < 10; i++) {
                    if (i < 3 || i > 5) {
                        assertEquals(1, perPixel[j * 10 + i], "pixel " + i + ", " + j);
                    }
                    double expected = i < 4 ? 1 : i > 4 ? 0 : 0.5;
                    double tolerance = i == 4 ? 1.0 / level : 0;
                    assertEquals(expected, img[j * 10 + i][0], tolerance, "pixel " + i + ", " + j);
                    assertEquals(expected, alpha[j * 10 + i], tolerance); // coverage
                }
            }
        }
    }

    @Test
    void aPixelDependsOnItsPositionOnlyWhateverTheBlock() {
        AdaptiveSampler s = new AdaptiveSampler(4, 0.1);
        int[] calls = {0};
        double[][] whole = image(s, 10, 8, 10, 8, FINE, calls, new float[80]);
        assertTrue(calls[0] > 80 && calls[0] < 80 * 16, "fine detail refined: " + calls[0]);
        for (int[] b : new int[][] {{1, 1}, {3, 2}, {4, 8}, {7, 5}}) {
            double[][] blocks = image(s, 10, 8, b[0], b[1], FINE, new int[1], new float[80]);
            for (int k = 0; k < 80; k++) {
                assertArrayEquals(whole[k], blocks[k], 0, "blocks " + b[0] + "x" + b[1] + ", pixel " + k);
            }
        }
        for (int k = 0; k < 80; k++) {
            double[] out = new double[3];
            s.pixel(k % 10, k / 10, 10, 8, (x, y, acc) -> FINE.trace(x, y, acc), out);
            assertArrayEquals(whole[k], out, 0);
        }
    }

    @Test
    void rendersTheSameImageWhateverTheThreadsAndRegion() {
        Scene scene = CsgScene.build();
        AdaptiveSampler s = new AdaptiveSampler(3, 0.1);
        RenderOptions o = RenderOptions.builder().size(70, 50).sampler(s).threads(3).build();
        BufferedImage a = new Renderer(o).render(scene);
        assertImagesEqual(a, new Renderer(o.toBuilder().threads(1).build()).render(scene));
        BufferedImage r = new Renderer(o.toBuilder().region(13, 9, 40, 35).build()).render(scene);
        for (int y = 0; y < 35; y++) {
            for (int x = 0; x < 40; x++) {
                assertEquals(a.getRGB(13 + x, 9 + y), r.getRGB(x, y), "pixel " + x + ", " + y);
            }
        }
    }

    @Test
    void beatsTheGridOfItsLevelWithFewerRays() {
        // The speed-accuracy goal at a small size: against a 16x16 grid reference of csg, adaptive -a 4
        // is at least as close as the 4x4 grid, with fewer rays (74% of them at 120x90, where
        // edges and the horizon cover more of the image; 35% of the time at 640x480, measured
        // by raja tradeoff in docs/tradeoff.md)
        Scene scene = CsgScene.build();
        RenderOptions base = RenderOptions.builder().size(120, 90).threads(2).build();
        BufferedImage reference = new Renderer(base.toBuilder().sampler(new GridSampler(16)).build()).render(scene);
        RenderStatistics gridRays = new RenderStatistics();
        BufferedImage grid = new Renderer(base.toBuilder().sampler(new GridSampler(4)).build()).render(scene, gridRays);
        RenderStatistics adaptiveRays = new RenderStatistics();
        BufferedImage adaptive = new Renderer(base.toBuilder()
                .sampler(new AdaptiveSampler(4, AdaptiveSampler.DEFAULT_THRESHOLD)).build()).render(scene, adaptiveRays);
        double gridPsnr = ImageComparison.filteredPsnr(reference, grid);
        double adaptivePsnr = ImageComparison.filteredPsnr(reference, adaptive);
        assertTrue(adaptivePsnr >= gridPsnr, adaptivePsnr + " dB against the grid's " + gridPsnr);
        assertTrue(adaptiveRays.getTotal() < gridRays.getTotal(),
                adaptiveRays.getTotal() + " rays against the grid's " + gridRays.getTotal());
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
