package org.raja.renderer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.RepeatedTest;
import org.raja.io.SceneReader;
import org.raja.scene.Scene;

/** Progress reports: in order whatever the threads, the first with its ETA unknown. */
class RenderProgressTest {
    private static final Scene GLASS = SceneReader.standard().read(Path.of("scenes", "nested-glass.raj"));

    @RepeatedTest(3)
    void reportsArriveInOrderFromEveryThread() {
        List<RenderProgress> seen = new ArrayList<>(); // no lock: the reports come one at a time
        RenderOptions o = RenderOptions.builder().size(160, 120).depth(2).threads(4).build();
        new Renderer(o).renderRaster(GLASS, new RenderStatistics(), seen::add);
        RenderProgress first = seen.get(0);
        assertEquals(0, first.getTilesDone());
        assertTrue(first.getEta().isEmpty(), "nothing done: the ETA is unknown");
        assertTrue(first.toString().endsWith("ETA unknown"), first::toString);
        for (int i = 1; i < seen.size(); i++) {
            assertEquals(i, seen.get(i).getTilesDone(), "report " + i);
            assertTrue(seen.get(i).getPixelsDone() > seen.get(i - 1).getPixelsDone(), "report " + i);
            assertTrue(seen.get(i).getEta().isPresent());
        }
        RenderProgress last = seen.get(seen.size() - 1);
        assertEquals(last.getTilesTotal(), last.getTilesDone());
        assertEquals(java.time.Duration.ZERO, last.getEta().get());
    }
}
