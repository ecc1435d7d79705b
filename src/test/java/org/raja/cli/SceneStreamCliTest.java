package org.raja.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.util.HexFormat;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.raja.tile.Tile;
import org.raja.tile.TileReader;

/**
 * A scene's bytes are read once, whatever the file (docs/reliability.md, "One read of the
 * scene"): pipes, FIFOs and {@code /dev/stdin} render as regular files do, a tile's fingerprint
 * is the digest of the bytes parsed, endless input fails at its first error in bounded memory,
 * and {@code --solver} reads as the plain reader does. Each case runs the command line in a
 * process of its own, as a user would, with a small heap.
 */
@Tag("slow")
class SceneStreamCliTest {

    @TempDir
    Path dir;

    /** A scene whose plane uses a label defined later: the one-pass reader of old gave up on it. */
    private static String scene(String colour) {
        return "Scene { world = World { solid = Aggregate { solids = [\n"
                + " BasicSolid { texturedForm = BasicTexturedForm { form = Plane { origin = Point3D { 0 ; 0 ; 0 }"
                + " normal = @up } texture = DamierTexture { kdDeux = RGB { 0.2 ; 0.2 ; 0.3 } step = 1 } } },\n"
                + " BasicSolid { texturedForm = BasicTexturedForm { form = Sphere { center = Point3D { 0 ; 0 ; 1.001 }"
                + " radius = 1 } texture = PlainTexture { localTexture = LocalTexture { kd = RGB { " + colour
                + " } krl = 0.5 ns = 40 } } } } ] }\n"
                + " lights = [ PointLightSource { origin = Point3D { -4 ; -4 ; 8 } }, DirectionalLightSource {"
                + " direction = Vector3D (@up) { 0 ; 0 ; 1 } light = RGB { 0 ; 0 ; 0 } } ]\n"
                + " backgroundLight = RGB { 0.3 ; 0.4 ; 0.6 } ambiantLight = RGB { 0.1 ; 0.1 ; 0.1 } }\n"
                + " camera = HorizontalCamera { origin = Point3D { -6 ; 0 ; 2 } direction = Vector3D { 1 ; 0 ; -0.2 }"
                + " focal = 2 screenWidth = 2 screenHeight = 1.5 } }\n";
    }

    private record Result(int code, String err, long millis) {
    }

    /** Runs {@code bash -c script} with {@code $RAJA} the command line on a small heap. */
    private Result shell(String heap, String script, int timeoutSeconds) throws Exception {
        String raja = Path.of(System.getProperty("java.home"), "bin", "java") + " " + heap + " -cp '"
                + System.getProperty("java.class.path") + "' " + Main.class.getName();
        ProcessBuilder pb = new ProcessBuilder("bash", "-c", script).directory(dir.toFile())
                .redirectOutput(ProcessBuilder.Redirect.DISCARD);
        pb.environment().put("RAJA", raja);
        long t0 = System.nanoTime();
        Process p = pb.start();
        byte[] err = p.getErrorStream().readAllBytes();
        boolean done = p.waitFor(timeoutSeconds, TimeUnit.SECONDS);
        if (!done) {
            p.descendants().forEach(ProcessHandle::destroyForcibly);
            p.destroyForcibly();
        }
        assertTrue(done, () -> "still running after " + timeoutSeconds + " s: " + script);
        return new Result(p.exitValue(), new String(err, StandardCharsets.UTF_8),
                (System.nanoTime() - t0) / 1_000_000);
    }

    private Path write(String name, String text) throws IOException {
        return Files.writeString(dir.resolve(name), text);
    }

    private static String sha256(byte[] bytes) throws Exception {
        return "sha256:" + HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256").digest(bytes));
    }

    @Test
    void aSceneFromAPipeRendersAsTheFileDoes() throws Exception {
        write("later.raj", scene("0.8 ; 0.1 ; 0.1"));
        Result file = shell("-Xmx128m", "$RAJA render later.raj -r 16x12 -q -o f.png", 60);
        assertEquals(0, file.code(), file.err());
        for (String how : List.of("cat later.raj | $RAJA render /dev/stdin -r 16x12 -q -o p.png",
                "$RAJA render <(cat later.raj) -r 16x12 -q -o p.png",
                "mkfifo ff; (cat later.raj > ff &); $RAJA render ff -r 16x12 -q -o p.png")) {
            Files.deleteIfExists(dir.resolve("ff"));
            Result r = shell("-Xmx128m", how, 60);
            assertEquals(0, r.code(), how + "\n" + r.err());
            assertTrue(java.util.Arrays.equals(Files.readAllBytes(dir.resolve("f.png")),
                    Files.readAllBytes(dir.resolve("p.png"))), how + ": the file's image");
        }
    }

    @Test
    void tilesOfPipedScenesCarryTheirOwnDigestAndDoNotMerge() throws Exception {
        String red = scene("0.8 ; 0.1 ; 0.1");
        String blue = scene("0.1 ; 0.1 ; 0.8");
        write("red.raj", red);
        write("blue.raj", blue);
        Result r = shell("-Xmx128m", "cat red.raj | $RAJA render /dev/stdin -r 16x12 -q --tile 0/2 -o t0.png"
                + " && mkfifo ff && { cat blue.raj > ff & } && $RAJA render ff -r 16x12 -q --tile 1/2 -o t1.png", 60);
        assertEquals(0, r.code(), r.err());
        assertEquals(sha256(red.getBytes(StandardCharsets.UTF_8)),
                TileReader.read(dir.resolve("t0.png")).getText().get(Tile.SCENE_KEY));
        assertEquals(sha256(blue.getBytes(StandardCharsets.UTF_8)),
                TileReader.read(dir.resolve("t1.png")).getText().get(Tile.SCENE_KEY));
        Result merge = shell("-Xmx128m", "$RAJA merge m.png t0.png t1.png", 60);
        assertEquals(Main.USAGE, merge.code(), merge.err());
        assertFalse(Files.exists(dir.resolve("m.png")));
    }

    /**
     * The scene changes after it is read (here: a FIFO that gives other bytes to a second
     * open, once the first reader has seen the end of the first): the tile's digest is that of
     * the bytes it was rendered from.
     */
    @Test
    void aTilesDigestIsThatOfTheBytesItWasRenderedFrom() throws Exception {
        String red = scene("0.8 ; 0.1 ; 0.1");
        write("red.raj", red);
        write("blue.raj", scene("0.1 ; 0.1 ; 0.8"));
        Result r = shell("-Xmx128m", "mkfifo ff; (cat red.raj > ff; sleep 3; cat blue.raj > ff) 2>/dev/null & writer=$!;"
                + " $RAJA render ff -r 16x12 -q --tile 0/2 -o t0.png; code=$?; kill $writer 2>/dev/null;"
                + " (exec 3<>ff) ; exit $code", 60);
        assertEquals(0, r.code(), r.err());
        assertEquals(sha256(red.getBytes(StandardCharsets.UTF_8)),
                TileReader.read(dir.resolve("t0.png")).getText().get(Tile.SCENE_KEY));
    }

    @Test
    void endlessInputFailsAtItsFirstErrorAtOnceInBoundedMemory() throws Exception {
        String[][] cases = {
            {"$RAJA check /dev/zero", "/dev/zero:1:1: unexpected character U+0000"},
            {"$RAJA render /dev/zero -r 8x6 -q -o z.png", "/dev/zero:1:1: unexpected character U+0000"},
            {"yes | $RAJA check /dev/stdin", "/dev/stdin:2:1: expected '{' or '(' after class name 'y', found 'y'"},
            {"head -c 100000000 /dev/zero | $RAJA check /dev/stdin", "/dev/stdin:1:1: unexpected character U+0000"},
        };
        for (String[] c : cases) {
            Result r = shell("-Xmx48m", c[0], 30);
            assertEquals(Main.USAGE, r.code(), c[0] + "\n" + r.err());
            assertTrue(r.err().contains(c[1]), () -> c[0] + "\n" + r.err());
            assertFalse(r.err().contains("memory"), r.err());
            assertTrue(r.millis() < 20_000, c[0] + ": " + r.millis() + " ms");
        }
        Result random = shell("-Xmx48m", "$RAJA render /dev/urandom -r 8x6 -q -o u.png", 30);
        assertEquals(Main.USAGE, random.code(), random.err());
        assertTrue(random.err().matches("(?s).*/dev/urandom:1:\\d+: .*"), random.err());
    }

    /** Tori in the scene of {@link #theSolverOptionNeedsNoTree()}. */
    static final int TORI = 30000;

    /** {@code --solver} reads in one pass too: a scene that renders in a small heap does with it. */
    @Test
    void theSolverOptionNeedsNoTree() throws Exception {
        StringBuilder b = new StringBuilder("Scene { world = World { solid = Aggregate { solids = [\n");
        String digits = "0000000000";
        for (int i = 0; i < TORI; i++) {
            b.append(i == 0 ? "" : ",\n").append("BasicSolid { texturedForm = BasicTexturedForm { form = Torus {")
                    .append(" center = Point3D { ").append(i % 100).append('.').append(digits).append(" ; ")
                    .append(i / 100).append('.').append(digits).append(" ; 0.").append(digits).append(" }")
                    .append(" axis = Vector3D { 0.").append(digits).append(" ; 0.").append(digits).append(" ; 1.")
                    .append(digits).append(" } majorRadius = 0.3").append(digits).append(" minorRadius = 0.1")
                    .append(digits).append(" } texture = ").append(i == 0 ? "PlainTexture (@t) { localTexture ="
                    + " LocalTexture { kd = 0.5 } }" : "@t").append(" } }");
        }
        b.append(" ] } }\n camera = HorizontalCamera { origin = Point3D { 50 ; -20 ; 40 } direction = Vector3D"
                + " { 0 ; 1 ; -1 } focal = 1 screenWidth = 1 screenHeight = 0.75 } }\n");
        write("tori.raj", b.toString());
        assertTrue(Files.size(dir.resolve("tori.raj")) > 6_000_000);
        for (String solver : List.of("", " --solver fast", " --solver robust")) {
            Result r = shell("-Xmx64m", "$RAJA render tori.raj -r 4x3 -q -o t.png" + solver, 120);
            assertEquals(0, r.code(), solver + "\n" + r.err());
        }
    }
}
