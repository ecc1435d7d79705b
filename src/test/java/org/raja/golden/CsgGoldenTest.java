package org.raja.golden;

import java.awt.image.BufferedImage;
import org.junit.jupiter.api.Test;
import org.raja.renderer.GridSampler;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;

/** {@code csg.raj} built through the Java API against the original's images. */
@Conformance
class CsgGoldenTest {

    @Test
    void csgMatchesTheOriginalAtDepth5() {
        BufferedImage image = new Renderer(RenderOptions.builder().size(400, 300).build()).render(CsgScene.build());
        GoldenAssert.assertFaithful(Shared.reference("csg_400x300_d5.png"), image, "csg_400x300_d5-java");
    }

    @Test
    void csgMatchesTheOriginalWithSupersampling3() {
        BufferedImage image = new Renderer(RenderOptions.builder().size(400, 300).sampler(new GridSampler(3)).build())
                .render(CsgScene.build());
        GoldenAssert.assertFaithful(Shared.reference("csg_400x300_d5_a3.png"), image, "csg_400x300_d5_a3-java");
    }
}
