package org.raja.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.raja.io.SceneReader;
import org.raja.scene.Scene;
import org.raja.solid.Aggregate;

/** The training run's generated scene is a valid scene of a floor and n² spheres. */
class TrainCacheTest {

    @Test
    void theGeneratedSceneReadsAsAFloorAndItsSpheres() {
        String text = TrainCache.grid(TrainCache.GRID);
        assertTrue(text.length() > 1_000_000, "a big file: " + text.length());
        Scene s = SceneReader.standard().read(text, "train.raj");
        Aggregate a = (Aggregate) s.getWorld().getSolid();
        assertEquals(1 + TrainCache.GRID * TrainCache.GRID, a.getSolids().size());
        assertEquals(2, SceneReader.standard().read(TrainCache.grid(1), "one.raj").getWorld().getSolid()
                .leafCount());
    }
}
