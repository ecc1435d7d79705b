package org.raja.golden;

import java.awt.image.BufferedImage;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.raja.io.SceneReader;
import org.raja.renderer.BasicSampler;
import org.raja.renderer.GridSampler;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.scene.Scene;

/**
 * Every image of {@code ../shared/reference/}, rendered from the original scene file with
 * the options its README names, by the two measures that README defines.
 */
@Conformance
@Tag("slow")
class ReferenceImagesGoldenTest {

    @ParameterizedTest(name = "{0} from {1} (depth {2}, supersampling {3}, accuracy {4})")
    @CsvSource({
        "transparency_400x300_d5.png, transparency.raj, 5, 0, 1",
        "csg_400x300_d5.png,          csg.raj,          5, 0, 1",
        "csg_400x300_d5_a3.png,       csg.raj,          5, 3, 1",
        "nested_400x300_d10.png,      nested.raj,      10, 0, 1",
        "nested_400x300_d10_exact.png, nested.raj,     10, 0, 0",
    })
    void referenceImageIsReproduced(String reference, String scene, int depth, int level, double accuracy) {
        Scene s = SceneReader.standard().read(Shared.originalScene(scene));
        RenderOptions options = RenderOptions.builder().size(400, 300).depth(depth).accuracy(accuracy)
                .sampler(level == 0 ? BasicSampler.INSTANCE : new GridSampler(level)).build();
        BufferedImage image = new Renderer(options).render(s);
        GoldenAssert.assertFaithful(Shared.reference(reference), image, reference.replace(".png", ""));
    }
}
