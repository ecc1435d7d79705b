package org.raja.production;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.raja.golden.Conformance;
import org.raja.golden.CsgScene;
import org.raja.golden.Shared;
import org.raja.image.FloatRaster;
import org.raja.image.ImageEncoder;
import org.raja.image.Region;
import org.raja.io.SceneReader;
import org.raja.renderer.BasicSampler;
import org.raja.renderer.DiadicSampler;
import org.raja.renderer.GridSampler;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.renderer.Sampler;
import org.raja.scene.Scene;
import org.raja.tile.Tile;
import org.raja.tile.TileMerge;
import org.raja.tile.TileReader;

/** Regions and tiles: every pixel of a window is the same pixel of the full render. */
class RegionTest {
    static final int W = 67;
    static final int H = 45;
    static Scene csg;
    static Scene nested;

    @TempDir
    Path dir;

    @BeforeAll
    static void scenes() {
        csg = CsgScene.build();
        // without ../shared only the tests that need no scene of it run (the others are @Conformance)
        nested = Shared.isPresent() ? SceneReader.standard().read(Shared.originalScene("nested.raj")) : null;
    }

    static RenderOptions.Builder opts(Sampler s) {
        return RenderOptions.builder().size(W, H).sampler(s).threads(3);
    }

    static int[] pixels(BufferedImage im) {
        return im.getRGB(0, 0, im.getWidth(), im.getHeight(), null, 0, im.getWidth());
    }

    /** Odd offsets and sizes, single pixels, single rows and columns, across the 32-pixel tile seams. */
    static final Region[] REGIONS = {
        new Region(0, 0, W, H), new Region(0, 0, 1, 1), new Region(W - 1, H - 1, 1, 1), new Region(31, 31, 1, 1),
        new Region(32, 32, 1, 1), new Region(13, 7, 31, 17), new Region(33, 0, 1, H), new Region(0, 9, W, 1),
        new Region(30, 29, 35, 13), new Region(31, 1, 3, 43), new Region(1, 31, 65, 3), new Region(5, 3, 33, 33),
    };

    @Test
    @Conformance
    void regionPixelsAreThoseOfTheFullRenderForEverySampler() {
        for (Scene scene : List.of(csg, nested)) {
            for (Sampler s : new Sampler[] {BasicSampler.INSTANCE, new GridSampler(3), DiadicSampler.INSTANCE}) {
                int[] full = pixels(new Renderer(opts(s).build()).render(scene));
                for (Region r : REGIONS) {
                    BufferedImage im = new Renderer(opts(s).region(r).build()).render(scene);
                    assertEquals(r.getWidth(), im.getWidth());
                    assertEquals(r.getHeight(), im.getHeight());
                    int[] px = pixels(im);
                    for (int j = 0; j < r.getHeight(); j++) {
                        for (int i = 0; i < r.getWidth(); i++) {
                            int expected = full[(r.getY() + j) * W + r.getX() + i];
                            if (px[j * r.getWidth() + i] != expected) {
                                throw new AssertionError(s + " region " + r + ": pixel (" + i + ", " + j + ") is "
                                        + Integer.toHexString(px[j * r.getWidth() + i]) + ", full render has "
                                        + Integer.toHexString(expected));
                            }
                        }
                    }
                }
            }
        }
    }

    @Test
    void regionRastersAreThoseOfTheFullRaster() {
        Sampler s = new GridSampler(3);
        FloatRaster full = new Renderer(opts(s).build()).renderRaster(csg);
        for (Region r : REGIONS) {
            FloatRaster part = new Renderer(opts(s).region(r).build()).renderRaster(csg);
            assertEquals(r, part.getWindow());
            for (int j = 0; j < r.getHeight(); j++) {
                for (int i = 0; i < r.getWidth(); i++) {
                    for (int c = 0; c < 3; c++) {
                        assertEquals(full.get(r.getX() + i, r.getY() + j, c), part.get(i, j, c), r + " " + i + "," + j);
                    }
                    assertEquals(full.getAlpha(r.getX() + i, r.getY() + j), part.getAlpha(i, j));
                }
            }
        }
    }

    @Test
    void regionsMustLieInsideTheImage() {
        assertThrows(IllegalArgumentException.class, () -> opts(BasicSampler.INSTANCE).region(60, 0, 8, 1).build());
        assertThrows(IllegalArgumentException.class, () -> opts(BasicSampler.INSTANCE).region(0, 45, 1, 1).build());
        assertThrows(IllegalArgumentException.class, () -> new Region(-1, 0, 1, 1));
        assertThrows(IllegalArgumentException.class, () -> new Region(0, 0, 0, 1));
        assertThrows(IllegalArgumentException.class, () -> Region.parse("1,2,3"));
        assertEquals(new Region(1, 2, 3, 4), Region.parse("1, 2,3,4"));
    }

    @Test
    void bandsPartitionTheRows() {
        for (int n = 1; n <= H; n++) {
            int next = 0;
            for (int i = 0; i < n; i++) {
                Region b = Region.band(i, n, W, H);
                assertEquals(next, b.getY());
                assertEquals(W, b.getWidth());
                next += b.getHeight();
            }
            assertEquals(H, next);
        }
        assertThrows(IllegalArgumentException.class, () -> Region.band(3, 3, W, H));
        assertThrows(IllegalArgumentException.class, () -> Region.band(0, H + 1, W, H));
    }

    @Test
    void tilesSplitAndMergedEqualTheFullRender() {
        for (Sampler s : new Sampler[] {BasicSampler.INSTANCE, new GridSampler(3), DiadicSampler.INSTANCE}) {
            int[] full = pixels(new Renderer(opts(s).build()).render(csg));
            for (int n : new int[] {1, 2, 5, 8}) {
                List<Tile> tiles = new ArrayList<>();
                for (int i = 0; i < n; i++) {
                    RenderOptions o = opts(s).region(Region.band(i, n, W, H)).build();
                    Path f = dir.resolve("tile-" + i + ".png");
                    ImageEncoder.writePng(new Renderer(o).render(csg), f,
                            ImageEncoder.tileText(o.getWindow(), W, H));
                    tiles.add(TileReader.read(f));
                }
                java.util.Collections.reverse(tiles); // order does not matter
                BufferedImage merged = TileMerge.merge(tiles);
                assertArrayEquals(full, pixels(merged), s + " in " + n + " tiles");
            }
        }
    }

    @Test
    void sixteenBitTilesWithAlphaMergeToTheFullImage() {
        FloatRaster full = new Renderer(opts(new GridSampler(3)).build()).renderRaster(csg);
        BufferedImage expected = ImageEncoder.toImage16(full, true, ImageEncoder.Gamma.LINEAR);
        List<Tile> tiles = new ArrayList<>();
        for (Region r : new Region[] {new Region(0, 0, 40, 20), new Region(40, 0, 27, 20), new Region(0, 20, W, 25)}) {
            FloatRaster part = new Renderer(opts(new GridSampler(3)).region(r).build()).renderRaster(csg);
            Path f = dir.resolve("t" + r.getX() + "-" + r.getY() + ".png");
            ImageEncoder.write(part, f, ImageEncoder.Format.PNG16, true, ImageEncoder.Gamma.LINEAR);
            tiles.add(TileReader.read(f));
        }
        BufferedImage merged = TileMerge.merge(tiles);
        for (int j = 0; j < H; j++) {
            for (int i = 0; i < W; i++) {
                for (int c = 0; c < 4; c++) {
                    assertEquals(expected.getRaster().getSample(i, j, c), merged.getRaster().getSample(i, j, c));
                }
            }
        }
    }

    @Test
    void mergeRejectsGapsAndOverlaps() {
        List<Tile> tiles = new ArrayList<>();
        for (Region r : new Region[] {new Region(0, 0, W, 20), new Region(0, 19, W, 20)}) {
            BufferedImage im = new Renderer(opts(BasicSampler.INSTANCE).region(r).build()).render(csg);
            tiles.add(new Tile(im, r, W, H));
        }
        assertThrows(IllegalArgumentException.class, () -> TileMerge.merge(tiles));
        tiles.remove(1);
        assertThrows(IllegalArgumentException.class, () -> TileMerge.merge(tiles));
    }
}
