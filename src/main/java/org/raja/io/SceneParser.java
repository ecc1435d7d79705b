package org.raja.io;

import java.io.IOException;
import java.nio.file.AccessDeniedException;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * The one parser of the Raja object notation: reads the tokens of {@link SceneLexer} and sends
 * each value, with its position, to a {@link ParserTarget}; its static methods read into an
 * untyped tree of {@link SceneNode}s ({@link TreeBuilder}), and {@link SceneReader} binds with a
 * {@link Binder}.
 *
 * <p>The parser knows nothing of the classes named in the file: {@code raja.shape.Sphere { radius
 * = 1 }} becomes an {@link ObjectNode} whatever {@code raja.shape.Sphere} is. See the {@linkplain
 * org.raja.io package documentation} for the notation and the error format.
 *
 * <p>Every error in the input is reported as a {@link SceneException} whose message is {@code
 * FILE:LINE:COLUMN: message}; no other exception escapes for any input text (only {@code null}
 * arguments give a {@link NullPointerException}). The parser does not recurse on the Java stack:
 * nesting is bounded only by {@link Options#maxNesting()} (default {@value #DEFAULT_MAX_NESTING}),
 * beyond which it reports {@code nesting deeper than N}.
 *
 * <p>As in the original, text after the top-level value is ignored unless {@link
 * Options#strictTrailingText()} is set. A field given twice keeps its last value.
 *
 * <p>This class is stateless and thread-safe.
 */
public final class SceneParser {

    /** The default nesting limit: objects, lists and graphs inside each other, the top level counting 1. */
    public static final int DEFAULT_MAX_NESTING = 4096;
    /** The largest file {@link #parse(Path)} reads whole: the largest byte array Java allocates. */
    static final long MAX_TREE_FILE_BYTES = Integer.MAX_VALUE - 8;

    /** The default limit on the length of a name, a label or a number, in characters. */
    public static final int DEFAULT_MAX_NAME_LENGTH = 1024;

    /** The file name used by {@link #parse(String, String)} when it is given {@code null}. */
    public static final String DEFAULT_FILE_NAME = "<input>";

    /**
     * Parser options; build them with {@link #builder()}.
     *
     * @param strictTrailingText whether text other than blanks and comments after the top-level
     *                           value is an error (default {@code false}: ignored, as in the original)
     * @param maxNesting         the deepest nesting of objects, lists and graphs accepted, at least 1
     *                           (default {@value SceneParser#DEFAULT_MAX_NESTING})
     * @param maxNameLength      the longest class name, field name, label or number accepted, in
     *                           characters, at least 1 (default {@value SceneParser#DEFAULT_MAX_NAME_LENGTH})
     */
    public record Options(boolean strictTrailingText, int maxNesting, int maxNameLength) {

        /** The default options: lenient trailing text, the default limits. */
        public static final Options DEFAULTS = new Options(false, DEFAULT_MAX_NESTING, DEFAULT_MAX_NAME_LENGTH);

        /**
         * Checks the limits.
         *
         * @param strictTrailingText whether trailing text is an error
         * @param maxNesting         the nesting limit, at least 1
         * @param maxNameLength      the name length limit, at least 1
         * @throws IllegalArgumentException if a limit is less than 1
         */
        public Options {
            if (maxNesting < 1) {
                throw new IllegalArgumentException("maxNesting must be at least 1: " + maxNesting);
            }
            if (maxNameLength < 1) {
                throw new IllegalArgumentException("maxNameLength must be at least 1: " + maxNameLength);
            }
        }

        /**
         * Starts building options from the defaults.
         *
         * @return a builder holding the default options
         */
        public static Builder builder() {
            return new Builder(DEFAULTS);
        }

        /**
         * Starts building options from these.
         *
         * @return a builder holding these options
         */
        public Builder toBuilder() {
            return new Builder(this);
        }

        /** A builder of {@link Options}. */
        public static final class Builder {

            private boolean strictTrailingText;
            private int maxNesting;
            private int maxNameLength;

            private Builder(Options from) {
                strictTrailingText = from.strictTrailingText;
                maxNesting = from.maxNesting;
                maxNameLength = from.maxNameLength;
            }

            /**
             * Sets whether trailing text after the top-level value is an error.
             *
             * @param strict {@code true} to reject trailing text, {@code false} to ignore it
             * @return this builder
             */
            public Builder strictTrailingText(boolean strict) {
                this.strictTrailingText = strict;
                return this;
            }

            /**
             * Sets the nesting limit.
             *
             * @param limit the deepest nesting accepted, at least 1 (checked by {@link #build()})
             * @return this builder
             */
            public Builder maxNesting(int limit) {
                this.maxNesting = limit;
                return this;
            }

            /**
             * Sets the limit on names, labels and numbers.
             *
             * @param limit the longest accepted, in characters, at least 1 (checked by {@link #build()})
             * @return this builder
             */
            public Builder maxNameLength(int limit) {
                this.maxNameLength = limit;
                return this;
            }

            /**
             * Builds the options.
             *
             * @return the options
             * @throws IllegalArgumentException if a limit is less than 1
             */
            public Options build() {
                return new Options(strictTrailingText, maxNesting, maxNameLength);
            }
        }
    }

    /** A container being read, for "unterminated ..." and "... opened at L:C" in messages; reused by depth. */
    private static final class Open {
        String what;
        String className;
        int line;
        int column;
        /** Whether a list has asked for its first item. */
        boolean started;

        Open set(String what, String className, int line, int column) {
            this.what = what;
            this.className = className;
            this.line = line;
            this.column = column;
            this.started = false;
            return this;
        }

        boolean isObject() {
            return className != null;
        }

        String describe() {
            return what + (className == null ? "" : " " + className) + " opened at " + line + ":" + column;
        }
    }

    /** Names found valid, by hash: the lexer gives the same String for the same name. */
    private final String[] validClassNames = new String[64];
    private final String[] validFieldNames = new String[64];

    private boolean isClassName(String s) {
        int slot = s.hashCode() & 63;
        if (validClassNames[slot] == s) {
            return true;
        }
        boolean valid = Syntax.isClassName(s);
        if (valid) {
            validClassNames[slot] = s;
        }
        return valid;
    }

    private boolean isFieldName(String s) {
        int slot = s.hashCode() & 63;
        if (validFieldNames[slot] == s) {
            return true;
        }
        boolean valid = Syntax.isFieldName(s);
        if (valid) {
            validFieldNames[slot] = s;
        }
        return valid;
    }

    private final SceneLexer lexer;
    private final Options options;
    private final ParserTarget<?> target;
    /** The open objects with fields and the open lists, {@code open} of them, deepest last. */
    private Open[] stack = new Open[16];
    private int open;
    /** A container read without a frame (a positional body or a graph), or null. */
    private Open inline;
    private final Open inlineOpen = new Open();

    private Open push(String what, String className, int line, int column) {
        if (open == stack.length) {
            stack = java.util.Arrays.copyOf(stack, 2 * open);
        }
        Open o = stack[open];
        if (o == null) {
            o = new Open();
            stack[open] = o;
        }
        open++;
        return o.set(what, className, line, column);
    }

    private Open top() {
        return open == 0 ? null : stack[open - 1];
    }

    private SceneParser(SceneLexer lexer, Options options, ParserTarget<?> target) {
        this.options = options;
        this.lexer = lexer;
        this.target = target;
    }

    /**
     * Reads one top-level value, sending each part of it to {@code target} as it is read; the
     * one parser of the notation, whoever the target is.
     *
     * @param <R> what the target makes
     * @param lexer the tokens
     * @param options the options
     * @param target told of each value
     * @return the target's result
     */
    static <R> R run(SceneLexer lexer, Options options, ParserTarget<R> target) {
        new SceneParser(lexer, options, target).run();
        return target.result();
    }

    /**
     * Parses a stream of UTF-8 bytes into a tree, holding a window of it; for tests and tools.
     *
     * @param in the bytes
     * @param file the file name for positions
     * @param options the options
     * @return the top-level value
     */
    static SceneNode parse(java.io.InputStream in, String file, Options options) {
        return run(new SceneLexer(in, file, options.maxNameLength(), null), options, new TreeBuilder(file));
    }

    /**
     * Parses a scene text with the default options.
     *
     * @param text     the text
     * @param fileName the file name for positions and messages; {@code null} for {@value #DEFAULT_FILE_NAME}
     * @return the top-level value
     * @throws SceneException       if the text is not in the notation
     * @throws NullPointerException if {@code text} is {@code null}
     */
    public static SceneNode parse(String text, String fileName) {
        return parse(text, fileName, Options.DEFAULTS);
    }

    /**
     * Parses a scene text.
     *
     * @param text     the text
     * @param fileName the file name for positions and messages; {@code null} for {@value #DEFAULT_FILE_NAME}
     * @param options  the options
     * @return the top-level value
     * @throws SceneException       if the text is not in the notation
     * @throws NullPointerException if {@code text} or {@code options} is {@code null}
     */
    public static SceneNode parse(String text, String fileName, Options options) {
        Objects.requireNonNull(text, "text");
        Objects.requireNonNull(options, "options");
        String file = fileName == null ? DEFAULT_FILE_NAME : fileName;
        return run(new SceneLexer(text, file, options.maxNameLength()), options, new TreeBuilder(file));
    }

    /**
     * Reads and parses a scene file, in UTF-8, with the default options; the file name in
     * positions is {@code path.toString()}.
     *
     * @param path the file
     * @return the top-level value
     * @throws SceneException       if the file is not in the notation; if it is not valid UTF-8
     *                              (at the position of the first bad byte); or if it cannot be
     *                              read, then with line and column 0, the message {@code FILE:
     *                              cannot read file: REASON} and the {@link IOException} as cause
     * @throws NullPointerException if {@code path} is {@code null}
     */
    public static SceneNode parse(Path path) {
        return parse(path, Options.DEFAULTS);
    }

    /**
     * Reads and parses a scene file in UTF-8, in one pass; see {@link #parse(Path)}.
     *
     * @param path    the file
     * @param options the options
     * @return the top-level value
     * @throws SceneException       if the file cannot be read, is not valid UTF-8 or is not in the notation
     * @throws NullPointerException if {@code path} or {@code options} is {@code null}
     */
    public static SceneNode parse(Path path, Options options) {
        Objects.requireNonNull(options, "options");
        String file = path.toString();
        try {
            if (Files.isRegularFile(path) && Files.size(path) > MAX_TREE_FILE_BYTES) {
                // A tree of it would not fit any heap: say so rather than run out of memory.
                throw new SceneException(file, 0, 0, "cannot read file: too large to parse as a tree ("
                        + Files.size(path) + " bytes, more than " + MAX_TREE_FILE_BYTES
                        + "); SceneReader.read(Path) streams it");
            }
        } catch (IOException e) {
            throw new SceneException(file, 0, 0, "cannot read file: " + reason(e), e);
        }
        return read(path, in -> run(new SceneLexer(in, file, options.maxNameLength(), null), options,
                new TreeBuilder(file)));
    }

    /**
     * Opens a file once and reads it with {@code reading}; a failure to open or read it is
     * {@code FILE: cannot read file: REASON}.
     */
    static <R> R read(Path path, java.util.function.Function<java.io.InputStream, R> reading) {
        String file = path.toString();
        try (java.io.InputStream in = Files.newInputStream(path)) {
            return reading.apply(in);
        } catch (IOException e) {
            throw new SceneException(file, 0, 0, "cannot read file: " + reason(e), e);
        } catch (java.io.UncheckedIOException e) {
            throw new SceneException(file, 0, 0, "cannot read file: " + reason(e.getCause()), e.getCause());
        }
    }

    private static String reason(IOException e) {
        if (e instanceof NoSuchFileException) {
            return "no such file";
        }
        if (e instanceof AccessDeniedException) {
            return "permission denied";
        }
        if (e instanceof FileSystemException f && f.getReason() != null) {
            return f.getReason();
        }
        return e.getMessage() != null ? e.getMessage() : e.getClass().getSimpleName();
    }

    static String reasonOf(IOException e) {
        return reason(e);
    }

    // ---------------------------------------------------------------- parsing

    private void run() {
        boolean complete = startValue();
        while (true) {
            if (complete && open == 0) {
                break;
            }
            Open top = stack[open - 1];
            boolean wantsValue = top.isObject() ? continueObject(top) : continueList(top);
            if (wantsValue) {
                complete = startValue();
            } else {
                open--;
                if (top.isObject()) {
                    target.endObject();
                } else {
                    target.endList();
                }
                complete = true;
            }
        }
        if (options.strictTrailingText()) {
            if (lexer.peek() != SceneLexer.Kind.EOF) {
                throw new SceneException(lexer.position(),
                        "expected end of file after the top-level value, found " + lexer.describe());
            }
        }
    }

    /** Reads a value; returns whether it is complete (false when an object or list is left open). */
    private boolean startValue() {
        SceneLexer.Kind k = lexer.peek();
        switch (k) {
            case NUMBER:
                target.number(lexer.value(), lexer, lexer.line(), lexer.column());
                lexer.next();
                return true;
            case LABEL:
                target.reference(lexer.label(), lexer.line(), lexer.column());
                lexer.next();
                return true;
            case NAME:
                return startObject();
            case LBRACKET:
                return startList();
            case LBRACKET2:
                graph();
                return true;
            default:
                throw expected("a value (number, object, @label, list or graph)");
        }
    }

    private void checkDepth(int line, int column) {
        if (open >= options.maxNesting()) {
            throw new SceneException(lexer.position(line, column), "nesting deeper than " + options.maxNesting());
        }
    }

    private boolean startObject() {
        String className = lexer.text();
        int line = lexer.line();
        int column = lexer.column();
        lexer.next();
        SceneLexer.Kind after = lexer.peek();
        boolean opens = after == SceneLexer.Kind.LBRACE || after == SceneLexer.Kind.LPAREN;
        if (!opens && (className.equals("NaN") || className.equals("Infinity"))) {
            throw new SceneException(lexer.position(line, column), "bad number " + Syntax.quote(className));
        }
        if (!isClassName(className)) {
            throw new SceneException(lexer.position(line, column), "bad class name " + Syntax.quote(className));
        }
        if (!opens) {
            throw expected("'{' or '(' after class name " + Syntax.quote(className));
        }
        checkDepth(line, column);
        String label = null;
        int labelLine = 0;
        int labelColumn = 0;
        if (after == SceneLexer.Kind.LPAREN) {
            lexer.next();
            if (lexer.peek() != SceneLexer.Kind.LABEL) {
                throw expected("'@label' after '(' in " + className);
            }
            String labelText = lexer.text();
            String labelDescribed = lexer.describe();
            label = lexer.label();
            labelLine = lexer.line();
            labelColumn = lexer.column();
            lexer.next();
            if (lexer.peek() != SceneLexer.Kind.RPAREN) {
                throw expected("')' after " + labelDescribed);
            }
            lexer.next();
            if (lexer.peek() != SceneLexer.Kind.LBRACE) {
                throw expected("'{' after (" + labelText + ") in " + className);
            }
        }
        int braceLine = lexer.line();
        int braceColumn = lexer.column();
        lexer.next();
        Open open = inlineOpen.set("object", className, line, column);
        inline = open;
        SceneLexer.Kind first = lexer.peek();
        switch (first) {
            case RBRACE:
                lexer.next();
                inline = null;
                target.startObject(className, line, column, label, labelLine, labelColumn, braceLine,
                        braceColumn);
                target.endObject();
                return true;
            case NUMBER:
                target.startObject(className, line, column, label, labelLine, labelColumn, braceLine,
                        braceColumn);
                positional(open);
                inline = null;
                target.endObject();
                return true;
            case NAME:
                if (isFieldName(lexer.text())) {
                    inline = null;
                    target.startObject(className, line, column, label, labelLine, labelColumn, braceLine,
                            braceColumn);
                    push("object", className, line, column);
                    return false;
                }
                break;
            default:
                break;
        }
        throw expected("a field name, a number or '}' in " + open.describe());
    }

    /** Reads {@code number { ; number } }} after the opening brace. */
    private void positional(Open open) {
        while (true) {
            target.number(lexer.value(), lexer, lexer.line(), lexer.column());
            lexer.next();
            SceneLexer.Kind sep = lexer.peek();
            if (sep == SceneLexer.Kind.RBRACE) {
                lexer.next();
                return;
            }
            if (sep != SceneLexer.Kind.SEMICOLON) {
                throw expected("';' or '}' after a number in " + open.describe());
            }
            lexer.next();
            if (lexer.peek() != SceneLexer.Kind.NUMBER) {
                throw expected("a number after ';' in " + open.describe());
            }
        }
    }

    /** Reads the next field name and '=' (returning true) or the closing brace (returning false). */
    private boolean continueObject(Open o) {
        SceneLexer.Kind k = lexer.peek();
        if (k == SceneLexer.Kind.NAME && isFieldName(lexer.text())) {
            String name = lexer.text();
            int line = lexer.line();
            int column = lexer.column();
            lexer.next();
            if (lexer.peek() != SceneLexer.Kind.EQUALS) {
                throw expected("'=' after field name " + Syntax.quote(name));
            }
            lexer.next();
            target.field(name, line, column);
            return true;
        }
        if (k == SceneLexer.Kind.RBRACE) {
            lexer.next();
            return false;
        }
        throw expected("a field name or '}' in " + o.describe());
    }

    private boolean startList() {
        int line = lexer.line();
        int column = lexer.column();
        checkDepth(line, column);
        lexer.next();
        SceneLexer.Kind k = lexer.peek();
        if (k == SceneLexer.Kind.RBRACKET2) {
            lexer.splitDoubleBracket();
            k = lexer.peek();
        }
        target.startList(line, column);
        if (k == SceneLexer.Kind.RBRACKET) {
            lexer.next();
            target.endList();
            return true;
        }
        push("list", null, line, column);
        return false;
    }

    /** Asks for the first item, or reads ',' (returning true) or the closing bracket (returning false). */
    private boolean continueList(Open l) {
        if (!l.started) {
            l.started = true;
            return true;
        }
        SceneLexer.Kind k = lexer.peek();
        if (k == SceneLexer.Kind.COMMA) {
            lexer.next();
            return true;
        }
        if (k == SceneLexer.Kind.RBRACKET2) {
            lexer.splitDoubleBracket();
            k = lexer.peek();
        }
        if (k == SceneLexer.Kind.RBRACKET) {
            lexer.next();
            return false;
        }
        throw expected("',' or ']' in " + l.describe());
    }

    private void graph() {
        Position opening = lexer.position();
        checkDepth(opening.line(), opening.column());
        lexer.next();
        Open open = inlineOpen.set("graph", null, opening.line(), opening.column());
        inline = open;
        List<Edge> edges = new ArrayList<>();
        if (lexer.peek() == SceneLexer.Kind.RBRACKET2) {
            lexer.next();
        } else {
            if (lexer.peek() != SceneLexer.Kind.LABEL) {
                throw expected("'@label' or ']]' in " + open.describe());
            }
            while (true) {
                ReferenceNode a = new ReferenceNode(lexer.label(), lexer.position());
                String aDescribed = lexer.describe();
                lexer.next();
                if (lexer.peek() != SceneLexer.Kind.ARROW) {
                    throw expected("'>>' after " + aDescribed + " in " + open.describe());
                }
                lexer.next();
                if (lexer.peek() != SceneLexer.Kind.LABEL) {
                    throw expected("'@label' after '>>' in " + open.describe());
                }
                ReferenceNode b = new ReferenceNode(lexer.label(), lexer.position());
                lexer.next();
                edges.add(new Edge(a, b));
                SceneLexer.Kind sep = lexer.peek();
                if (sep == SceneLexer.Kind.RBRACKET2) {
                    lexer.next();
                    break;
                }
                if (sep != SceneLexer.Kind.COMMA) {
                    throw expected("',' or ']]' in " + open.describe());
                }
                lexer.next();
                if (lexer.peek() != SceneLexer.Kind.LABEL) {
                    throw expected("'@label' after ',' in " + open.describe());
                }
            }
        }
        inline = null;
        target.graph(new GraphNode(edges, opening));
    }

    /**
     * An error at the peeked token: "expected WHAT, found X", or "unterminated C opened at L:C"
     * at the end of the file inside an open container C.
     */
    private SceneException expected(String what) {
        if (lexer.peek() == SceneLexer.Kind.EOF) {
            Open open = inline != null ? inline : top();
            if (open != null) {
                return new SceneException(lexer.position(), "unterminated " + open.describe());
            }
        }
        return new SceneException(lexer.position(), "expected " + what + ", found " + lexer.describe());
    }
}
