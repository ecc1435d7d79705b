package org.raja.image;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;

/**
 * Writes files so that the target is never half-written: the content goes to a hidden
 * temporary file beside the target, which is then moved into place (atomically where the
 * file system can). The rules, for links, devices, modes, owners and temporary files, are
 * {@link OutputFile}'s: this is {@link OutputFile#write(Path, FileWriter)}.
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
     * Writes a file by the rules of {@link OutputFile}: through a temporary file beside the
     * target, moved into place, for a new or replaced regular file. The temporary file is
     * removed when the writer fails.
     *
     * @param file the target
     * @param writer writes the (temporary) file
     * @throws UncheckedIOException {@code cannot write FILE: REASON} when the file cannot be
     *     written (its directory does not exist, the writer fails, or the move fails)
     */
    public static void write(Path file, FileWriter writer) {
        OutputFile.write(file, writer);
    }
}
