package org.raja.renderer;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.raja.golden.CsgScene;
import org.raja.image.Quantization;
import org.raja.scene.Scene;

class SobolSamplerTest {

    @Test
    void levelMustLieBetweenOneAndTheMaximum() {
        assertThrows(IllegalArgumentException.class, () -> new SobolSampler(0));
        assertThrows(IllegalArgumentException.class, () -> new SobolSampler(SobolSampler.MAX_LEVEL + 1));
        assertEquals(4, new SobolSampler(4).getLevel());
    }

    private static List<double[]> samples(SobolSampler s, int i, int j, int w, int h) {
        List<double[]> calls = new ArrayList<>();
        double[] out = new double[3];
        s.pixel(i, j, w, h, (x, y, acc) -> {
            calls.add(new double[] {x, y});
            acc[0] += 3; // unclamped
        }, out);
        assertEquals(3, out[0], 1e-15);
        return calls;
    }

    @Test
    void tracesLevelSquaredRaysInsideThePixel() {
        for (int level : new int[] {1, 2, 4}) {
            SobolSampler s = new SobolSampler(level);
            for (int i = 0; i < 9; i += 4) {
                for (int j = 0; j < 7; j += 3) {
                    List<double[]> c = samples(s, i, j, 9, 7);
                    assertEquals(level * level, c.size());
                    for (double[] p : c) {
                        double u = p[0] * 9 - i;
                        double v = p[1] * 7 - j;
                        assertTrue(u >= 0 && u < 1 + 1e-12 && v >= 0 && v < 1 + 1e-12, "inside the pixel");
                    }
                }
            }
        }
    }

    @Test
    void isDeterministicAndDiffersBetweenNeighbours() {
        SobolSampler s = new SobolSampler(2);
        List<double[]> a = samples(s, 5, 5, 10, 10);
        List<double[]> b = samples(new SobolSampler(2), 5, 5, 10, 10);
        for (int k = 0; k < a.size(); k++) {
            assertArrayEquals(a.get(k), b.get(k), 0);
        }
        List<double[]> n = samples(s, 6, 5, 10, 10);
        boolean sameOffsets = true;
        for (int k = 0; k < a.size(); k++) {
            sameOffsets &= Math.abs(n.get(k)[0] - a.get(k)[0] - 0.1) < 1e-12 && Math.abs(n.get(k)[1] - a.get(k)[1]) < 1e-12;
        }
        assertFalse(sameOffsets, "neighbours share a pattern");
    }

    @Test
    void renderIsRegionIndependentAndCountsRays() {
        Scene scene = CsgScene.build();
        SobolSampler s = new SobolSampler(2);
        RenderOptions o = RenderOptions.builder().size(32, 24).sampler(s).threads(2).build();
        RenderStatistics st = new RenderStatistics();
        BufferedImage a = new Renderer(o).render(scene, st);
        assertTrue(st.getPrimary() <= 32L * 24 * 4 && st.getPrimary() > 0);
        AdaptiveSamplerTest.assertImagesEqual(a, new Renderer(o.toBuilder().threads(1).build()).render(scene));
        AdvancedRayTracer tracer = new AdvancedRayTracer(scene.getWorld(), o.getDepth(), o.getAccuracy());
        TraceContext ctx = new TraceContext();
        for (int j = 0; j < 24; j += 5) {
            for (int i = 0; i < 32; i += 3) {
                double[] c = AdaptiveSamplerTest.value(s, i, j, 32, 24,
                        (x, y, acc) -> tracer.trace(scene.getCamera().ray(x, y), ctx, acc));
                assertEquals(a.getRGB(i, j) & 0xffffff, Quantization.toPixel(c), "pixel " + i + ", " + j);
            }
        }
    }
}
