package org.raja.renderer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class BasicSamplerTest {

    @Test
    void oneRayThroughThePixelCentre() {
        for (int[] size : new int[][] {{1, 1}, {7, 5}, {640, 480}}) {
            int w = size[0];
            int h = size[1];
            for (int i = 0; i < w; i += Math.max(1, w / 7)) {
                for (int j = 0; j < h; j += Math.max(1, h / 5)) {
                    List<double[]> calls = new ArrayList<>();
                    double[] out = {9, 9, 9}; // overwritten, not accumulated
                    BasicSampler.INSTANCE.pixel(i, j, w, h, (x, y, acc) -> {
                        calls.add(new double[] {x, y});
                        acc[0] += x;
                        acc[1] += y;
                        acc[2] += 1;
                    }, out);
                    assertEquals(1, calls.size());
                    assertEquals((i + 0.5) / w, calls.get(0)[0], 0);
                    assertEquals((j + 0.5) / h, calls.get(0)[1], 0);
                    assertEquals((i + 0.5) / w, out[0], 0);
                    assertEquals((j + 0.5) / h, out[1], 0);
                    assertEquals(1, out[2], 0);
                }
            }
        }
        assertFalse(BasicSampler.INSTANCE.isProgressive());
    }
}
