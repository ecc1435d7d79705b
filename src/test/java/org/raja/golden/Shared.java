package org.raja.golden;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import javax.imageio.ImageIO;

/**
 * Locates the read-only files of {@code ../shared} (overridable by -Draja.shared), and the
 * project directory. Tests that read them are {@link Conformance} tests.
 */
public final class Shared {
    private Shared() {
    }

    /**
     * @return the project directory: surefire's {@code basedir}, else the working directory
     */
    public static Path projectDir() {
        String basedir = System.getProperty("basedir");
        return Paths.get(basedir != null && !basedir.isBlank() ? basedir : "").toAbsolutePath().normalize();
    }

    /**
     * @return where the shared directory should be, whether or not it exists: the system
     *     property {@code raja.shared} (set by the pom to {@code ${project.basedir}/../shared}),
     *     else {@code ../shared} of the project directory
     */
    public static Path location() {
        String p = System.getProperty("raja.shared");
        Path path = p != null && !p.isBlank() ? Paths.get(p) : Paths.get("..", "shared");
        return projectDir().resolve(path).normalize();
    }

    /** @return whether the shared directory exists */
    public static boolean isPresent() {
        return Files.isDirectory(location());
    }

    /** @return the shared directory */
    public static Path root() {
        Path p = location();
        if (!Files.isDirectory(p)) {
            throw new IllegalStateException("shared files not found at " + p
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
