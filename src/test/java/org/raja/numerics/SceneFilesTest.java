package org.raja.numerics;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.raja.golden.Conformance;
import org.raja.golden.ImageMetrics;
import org.raja.io.SceneParser;
import org.raja.io.SceneReader;
import org.raja.scene.Scene;

/**
 * The files of {@code scenes/numerics/} (measured with the command line by
 * {@code scripts/numerics.sh}) are the scenes of the suite: each parses to the tree of the
 * text {@link SceneFiles} generates, and reads back into a scene that renders like the one the
 * tests build through the Java API.
 */
class SceneFilesTest {

    /** The files parse to the same trees as the generated texts (layout and comments aside). */
    @Test
    @Conformance
    void filesAreUpToDate() throws IOException {
        for (Map.Entry<String, String> e : SceneFiles.all().entrySet()) {
            String found = Files.readString(SceneFiles.DIR.resolve(e.getKey()), StandardCharsets.UTF_8);
            assertEquals(SceneParser.parse(e.getValue(), e.getKey()), SceneParser.parse(found, e.getKey()),
                    e.getKey() + " differs from its generator: run SceneFiles.main");
        }
    }

    private static Scene read(String name) {
        return SceneReader.standard().read(SceneFiles.DIR.resolve(name));
    }

    @Test
    void telescopeFilesRenderAsTheJavaScenes() {
        for (int k : new int[] {5, 8, 12}) {
            assertEquals(0, ImageMetrics.maxDifference(Numerics.render(TelescopeScene.build(k), 80, 60),
                    Numerics.render(read(SceneFiles.telescopeName(k)), 80, 60)), "k = " + k);
        }
    }

    @Test
    void csgFilesRenderAsTheJavaScenes() {
        assertEquals(0, ImageMetrics.maxDifference(Numerics.render(CsgScenes.build(1, 1e12), 80, 60),
                Numerics.render(read(SceneFiles.translatedName(1e12)), 80, 60)), "T = 1e12");
        assertEquals(0, ImageMetrics.maxDifference(Numerics.render(CsgScenes.build(1e-6, 0), 80, 60),
                Numerics.render(read(SceneFiles.scaledName(1e-6)), 80, 60)), "s = 1e-6");
    }
}
