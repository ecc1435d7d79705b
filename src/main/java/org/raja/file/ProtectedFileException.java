package org.raja.file;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;

/**
 * An {@link TargetFile} refused to write a file because it is one of the files it was told to
 * spare (a command's inputs: the scene file of a render, the tiles of a merge): the same file,
 * by its identity (device and inode), through any link. It is checked when the output is
 * checked, again when it is written, and just before the final rename, so a name that comes to
 * lead to an input during a render (a directory link switched, a hard link made) is caught
 * then; nothing is written.
 */
public final class ProtectedFileException extends UncheckedIOException {
    private static final long serialVersionUID = 1L;

    /** The output, as named. */
    private final transient Path file;
    /** The input it is, as named. */
    private final transient Path spared;
    /** Whether it was found when the file was about to be written, not when it was checked. */
    private final boolean whileWriting;

    ProtectedFileException(Path file, Path spared, boolean whileWriting) {
        super(message(file, spared, whileWriting), new IOException(message(file, spared, whileWriting)));
        this.file = file;
        this.spared = spared;
        this.whileWriting = whileWriting;
    }

    private static String message(Path file, Path spared, boolean whileWriting) {
        return "cannot write " + file + ": it is " + spared + ", which must not be written over"
                + (whileWriting ? " (it was not when checked: a link or a name changed since); nothing was written"
                        : "");
    }

    /** @return the output, as it was named */
    public Path getFile() {
        return file;
    }

    /** @return the input the output turned out to be, as it was named */
    public Path getSpared() {
        return spared;
    }

    /** @return true when found as the file was written (after the check had passed) */
    public boolean isWhileWriting() {
        return whileWriting;
    }
}
