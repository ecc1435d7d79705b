package org.raja.tile;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.raja.image.Region;

/** Merging many tiles: the overlap and coverage checks are linear, and name the tiles. */
class TileMergeTest {
    private static Tile pixel(int x, int y, int w, int rgb) {
        BufferedImage im = new BufferedImage(1, 1, BufferedImage.TYPE_INT_RGB);
        im.setRGB(0, 0, rgb);
        return new Tile(im, new Region(x, y, 1, 1), w, w, java.util.Map.of(), "t" + x + "_" + y);
    }

    @Test
    void tensOfThousandsOfOnePixelTilesMergeInAnyOrder() {
        int w = 200;
        List<Tile> tiles = new ArrayList<>();
        for (int y = 0; y < w; y++) {
            for (int x = 0; x < w; x++) {
                tiles.add(pixel(x, y, w, (x * 1103 + y * 7) & 0xffffff));
            }
        }
        Collections.shuffle(tiles, new Random(3));
        BufferedImage m = TileMerge.merge(tiles);
        for (int y = 0; y < w; y++) {
            for (int x = 0; x < w; x++) {
                assertEquals((x * 1103 + y * 7) & 0xffffff, m.getRGB(x, y) & 0xffffff);
            }
        }
    }

    @Test
    void anOverlapNamesBothTilesAndAGapItsPixel() {
        List<Tile> tiles = new ArrayList<>();
        for (int y = 0; y < 3; y++) {
            for (int x = 0; x < 3; x++) {
                tiles.add(pixel(x, y, 3, 0));
            }
        }
        tiles.add(pixel(1, 2, 3, 0));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> TileMerge.merge(tiles));
        assertEquals("tiles overlap: t1_2 (window " + new Region(1, 2, 1, 1) + ") and t1_2 (window "
                + new Region(1, 2, 1, 1) + ")", e.getMessage());
        tiles.remove(tiles.size() - 1);
        tiles.remove(4);
        e = assertThrows(IllegalArgumentException.class, () -> TileMerge.merge(tiles));
        assertEquals("the tiles do not cover the 3x3 image: pixel (1, 1) is missing", e.getMessage());
    }
}
