package org.raja.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.raja.cli.MainTest.run;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.raja.image.ImageEncoder;
import org.raja.io.SceneReader;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.scene.CameraPath;
import org.raja.scene.Scene;

/** {@code raja render --frames A..B}: the frames of a camera path, each a PNG of its own. */
class FramesCliTest {
    static final Path TURN = Path.of("scenes", "turn.raj");

    @Test
    void eachFrameIsTheRenderOfItsCamera(@TempDir Path dir) throws Exception {
        String pattern = dir.resolve("f-%03d.png").toString();
        MainTest.Run r = run("render", TURN.toString(), "-q", "-r", "40x30", "-a", "1", "-d", "3", "--frames", "5..7",
                "-o", pattern);
        assertEquals(0, r.code(), r::toString);
        Scene s = SceneReader.standard().read(TURN);
        CameraPath path = (CameraPath) s.getCamera();
        Renderer renderer = new Renderer(RenderOptions.builder().size(40, 30).depth(3).build());
        for (int f = 5; f <= 7; f++) {
            byte[] expected = ImageEncoder.encodePng(renderer.render(new Scene(s.getWorld(), path.at(f))), Map.of());
            assertArrayEquals(expected, Files.readAllBytes(dir.resolve(String.format("f-%03d.png", f))), "frame " + f);
        }
        try (var files = Files.list(dir)) {
            assertEquals(3, files.count(), "three frames, no temporary file");
        }
    }

    @Test
    void theFirstFrameIsTheStill(@TempDir Path dir) throws Exception {
        assertEquals(0, run("render", TURN.toString(), "-q", "-r", "32x24", "--frames", "0", "-o",
                dir.resolve("frame-%04d.png").toString()).code());
        assertEquals(0, run("render", TURN.toString(), "-q", "-r", "32x24", "-o", dir.resolve("still.png").toString())
                .code());
        assertArrayEquals(Files.readAllBytes(dir.resolve("still.png")), Files.readAllBytes(dir.resolve("frame-0000.png")));
    }

    @Test
    void usageErrors(@TempDir Path dir) throws Exception {
        MainTest.Run r = run("render", TURN.toString(), "--frames", "3..1", "-o", dir.resolve("f%d.png").toString());
        assertEquals(2, r.code());
        assertTrue(r.err().contains("invalid value for --frames: expected A..B"), r::toString);
        r = run("render", TURN.toString(), "--frames", "0..1", "-o", dir.resolve("same.png").toString());
        assertEquals(2, r.code());
        assertTrue(r.err().contains("gives frame 1 the name of another frame"), r::toString);
        r = run("render", TURN.toString(), "--frames", "0..1", "-o", "-");
        assertEquals(2, r.code());
        assertTrue(r.err().contains("one file a frame"), r::toString);
        r = run("render", "scenes/nested-glass.raj", "--frames", "0..1", "-q", "-o", dir.resolve("n%d.png").toString());
        assertEquals(2, r.code());
        assertTrue(r.err().contains("--frames needs a scene whose camera is a CameraPath"), r::toString);
        r = run("render", TURN.toString(), "--frames", "0..1", "-o", dir.resolve("no/such/f%d.png").toString());
        assertEquals(2, r.code(), "outputs are checked before the scene is read");
        r.assertNoStackTrace();
        try (var files = Files.list(dir)) {
            assertFalse(files.findAny().isPresent(), "nothing written");
        }
    }
}
