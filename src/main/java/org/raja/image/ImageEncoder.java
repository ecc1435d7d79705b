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
import java.nio.file.Path;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import javax.imageio.IIOImage;
import javax.imageio.ImageIO;
import javax.imageio.ImageTypeSpecifier;
import javax.imageio.ImageWriteParam;
import javax.imageio.ImageWriter;
import javax.imageio.metadata.IIOMetadata;
import javax.imageio.metadata.IIOMetadataNode;
import javax.imageio.stream.ImageOutputStream;
import org.raja.file.TargetFile;

/**
 * The image codecs: 8-bit PNG (the original's single-precision quantisation), 16-bit PNG, PFM
 * (linear, unclamped floats) and JPEG (the 8-bit PNG's pixels, lossy), each to a path by the
 * rules of {@link TargetFile} or to a stream. A PNG of a partial raster (a {@link Region})
 * carries {@value #WINDOW_KEY} and {@value #SIZE_KEY} text entries, which {@code org.raja.tile}
 * reads back to merge tiles.
 */
public final class ImageEncoder {
    /** The PNG text keyword of a tile's window in the full image: {@code X,Y,W,H}. */
    public static final String WINDOW_KEY = "raja.window";
    /** The PNG text keyword of the full image size of a tile: {@code W,H}. */
    public static final String SIZE_KEY = "raja.size";
    private static final String PNG_FORMAT = "javax_imageio_png_1.0";

    /** The quality of JPEG outputs, 0 to 1 ({@link ImageWriteParam#setCompressionQuality}). */
    public static final float JPEG_QUALITY = 0.95f;

    /** The file formats. */
    public enum Format {
        /** 8-bit PNG, quantised as the original did (the default). */
        PNG,
        /** 16-bit PNG: clamped to [0, 1], {@code round(v·65535)}. */
        PNG16,
        /** Portable float map: linear, unclamped 32-bit floats, little-endian, rows bottom to top. */
        PFM,
        /**
         * JPEG through ImageIO: the pixels of the 8-bit PNG (same quantisation and gamma), 8-bit
         * RGB taken as sRGB, no alpha, quality {@value ImageEncoder#JPEG_QUALITY}; lossy.
         */
        JPEG;

        /**
         * @param name {@code png}, {@code png16}, {@code pfm}, {@code jpeg} or {@code jpg}, in any case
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
                case "jpeg":
                case "jpg":
                    return JPEG;
                default:
                    throw new IllegalArgumentException("expected png, png16, pfm or jpeg, found '" + name + "'");
            }
        }

        /**
         * The format a file name suggests, leniently.
         *
         * @param file a file name
         * @return PFM for a {@code .pfm} suffix, JPEG for {@code .jpg} or {@code .jpeg} (in any
         *     case), PNG otherwise
         * @see #ofOutput(Path)
         */
        public static Format ofFile(Path file) {
            String suffix = suffixOf(file);
            return suffix == null ? PNG : ofSuffix(suffix).orElse(PNG);
        }

        /**
         * The format of an output file by its suffix, strictly: {@code .png} PNG, {@code .pfm}
         * PFM, {@code .jpg} and {@code .jpeg} JPEG, in any case; a name without a suffix
         * ({@code out}, {@code -}, {@code /dev/stdout}, a hidden {@code .name}) is PNG.
         *
         * @param file a file name
         * @return its format
         * @throws IllegalArgumentException for another suffix ({@code .webp}, {@code .tif}...),
         *     naming it and the suffixes known
         */
        public static Format ofOutput(Path file) {
            String suffix = suffixOf(file);
            if (suffix == null) {
                return PNG;
            }
            return ofSuffix(suffix).orElseThrow(() -> new IllegalArgumentException("unknown image suffix '." + suffix
                    + "' (expected .png, .pfm, .jpg or .jpeg)"));
        }

        private static java.util.Optional<Format> ofSuffix(String suffix) {
            switch (suffix.toLowerCase(Locale.ROOT)) {
                case "png":
                    return java.util.Optional.of(PNG);
                case "pfm":
                    return java.util.Optional.of(PFM);
                case "jpg":
                case "jpeg":
                    return java.util.Optional.of(JPEG);
                default:
                    return java.util.Optional.empty();
            }
        }

        /** The suffix of a file's name, without its dot: null when there is none (or only a leading dot). */
        private static String suffixOf(Path file) {
            Path name = file.getFileName(); // none for the root directory
            if (name == null) {
                return null;
            }
            String n = name.toString();
            int dot = n.lastIndexOf('.');
            return dot > 0 && dot < n.length() - 1 ? n.substring(dot + 1) : null;
        }

        /** @return the usual file suffix, with its dot */
        public String suffix() {
            switch (this) {
                case PFM:
                    return ".pfm";
                case JPEG:
                    return ".jpg";
                default:
                    return ".png";
            }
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

    private ImageEncoder() {
    }

    /**
     * Writes a raster in a format, with the tile text entries of a partial raster
     * ({@link #tileText(FloatRaster)}).
     *
     * @param raster the raster
     * @param file the target
     * @param format the format
     * @param alpha whether PNGs get an alpha channel (the coverage); PFM and JPEG have none
     * @param gamma the transfer function of PNGs and JPEG (PFM stays linear)
     * @throws IllegalArgumentException when alpha or sRGB is asked of PFM, or alpha of JPEG
     * @throws UncheckedIOException when the file cannot be written
     */
    public static void write(FloatRaster raster, Path file, Format format, boolean alpha, Gamma gamma) {
        write(raster, file, format, alpha, gamma, tileText(raster));
    }

    /**
     * Writes a raster in a format, with the given PNG text entries, by the rules of
     * {@link TargetFile}.
     *
     * @param raster the raster
     * @param file the target
     * @param format the format
     * @param alpha whether PNGs get an alpha channel (the coverage); PFM and JPEG have none
     * @param gamma the transfer function of PNGs and JPEG (PFM stays linear)
     * @param text {@code tEXt} entries of a PNG (keyword to value), possibly none; PFM and JPEG have none
     * @throws IllegalArgumentException when alpha or sRGB is asked of PFM, or alpha of JPEG
     * @throws UncheckedIOException when the file cannot be written
     */
    public static void write(FloatRaster raster, Path file, Format format, boolean alpha, Gamma gamma,
            Map<String, String> text) {
        checkFormat(format, alpha, gamma);
        TargetFile.writeStream(file, out -> write(raster, out, format, alpha, gamma, text));
    }

    /**
     * Writes a raster in a format to a stream (standard output, for one), which stays open.
     *
     * @param raster the raster
     * @param out the stream
     * @param format the format
     * @param alpha whether PNGs get an alpha channel (the coverage); PFM and JPEG have none
     * @param gamma the transfer function of PNGs and JPEG (PFM stays linear)
     * @param text {@code tEXt} entries of a PNG (keyword to value), possibly none; PFM and JPEG have none
     * @throws IllegalArgumentException when alpha or sRGB is asked of PFM, or alpha of JPEG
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
            case JPEG:
                out.write(encodeJpeg(toImage8(raster, false, gamma)));
                break;
            default:
                throw new AssertionError(format);
        }
    }

    private static void checkFormat(Format format, boolean alpha, Gamma gamma) {
        if (format == Format.PFM && (alpha || gamma != Gamma.LINEAR)) {
            throw new IllegalArgumentException("PFM holds linear RGB only: no alpha and no sRGB gamma");
        }
        if (format == Format.JPEG && alpha) {
            throw new IllegalArgumentException("JPEG has no alpha channel");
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
     * Writes a PNG by the rules of {@link TargetFile}. The bytes are those of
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
     * Writes a PNG with text entries by the rules of {@link TargetFile} (the image is encoded
     * while the temporary file exists, so that a stop during the encoding removes it too);
     * with no entries, the bytes are those of {@link #writePng(BufferedImage, Path)}.
     *
     * @param image the image
     * @param file the target
     * @param text {@code tEXt} entries (keyword to value), possibly none
     * @throws UncheckedIOException when the file cannot be written
     */
    public static void writePng(BufferedImage image, Path file, Map<String, String> text) {
        TargetFile.writeStream(file, out -> out.write(encodePng(image, text)));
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
     * Checks that an image can be written as JPEG without losing a channel or bits.
     *
     * @param image an image
     * @throws IllegalArgumentException when it has alpha or samples of more than 8 bits, saying which
     */
    public static void checkJpeg(BufferedImage image) {
        if (image.getColorModel().hasAlpha()) {
            throw new IllegalArgumentException("JPEG has no alpha channel");
        }
        int bits = image.getColorModel().getComponentSize(0);
        if (bits > 8) {
            throw new IllegalArgumentException("JPEG holds 8-bit samples, not " + bits + "-bit ones");
        }
    }

    /**
     * Encodes a JPEG in memory through ImageIO, at quality {@value #JPEG_QUALITY} (its
     * default chroma subsampling, JFIF, 8-bit RGB taken as sRGB).
     *
     * @param image an image of 8-bit samples without alpha (an RGB image of {@link #toImage8})
     * @return the JPEG file's bytes
     * @throws IllegalArgumentException when the image has alpha or samples of more than 8 bits
     * @throws UncheckedIOException when the image cannot be encoded
     */
    public static byte[] encodeJpeg(BufferedImage image) {
        checkJpeg(image);
        try {
            Iterator<ImageWriter> it = ImageIO.getImageWritersByFormatName("jpeg");
            if (!it.hasNext()) {
                throw new IOException("no JPEG writer available");
            }
            ImageWriter writer = it.next();
            java.io.ByteArrayOutputStream bytes = new java.io.ByteArrayOutputStream(
                    Math.max(1024, image.getWidth() * image.getHeight() / 4));
            try (ImageOutputStream out = new javax.imageio.stream.MemoryCacheImageOutputStream(bytes)) {
                ImageWriteParam param = writer.getDefaultWriteParam();
                param.setCompressionMode(ImageWriteParam.MODE_EXPLICIT);
                param.setCompressionQuality(JPEG_QUALITY);
                writer.setOutput(out);
                writer.write(null, new IIOImage(image, null, null), param);
            } finally {
                writer.dispose();
            }
            return bytes.toByteArray();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /**
     * Writes a PFM by the rules of {@link TargetFile}: as {@link #writePfm(FloatRaster, OutputStream)}.
     *
     * @param raster the raster
     * @param file the target
     * @throws UncheckedIOException when the file cannot be written
     */
    public static void writePfm(FloatRaster raster, Path file) {
        TargetFile.writeStream(file, out -> writePfm(raster, out));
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
}
