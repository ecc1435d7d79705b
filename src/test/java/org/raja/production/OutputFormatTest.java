package org.raja.production;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.awt.image.Raster;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Vector3D;
import org.raja.form.Sphere;
import org.raja.golden.CsgScene;
import org.raja.image.FloatRaster;
import org.raja.image.ImageEncoder.Format;
import org.raja.image.ImageEncoder.Gamma;
import org.raja.image.ImageEncoder;
import org.raja.image.Quantization;
import org.raja.light.PointLightSource;
import org.raja.renderer.GridSampler;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.RenderStatistics;
import org.raja.renderer.Renderer;
import org.raja.scene.HorizontalCamera;
import org.raja.scene.Scene;
import org.raja.scene.World;
import org.raja.solid.Aggregate;
import org.raja.solid.BasicSolid;
import org.raja.solid.DirectedGraph;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.volume.IsotropicVolume;

/** PNG, 16-bit PNG, PFM, alpha and gamma, read back and checked against the float raster. */
class OutputFormatTest {
    @TempDir
    Path dir;

    /** A bright glass ball in the void: background around it, colours above 1 on its highlight. */
    static Scene ball() {
        LocalTexture glass = new LocalTexture(new RGB(0.9, 0.2, 0.1), RGB.grey(0.5), RGB.grey(0.2),
                RGB.BLACK, RGB.grey(0.6), 40, 0);
        BasicSolid ball = new BasicSolid(
                new BasicTexturedForm(new Sphere(new Point3D(0, 0, 1), 1), new PlainTexture(glass)),
                new IsotropicVolume(1.5));
        World world = new World(new Aggregate(List.of(ball), DirectedGraph.empty()),
                List.of(new PointLightSource(new Point3D(-5, 5, 8), RGB.grey(2))),
                new RGB(0.2, 0.3, 0.5), RGB.grey(0.1), new IsotropicVolume(1.0));
        return new Scene(world, new HorizontalCamera(new Point3D(-6, 0, 1), new Vector3D(1, 0, 0), 2, 2, 1.5));
    }

    static Renderer renderer(int level) {
        return new Renderer(RenderOptions.builder().size(61, 43).sampler(new GridSampler(level)).threads(2).build());
    }

    static int[] pixels(BufferedImage im) {
        return im.getRGB(0, 0, im.getWidth(), im.getHeight(), null, 0, im.getWidth());
    }

    @Test
    void theRasterGivesTheEightBitImageBitForBit() {
        for (Scene s : List.of(ball(), CsgScene.build())) {
            for (int level : new int[] {1, 3}) {
                Renderer r = renderer(level);
                assertArrayEquals(pixels(r.render(s)), pixels(r.renderRaster(s).toImage()));
            }
        }
    }

    @Test
    void eightBitPngWithAlphaAndGamma() throws IOException {
        FloatRaster raster = renderer(1).renderRaster(ball());
        for (Gamma g : Gamma.values()) {
            Path f = dir.resolve("a-" + g + ".png");
            ImageEncoder.write(raster, f, Format.PNG, true, g);
            BufferedImage im = ImageIO.read(f.toFile());
            assertEquals(4, im.getRaster().getNumBands());
            Raster px = im.getRaster();
            for (int j = 0; j < raster.getHeight(); j++) {
                for (int i = 0; i < raster.getWidth(); i++) {
                    for (int c = 0; c < 3; c++) {
                        assertEquals(Quantization.toChannel(g.encode(raster.get(i, j, c))), px.getSample(i, j, c));
                    }
                    assertEquals(Quantization.toChannel(raster.getAlpha(i, j)), px.getSample(i, j, 3));
                }
            }
        }
        // sRGB brightens mid-tones
        assertEquals(0.5, Gamma.SRGB.encode(0.214), 1e-3);
        assertEquals(1, Gamma.SRGB.encode(7), 0);
    }

    @Test
    void coverageIsZeroOnMissesOneOnHitsAndAFractionOnEdges() {
        FloatRaster basic = renderer(1).renderRaster(ball());
        int zeros = 0;
        int ones = 0;
        for (float a : basic.getAlpha()) {
            assertTrue(a == 0 || a == 1, "one ray per pixel: " + a);
            zeros += a == 0 ? 1 : 0;
            ones += a == 1 ? 1 : 0;
        }
        assertTrue(zeros > 100 && ones > 100, zeros + " misses, " + ones + " hits");
        // the corner sees the background
        assertEquals(0f, basic.getAlpha(0, 0));
        assertEquals(0.2f, basic.get(0, 0, 0), 1e-6);
        assertEquals(1f, basic.getAlpha(30, 21));
        FloatRaster grid = renderer(4).renderRaster(ball());
        int partial = 0;
        for (float a : grid.getAlpha()) {
            partial += a > 0 && a < 1 ? 1 : 0;
            assertEquals(0, Math.round(a * 16) - a * 16, 1e-6, "a multiple of 1/16");
        }
        assertTrue(partial > 10, partial + " edge pixels");
    }

    @Test
    void sixteenBitPngReadsBackClampedAndRounded() throws IOException {
        FloatRaster raster = renderer(3).renderRaster(CsgScene.build());
        for (boolean alpha : new boolean[] {false, true}) {
            Path f = dir.resolve("x" + alpha + ".png");
            ImageEncoder.write(raster, f, Format.PNG16, alpha, Gamma.LINEAR);
            BufferedImage im = ImageIO.read(f.toFile());
            assertEquals(16, im.getColorModel().getComponentSize(0));
            assertEquals(alpha ? 4 : 3, im.getRaster().getNumBands());
            Raster px = im.getRaster();
            int mid = 0;
            for (int j = 0; j < raster.getHeight(); j++) {
                for (int i = 0; i < raster.getWidth(); i++) {
                    for (int c = 0; c < 3; c++) {
                        float v = raster.get(i, j, c);
                        int expected = v <= 0 ? 0 : v >= 1 ? 65535 : (int) Math.round(v * 65535.0);
                        assertEquals(expected, px.getSample(i, j, c), i + "," + j + "," + c);
                        mid += expected % 257 != 0 ? 1 : 0;
                    }
                    if (alpha) {
                        assertEquals(Math.round(raster.getAlpha(i, j) * 65535.0), px.getSample(i, j, 3));
                    }
                }
            }
            assertTrue(mid > 100, "16-bit values that 8 bits cannot hold: " + mid);
        }
    }

    /** A PFM reader after the spec: "PF" (RGB) or "Pf" (grey), W H, scale (negative: little-endian), rows bottom to top. */
    static float[][] readPfm(Path f) throws IOException {
        byte[] b = Files.readAllBytes(f);
        int pos = 0;
        String[] header = new String[3];
        for (int k = 0; k < 3; k++) {
            int start = pos;
            while (b[pos] != '\n') {
                pos++;
            }
            header[k] = new String(b, start, pos - start, StandardCharsets.US_ASCII);
            pos++;
        }
        int channels = header[0].equals("PF") ? 3 : header[0].equals("Pf") ? 1 : -1;
        assertTrue(channels > 0, header[0]);
        String[] wh = header[1].trim().split("\\s+");
        int w = Integer.parseInt(wh[0]);
        int h = Integer.parseInt(wh[1]);
        double scale = Double.parseDouble(header[2].trim());
        ByteBuffer buf = ByteBuffer.wrap(b, pos, b.length - pos)
                .order(scale < 0 ? ByteOrder.LITTLE_ENDIAN : ByteOrder.BIG_ENDIAN);
        assertEquals((long) w * h * channels * 4, b.length - pos);
        float[][] rows = new float[h][w * channels];
        for (int j = h - 1; j >= 0; j--) {
            for (int k = 0; k < w * channels; k++) {
                rows[j][k] = buf.getFloat();
            }
        }
        return rows;
    }

    @Test
    void pfmHoldsTheLinearUnclampedFloats() throws IOException {
        FloatRaster raster = renderer(1).renderRaster(ball());
        Path f = dir.resolve("x.pfm");
        ImageEncoder.write(raster, f, Format.PFM, false, Gamma.LINEAR);
        String head = new String(Files.readAllBytes(f), 0, 16, StandardCharsets.US_ASCII);
        assertTrue(head.startsWith("PF\n61 43\n-1.0\n"), head);
        float[][] rows = readPfm(f);
        float max = 0;
        for (int j = 0; j < raster.getHeight(); j++) {
            for (int i = 0; i < raster.getWidth(); i++) {
                for (int c = 0; c < 3; c++) {
                    assertEquals(Float.floatToIntBits(raster.get(i, j, c)), Float.floatToIntBits(rows[j][3 * i + c]));
                    max = Math.max(max, rows[j][3 * i + c]);
                }
            }
        }
        assertTrue(max > 1, "unclamped highlight: " + max);
    }

    @Test
    void writersLeaveNoTemporaryFiles() throws IOException {
        FloatRaster raster = renderer(1).renderRaster(ball());
        for (Format fm : Format.values()) {
            ImageEncoder.write(raster, dir.resolve("o" + fm.suffix()), fm, false, Gamma.LINEAR);
        }
        try (var s = Files.list(dir)) {
            assertEquals(3, s.count()); // o.png (written twice), o.pfm and o.jpg
        }
    }

    @Test
    void statisticsCountTimesRaysAndMemory() {
        RenderStatistics st = new RenderStatistics();
        renderer(2).renderRaster(CsgScene.build(), st, p -> { });
        assertEquals(61L * 43 * 4, st.getPrimary());
        assertTrue(st.getShadow() > 0);
        assertTrue(st.getRenderNanos() > 0 && st.getBuildNanos() > 0);
        assertTrue(st.getRaysPerSecond() > 0);
        assertTrue(st.getPeakHeapBytes() > 0);
        assertEquals(61L * 43, st.getPixels());
        String text = st.toString();
        assertTrue(text.contains("rays/s") && text.contains("peak heap"), text);
        assertTrue(text.startsWith("render ") && !text.contains("parsed"), "a library's figures, not the CLI's: " + text);
        assertEquals(3, text.split("\n").length, text);
    }
}
