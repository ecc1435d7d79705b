package org.raja.io;

import java.util.Objects;

/**
 * A place in a scene file: the file name, a 1-based line and a 1-based column.
 *
 * <p>Lines are separated by {@code \n}, {@code \r\n} or a lone {@code \r}; columns count UTF-16
 * characters from the start of the line, a tab counting as one column. A byte order mark at the
 * very start of a file is not counted. Nodes built by programs rather than read from a file carry
 * {@link #NONE}, whose line and column are 0.
 *
 * @param file   the file name as given to the parser (never {@code null})
 * @param line   the 1-based line, or 0 when the position is unknown
 * @param column the 1-based column, or 0 when the position is unknown
 */
public record Position(String file, int line, int column) {

    /** The position of nodes that do not come from a file: file {@code "<none>"}, line and column 0. */
    public static final Position NONE = new Position("<none>", 0, 0);

    /**
     * Checks the components.
     *
     * @param file   the file name
     * @param line   the 1-based line, or 0
     * @param column the 1-based column, or 0
     * @throws NullPointerException     if {@code file} is {@code null}
     * @throws IllegalArgumentException if {@code line} or {@code column} is negative
     */
    public Position {
        Objects.requireNonNull(file, "file");
        if (line < 0 || column < 0) {
            throw new IllegalArgumentException("negative line or column: " + line + ":" + column);
        }
    }

    /**
     * Tells whether this position designates a place in a file.
     *
     * @return {@code true} if the line is at least 1
     */
    public boolean isKnown() {
        return line > 0;
    }

    /**
     * Returns {@code LINE:COLUMN}, as used in messages such as "opened at 3:11".
     *
     * @return the line and column separated by a colon
     */
    public String lineColumn() {
        return line + ":" + column;
    }

    /**
     * Returns {@code FILE:LINE:COLUMN}, or only {@code FILE} when the position is not {@linkplain
     * #isKnown() known}.
     *
     * @return the position as it prefixes error messages
     */
    @Override
    public String toString() {
        return isKnown() ? file + ":" + line + ":" + column : file;
    }
}
