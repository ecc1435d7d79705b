package org.raja.image;

import java.awt.Transparency;
import java.awt.color.ColorSpace;
import java.awt.image.BufferedImage;
import java.awt.image.ComponentColorModel;
import java.awt.image.DataBuffer;
import java.awt.image.WritableRaster;
import java.io.IOException;
import java.io.OutputStream;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.BitSet;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import javax.imageio.IIOImage;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.ImageTypeSpecifier;
import javax.imageio.ImageWriter;
import javax.imageio.metadata.IIOMetadata;
import javax.imageio.metadata.IIOMetadataNode;
import javax.imageio.stream.ImageInputStream;
import javax.imageio.stream.ImageOutputStream;
import org.w3c.dom.Node;

/**
 * Writes rendered images: 8-bit PNG (the original's single-precision quantisation), 16-bit
 * PNG, and PFM (linear, unclamped floats); reads back and merges the tiles of a split
 * render. Every writer to a path goes through {@link OutputFile}, so the target is never
 * half-written (and links, devices and modes are as its rules say); each has a twin writing to
 * a stream. Quantisation is {@link Quantization}'s.
 *
 * <p>A PNG of a partial raster (a {@link Region} of the image) carries two {@code tEXt}
 * entries: {@value #WINDOW_KEY} ({@code X,Y,W,H}, its place in the full image) and
 * {@value #SIZE_KEY} ({@code W,H}, the full size); {@link #merge} assembles such tiles.
 */
public final class ImageOutput {
    /** The PNG text keyword of a tile's window in the full image: {@code X,Y,W,H}. */
    public static final String WINDOW_KEY = "raja.window";
    /** The PNG text keyword of the full image size of a tile: {@code W,H}. */
    public static final String SIZE_KEY = "raja.size";

    private static final String PNG_FORMAT = "javax_imageio_png_1.0";

    /** The file formats. */
    public enum Format {
        /** 8-bit PNG, quantised as the original did (the default). */
        PNG,
        /** 16-bit PNG: clamped to [0, 1], {@code round(v·65535)}. */
        PNG16,
        /** Portable float map: linear, unclamped 32-bit floats, little-endian, rows bottom to top. */
        PFM;

        /**
         * @param name {@code png}, {@code png16} or {@code pfm}, in any case
         * @return the format
         * @throws IllegalArgumentException on another name
         */
        public static Format ofName(String name) {
            switch (name.toLowerCase(Locale.ROOT)) {
                case "png":
                    return PNG;
                case "png16":
                    return PNG16;
                case "pfm":
                    return PFM;
                default:
                    throw new IllegalArgumentException("expected png, png16 or pfm, found '" + name + "'");
            }
        }

        /**
         * @param file a file name
         * @return PFM for a {@code .pfm} suffix, PNG otherwise
         */
        public static Format ofFile(Path file) {
            Path name = file.getFileName(); // none for the root directory
            return name != null && name.toString().toLowerCase(Locale.ROOT).endsWith(".pfm") ? PFM : PNG;
        }

        /** @return the usual file suffix, with its dot */
        public String suffix() {
            return this == PFM ? ".pfm" : ".png";
        }
    }

    /** The transfer function applied to the clamped values of PNG outputs. */
    public enum Gamma {
        /** None: the values as traced (the original's output). */
        LINEAR,
        /** The sRGB encoding (IEC 61966-2-1). */
        SRGB;

        /**
         * @param name {@code linear} or {@code srgb}, in any case
         * @return the gamma
         * @throws IllegalArgumentException on another name
         */
        public static Gamma ofName(String name) {
            switch (name.toLowerCase(Locale.ROOT)) {
                case "linear":
                    return LINEAR;
                case "srgb":
                    return SRGB;
                default:
                    throw new IllegalArgumentException("expected linear or srgb, found '" + name + "'");
            }
        }

        /**
         * @param v a value
         * @return the value clamped to [0, 1] and encoded (NaN gives 0)
         */
        public double encode(double v) {
            if (!(v > 0)) {
                return 0;
            }
            double c = Math.min(v, 1.0);
            if (this == LINEAR || c == 1) {
                return c;
            }
            return c <= 0.0031308 ? 12.92 * c : 1.055 * Math.pow(c, 1 / 2.4) - 0.055;
        }
    }

    /** A tile read back from a PNG: its image, its window and the full image size. */
    public static final class Tile {
        private final BufferedImage image;
        private final Region window;
        private final int fullWidth;
        private final int fullHeight;

        /**
         * @param image the pixels
         * @param window where they lie in the full image
         * @param fullWidth full image width
         * @param fullHeight full image height
         */
        public Tile(BufferedImage image, Region window, int fullWidth, int fullHeight) {
            this.image = image;
            this.window = window;
            this.fullWidth = fullWidth;
            this.fullHeight = fullHeight;
        }

        /** @return the pixels */
        public BufferedImage getImage() {
            return image;
        }

        /** @return where they lie in the full image */
        public Region getWindow() {
            return window;
        }

        /** @return full image width */
        public int getFullWidth() {
            return fullWidth;
        }

        /** @return full image height */
        public int getFullHeight() {
            return fullHeight;
        }
    }

    private ImageOutput() {
    }

    /**
     * Writes a raster in a format, with the tile text entries of a partial raster
     * ({@link #tileText(FloatRaster)}).
     *
     * @param raster the raster
     * @param file the target
     * @param format the format
     * @param alpha whether PNGs get an alpha channel (the coverage); PFM has none
     * @param gamma the transfer function of PNGs (PFM stays linear)
     * @throws IllegalArgumentException when alpha or sRGB is asked of PFM
     * @throws UncheckedIOException when the file cannot be written
     */
    public static void write(FloatRaster raster, Path file, Format format, boolean alpha, Gamma gamma) {
        write(raster, file, format, alpha, gamma, tileText(raster));
    }

    /**
     * Writes a raster in a format, with the given PNG text entries, by the rules of
     * {@link OutputFile}.
     *
     * @param raster the raster
     * @param file the target
     * @param format the format
     * @param alpha whether PNGs get an alpha channel (the coverage); PFM has none
     * @param gamma the transfer function of PNGs (PFM stays linear)
     * @param text {@code tEXt} entries of a PNG (keyword to value), possibly none; PFM has none
     * @throws IllegalArgumentException when alpha or sRGB is asked of PFM
     * @throws UncheckedIOException when the file cannot be written
     */
    public static void write(FloatRaster raster, Path file, Format format, boolean alpha, Gamma gamma,
            Map<String, String> text) {
        checkFormat(format, alpha, gamma);
        OutputFile.of(file).writeStream(out -> write(raster, out, format, alpha, gamma, text));
    }

    /**
     * Writes a raster in a format to a stream (standard output, for one), which stays open.
     *
     * @param raster the raster
     * @param out the stream
     * @param format the format
     * @param alpha whether PNGs get an alpha channel (the coverage); PFM has none
     * @param gamma the transfer function of PNGs (PFM stays linear)
     * @param text {@code tEXt} entries of a PNG (keyword to value), possibly none; PFM has none
     * @throws IllegalArgumentException when alpha or sRGB is asked of PFM
     * @throws IOException when the stream fails
     */
    public static void write(FloatRaster raster, OutputStream out, Format format, boolean alpha, Gamma gamma,
            Map<String, String> text) throws IOException {
        checkFormat(format, alpha, gamma);
        switch (format) {
            case PNG:
                out.write(encodePng(toImage8(raster, alpha, gamma), text));
                break;
            case PNG16:
                out.write(encodePng(toImage16(raster, alpha, gamma), text));
                break;
            case PFM:
                writePfm(raster, out);
                break;
            default:
                throw new AssertionError(format);
        }
    }

    private static void checkFormat(Format format, boolean alpha, Gamma gamma) {
        if (format == Format.PFM && (alpha || gamma != Gamma.LINEAR)) {
            throw new IllegalArgumentException("PFM holds linear RGB only: no alpha and no sRGB gamma");
        }
    }

    /**
     * @param raster a raster
     * @return the tile text entries of a partial raster, none for a full one
     */
    public static Map<String, String> tileText(FloatRaster raster) {
        return tileText(raster.getWindow(), raster.getFullWidth(), raster.getFullHeight());
    }

    /**
     * @param window where a tile lies
     * @param fullWidth full image width
     * @param fullHeight full image height
     * @return the tile text entries, none when the window is the full image
     */
    public static Map<String, String> tileText(Region window, int fullWidth, int fullHeight) {
        Map<String, String> m = new LinkedHashMap<>();
        if (!window.equals(new Region(0, 0, fullWidth, fullHeight))) {
            m.put(WINDOW_KEY, window.toString());
            m.put(SIZE_KEY, fullWidth + "," + fullHeight);
        }
        return m;
    }

    /**
     * The 8-bit image of a raster: {@link Quantization#toChannel} of the encoded values (with
     * linear gamma and no alpha, exactly {@link FloatRaster#toImage()}).
     *
     * @param raster the raster
     * @param alpha whether to add the coverage as alpha (quantised likewise)
     * @param gamma the transfer function
     * @return an RGB or ARGB image
     */
    public static BufferedImage toImage8(FloatRaster raster, boolean alpha, Gamma gamma) {
        if (!alpha && gamma == Gamma.LINEAR) {
            return raster.toImage();
        }
        int w = raster.getWidth();
        int h = raster.getHeight();
        float[] f = raster.getRgb();
        float[] a = raster.getAlpha();
        int[] px = new int[w * h];
        for (int p = 0; p < px.length; p++) {
            int v = Quantization.toChannel(gamma.encode(f[3 * p])) << 16 | Quantization.toChannel(gamma.encode(f[3 * p + 1])) << 8
                    | Quantization.toChannel(gamma.encode(f[3 * p + 2]));
            px[p] = alpha ? Quantization.toChannel(a[p]) << 24 | v : v;
        }
        BufferedImage image = new BufferedImage(w, h, alpha ? BufferedImage.TYPE_INT_ARGB : BufferedImage.TYPE_INT_RGB);
        image.setRGB(0, 0, w, h, px, 0, w);
        return image;
    }

    /**
     * The 16-bit image of a raster: clamped, encoded, {@code round(v·65535)}.
     *
     * @param raster the raster
     * @param alpha whether to add the coverage as alpha
     * @param gamma the transfer function
     * @return an image of 16-bit samples (RGB or RGBA, non-premultiplied)
     */
    public static BufferedImage toImage16(FloatRaster raster, boolean alpha, Gamma gamma) {
        int w = raster.getWidth();
        int h = raster.getHeight();
        ComponentColorModel cm = new ComponentColorModel(ColorSpace.getInstance(ColorSpace.CS_sRGB), alpha, false,
                alpha ? Transparency.TRANSLUCENT : Transparency.OPAQUE, DataBuffer.TYPE_USHORT);
        WritableRaster wr = cm.createCompatibleWritableRaster(w, h);
        float[] f = raster.getRgb();
        float[] a = raster.getAlpha();
        int bands = alpha ? 4 : 3;
        int[] row = new int[w * bands];
        for (int j = 0; j < h; j++) {
            for (int i = 0; i < w; i++) {
                int p = j * w + i;
                for (int c = 0; c < 3; c++) {
                    row[i * bands + c] = Quantization.toChannel16(gamma.encode(f[3 * p + c]));
                }
                if (alpha) {
                    row[i * bands + 3] = Quantization.toChannel16(a[p]);
                }
            }
            wr.setPixels(0, j, w, 1, row);
        }
        return new BufferedImage(cm, wr, false, null);
    }

    /**
     * Writes a PNG by the rules of {@link OutputFile}. The bytes are those of
     * {@code ImageIO.write(image, "png", file)}.
     *
     * @param image the image
     * @param file the target
     * @throws UncheckedIOException when the file cannot be written
     */
    public static void writePng(BufferedImage image, Path file) {
        writePng(image, file, Map.of());
    }

    /**
     * Writes a PNG with text entries by the rules of {@link OutputFile} (the image is encoded
     * while the temporary file exists, so that a stop during the encoding removes it too);
     * with no entries, the bytes are those of {@link #writePng(BufferedImage, Path)}.
     *
     * @param image the image
     * @param file the target
     * @param text {@code tEXt} entries (keyword to value), possibly none
     * @throws UncheckedIOException when the file cannot be written
     */
    public static void writePng(BufferedImage image, Path file, Map<String, String> text) {
        OutputFile.of(file).writeStream(out -> out.write(encodePng(image, text)));
    }

    /**
     * Encodes a PNG in memory: the bytes {@link #writePng(BufferedImage, Path, Map)} writes.
     *
     * @param image the image
     * @param text {@code tEXt} entries (keyword to value), possibly none
     * @return the PNG file's bytes
     * @throws UncheckedIOException when the image cannot be encoded
     */
    public static byte[] encodePng(BufferedImage image, Map<String, String> text) {
        try {
            Iterator<ImageWriter> it = ImageIO.getImageWritersByFormatName("png");
            if (!it.hasNext()) {
                throw new IOException("no PNG writer available");
            }
            ImageWriter writer = it.next();
            java.io.ByteArrayOutputStream bytes = new java.io.ByteArrayOutputStream(
                    Math.max(1024, image.getWidth() * image.getHeight()));
            try (ImageOutputStream out = new javax.imageio.stream.MemoryCacheImageOutputStream(bytes)) {
                IIOMetadata meta = null;
                if (!text.isEmpty()) {
                    meta = writer.getDefaultImageMetadata(ImageTypeSpecifier.createFromRenderedImage(image), null);
                    IIOMetadataNode root = new IIOMetadataNode(PNG_FORMAT);
                    IIOMetadataNode t = new IIOMetadataNode("tEXt");
                    for (Map.Entry<String, String> e : text.entrySet()) {
                        IIOMetadataNode entry = new IIOMetadataNode("tEXtEntry");
                        entry.setAttribute("keyword", e.getKey());
                        entry.setAttribute("value", e.getValue());
                        t.appendChild(entry);
                    }
                    root.appendChild(t);
                    meta.mergeTree(PNG_FORMAT, root);
                }
                writer.setOutput(out);
                writer.write(null, new IIOImage(image, null, meta), null);
            } finally {
                writer.dispose();
            }
            return bytes.toByteArray();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /**
     * Writes encoded bytes (of {@link #encodePng}) by the rules of {@link OutputFile}.
     *
     * @param png the bytes
     * @param file the target
     * @throws UncheckedIOException when the file cannot be written
     */
    public static void writePngBytes(byte[] png, Path file) {
        OutputFile.of(file).writeStream(out -> out.write(png));
    }

    /**
     * Writes a PFM by the rules of {@link OutputFile}: as {@link #writePfm(FloatRaster, OutputStream)}.
     *
     * @param raster the raster
     * @param file the target
     * @throws UncheckedIOException when the file cannot be written
     */
    public static void writePfm(FloatRaster raster, Path file) {
        OutputFile.of(file).writeStream(out -> writePfm(raster, out));
    }

    /**
     * Writes a PFM to a stream, which stays open: header {@code PF}, width and height, scale
     * {@code -1.0} (little-endian), then the linear, unclamped RGB floats of the rows from the
     * bottom up.
     *
     * @param raster the raster
     * @param out the stream
     * @throws IOException when the stream fails
     */
    public static void writePfm(FloatRaster raster, OutputStream out) throws IOException {
        int w = raster.getWidth();
        int h = raster.getHeight();
        float[] f = raster.getRgb();
        out.write(("PF\n" + w + " " + h + "\n-1.0\n").getBytes(StandardCharsets.US_ASCII));
        ByteBuffer row = ByteBuffer.allocate(12 * w).order(ByteOrder.LITTLE_ENDIAN);
        for (int j = h - 1; j >= 0; j--) {
            row.clear();
            for (int k = 0; k < 3 * w; k++) {
                row.putFloat(f[3 * j * w + k]);
            }
            out.write(row.array(), 0, row.position());
        }
    }

    /**
     * Reads a PNG tile and its text entries.
     *
     * @param file the PNG
     * @return the tile; a PNG without tile entries is a tile covering a whole image
     * @throws UncheckedIOException when the file cannot be read
     * @throws IllegalArgumentException when its tile entries are invalid
     */
    public static Tile readTile(Path file) {
        try (ImageInputStream in = ImageIO.createImageInputStream(file.toFile())) {
            if (in == null) {
                throw new IOException("cannot open");
            }
            Iterator<ImageReader> it = ImageIO.getImageReaders(in);
            if (!it.hasNext()) {
                throw new IOException("not an image ImageIO can read");
            }
            ImageReader reader = it.next();
            try {
                reader.setInput(in);
                BufferedImage image = reader.read(0);
                String window = null;
                String size = null;
                IIOMetadata meta = reader.getImageMetadata(0);
                if (meta != null && List.of(meta.getMetadataFormatNames()).contains(PNG_FORMAT)) {
                    for (Node n = meta.getAsTree(PNG_FORMAT).getFirstChild(); n != null; n = n.getNextSibling()) {
                        if (!"tEXt".equals(n.getNodeName())) {
                            continue;
                        }
                        for (Node e = n.getFirstChild(); e != null; e = e.getNextSibling()) {
                            IIOMetadataNode entry = (IIOMetadataNode) e;
                            if (WINDOW_KEY.equals(entry.getAttribute("keyword"))) {
                                window = entry.getAttribute("value");
                            } else if (SIZE_KEY.equals(entry.getAttribute("keyword"))) {
                                size = entry.getAttribute("value");
                            }
                        }
                    }
                }
                if (window == null || size == null) {
                    return new Tile(image, new Region(0, 0, image.getWidth(), image.getHeight()),
                            image.getWidth(), image.getHeight());
                }
                Region r = Region.parse(window);
                String[] s = size.split(",", -1);
                int fw;
                int fh;
                try {
                    fw = Integer.parseInt(s[0].trim());
                    fh = Integer.parseInt(s[1].trim());
                } catch (NumberFormatException | ArrayIndexOutOfBoundsException e) {
                    throw new IllegalArgumentException(file + ": invalid " + SIZE_KEY + " '" + size + "'");
                }
                if (!r.fitsIn(fw, fh) || r.getWidth() != image.getWidth() || r.getHeight() != image.getHeight()) {
                    throw new IllegalArgumentException(file + ": tile window " + r + " does not match its "
                            + image.getWidth() + "x" + image.getHeight() + " pixels in a " + fw + "x" + fh + " image");
                }
                return new Tile(image, r, fw, fh);
            } finally {
                reader.dispose();
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + file + ": " + e.getMessage(), e);
        }
    }

    /**
     * Assembles tiles into the full image. The tiles must agree on the full size and on
     * their pixel layout (all 8-bit, or all 16-bit, with or without alpha), must not
     * overlap, and must cover the image.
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
        BufferedImage proto = first.getImage();
        java.awt.image.ColorModel cm = proto.getColorModel();
        WritableRaster out = cm.createCompatibleWritableRaster(fw, fh);
        BitSet covered = new BitSet((int) Math.min(Integer.MAX_VALUE, (long) fw * fh));
        for (Tile t : tiles) {
            if (t.getFullWidth() != fw || t.getFullHeight() != fh) {
                throw new IllegalArgumentException("tiles of different images: " + fw + "x" + fh + " and "
                        + t.getFullWidth() + "x" + t.getFullHeight());
            }
            BufferedImage im = t.getImage();
            if (!im.getColorModel().equals(cm) || im.getSampleModel().getNumBands() != proto.getSampleModel().getNumBands()
                    || im.getSampleModel().getTransferType() != proto.getSampleModel().getTransferType()) {
                throw new IllegalArgumentException("tiles of different pixel formats (mixing 8-bit, 16-bit or alpha)");
            }
            Region r = t.getWindow();
            for (int j = r.getY(); j < r.getY() + r.getHeight(); j++) {
                int from = j * fw + r.getX();
                if (covered.nextSetBit(from) >= 0 && covered.nextSetBit(from) < from + r.getWidth()) {
                    throw new IllegalArgumentException("tiles overlap at row " + j + " (tile " + r + ")");
                }
                covered.set(from, from + r.getWidth());
            }
            out.setDataElements(r.getX(), r.getY(), im.getRaster());
        }
        if (covered.cardinality() != (long) fw * fh) {
            int hole = covered.nextClearBit(0);
            throw new IllegalArgumentException("the tiles do not cover the " + fw + "x" + fh + " image: pixel ("
                    + hole % fw + ", " + hole / fw + ") is missing");
        }
        return new BufferedImage(cm, out, cm.isAlphaPremultiplied(), null);
    }
}
