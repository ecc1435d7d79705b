package org.raja.cli;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;
import org.raja.image.ImageOutput;
import picocli.CommandLine.Command;
import picocli.CommandLine.Parameters;

/**
 * {@code raja merge OUT TILE...}: assembles the PNG tiles of a split render ({@code raja
 * render --tile I/N} or {@code --region}) into the full image. Each tile carries its place
 * and the full size in PNG text entries ({@link ImageOutput#WINDOW_KEY},
 * {@link ImageOutput#SIZE_KEY}); the tiles must cover the image without overlapping.
 */
@Command(versionProvider = RajaCommand.Version.class, name = "merge", mixinStandardHelpOptions = true,
        description = {"Assembles PNG tiles written by `raja render --tile I/N` (or --region) into the full image.",
            "The tiles must come from the same image, share a format (png or png16, alpha or not),",
            "and cover it without overlapping; the result is bit-identical to the full render."})
final class MergeCommand implements Callable<Integer> {
    @Parameters(index = "0", paramLabel = "OUT", description = "the PNG to write, or - for standard output")
    private String output;

    @Parameters(index = "1..*", arity = "1..*", paramLabel = "TILE", description = "the tile PNGs")
    private List<Path> tiles;

    @Override
    public Integer call() {
        Output out = Output.of(output, tiles, "tile");
        List<ImageOutput.Tile> read = new ArrayList<>();
        for (Path t : tiles) {
            if (!Files.isRegularFile(t)) {
                throw new UsageException("no such tile: " + t);
            }
            if (ImageOutput.Format.ofFile(t) == ImageOutput.Format.PFM) {
                throw new UsageException("cannot merge " + t + ": PFM tiles carry no offset; render PNG tiles");
            }
            try {
                read.add(ImageOutput.readTile(t));
            } catch (IllegalArgumentException e) {
                throw new UsageException(e.getMessage());
            }
        }
        java.awt.image.BufferedImage merged;
        try {
            merged = ImageOutput.merge(read);
        } catch (IllegalArgumentException e) {
            throw new UsageException(e.getMessage());
        }
        // encoded while the temporary file exists: a Ctrl-C then removes it (OutputFile)
        out.write(stream -> stream.write(ImageOutput.encodePng(merged, Map.of())));
        return Main.OK;
    }
}
