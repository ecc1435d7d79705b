package org.raja.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.security.MessageDigest;
import java.util.ArrayList;
import java.util.HexFormat;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import java.util.zip.CRC32;
import java.util.zip.Deflater;
import java.util.zip.DeflaterOutputStream;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.raja.cli.MainTest.Run;
import org.raja.image.ImageEncoder;
import org.raja.tile.Tile;
import org.raja.tile.TileReader;

/**
 * {@code raja merge} and the fingerprint of tiles (docs/reliability.md, "Merge
 * fingerprint"): tiles of other scenes, options or versions, plain images, crafted and
 * damaged tiles are usage errors (exit 2) that name the file, refused before anything large
 * is allocated.
 */
@Tag("slow")
class MergeFingerprintTest {
    private static final Path SCENE = Path.of("scenes", "nested-glass.raj").toAbsolutePath();

    @TempDir
    Path dir;

    private Path tile(Path scene, int i, String... more) {
        Path t = dir.resolve("tile-" + i + "-" + Integer.toHexString(List.of(more).hashCode()) + ".png");
        List<String> args = new ArrayList<>(List.of("render", scene.toString(), "-r", "8x6", "-q", "--tile", i + "/2",
                "-o", t.toString()));
        args.addAll(List.of(more));
        Run r = MainTest.run(args.toArray(new String[0]));
        assertEquals(0, r.code(), r::toString);
        return t;
    }

    private Run merge(Path... tiles) {
        List<String> args = new ArrayList<>(List.of("merge", dir.resolve("merged.png").toString()));
        for (Path t : tiles) {
            args.add(t.toString());
        }
        return MainTest.run(args.toArray(new String[0]));
    }

    private void assertRefused(Run r, String message) {
        assertEquals(Main.USAGE, r.code(), r::toString);
        assertEquals("raja: " + message, r.err().strip(), r::toString);
        r.assertNoStackTrace();
        assertFalse(Files.exists(dir.resolve("merged.png")), "nothing is written");
    }

    /** Rewrites a tile with some of its text entries changed (null: removed). */
    private Path retext(Path tile, String name, Map<String, String> changes) {
        Tile t = TileReader.read(tile);
        Map<String, String> text = new LinkedHashMap<>(t.getText());
        changes.forEach((k, v) -> {
            if (v == null) {
                text.remove(k);
            } else {
                text.put(k, v);
            }
        });
        Path out = dir.resolve(name);
        ImageEncoder.writePng(t.getImage(), out, text);
        return out;
    }

    @Test
    void aTileCarriesTheHashOfItsSceneFileItsOptionsAndTheVersion() throws Exception {
        Path t = tile(SCENE, 1, "-a", "2", "--gamma", "srgb");
        Map<String, String> text = TileReader.read(t).getText();
        String sha = HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256").digest(Files.readAllBytes(SCENE)));
        assertEquals("sha256:" + sha, text.get(Tile.SCENE_KEY));
        assertEquals("8x6, grid 2x2, depth 8, accuracy 1, png, gamma srgb", text.get(Tile.OPTIONS_KEY));
        assertEquals(RajaCommand.version(), text.get(Tile.VERSION_KEY));
        assertEquals("0,3,8,3", text.get(ImageEncoder.WINDOW_KEY));
        assertEquals("8,6", text.get(ImageEncoder.SIZE_KEY));
        // a full render carries none of it: its bytes stay those of the library's renderToPng
        Path full = dir.resolve("full.png");
        assertEquals(0, MainTest.run("render", SCENE.toString(), "-r", "8x6", "-q", "-o", full.toString()).code());
        assertEquals(Map.of(), TileReader.read(full).getText());
    }

    @Test
    void tilesOfAnotherSceneOptionsOrVersionAreRefused() throws IOException {
        Path t0 = tile(SCENE, 0);
        Path copy = Files.writeString(dir.resolve("edited.raj"), Files.readString(SCENE) + "\n// a comment\n");
        Path other = tile(copy, 1);
        Run r = merge(t0, other);
        assertEquals(Main.USAGE, r.code(), r::toString);
        assertTrue(r.err().startsWith("raja: " + t0 + " and " + other + " come from different scene files (raja.scene "
                + "'sha256:"), r::toString);
        assertFalse(Files.exists(dir.resolve("merged.png")));
        Path deeper = tile(SCENE, 1, "-d", "5");
        assertRefused(merge(t0, deeper), t0 + " and " + deeper + " were rendered with different options (raja.options "
                + "'8x6, " + org.raja.renderer.Samplers.recommended() + ", depth 8, accuracy 1, png, gamma linear' and '8x6, "
                + org.raja.renderer.Samplers.recommended() + ", depth 5, accuracy 1, png, gamma linear')");
        Path srgb = tile(SCENE, 1, "--gamma", "srgb");
        assertTrue(merge(t0, srgb).err().contains("were rendered with different options"), "the gamma is an option");
        Path older = retext(tile(SCENE, 1), "older.png", Map.of(Tile.VERSION_KEY, "0.4.0"));
        assertRefused(merge(t0, older), t0 + " and " + older + " were rendered by different versions of Raja (raja.version '"
                + RajaCommand.version() + "' and '0.4.0')");
        assertEquals(0, merge(t0, tile(SCENE, 1)).code(), "the same scene, options and version merge");
    }

    @Test
    void plainImagesAndTilesWithoutAFingerprintAreRefused() throws IOException {
        Path t0 = tile(SCENE, 0);
        Path png = dir.resolve("plain.png");
        Path jpeg = dir.resolve("photo.jpg");
        BufferedImage im = new BufferedImage(8, 6, BufferedImage.TYPE_INT_RGB);
        assertTrue(ImageIO.write(im, "png", png.toFile()));
        assertTrue(ImageIO.write(im, "jpeg", jpeg.toFile()));
        for (Path p : new Path[] {png, jpeg}) {
            assertRefused(merge(p), p + " is not a tile of Raja: it has no raja.window and raja.size text entries "
                    + "(render tiles with raja render --tile I/N or --region)");
        }
        Map<String, String> none = new LinkedHashMap<>();
        Tile.FINGERPRINT_KEYS.forEach(k -> none.put(k, null));
        Path bare = retext(tile(SCENE, 1), "bare.png", none);
        assertRefused(merge(t0, bare), bare + " has no fingerprint (raja.scene, raja.options, raja.version): an older "
                + "Raja rendered it, and it cannot be told from tiles of another scene; render it again");
    }

    /** A PNG of the given header and text entries, its pixel data a few zero bytes: what an attacker can send. */
    static byte[] craftedPng(int width, int height, int bitDepth, int colourType, String... text) throws IOException {
        ByteArrayOutputStream png = new ByteArrayOutputStream();
        png.write(new byte[] {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'});
        chunk(png, "IHDR", ByteBuffer.allocate(13).putInt(width).putInt(height).put((byte) bitDepth)
                .put((byte) colourType).put(new byte[3]).array());
        for (int i = 0; i < text.length; i += 2) {
            chunk(png, "tEXt", (text[i] + "\0" + text[i + 1]).getBytes(StandardCharsets.ISO_8859_1));
        }
        ByteArrayOutputStream data = new ByteArrayOutputStream();
        try (DeflaterOutputStream z = new DeflaterOutputStream(data, new Deflater(9))) {
            z.write(new byte[4]);
        }
        chunk(png, "IDAT", data.toByteArray());
        chunk(png, "IEND", new byte[0]);
        return png.toByteArray();
    }

    private static void chunk(ByteArrayOutputStream png, String type, byte[] data) throws IOException {
        byte[] t = type.getBytes(StandardCharsets.US_ASCII);
        png.write(ByteBuffer.allocate(4).putInt(data.length).array());
        png.write(t);
        png.write(data);
        CRC32 crc = new CRC32();
        crc.update(t);
        crc.update(data);
        png.write(ByteBuffer.allocate(4).putInt((int) crc.getValue()).array());
    }

    /** In a JVM of 64 MB: the crafted size is refused before anything is allocated, not after an OutOfMemoryError. */
    @Test
    void aCraftedTileOfAHugeImageIsRefusedBeforeAnythingIsAllocated() throws Exception {
        byte[] crafted = craftedPng(1, 1, 8, 2, "raja.window", "0,0,1,1", "raja.size", "20000,20000");
        assertEquals(133, crafted.length);
        Path t = Files.write(dir.resolve("crafted.png"), crafted);
        Path wide = Files.write(dir.resolve("wide.png"), craftedPng(1 << 30, 1, 16, 6));
        Path big = Files.write(dir.resolve("big.png"), craftedPng(16000, 16000, 16, 6, "raja.window", "0,0,16000,16000",
                "raja.size", "16000,16000"));
        String[][] cases = {
            {t.toString(), t + ": its raja.size 20000x20000 exceeds 268435456 pixels"},
            {wide.toString(), wide + ": its size 1073741824x1 exceeds 268435456 pixels"},
            {big.toString(), big + ": its 16000x16000 pixels need about 1954 MB, more than the "},
        };
        for (String[] c : cases) {
            List<String> cmd = List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(), "-Xmx64m",
                    "-XX:-UsePerfData", "-cp", System.getProperty("java.class.path"), Main.class.getName(), "merge",
                    dir.resolve("merged.png").toString(), c[0]);
            Process p = new ProcessBuilder(cmd).redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
            String err = new String(p.getErrorStream().readAllBytes(), StandardCharsets.UTF_8);
            assertTrue(p.waitFor(60, TimeUnit.SECONDS));
            assertEquals(Main.USAGE, p.exitValue(), err);
            assertTrue(err.startsWith("raja: " + c[1]), err);
            assertFalse(err.contains("out of memory"), err);
        }
        assertFalse(Files.exists(dir.resolve("merged.png")));
    }

    @Test
    void damagedDirectoryMissingAndUnreadableTilesAreUsageErrorsNamingTheFile() throws Exception {
        Path t0 = tile(SCENE, 0);
        byte[] good = Files.readAllBytes(t0);
        Path cut = Files.write(dir.resolve("cut.png"), java.util.Arrays.copyOf(good, 100));
        assertRefused(merge(cut), cut + " is not a valid image (invalid chunk length 82)");
        Path sub = Files.createDirectory(dir.resolve("sub.png"));
        assertRefused(merge(t0, sub), sub + " is a directory, not a tile");
        Path missing = dir.resolve("missing.png");
        assertRefused(merge(t0, missing), "no such tile: " + missing);
        Run over = MainTest.run("merge", t0.toString(), t0.toString(), tile(SCENE, 1).toString());
        assertRefused(over, "refusing to write the image over the tile " + t0);
        // unreadable: as a user who may not read it (root may read anything)
        Unprivileged.open(dir, "rwxrwxrwx");
        Path secret = Files.copy(tile(SCENE, 1), dir.resolve("secret.png"));
        Files.setPosixFilePermissions(secret, PosixFilePermissions.fromString("---------"));
        Files.setPosixFilePermissions(t0, PosixFilePermissions.fromString("rw-r--r--"));
        Run r = Unprivileged.run(dir, "merge", dir.resolve("merged.png").toString(), t0.toString(), secret.toString());
        assertRefused(r, "cannot read " + secret + ": permission denied");
    }
}
