package org.raja.renderer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.raja.golden.CsgScene;

class GridSamplerTest {

    @Test
    void levelMustLieBetweenOneAndTheMaximum() {
        assertThrows(IllegalArgumentException.class, () -> new GridSampler(0));
        assertThrows(IllegalArgumentException.class, () -> new GridSampler(-1));
        assertThrows(IllegalArgumentException.class, () -> new GridSampler(GridSampler.MAX_LEVEL + 1));
        assertEquals(GridSampler.MAX_LEVEL, new GridSampler(GridSampler.MAX_LEVEL).getLevel());
    }

    @Test
    void samplesTheRegularSubgridAndAveragesUnclampedColours() {
        for (int level = 1; level <= 5; level++) {
            GridSampler s = new GridSampler(level);
            int w = 13;
            int h = 7;
            for (int i = 0; i < w; i += 4) {
                for (int j = 0; j < h; j += 3) {
                    List<double[]> calls = new ArrayList<>();
                    double[] out = {5, 5, 5};
                    s.pixel(i, j, w, h, (x, y, acc) -> {
                        calls.add(new double[] {x, y});
                        acc[0] += 3 * x; // unclamped: far above 1
                        acc[1] += y;
                        acc[2] += 2;
                    }, out);
                    assertEquals(level * level, calls.size());
                    int k = 0;
                    for (int kx = 0; kx < level; kx++) {
                        for (int ky = 0; ky < level; ky++) {
                            double ex = (double) i / w + (kx + 0.5) / (level * w);
                            double ey = (double) j / h + (ky + 0.5) / (level * h);
                            boolean found = false;
                            for (double[] c : calls) {
                                found |= Math.abs(c[0] - ex) < 1e-15 && Math.abs(c[1] - ey) < 1e-15;
                            }
                            assertEquals(true, found, "sample " + kx + ", " + ky);
                            k++;
                        }
                    }
                    // the mean of the sub-grid is the pixel centre
                    assertEquals(3 * (i + 0.5) / w, out[0], 1e-14);
                    assertEquals((j + 0.5) / h, out[1], 1e-14);
                    assertEquals(2, out[2], 1e-15);
                }
            }
        }
    }

    @Test
    void rendererTracesLevelSquaredPrimaryRaysPerPixel() {
        for (int level : new int[] {1, 2, 3}) {
            RenderStatistics st = new RenderStatistics();
            new Renderer(RenderOptions.builder().size(20, 15).sampler(new GridSampler(level)).threads(2).build())
                    .render(CsgScene.build(), st);
            assertEquals(20L * 15 * level * level, st.getPrimary(), "level " + level);
        }
    }

    @Test
    void levelOneIsTheBasicSampler() {
        RenderOptions.Builder b = RenderOptions.builder().size(24, 18).threads(1);
        java.awt.image.BufferedImage basic = new Renderer(b.build()).render(CsgScene.build());
        java.awt.image.BufferedImage grid = new Renderer(b.sampler(new GridSampler(1)).build()).render(CsgScene.build());
        for (int y = 0; y < 18; y++) {
            for (int x = 0; x < 24; x++) {
                assertEquals(basic.getRGB(x, y), grid.getRGB(x, y));
            }
        }
    }
}
