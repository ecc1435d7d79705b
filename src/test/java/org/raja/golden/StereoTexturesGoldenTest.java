package org.raja.golden;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.raja.io.SceneReader;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.scene.Scene;
import org.raja.scene.StereoCamera;

/**
 * {@code scenes/stereo-textures.raj} (a StereoCamera over a HamierTexture floor and a
 * MamierTexture ball) against the image Raja rendered of it when it was added: 160x60 (two
 * 80x60 eyes), the basic sampler, depth 5, accuracy 1, compared by the shared measures.
 *
 * <p>To regenerate the reference after an intended change, run from the project directory
 * {@code mvn -o test -Dtest=StereoTexturesGoldenTest -Draja.golden.regenerate=true}, look at
 * {@code src/test/resources/golden/stereo-textures_160x60.png}, and commit it.
 */
class StereoTexturesGoldenTest {
    private static final String NAME = "stereo-textures_160x60";

    private static BufferedImage render() {
        Path scene = Path.of(System.getProperty("basedir", ".")).resolve("scenes").resolve("stereo-textures.raj");
        Scene s = SceneReader.standard().read(scene);
        assertEquals(StereoCamera.class, s.getCamera().getClass());
        return new Renderer(RenderOptions.builder().size(160, 60).depth(5).build()).render(s);
    }

    @Test
    void stereoTexturesMatchesItsReference() throws IOException {
        BufferedImage image = render();
        Path file = Path.of(System.getProperty("basedir", ".")).resolve("src/test/resources/golden")
                .resolve(NAME + ".png");
        if (Boolean.getBoolean("raja.golden.regenerate")) {
            Files.createDirectories(file.getParent());
            Renderer.writePng(image, file);
            System.out.println("wrote " + file);
        }
        assertTrue(Files.isRegularFile(file), file + " is missing (see the class comment to regenerate it)");
        BufferedImage reference = ImageIO.read(file.toFile());
        assertEquals(160, reference.getWidth());
        assertEquals(60, reference.getHeight());
        GoldenAssert.assertFaithful(reference, image, NAME);
    }
}
