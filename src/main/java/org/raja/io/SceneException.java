package org.raja.io;

import java.util.Objects;

/**
 * An error in a scene file: bad syntax, or (for the layers built on the parser) a bad value.
 *
 * <p>It carries the file name, the 1-based line and column where the offending text starts, and
 * a message saying what was expected and what was found. {@link #getMessage()} returns exactly
 * {@code FILE:LINE:COLUMN: message}, e.g. <code>scene.raj:12:7: expected '=' after field name
 * 'radius', found '&#123;'</code>. When no position applies (the file cannot be read) the line and column are
 * 0 and the message is {@code FILE: message}.
 *
 * <p>This exception is meant to be shown to the user as is, without a stack trace.
 */
public class SceneException extends IllegalArgumentException {

    private static final long serialVersionUID = 1L;

    /** The file name. */
    private final String file;
    /** The 1-based line, or 0. */
    private final int line;
    /** The 1-based column, or 0. */
    private final int column;
    /** The message without the position prefix. */
    private final String detail;

    /**
     * Creates an exception at a position.
     *
     * @param position where the offending text starts
     * @param detail   what was expected and what was found, without the position prefix
     */
    public SceneException(Position position, String detail) {
        this(position, detail, null);
    }

    /**
     * Creates an exception at a position, with a cause.
     *
     * @param position where the offending text starts
     * @param detail   what was expected and what was found, without the position prefix
     * @param cause    the underlying exception, or {@code null}
     */
    public SceneException(Position position, String detail, Throwable cause) {
        this(position.file(), position.line(), position.column(), detail, cause);
    }

    /**
     * Creates an exception from its parts.
     *
     * @param file   the file name
     * @param line   the 1-based line, or 0 when no position applies
     * @param column the 1-based column, or 0 when no position applies
     * @param detail the message without the position prefix
     */
    public SceneException(String file, int line, int column, String detail) {
        this(file, line, column, detail, null);
    }

    /**
     * Creates an exception from its parts, with a cause.
     *
     * @param file   the file name
     * @param line   the 1-based line, or 0 when no position applies
     * @param column the 1-based column, or 0 when no position applies
     * @param detail the message without the position prefix
     * @param cause  the underlying exception, or {@code null}
     */
    public SceneException(String file, int line, int column, String detail, Throwable cause) {
        super(format(file, line, column, detail), cause);
        this.file = file;
        this.line = line;
        this.column = column;
        this.detail = detail;
    }

    private static String format(String file, int line, int column, String detail) {
        Objects.requireNonNull(file, "file");
        Objects.requireNonNull(detail, "detail");
        return line > 0 ? file + ":" + line + ":" + column + ": " + detail : file + ": " + detail;
    }

    /**
     * Returns the file name.
     *
     * @return the file name as given to the parser
     */
    public String getFile() {
        return file;
    }

    /**
     * Returns the line where the offending text starts.
     *
     * @return the 1-based line, or 0 when no position applies
     */
    public int getLine() {
        return line;
    }

    /**
     * Returns the column where the offending text starts.
     *
     * @return the 1-based column, or 0 when no position applies
     */
    public int getColumn() {
        return column;
    }

    /**
     * Returns the message without the {@code FILE:LINE:COLUMN: } prefix.
     *
     * @return what was expected and what was found
     */
    public String getDetail() {
        return detail;
    }

    /**
     * Returns the position of the error.
     *
     * @return the file, line and column (line and column 0 when no position applies)
     */
    public Position getPosition() {
        return new Position(file, Math.max(line, 0), Math.max(column, 0));
    }
}
