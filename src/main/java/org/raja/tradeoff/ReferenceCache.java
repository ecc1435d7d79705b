package org.raja.tradeoff;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import org.raja.Numbers;
import org.raja.image.ImageEncoder;

/** The references of a study kept as PNGs in its directory, read back instead of rendered again when asked. */
final class ReferenceCache {
    private final StudyParameters p;
    private final PrintStream log;

    ReferenceCache(StudyParameters p, PrintStream log) {
        this.p = p;
        this.log = log;
    }

    /** @return the file a reference is cached in: the accuracy is in the name only when it is not 0 */
    Path file(String name, int depth) {
        return p.referenceDir() == null ? null : p.referenceDir().resolve(String.format(Locale.ROOT,
                "reference-%s-%dx%d-a%d-d%d%s.png", name, p.width(), p.height(), p.referenceLevel(), depth,
                p.referenceAccuracy() == 0 ? "" : "-acc" + Numbers.brief(p.referenceAccuracy())));
    }

    /**
     * @return the reference cached at this depth, when {@code reuseReference} is set and it is
     *     there at the study's size; else null
     */
    BufferedImage read(String name, int depth) {
        Path cached = file(name, depth);
        if (cached == null || !p.reuseReference() || !Files.isRegularFile(cached)) {
            return null;
        }
        BufferedImage image;
        try {
            image = javax.imageio.ImageIO.read(cached.toFile());
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        if (image == null || image.getWidth() != p.width() || image.getHeight() != p.height()) {
            return null;
        }
        log.printf(Locale.ROOT, "%s: reference read from %s (grid %d, depth %d, %s)%n", name, cached, p.referenceLevel(),
                depth, TradeoffStudy.accuracyLabel(p.referenceAccuracy()));
        return image;
    }

    /** Writes a reference rendered at this depth, when the study has a directory. */
    void write(String name, int depth, BufferedImage image) {
        Path cached = file(name, depth);
        if (cached != null) {
            ImageEncoder.writePng(image, cached);
        }
    }
}
