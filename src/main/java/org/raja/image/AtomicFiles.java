package org.raja.image;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.DirectoryStream;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.nio.file.StandardCopyOption;

/**
 * Writes files so that the target is never half-written: the content goes to a hidden
 * temporary file beside the target, which is then moved into place (atomically where the
 * file system can). The temporary files of this process are named with
 * {@link #temporaryPrefix}, so that a shutdown hook can remove them with
 * {@link #deleteTemporaries} when the process is stopped during a write.
 */
public final class AtomicFiles {
    private AtomicFiles() {
    }

    /** Writes the content of a file to the path it is given. */
    @FunctionalInterface
    public interface FileWriter {
        /**
         * @param file the (temporary) file to write
         * @throws IOException on failure
         */
        void write(Path file) throws IOException;
    }

    /**
     * The prefix of the temporary files this process writes beside a target: a hidden name
     * with the target's name and the process id.
     *
     * @param target the file to be written
     * @return the prefix
     */
    public static String temporaryPrefix(Path target) {
        return "." + target.getFileName() + "." + ProcessHandle.current().pid() + ".";
    }

    /**
     * Writes a file through a temporary file beside the target, moved into place. The
     * temporary file is removed when the writer fails.
     *
     * @param file the target
     * @param writer writes the temporary file
     * @throws UncheckedIOException when the file cannot be written (its directory does not
     *     exist, the writer fails, or the move fails)
     */
    public static void write(Path file, FileWriter writer) {
        Path target = file.toAbsolutePath();
        Path dir = target.getParent();
        Path tmp = null;
        try {
            if (dir != null && !Files.isDirectory(dir)) {
                throw new IOException("directory " + dir + " does not exist");
            }
            tmp = createTemporary(target);
            writer.write(tmp);
            try {
                Files.move(tmp, target, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(tmp, target, StandardCopyOption.REPLACE_EXISTING);
            }
            tmp = null;
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write " + file + ": " + e.getMessage(), e);
        } finally {
            if (tmp != null) {
                try {
                    Files.deleteIfExists(tmp);
                } catch (IOException ignored) {
                    // best effort: the temporary file is hidden and named after the target
                }
            }
        }
    }

    /**
     * A new, empty temporary file beside the target. It is created as any new file is (with
     * the permissions the process's umask gives), not owner-only as
     * {@link Files#createTempFile} would make it, so that the file moved into place is
     * readable as a file written directly would be.
     */
    private static Path createTemporary(Path target) throws IOException {
        Path dir = target.getParent() == null ? Paths.get(".") : target.getParent();
        String prefix = temporaryPrefix(target);
        for (;;) {
            try {
                return Files.createFile(dir.resolve(prefix + Long.toUnsignedString(RANDOM.nextLong()) + ".tmp"));
            } catch (FileAlreadyExistsException e) {
                // another name
            }
        }
    }

    private static final java.security.SecureRandom RANDOM = new java.security.SecureRandom();

    /**
     * Removes the temporary files this process left beside a target (when it was stopped
     * during a write): the target itself is either the old file or the complete new one.
     * Best effort: failures are ignored, as this runs while the JVM stops.
     *
     * @param file the target
     */
    public static void deleteTemporaries(Path file) {
        Path target = file.toAbsolutePath();
        Path dir = target.getParent();
        if (dir == null) {
            return;
        }
        String prefix = temporaryPrefix(target);
        try (DirectoryStream<Path> ds = Files.newDirectoryStream(dir,
                p -> p.getFileName().toString().startsWith(prefix))) {
            for (Path p : ds) {
                Files.deleteIfExists(p);
            }
        } catch (IOException | RuntimeException e) {
            // best effort while the JVM stops
        }
    }
}
