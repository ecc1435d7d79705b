package org.raja.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.raja.cli.MainTest.original;
import static org.raja.cli.MainTest.run;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.raja.cli.MainTest.Run;
import org.raja.golden.Conformance;
import org.raja.io.SceneReader;
import org.raja.renderer.GridSampler;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.scene.Scene;

/** {@code raja render --region/--tile/--format/--alpha/--gamma/--stats} and {@code raja merge}. */
@Conformance
class ProductionCliTest {
    private static final Path CSG = original("csg.raj");

    @TempDir
    Path dir;

    static int[] pixels(BufferedImage image) {
        return image.getRGB(0, 0, image.getWidth(), image.getHeight(), null, 0, image.getWidth());
    }

    private int[] full(int level) {
        Scene s = SceneReader.standard().read(CSG);
        RenderOptions.Builder b = RenderCommandTest.cli().size(67, 45); // the command line's default sampler
        if (level > 0) {
            b.sampler(new GridSampler(level));
        }
        return pixels(new Renderer(b.build()).render(s));
    }

    @Test
    void regionWritesTheWindowOfTheFullImage() throws IOException {
        Path out = dir.resolve("r.png");
        Run r = run("render", CSG.toString(), "-q", "-r", "67x45", "-a", "3", "--region", "31,3,5,40", "-o", out.toString());
        assertEquals(0, r.code(), r.err());
        BufferedImage im = ImageIO.read(out.toFile());
        assertEquals(5, im.getWidth());
        assertEquals(40, im.getHeight());
        int[] full = full(3);
        int[] px = pixels(im);
        for (int j = 0; j < 40; j++) {
            for (int i = 0; i < 5; i++) {
                assertEquals(full[(3 + j) * 67 + 31 + i], px[j * 5 + i]);
            }
        }
    }

    @Test
    void tilesMergeIntoTheFullImage() throws IOException {
        int n = 7;
        List<String> args = new ArrayList<>(List.of("merge", dir.resolve("merged.png").toString()));
        for (int i = n - 1; i >= 0; i--) {
            Path t = dir.resolve("tile-" + i + ".png");
            Run r = run("render", CSG.toString(), "-q", "-r", "67x45", "--tile", i + "/" + n, "-o", t.toString());
            assertEquals(0, r.code(), r.err());
            args.add(t.toString());
        }
        Run m = run(args.toArray(new String[0]));
        assertEquals(0, m.code(), m.err());
        assertArrayEquals(full(0), pixels(ImageIO.read(dir.resolve("merged.png").toFile())));
        // a missing tile is reported
        args.remove(args.size() - 1);
        Run bad = run(args.toArray(new String[0]));
        assertEquals(Main.USAGE, bad.code());
        assertTrue(bad.err().contains("do not cover"), bad.err());
    }

    @Test
    void formatsBySuffixAndOption() throws IOException {
        Path pfm = dir.resolve("x.pfm");
        assertEquals(0, run("render", CSG.toString(), "-q", "-r", "20x10", "-o", pfm.toString()).code());
        assertTrue(new String(Files.readAllBytes(pfm), 0, 3, StandardCharsets.US_ASCII).equals("PF\n"));
        assertEquals(20L * 10 * 12 + "PF\n20 10\n-1.0\n".length(), Files.size(pfm));
        Path p16 = dir.resolve("x16.png");
        Run r = run("render", CSG.toString(), "-q", "-r", "20x10", "--format", "png16", "--alpha", "--gamma", "srgb",
                "-o", p16.toString());
        assertEquals(0, r.code(), r.err());
        BufferedImage im = ImageIO.read(p16.toFile());
        assertEquals(16, im.getColorModel().getComponentSize(0));
        assertEquals(4, im.getRaster().getNumBands());
        Run bad = run("render", CSG.toString(), "-q", "-r", "20x10", "--alpha", "-o", dir.resolve("y.pfm").toString());
        assertEquals(Main.USAGE, bad.code());
        assertEquals(Main.USAGE, run("render", CSG.toString(), "-q", "--format", "tiff").code());
        assertEquals(Main.USAGE, run("render", CSG.toString(), "-q", "--region", "250,0,10,10").code());
        assertEquals(Main.USAGE, run("render", CSG.toString(), "-q", "--tile", "3/3").code());
        assertFalse(Files.exists(dir.resolve("y.pfm")));
    }

    @Test
    void statsArePrintedOnStandardError() {
        Run r = run("render", CSG.toString(), "-q", "--stats", "--sampler", "basic", "-r", "40x30", "-o",
                dir.resolve("s.png").toString());
        assertEquals(0, r.code(), r.err());
        for (String word : new String[] {"parse", "build", "render", "rays", "primary 1,200", "rays/s", "peak heap"}) {
            assertTrue(r.err().contains(word), word + " in:\n" + r.err());
        }
    }
}
