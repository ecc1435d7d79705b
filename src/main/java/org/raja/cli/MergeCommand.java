package org.raja.cli;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.attribute.BasicFileAttributes;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;
import org.raja.file.FileErrors;
import org.raja.file.TargetFile;
import org.raja.image.ImageEncoder;
import org.raja.tile.Tile;
import org.raja.tile.TileMerge;
import org.raja.tile.TileReader;
import picocli.CommandLine.Command;
import picocli.CommandLine.Parameters;

/**
 * {@code raja merge OUT TILE...}: assembles the PNG tiles of a split render ({@code raja
 * render --tile I/N} or {@code --region}) into the full image. Each tile carries its place
 * and the full size in PNG text entries ({@link ImageEncoder#WINDOW_KEY},
 * {@link ImageEncoder#SIZE_KEY}) and a fingerprint of its scene file, options and Raja version
 * ({@link ImageEncoder#FINGERPRINT_KEYS}); the tiles must agree on it and cover the image
 * without overlapping. Every bad tile is a usage error (exit 2) naming it; OUT is checked
 * before a tile is read, its format too: PNG (in the tiles' layout) for a {@code .png} suffix,
 * none, or standard output; JPEG for {@code .jpg} and {@code .jpeg} (8-bit tiles without alpha).
 */
@Command(versionProvider = RajaCommand.Version.class, name = "merge", mixinStandardHelpOptions = true,
        description = {"Assembles PNG tiles written by `raja render --tile I/N` (or --region) into the full image.",
            "The tiles must come from the same scene file, options and Raja version, share a format (png or png16,",
            "alpha or not), and cover the image without overlapping; the result is bit-identical to the full render.",
            "OUT's suffix chooses its format: .png (or none, or -) PNG, .jpg or .jpeg JPEG (8-bit tiles without alpha)."})
final class MergeCommand implements Callable<Integer> {
    @Parameters(index = "0", paramLabel = "OUT", description = "the image to write (.png or .jpg/.jpeg), or - for "
            + "standard output (PNG)")
    private String output;

    @Parameters(index = "1..*", arity = "1..*", paramLabel = "TILE", description = "the tile PNGs")
    private List<Path> tiles;

    @Override
    public Integer call() {
        ImageEncoder.Format format = RenderCommand.formatOfOutput(output, tiles, "tile");
        if (format != ImageEncoder.Format.PNG && format != ImageEncoder.Format.JPEG) {
            throw new UsageException("cannot write " + output + ": merge writes PNG (.png) or JPEG (.jpg, .jpeg), "
                    + "not " + format.name() + " (the tiles are PNGs)");
        }
        ImageDestination out = ImageDestination.of(output, tiles, "tile");
        List<Tile> read = new ArrayList<>();
        for (Path t : tiles) {
            checkTileFile(t);
            Tile tile;
            try {
                tile = TileReader.read(t);
            } catch (IllegalArgumentException | UncheckedIOException e) {
                throw new UsageException(e.getMessage());
            }
            if (!tile.isTile()) {
                throw new UsageException(t + " is not a tile of Raja: it has no " + ImageEncoder.WINDOW_KEY + " and "
                        + ImageEncoder.SIZE_KEY + " text entries (render tiles with raja render --tile I/N or --region)");
            }
            for (String key : Tile.FINGERPRINT_KEYS) {
                if (!tile.getText().containsKey(key)) {
                    throw new UsageException(t + " has no fingerprint (" + String.join(", ", Tile.FINGERPRINT_KEYS)
                            + "): an older Raja rendered it, and it cannot be told from tiles of another scene; "
                            + "render it again");
                }
            }
            read.add(tile);
        }
        if (format == ImageEncoder.Format.JPEG && !read.isEmpty()) {
            try {
                ImageEncoder.checkJpeg(read.get(0).getImage()); // merge checks that the tiles agree on it
            } catch (IllegalArgumentException e) {
                throw new UsageException("cannot write " + output + ": " + e.getMessage() + ", and the tiles are "
                        + describe(read.get(0).getImage()) + "; write a .png");
            }
        }
        java.awt.image.BufferedImage merged;
        try {
            merged = TileMerge.merge(read);
        } catch (IllegalArgumentException e) {
            throw new UsageException(e.getMessage());
        }
        // encoded while the temporary file exists: a Ctrl-C then removes it (TargetFile)
        out.write(stream -> stream.write(format == ImageEncoder.Format.JPEG ? ImageEncoder.encodeJpeg(merged)
                : ImageEncoder.encodePng(merged, Map.of())));
        return Main.OK;
    }

    /** @return "16-bit", "8-bit with alpha"...: the layout of a merged image, for messages */
    private static String describe(java.awt.image.BufferedImage image) {
        return image.getColorModel().getComponentSize(0) + "-bit" + (image.getColorModel().hasAlpha() ? " with alpha" : "");
    }

    /** A tile must be an existing regular file, in PNG. */
    private static void checkTileFile(Path t) {
        BasicFileAttributes a;
        try {
            a = Files.readAttributes(t, BasicFileAttributes.class);
        } catch (NoSuchFileException e) {
            throw new UsageException("no such tile: " + t);
        } catch (IOException e) {
            throw new UsageException("cannot read tile " + t + ": " + FileErrors.reason(e));
        }
        if (a.isDirectory()) {
            throw new UsageException(t + " is a directory, not a tile");
        }
        if (!a.isRegularFile()) {
            throw new UsageException(t + " is not a regular file, not a tile");
        }
        if (ImageEncoder.Format.ofFile(t) == ImageEncoder.Format.PFM) {
            throw new UsageException("cannot merge " + t + ": PFM tiles carry no offset; render PNG tiles");
        }
    }
}
