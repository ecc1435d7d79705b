package org.raja.tile;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.ImageTypeSpecifier;
import javax.imageio.metadata.IIOMetadata;
import javax.imageio.metadata.IIOMetadataNode;
import javax.imageio.stream.ImageInputStream;
import javax.imageio.stream.MemoryCacheImageInputStream;
import org.raja.file.FileErrors;
import org.raja.image.FloatRaster;
import org.raja.image.ImageEncoder;
import org.raja.image.Region;
import org.w3c.dom.Node;

/** Reads a tile back from a PNG: its pixels and its {@code raja.*} text entries, checked before decoding. */
public final class TileReader {
    private static final String PNG_FORMAT = "javax_imageio_png_1.0";

    private TileReader() {
    }

    /**
     * Reads a PNG tile and its {@code raja.*} text entries. Its size, and the full size its
     * entries give, are checked against {@link FloatRaster#MAX_PIXELS} and the heap from the
     * file's header and text, before a pixel is decoded.
     *
     * @param file the PNG
     * @return the tile; an image without tile entries is a tile covering a whole image, whose
     *     {@link Tile#isTile()} is false
     * @throws UncheckedIOException {@code cannot read FILE: REASON} when the file cannot be read
     * @throws IllegalArgumentException when it is a directory, not an image, a damaged or
     *     crafted one, or its tile entries are invalid (the message starts with the file)
     */
    public static Tile read(Path file) {
        if (Files.isDirectory(file)) {
            throw new BadTileException(file + " is a directory, not a tile");
        }
        try (InputStream raw = Files.newInputStream(file);
                ImageInputStream in = new MemoryCacheImageInputStream(raw)) {
            Iterator<ImageReader> it = ImageIO.getImageReaders(in);
            if (!it.hasNext()) {
                throw new BadTileException(file + " is not an image (not a PNG, nor any format ImageIO reads)");
            }
            ImageReader reader = it.next();
            try {
                return read(file, reader, in);
            } catch (BadTileException e) {
                throw e;
            } catch (IOException | RuntimeException e) {
                // a damaged or crafted file: ImageIO says "Invalid scanline stride", "Error reading PNG image data"...
                throw new BadTileException(file + " is not a valid image (" + FileErrors.reason(e) + ")", e);
            } finally {
                reader.dispose();
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + file + ": " + FileErrors.reason(e), e);
        }
    }

    private static Tile read(Path file, ImageReader reader, ImageInputStream in) throws IOException {
        reader.setInput(in, true, false);
        int w = reader.getWidth(0);
        int h = reader.getHeight(0);
        TileLimits.checkPixels(file + ": its size", w, h);
        Map<String, String> text = rajaText(reader.getImageMetadata(0));
        String window = text.get(ImageEncoder.WINDOW_KEY);
        String size = text.get(ImageEncoder.SIZE_KEY);
        Region r = new Region(0, 0, w, h);
        int fw = w;
        int fh = h;
        if (window != null && size != null) {
            try {
                r = Region.parse(window);
            } catch (IllegalArgumentException e) {
                throw new BadTileException(file + ": invalid " + ImageEncoder.WINDOW_KEY + " '" + window + "': " + e.getMessage());
            }
            String[] s = size.split(",", -1);
            try {
                fw = Integer.parseInt(s[0].trim());
                fh = Integer.parseInt(s[1].trim());
            } catch (NumberFormatException | ArrayIndexOutOfBoundsException e) {
                throw new BadTileException(file + ": invalid " + ImageEncoder.SIZE_KEY + " '" + size + "'");
            }
            if (s.length != 2 || fw < 1 || fh < 1) {
                throw new BadTileException(file + ": invalid " + ImageEncoder.SIZE_KEY + " '" + size + "'");
            }
            TileLimits.checkPixels(file + ": its " + ImageEncoder.SIZE_KEY, fw, fh);
            if (!r.fitsIn(fw, fh) || r.getWidth() != w || r.getHeight() != h) {
                throw new BadTileException(file + ": tile window " + r + " does not match its " + w + "x" + h
                        + " pixels in a " + fw + "x" + fh + " image");
            }
        }
        ImageTypeSpecifier type = reader.getRawImageType(0);
        TileLimits.checkHeap(file + ": its " + w + "x" + h + " pixels", (long) w * h * TileLimits.bytesPerPixel(
                type != null ? type.getSampleModel(1, 1) : null));
        return new Tile(reader.read(0), r, fw, fh, text, file.toString());
    }

    /** The {@code raja.*} entries of a PNG's text. */
    private static Map<String, String> rajaText(IIOMetadata meta) {
        Map<String, String> text = new LinkedHashMap<>();
        if (meta == null || !List.of(meta.getMetadataFormatNames()).contains(PNG_FORMAT)) {
            return text;
        }
        for (Node n = meta.getAsTree(PNG_FORMAT).getFirstChild(); n != null; n = n.getNextSibling()) {
            if ("tEXt".equals(n.getNodeName())) {
                for (Node e = n.getFirstChild(); e != null; e = e.getNextSibling()) {
                    IIOMetadataNode entry = (IIOMetadataNode) e;
                    String keyword = entry.getAttribute("keyword");
                    if (keyword.startsWith("raja.")) {
                        text.put(keyword, entry.getAttribute("value"));
                    }
                }
            }
        }
        return text;
    }
}
