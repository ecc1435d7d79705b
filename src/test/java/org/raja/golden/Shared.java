package org.raja.golden;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import javax.imageio.ImageIO;

/** Locates the read-only files of {@code ../shared} (overridable by -Draja.shared). */
public final class Shared {
    private Shared() {
    }

    /** @return the shared directory */
    public static Path root() {
        Path p = Paths.get(System.getProperty("raja.shared", "../shared"));
        if (!Files.isDirectory(p)) {
            throw new IllegalStateException("shared files not found at " + p.toAbsolutePath()
                    + " (set -Draja.shared=DIR)");
        }
        return p;
    }

    /**
     * @param name a file of {@code scenes/original}
     * @return its path
     */
    public static Path originalScene(String name) {
        return root().resolve("scenes").resolve("original").resolve(name);
    }

    /**
     * @param name a file of {@code reference}
     * @return the image
     */
    public static BufferedImage reference(String name) {
        try {
            return ImageIO.read(root().resolve("reference").resolve(name).toFile());
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
