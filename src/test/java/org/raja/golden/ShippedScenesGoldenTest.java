package org.raja.golden;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.raja.io.SceneReader;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;

/**
 * The project's own golden images: every scene shipped in {@code scenes/} ({@code scenes/*.raj}
 * and {@code scenes/numerics/*.raj}) rendered at {@value #WIDTH}x{@value #HEIGHT} with the
 * library's default {@link RenderOptions} otherwise (depth 5, accuracy 1, basic sampler),
 * against the image checked in under {@code src/test/resources/golden/} (same relative path,
 * {@code .png}), by the two measures of the golden tests against the original's references
 * ({@link GoldenAssert}). Needs no {@code ../shared}, so it runs in a fresh clone.
 *
 * <p>Each scene is rendered three times, each time read again from its file: with 1 thread
 * (compared with the golden image), then twice with 2 threads. The two 2-thread renders must
 * give the same PNG bytes (a render is deterministic), and the same pixels as the 1-thread one
 * (the thread count does not change the image).
 *
 * <p>To regenerate the images after a deliberate change of the rendering (or for a new scene),
 * run from the project directory
 *
 * <pre>
 * mvn -B test -Dtest=ShippedScenesGoldenTest -Draja.golden.update=true
 * </pre>
 *
 * which writes {@code src/test/resources/golden/**}{@code /*.png} instead of comparing (the
 * determinism checks still run), then review and commit the images.
 */
@Tag("slow")
class ShippedScenesGoldenTest {
    static final int WIDTH = 160;
    static final int HEIGHT = 120;
    /** {@code -Draja.golden.update=true} writes the golden images instead of comparing. */
    static final boolean UPDATE = Boolean.getBoolean("raja.golden.update");

    static Path scenesDir() {
        return Shared.projectDir().resolve("scenes");
    }

    static Path goldenDir() {
        return Shared.projectDir().resolve("src/test/resources/golden");
    }

    /** @return every shipped scene, relative to {@code scenes/}, with '/' separators, sorted */
    static List<String> scenes() throws IOException {
        Path dir = scenesDir();
        try (Stream<Path> files = Files.walk(dir)) {
            return files.filter(p -> p.toString().endsWith(".raj") && Files.isRegularFile(p))
                    .map(p -> dir.relativize(p).toString().replace('\\', '/')).sorted().toList();
        }
    }

    static Path golden(String scene) {
        return goldenDir().resolve(scene.replaceAll("\\.raj$", ".png"));
    }

    static BufferedImage render(String scene, int threads) {
        RenderOptions options = RenderOptions.builder().size(WIDTH, HEIGHT).threads(threads).build();
        return new Renderer(options).render(SceneReader.standard().read(scenesDir().resolve(scene)));
    }

    static byte[] png(BufferedImage image) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try {
            assertTrue(ImageIO.write(image, "png", out), "no PNG writer");
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return out.toByteArray();
    }

    static int[] pixels(BufferedImage image) {
        return image.getRGB(0, 0, image.getWidth(), image.getHeight(), null, 0, image.getWidth());
    }

    @Test
    void theShippedScenesAreFound() throws IOException {
        List<String> scenes = scenes();
        assertTrue(scenes.contains("nested-glass.raj") && scenes.contains("numerics/csg-T0.raj"), scenes::toString);
    }

    @Test
    void everyGoldenImageHasItsScene() throws IOException {
        List<String> scenes = scenes();
        Path dir = goldenDir();
        if (UPDATE || !Files.isDirectory(dir)) {
            return;
        }
        try (Stream<Path> files = Files.walk(dir)) {
            for (Path p : files.filter(f -> f.toString().endsWith(".png")).toList()) {
                String scene = dir.relativize(p).toString().replace('\\', '/').replaceAll("\\.png$", ".raj");
                assertTrue(scenes.contains(scene), () -> p + " has no scene scenes/" + scene + ": delete it");
            }
        }
    }

    @ParameterizedTest(name = "scenes/{0}")
    @MethodSource("scenes")
    void rendersAsItsGoldenImageWhateverTheThreadCount(String scene) throws IOException {
        BufferedImage one = render(scene, 1);
        BufferedImage two = render(scene, 2);
        BufferedImage again = render(scene, 2);
        byte[] bytes = png(two);
        assertArrayEquals(bytes, png(again), scene + ": two renders with the same options differ");
        assertArrayEquals(pixels(one), pixels(two), scene + ": 1 and 2 threads give different pixels");

        Path golden = golden(scene);
        if (UPDATE) {
            Files.createDirectories(golden.getParent());
            Files.write(golden, png(one));
            System.out.println("golden image written: " + golden);
            return;
        }
        assertTrue(Files.isRegularFile(golden), () -> "no golden image " + golden + " for scenes/" + scene
                + ": run mvn -B test -Dtest=ShippedScenesGoldenTest -Draja.golden.update=true");
        BufferedImage reference = ImageIO.read(golden.toFile());
        assertNotNull(reference, "not a readable image: " + golden);
        assertEquals(WIDTH + "x" + HEIGHT, reference.getWidth() + "x" + reference.getHeight(), golden.toString());
        GoldenAssert.assertFaithful(reference, one, "shipped-" + scene.replace('/', '-').replaceAll("\\.raj$", ""));
    }
}
