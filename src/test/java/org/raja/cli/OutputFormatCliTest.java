package org.raja.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.raja.cli.MainTest.RawRun;
import org.raja.cli.MainTest.Run;

/**
 * The format of the images the command line writes (issue 30): {@code --format} when given,
 * else the output's suffix ({@code .png}, {@code .pfm}, {@code .jpg}, {@code .jpeg}, in any
 * case; PNG without one); an unknown suffix is a usage error before the scene is read. Each
 * file's format is told by its magic bytes, not by its name.
 */
class OutputFormatCliTest {
    private static final Path SCENE = Path.of("scenes", "torus.raj").toAbsolutePath();
    private static final byte[] PNG = {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    private static final byte[] JPEG = {(byte) 0xFF, (byte) 0xD8, (byte) 0xFF};

    @TempDir
    Path dir;

    private static Run render(String... more) {
        List<String> args = new ArrayList<>(List.of("render", SCENE.toString(), "-r", "16x12", "-q"));
        args.addAll(List.of(more));
        return MainTest.run(args.toArray(new String[0]));
    }

    /** @return the file's format by its first bytes: "png", "jpeg", "pfm" (PF, colour) or something else */
    private static String magic(Path file) throws IOException {
        return magic(Files.readAllBytes(file));
    }

    private static String magic(byte[] b) {
        if (startsWith(b, PNG)) {
            return "png";
        }
        if (startsWith(b, JPEG)) {
            return "jpeg";
        }
        if (b.length >= 3 && b[0] == 'P' && (b[1] == 'F' || b[1] == 'f') && b[2] == '\n') {
            return "pfm";
        }
        return "unknown: " + new String(b, 0, Math.min(8, b.length), StandardCharsets.ISO_8859_1);
    }

    private static boolean startsWith(byte[] b, byte[] prefix) {
        return b.length >= prefix.length && Arrays.equals(Arrays.copyOf(b, prefix.length), prefix);
    }

    private List<String> names() throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            return s.map(p -> p.getFileName().toString()).sorted().toList();
        }
    }

    @Test
    void theSuffixChoosesTheFormatInAnyCase() throws IOException {
        String[][] cases = {
            {"a.png", "png"}, {"b.PNG", "png"}, {"c.jpg", "jpeg"}, {"d.JPG", "jpeg"}, {"e.jpeg", "jpeg"},
            {"f.Jpeg", "jpeg"}, {"g.pfm", "pfm"}, {"h.PFM", "pfm"}, {"noSuffix", "png"}, {"frame.0001.jpg", "jpeg"},
        };
        for (String[] c : cases) {
            Path out = dir.resolve(c[0]);
            Run r = render("-o", out.toString());
            assertEquals(0, r.code(), () -> c[0] + ": " + r);
            assertEquals(c[1], magic(out), c[0]);
            r.assertNoStackTrace();
        }
    }

    @Test
    void aJpegIsTheEightBitPngsImageLossilyAtHighQuality() throws IOException {
        Path png = dir.resolve("x.png");
        Path jpg = dir.resolve("x.jpg");
        for (Path out : List.of(png, jpg)) {
            Run r = MainTest.run("render", SCENE.toString(), "-r", "64x48", "-q", "-o", out.toString());
            assertEquals(0, r.code(), r::toString);
        }
        BufferedImage p = ImageIO.read(png.toFile());
        BufferedImage j = ImageIO.read(jpg.toFile());
        assertNotNull(j, "ImageIO reads the JPEG back");
        assertEquals(64, j.getWidth());
        assertEquals(48, j.getHeight());
        assertFalse(j.getColorModel().hasAlpha());
        assertEquals(8, j.getColorModel().getComponentSize(0));
        // quality 0.95: close to the PNG on average, though not equal
        long sum = 0;
        boolean differs = false;
        for (int y = 0; y < 48; y++) {
            for (int x = 0; x < 64; x++) {
                int a = p.getRGB(x, y);
                int b = j.getRGB(x, y);
                differs |= a != b;
                for (int s = 0; s < 24; s += 8) {
                    sum += Math.abs((a >> s & 0xFF) - (b >> s & 0xFF));
                }
            }
        }
        double mean = sum / (64.0 * 48 * 3);
        assertTrue(differs, "a JPEG is lossy");
        assertTrue(mean < 6, "mean channel difference " + mean);
    }

    @Test
    void formatWinsOverTheSuffix() throws IOException {
        String[][] cases = {
            {"a.jpg", "png", "png"}, {"b.png", "jpeg", "jpeg"}, {"c.png", "jpg", "jpeg"}, {"d.webp", "png", "png"},
            {"e.png", "pfm", "pfm"}, {"f.jpg", "png16", "png"},
        };
        for (String[] c : cases) {
            Path out = dir.resolve(c[0]);
            Run r = render("-o", out.toString(), "--format", c[1]);
            assertEquals(0, r.code(), () -> c[0] + ": " + r);
            assertEquals(c[2], magic(out), c[0] + " --format " + c[1]);
        }
        assertEquals(16, ImageIO.read(dir.resolve("f.jpg").toFile()).getColorModel().getComponentSize(0),
                "--format png16 writes 16 bits whatever the name");
    }

    @Test
    void anUnknownSuffixIsAUsageErrorBeforeTheSceneIsRead() throws IOException {
        for (String name : new String[] {"out.webp", "out.TIFF", "out.gif", "out.bmp"}) {
            Path out = dir.resolve(name);
            // the scene does not exist: the suffix is checked before it would be read
            Run r = MainTest.run("render", dir.resolve("missing.raj").toString(), "-q", "-o", out.toString());
            assertEquals(Main.USAGE, r.code(), r::toString);
            String suffix = name.substring(name.indexOf('.'));
            assertEquals("raja: cannot write " + out + ": unknown image suffix '" + suffix
                    + "' (expected .png, .pfm, .jpg or .jpeg); or choose the format with --format png|png16|pfm|jpeg",
                    r.err().strip(), r::toString);
            r.assertNoStackTrace();
        }
        assertEquals(List.of(), names(), "nothing written, no temporary file");
    }

    @Test
    void withoutOutputTheNameTakesTheFormatsSuffix() throws Exception {
        Path scene = Files.copy(SCENE, dir.resolve("torus.raj"));
        // one process, for its working directory: --format jpeg names the output torus.jpg
        for (String[] c : new String[][] {{"jpeg", "torus.jpg", "jpeg"}}) {
            Process p = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                    "-XX:-UsePerfData", "-cp", System.getProperty("java.class.path"), Main.class.getName(), "render",
                    scene.toString(), "-q", "-r", "8x6", "--format", c[0]).directory(dir.toFile()).redirectErrorStream(true)
                    .start();
            String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
            assertEquals(0, p.waitFor(), out);
            assertEquals(c[2], magic(dir.resolve(c[1])), c[1]);
        }
    }

    @Test
    void standardOutputIsPngUnlessFormatSays() {
        RawRun png = MainTest.runRaw("render", SCENE.toString(), "-r", "8x6", "-q", "-o", "-");
        assertEquals(0, png.code(), png.err());
        assertEquals("png", magic(png.out()));
        RawRun jpeg = MainTest.runRaw("render", SCENE.toString(), "-r", "8x6", "-q", "-o", "-", "--format", "jpeg");
        assertEquals(0, jpeg.code(), jpeg.err());
        assertEquals("jpeg", magic(jpeg.out()));
    }

    @Test
    void jpegRefusesAlphaButTakesTheGamma() throws IOException {
        Path out = dir.resolve("a.jpg");
        Run alpha = render("-o", out.toString(), "--alpha");
        assertEquals(Main.USAGE, alpha.code(), alpha::toString);
        assertEquals("raja: JPEG has no alpha channel: --alpha needs a PNG format (png or png16)", alpha.err().strip());
        alpha.assertNoStackTrace();
        assertFalse(Files.exists(out));
        Path linear = dir.resolve("linear.jpg");
        Path srgb = dir.resolve("srgb.jpg");
        assertEquals(0, render("-o", linear.toString()).code());
        Run s = render("-o", srgb.toString(), "--gamma", "srgb");
        assertEquals(0, s.code(), s::toString);
        assertEquals("jpeg", magic(srgb));
        assertTrue(mean(ImageIO.read(srgb.toFile())) > mean(ImageIO.read(linear.toFile())) + 10,
                "the sRGB curve brightens the mid-tones");
    }

    private static double mean(BufferedImage im) {
        long sum = 0;
        for (int y = 0; y < im.getHeight(); y++) {
            for (int x = 0; x < im.getWidth(); x++) {
                int v = im.getRGB(x, y);
                sum += (v >> 16 & 0xFF) + (v >> 8 & 0xFF) + (v & 0xFF);
            }
        }
        return sum / (3.0 * im.getWidth() * im.getHeight());
    }

    @Test
    void mergeWritesPngOrJpegByItsSuffix() throws IOException {
        List<String> tiles = new ArrayList<>();
        for (int i = 0; i < 2; i++) {
            Path t = dir.resolve("tile-" + i + ".png");
            assertEquals(0, render("--tile", i + "/2", "-o", t.toString()).code());
            tiles.add(t.toString());
        }
        Path png = dir.resolve("merged.png");
        Path jpg = dir.resolve("merged.JPG");
        Path none = dir.resolve("merged");
        for (Path out : List.of(png, jpg, none)) {
            List<String> args = new ArrayList<>(List.of("merge", out.toString()));
            args.addAll(tiles);
            Run r = MainTest.run(args.toArray(new String[0]));
            assertEquals(0, r.code(), r::toString);
        }
        assertEquals("png", magic(png));
        assertEquals("jpeg", magic(jpg));
        assertEquals("png", magic(none));
        assertArrayEquals(Files.readAllBytes(png), Files.readAllBytes(none));
        BufferedImage j = ImageIO.read(jpg.toFile());
        assertEquals(16, j.getWidth());
        assertEquals(12, j.getHeight());
        for (String bad : new String[] {"merged.webp", "merged.pfm"}) {
            List<String> args = new ArrayList<>(List.of("merge", dir.resolve(bad).toString(), "missing-tile.png"));
            Run r = MainTest.run(args.toArray(new String[0]));
            assertEquals(Main.USAGE, r.code(), r::toString);
            assertTrue(r.err().startsWith("raja: cannot write " + dir.resolve(bad) + ": "), r::toString);
            assertFalse(r.err().contains("missing-tile"), () -> "OUT is checked before a tile is read: " + r);
            r.assertNoStackTrace();
            assertFalse(Files.exists(dir.resolve(bad)));
        }
    }

    @Test
    void mergeRefusesAJpegOfTilesWithAlphaOrSixteenBits() throws IOException {
        for (String[] c : new String[][] {{"--alpha", "8-bit with alpha", "JPEG has no alpha channel"},
            {"--format=png16", "16-bit", "JPEG holds 8-bit samples, not 16-bit ones"}}) {
            List<String> args = new ArrayList<>(List.of("merge", dir.resolve("m.jpg").toString()));
            for (int i = 0; i < 2; i++) {
                Path t = dir.resolve("t" + c[0].length() + "-" + i + ".png");
                assertEquals(0, render("--tile", i + "/2", c[0], "-o", t.toString()).code());
                args.add(t.toString());
            }
            Run r = MainTest.run(args.toArray(new String[0]));
            assertEquals(Main.USAGE, r.code(), r::toString);
            assertEquals("raja: cannot write " + dir.resolve("m.jpg") + ": " + c[2] + ", and the tiles are " + c[1]
                    + "; write a .png", r.err().strip());
            assertFalse(Files.exists(dir.resolve("m.jpg")));
        }
    }

    @Test
    void helpStatesTheRule() {
        Run r = MainTest.run("render", "--help");
        assertEquals(0, r.code());
        String help = r.out().replaceAll("\\s+", " ");
        assertTrue(help.contains("--format=png|png16|pfm|jpeg"), help);
        assertTrue(help.contains(".png, .pfm, .jpg or .jpeg (any case), none: png"), help);
        assertTrue(help.contains("no alpha, quality 0.95"), help);
        Run m = MainTest.run("merge", "--help");
        assertTrue(m.out().replaceAll("\\s+", " ").contains(".jpg or .jpeg JPEG"), m::toString);
    }
}
