package org.raja.tile;

import java.awt.image.BufferedImage;
import java.awt.image.WritableRaster;
import java.util.BitSet;
import java.util.List;
import org.raja.image.Region;

/** Merges the tiles of a split render into the full image, once they are checked to make one. */
public final class TileMerge {
    private TileMerge() {
    }

    /**
     * Assembles tiles into the full image. The tiles must agree on the full size, on their
     * pixel layout (all 8-bit, or all 16-bit, with or without alpha) and on their fingerprint
     * ({@link Tile#FINGERPRINT_KEYS}: a key one tile has, every tile has, with the same value),
     * must lie in the image without overlapping, and must cover it. All of this is checked
     * before the image is allocated, and so is the heap.
     *
     * @param tiles the tiles
     * @return the full image, of the tiles' pixel layout
     * @throws IllegalArgumentException when the tiles do not make one image
     */
    public static BufferedImage merge(List<Tile> tiles) {
        if (tiles.isEmpty()) {
            throw new IllegalArgumentException("no tiles to merge");
        }
        Tile first = tiles.get(0);
        int fw = first.getFullWidth();
        int fh = first.getFullHeight();
        TileLimits.checkPixels(first.getName() + ": the full size", fw, fh);
        BufferedImage proto = first.getImage();
        java.awt.image.ColorModel cm = proto.getColorModel();
        long area = 0;
        for (Tile t : tiles) {
            if (t.getFullWidth() != fw || t.getFullHeight() != fh) {
                throw new IllegalArgumentException("tiles of different images: " + first.getName() + " is a tile of a "
                        + fw + "x" + fh + " image, " + t.getName() + " of a " + t.getFullWidth() + "x"
                        + t.getFullHeight() + " one");
            }
            for (String key : Tile.FINGERPRINT_KEYS) {
                String a = first.getText().get(key);
                String b = t.getText().get(key);
                if (!java.util.Objects.equals(a, b)) {
                    throw new IllegalArgumentException(first.getName() + " and " + t.getName() + " " + difference(key)
                            + " (" + key + " " + quoted(a) + " and " + quoted(b) + ")");
                }
            }
            BufferedImage im = t.getImage();
            if (!im.getColorModel().equals(cm) || im.getSampleModel().getNumBands() != proto.getSampleModel().getNumBands()
                    || im.getSampleModel().getTransferType() != proto.getSampleModel().getTransferType()) {
                throw new IllegalArgumentException("tiles of different pixel formats (mixing 8-bit, 16-bit or alpha): "
                        + first.getName() + " and " + t.getName());
            }
            Region r = t.getWindow();
            if (!r.fitsIn(fw, fh) || r.getWidth() != im.getWidth() || r.getHeight() != im.getHeight()) {
                throw new IllegalArgumentException(t.getName() + ": tile window " + r + " does not match its "
                        + im.getWidth() + "x" + im.getHeight() + " pixels in a " + fw + "x" + fh + " image");
            }
            area += (long) r.getWidth() * r.getHeight();
        }
        // one bit per pixel: a tile whose rows meet bits already set overlaps an earlier tile
        // (found by a scan on failure only), so the check is linear in the pixels and the tiles
        BitSet covered = new BitSet(fw * fh);
        for (int i = 0; i < tiles.size(); i++) {
            Region r = tiles.get(i).getWindow();
            for (int j = r.getY(); j < r.getY() + r.getHeight(); j++) {
                int from = j * fw + r.getX();
                int to = from + r.getWidth();
                int taken = covered.nextSetBit(from);
                if (taken >= 0 && taken < to) {
                    Tile other = firstCovering(tiles, i, taken % fw, taken / fw);
                    throw new IllegalArgumentException("tiles overlap: " + other.getName() + " (window "
                            + other.getWindow() + ") and " + tiles.get(i).getName() + " (window " + r + ")");
                }
                covered.set(from, to);
            }
        }
        if (area != (long) fw * fh) { // the tiles lie in the image without overlapping: a gap is all that remains
            int hole = covered.nextClearBit(0);
            throw new IllegalArgumentException("the tiles do not cover the " + fw + "x" + fh + " image: pixel ("
                    + hole % fw + ", " + hole / fw + ") is missing");
        }
        TileLimits.checkHeap("the merged " + fw + "x" + fh + " image would", (long) fw * fh * TileLimits.bytesPerPixel(proto.getSampleModel()));
        WritableRaster out = cm.createCompatibleWritableRaster(fw, fh);
        for (Tile t : tiles) {
            out.setDataElements(t.getWindow().getX(), t.getWindow().getY(), t.getImage().getRaster());
        }
        return new BufferedImage(cm, out, cm.isAlphaPremultiplied(), null);
    }

    /** The first of the tiles before {@code end} whose window holds pixel (x, y). */
    private static Tile firstCovering(List<Tile> tiles, int end, int x, int y) {
        for (int k = 0; k < end; k++) {
            Region r = tiles.get(k).getWindow();
            if (x >= r.getX() && x < r.getX() + r.getWidth() && y >= r.getY() && y < r.getY() + r.getHeight()) {
                return tiles.get(k);
            }
        }
        throw new IllegalStateException("no tile holds pixel (" + x + ", " + y + ")");
    }

    private static String difference(String key) {
        switch (key) {
            case Tile.SCENE_KEY:
                return "come from different scene files";
            case Tile.OPTIONS_KEY:
                return "were rendered with different options";
            case Tile.VERSION_KEY:
                return "were rendered by different versions of Raja";
            default:
                return "differ";
        }
    }

    private static String quoted(String v) {
        return v == null ? "none" : "'" + v + "'";
    }
}
