package org.raja.renderer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import org.junit.jupiter.api.Test;
import org.raja.NestedScene;
import org.raja.golden.CsgScene;
import org.raja.image.QuantizationTest;

class RendererTest {

    @Test
    void imageDoesNotDependOnTheThreadCount() {
        for (int[] size : new int[][] {{80, 60}, {3, 50}}) {
            RenderOptions.Builder b = RenderOptions.builder().size(size[0], size[1]);
            BufferedImage one = new Renderer(b.threads(1).build()).render(CsgScene.build());
            BufferedImage three = new Renderer(b.threads(3).build()).render(CsgScene.build());
            BufferedImage seven = new Renderer(b.threads(7).build()).render(new NestedScene().scene());
            BufferedImage oneNested = new Renderer(b.threads(1).build()).render(new NestedScene().scene());
            int distinct = 0;
            for (int y = 0; y < size[1]; y++) {
                for (int x = 0; x < size[0]; x++) {
                    assertEquals(one.getRGB(x, y), three.getRGB(x, y), "at " + x + ", " + y);
                    assertEquals(oneNested.getRGB(x, y), seven.getRGB(x, y), "at " + x + ", " + y);
                    if (one.getRGB(x, y) != one.getRGB(0, 0)) {
                        distinct++;
                    }
                }
            }
            assertTrue(distinct > size[0] * size[1] / 10, "the image shows something");
        }
    }

    @Test
    void imageHasTheRequestedSizeAndStatisticsAddUp() {
        RenderStatistics st = new RenderStatistics();
        BufferedImage img = new Renderer(RenderOptions.builder().size(31, 17).threads(4).build())
                .render(CsgScene.build(), st);
        assertEquals(31, img.getWidth());
        assertEquals(17, img.getHeight());
        assertEquals(31 * 17, st.getPrimary());
        assertEquals(st.getPrimary() + st.getShadow() + st.getReflected() + st.getRefracted(), st.getTotal());
        assertTrue(st.getShadow() > 0 && st.getReflected() > 0);
    }

    @Test
    void pixelsAreTheQuantisedTracedColours() {
        // Renderer = camera ray through the pixel centre, traced, quantised by toPixel.
        org.raja.scene.Scene scene = CsgScene.build();
        int w = 20;
        int h = 15;
        BufferedImage img = new Renderer(RenderOptions.builder().size(w, h).threads(2).build()).render(scene);
        AdvancedRayTracer t = new AdvancedRayTracer(scene.getWorld(), AdvancedRayTracer.DEFAULT_DEPTH, 1);
        for (int j = 0; j < h; j++) {
            for (int i = 0; i < w; i++) {
                org.raja.RGB c = t.trace(scene.getCamera().ray((i + 0.5) / w, (j + 0.5) / h));
                int expected = QuantizationTest.singlePrecision(c.getRed()) << 16 | QuantizationTest.singlePrecision(c.getGreen()) << 8
                        | QuantizationTest.singlePrecision(c.getBlue());
                assertEquals(expected, img.getRGB(i, j) & 0xFFFFFF, "at " + i + ", " + j);
            }
        }
    }
}
