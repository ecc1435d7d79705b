package org.raja.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.raja.image.OutputFile;

/**
 * Where a command writes its image: a file, checked before anything is computed and written
 * by the rules of {@link OutputFile}, or standard output for {@code -} ({@code raja render
 * s.raj -o - | display}).
 */
final class Output {
    /** The name of standard output. */
    static final String STANDARD_OUTPUT = "-";

    private final OutputFile file;
    private final String name;

    private Output(OutputFile file, String name) {
        this.file = file;
        this.name = name;
    }

    /**
     * @param name a file name, or {@code -}
     * @param inputs the files the command reads, which it must not write over
     * @param role what an input is, for the message: "scene file", "tile"
     * @return the output, checked
     * @throws UsageException when the file is an input or cannot be written, saying why
     */
    static Output of(String name, List<Path> inputs, String role) {
        if (STANDARD_OUTPUT.equals(name)) {
            return new Output(null, "standard output");
        }
        Path p = Main.path(name);
        for (Path input : inputs) {
            if (sameFile(p, input)) {
                throw new UsageException("refusing to write the image over the " + role + " " + input);
            }
        }
        if (name.length() > 1 && name.endsWith("/") && !Files.isDirectory(p)) {
            throw new UsageException("cannot write " + name + ": not a directory (the name ends with '/')");
        }
        try {
            return new Output(OutputFile.of(p), name);
        } catch (UncheckedIOException e) {
            throw new UsageException(e.getMessage());
        }
    }

    /** Whether two paths name one existing file (through links too). */
    private static boolean sameFile(Path a, Path b) {
        try {
            return Files.exists(a) && Files.exists(b) && Files.isSameFile(a, b);
        } catch (IOException e) {
            return false;
        }
    }

    /**
     * Writes the content: through the file's rules, or to standard output (left open).
     *
     * @param writer writes the content
     * @throws UncheckedIOException {@code cannot write NAME: REASON} on failure
     */
    void write(OutputFile.StreamWriter writer) {
        if (file != null) {
            file.writeStream(writer);
            return;
        }
        PrintStream out = System.out;
        try {
            writer.write(out);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write standard output: " + OutputFile.reason(e), e);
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
