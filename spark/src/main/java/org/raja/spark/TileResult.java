package org.raja.spark;

import java.io.ByteArrayOutputStream;
import java.io.Serializable;
import java.util.zip.DataFormatException;
import java.util.zip.Deflater;
import java.util.zip.Inflater;
import org.raja.image.Region;

/**
 * A rendered band of one frame, as a task returns it to the driver: its place, the fingerprint
 * it was rendered with (the SHA-256 of the scene's bytes as the executor received them, the
 * options, the library's version there) and its 8-bit pixels, deflated (3 bytes a pixel before
 * compression). Immutable.
 */
public final class TileResult implements Serializable {
    private static final long serialVersionUID = 1L;

    private final int task;
    private final int frame;
    private final int tile;
    private final int x;
    private final int y;
    private final int width;
    private final int height;
    private final String sceneSha256;
    private final String options;
    private final String version;
    private final byte[] pixels;

    /**
     * @param task the task (partition) that rendered it
     * @param frame the frame
     * @param tile the band
     * @param window the band's window of the image
     * @param sceneSha256 the SHA-256 of the scene bytes it was rendered from
     * @param options the options fingerprint ({@link RenderSpec#optionsFingerprint()})
     * @param version the library version that rendered it
     * @param rgb the pixels, 0xRRGGBB, row by row, of the window's size
     */
    public TileResult(int task, int frame, int tile, Region window, String sceneSha256, String options, String version,
            int[] rgb) {
        this.task = task;
        this.frame = frame;
        this.tile = tile;
        this.x = window.getX();
        this.y = window.getY();
        this.width = window.getWidth();
        this.height = window.getHeight();
        this.sceneSha256 = sceneSha256;
        this.options = options;
        this.version = version;
        this.pixels = deflate(rgb);
    }

    /** @return the task that rendered it */
    public int getTask() {
        return task;
    }

    /** @return the frame */
    public int getFrame() {
        return frame;
    }

    /** @return the band */
    public int getTile() {
        return tile;
    }

    /** @return the band's window of the image */
    public Region getWindow() {
        return new Region(x, y, width, height);
    }

    /** @return the SHA-256 of the scene bytes the tile was rendered from */
    public String getSceneSha256() {
        return sceneSha256;
    }

    /** @return the options it was rendered with */
    public String getOptions() {
        return options;
    }

    /** @return the library version that rendered it */
    public String getVersion() {
        return version;
    }

    /** @return the size of the deflated pixels, in bytes */
    public int getCompressedSize() {
        return pixels.length;
    }

    /**
     * Writes the pixels into a full image's packed pixels.
     *
     * @param image the image's pixels, 0xRRGGBB, row by row
     * @param imageWidth the image's width
     */
    public void copyInto(int[] image, int imageWidth) {
        byte[] b = new byte[3 * width * height];
        Inflater inf = new Inflater();
        try {
            inf.setInput(pixels);
            int n = 0;
            while (n < b.length) {
                int k = inf.inflate(b, n, b.length - n);
                if (k == 0 && (inf.finished() || inf.needsInput())) {
                    break;
                }
                n += k;
            }
            if (n != b.length) {
                throw new IllegalStateException("tile " + tile + " of frame " + frame + " holds " + n + " bytes of pixels, "
                        + "not " + b.length);
            }
        } catch (DataFormatException e) {
            throw new IllegalStateException("tile " + tile + " of frame " + frame + " is damaged: " + e.getMessage(), e);
        } finally {
            inf.end();
        }
        for (int j = 0, p = 0; j < height; j++) {
            int row = (y + j) * imageWidth + x;
            for (int i = 0; i < width; i++, p += 3) {
                image[row + i] = (b[p] & 0xff) << 16 | (b[p + 1] & 0xff) << 8 | (b[p + 2] & 0xff);
            }
        }
    }

    private static byte[] deflate(int[] rgb) {
        byte[] b = new byte[3 * rgb.length];
        for (int i = 0, p = 0; i < rgb.length; i++, p += 3) {
            b[p] = (byte) (rgb[i] >> 16);
            b[p + 1] = (byte) (rgb[i] >> 8);
            b[p + 2] = (byte) rgb[i];
        }
        Deflater d = new Deflater(Deflater.BEST_SPEED);
        try {
            d.setInput(b);
            d.finish();
            ByteArrayOutputStream out = new ByteArrayOutputStream(Math.max(64, b.length / 4));
            byte[] buf = new byte[1 << 16];
            while (!d.finished()) {
                out.write(buf, 0, d.deflate(buf));
            }
            return out.toByteArray();
        } finally {
            d.end();
        }
    }
}
