package org.raja.renderer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import org.junit.jupiter.api.Test;
import org.raja.golden.CsgScene;

class DiadicSamplerTest {

    @Test
    void isProgressiveAndSamplesLikeTheBasicSampler() {
        assertTrue(DiadicSampler.INSTANCE.isProgressive());
        double[] a = new double[3];
        double[] b = new double[3];
        DiadicSampler.INSTANCE.pixel(3, 4, 10, 9, (x, y, acc) -> {
            acc[0] += x;
            acc[1] += y;
        }, a);
        BasicSampler.INSTANCE.pixel(3, 4, 10, 9, (x, y, acc) -> {
            acc[0] += x;
            acc[1] += y;
        }, b);
        assertEquals(3.5 / 10, a[0], 0);
        assertEquals(4.5 / 9, a[1], 0);
        assertEquals(b[0], a[0], 0);
    }

    @Test
    void finalImageEqualsTheBasicOne() {
        // sizes that are and are not powers of two, so the coarse blocks overhang the edges
        for (int[] size : new int[][] {{64, 48}, {67, 41}, {1, 9}, {17, 1}}) {
            int w = size[0];
            int h = size[1];
            for (int threads : new int[] {1, 3}) {
                RenderOptions.Builder opt = RenderOptions.builder().size(w, h).threads(threads);
                RenderStatistics sb = new RenderStatistics();
                RenderStatistics sd = new RenderStatistics();
                BufferedImage basic = new Renderer(opt.build()).render(CsgScene.build(), sb);
                BufferedImage diadic = new Renderer(opt.sampler(DiadicSampler.INSTANCE).build()).render(CsgScene.build(), sd);
                for (int y = 0; y < h; y++) {
                    for (int x = 0; x < w; x++) {
                        assertEquals(basic.getRGB(x, y), diadic.getRGB(x, y),
                                w + "x" + h + " threads " + threads + " at " + x + ", " + y);
                    }
                }
                // the same rays, each traced once
                assertEquals((long) w * h, sd.getPrimary());
                assertEquals(sb.getTotal(), sd.getTotal());
            }
        }
    }
}
