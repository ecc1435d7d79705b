package org.raja.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.raja.file.FileErrors;
import org.raja.file.ProtectedFileException;
import org.raja.file.TargetFile;

/**
 * Where a command writes its image: a file, checked before anything is computed and written
 * by the rules of {@link TargetFile}, or standard output for {@code -} ({@code raja render
 * s.raj -o - | display}). The command's inputs are never written over: the file is checked
 * against them by identity before anything is computed, and again when it is written
 * ({@link TargetFile#of(Path, java.util.Collection)}).
 */
final class ImageDestination {
    /** The name of standard output. */
    static final String STANDARD_OUTPUT = "-";

    private final TargetFile file;
    private final String name;
    private final String role;

    private ImageDestination(TargetFile file, String name, String role) {
        this.file = file;
        this.name = name;
        this.role = role;
    }

    /**
     * @param name a file name, or {@code -}
     * @param inputs the files the command reads, which it must not write over
     * @param role what an input is, for the message: "scene file", "tile"
     * @return the output, checked
     * @throws UsageException when the file is an input or cannot be written, saying why
     */
    static ImageDestination of(String name, List<Path> inputs, String role) {
        if (STANDARD_OUTPUT.equals(name)) {
            return new ImageDestination(null, "standard output", role);
        }
        Path p = Main.path(name);
        if (name.length() > 1 && name.endsWith("/") && !Files.isDirectory(p)) {
            throw new UsageException("cannot write " + name + ": not a directory (the name ends with '/')");
        }
        try {
            return new ImageDestination(TargetFile.of(p, inputs), name, role);
        } catch (ProtectedFileException e) {
            throw new UsageException("refusing to write the image over the " + role + " " + e.getSpared());
        } catch (UncheckedIOException e) {
            throw new UsageException(e.getMessage());
        }
    }

    /**
     * Writes the content: through the file's rules, or to standard output (left open).
     *
     * @param writer writes the content
     * @throws UncheckedIOException {@code cannot write NAME: REASON} on failure, and {@code
     *     refusing to write the image over the scene file ...} when the file has come to be an
     *     input since it was checked (a link switched during the render): nothing is written
     */
    void write(TargetFile.StreamWriter writer) {
        if (file != null) {
            try {
                file.writeStream(writer);
            } catch (ProtectedFileException e) {
                String m = "refusing to write the image over the " + role + " " + e.getSpared() + ": " + name
                        + " has come to name it since it was checked; nothing was written";
                throw new UncheckedIOException(m, new IOException(m, e));
            }
            return;
        }
        PrintStream out = System.out;
        try {
            writer.write(out);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write standard output: " + FileErrors.reason(e), e);
        }
        out.flush();
        if (out.checkError()) {
            String m = "cannot write standard output: it is closed, or a broken pipe";
            throw new UncheckedIOException(m, new IOException(m));
        }
    }

    /** @return the name as given, or "standard output" */
    @Override
    public String toString() {
        return name;
    }
}
