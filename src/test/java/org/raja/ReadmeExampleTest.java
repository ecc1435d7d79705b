package org.raja;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.List;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.image.Quantization;
import org.raja.light.PointLightSource;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.scene.HorizontalCamera;
import org.raja.scene.Scene;
import org.raja.scene.World;
import org.raja.solid.Aggregate;
import org.raja.solid.BasicSolid;
import org.raja.solid.DirectedGraph;
import org.raja.texture.DamierTexture;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.volume.IsotropicVolume;

/** Keeps the embedding example of README.md compiled, running, and identical to the README. */
class ReadmeExampleTest {

    static BufferedImage example(Path output) {
        // README-EXAMPLE-BEGIN
        // A red glass ball over a checkered floor, lit by one point light.
        LocalTexture glass = new LocalTexture(new RGB(0.3, 0, 0), RGB.grey(0.5), RGB.grey(0.2),
                RGB.BLACK, RGB.grey(0.6), 40, 0);
        BasicSolid ball = new BasicSolid(
                new BasicTexturedForm(new Sphere(new Point3D(0, 0, 1), 1), new PlainTexture(glass)),
                new IsotropicVolume(1.5));
        BasicSolid floor = new BasicSolid(new BasicTexturedForm(
                new Plane(new Point3D(0, 0, 0), new Vector3D(0, 0, 1)),
                new DamierTexture(RGB.WHITE, RGB.grey(0.1), RGB.BLACK, RGB.BLACK, 1, 1, 1.0, 0, 0)));
        World world = new World(new Aggregate(List.of(floor, ball), DirectedGraph.empty()),
                List.of(new PointLightSource(new Point3D(-5, 5, 8), RGB.WHITE)),
                new RGB(0.2, 0.3, 0.5), RGB.grey(0.1), new IsotropicVolume(1.0));
        Scene scene = new Scene(world,
                new HorizontalCamera(new Point3D(-6, 0, 2), new Vector3D(1, 0, -0.15), 2, 2, 1.5));

        Renderer renderer = new Renderer(RenderOptions.builder().size(320, 240).depth(5).build());
        BufferedImage image = renderer.render(scene);   // in memory
        renderer.renderToPng(scene, output);            // or straight to a PNG file
        // README-EXAMPLE-END
        return image;
    }

    static Scene builtExample() {
        // README-BUILDERS-BEGIN
        // The same scene with the builders: the file format's field names, its defaults left out.
        LocalTexture redGlass = LocalTexture.builder().kd(new RGB(0.3, 0, 0)).krl(0.5).krg(0.2).ktg(0.6)
                .ns(40).nt(0).build();
        BasicSolid floor = new BasicSolid(new BasicTexturedForm(
                new Plane(new Point3D(0, 0, 0), new Vector3D(0, 0, 1)),
                DamierTexture.builder().kdDeux(0.1).ns(1).nt(1).step(1).build()));
        BasicSolid ball = new BasicSolid(new BasicTexturedForm(
                new Sphere(new Point3D(0, 0, 1), 1), new PlainTexture(redGlass)), new IsotropicVolume(1.5));
        Scene scene = Scene.builder()
                .world(World.builder()
                        .solid(Aggregate.builder().solid(floor).solid(ball).build())
                        .light(new PointLightSource(new Point3D(-5, 5, 8), RGB.WHITE))
                        .backgroundLight(new RGB(0.2, 0.3, 0.5))
                        .ambiantLight(RGB.grey(0.1))
                        .build())
                .camera(HorizontalCamera.builder().origin(new Point3D(-6, 0, 2))
                        .direction(new Vector3D(1, 0, -0.15)).focal(2).screenWidth(2).screenHeight(1.5)
                        .build())
                .build();
        // README-BUILDERS-END
        return scene;
    }

    @Test
    void theBuiltExampleIsTheSameScene(@TempDir Path dir) {
        BufferedImage positional = example(dir.resolve("positional.png"));
        BufferedImage built = new Renderer(RenderOptions.builder().size(320, 240).depth(5).build())
                .render(builtExample());
        assertArrayEquals(positional.getRGB(0, 0, 320, 240, null, 0, 320), built.getRGB(0, 0, 320, 240, null, 0, 320));
    }

    @Test
    void theExampleRendersTheBallOverTheFloor(@TempDir Path dir) throws IOException {
        Path png = dir.resolve("ball.png");
        BufferedImage image = example(png);
        assertEquals(320, image.getWidth());
        assertEquals(240, image.getHeight());
        BufferedImage read = ImageIO.read(png.toFile());
        assertEquals(image.getRGB(160, 120), read.getRGB(160, 120));
        // The centre of the image sees the ball: red dominates there.
        int c = image.getRGB(160, 120);
        assertTrue(((c >> 16) & 0xff) > ((c >> 8) & 0xff), "centre pixel should be reddish: " + Integer.toHexString(c));
        // The top row sees the background (0.2, 0.3, 0.5).
        assertEquals(Quantization.toChannel(0.5), image.getRGB(0, 0) & 0xff);
    }

    @Test
    void theReadmeShowsExactlyThisExample() throws IOException {
        assertShownVerbatim("// README-EXAMPLE-BEGIN", "// README-EXAMPLE-END");
        assertShownVerbatim("// README-BUILDERS-BEGIN", "// README-BUILDERS-END");
    }

    private static void assertShownVerbatim(String begin, String end) throws IOException {
        String source = Files.readString(Paths.get("src/test/java/org/raja/ReadmeExampleTest.java"), StandardCharsets.UTF_8);
        String readme = Files.readString(Paths.get("README.md"), StandardCharsets.UTF_8);
        String body = source.substring(source.indexOf(begin) + begin.length(), source.indexOf(end));
        StringBuilder expected = new StringBuilder();
        for (String line : body.strip().split("\n")) {
            expected.append(line.strip()).append('\n');
        }
        StringBuilder shown = new StringBuilder();
        for (String line : readme.split("\n")) {
            shown.append(line.strip()).append('\n');
        }
        assertTrue(shown.toString().contains(expected.toString()),
                "README.md must contain the example " + begin + " of ReadmeExampleTest verbatim (modulo indentation)");
    }
}
