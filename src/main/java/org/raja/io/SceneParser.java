package org.raja.io;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CoderResult;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.AccessDeniedException;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;

/**
 * Reads the Raja object notation into an untyped tree of {@link SceneNode}s with source positions.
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

    /** A container being read, for "unterminated ..." and "... opened at L:C" in messages. */
    private record Open(String what, String className, Position at) {
        String describe() {
            return what + (className == null ? "" : " " + className) + " opened at " + at.lineColumn();
        }
    }

    /**
     * What a streaming reader does with each object as soon as it is complete: it may return a
     * smaller node standing for the same value, which the tree then holds in its place.
     */
    interface Completion {
        /**
         * @param object an object just closed, its fields and numbers complete
         * @return the node to keep in its place
         */
        ObjectNode completed(ObjectNode object);

        /**
         * Called when a field given twice drops its earlier value.
         *
         * @param dropped the value no longer in the tree
         */
        void dropped(SceneNode dropped);
    }

    /** An open object or list on the explicit parse stack. */
    private abstract class Frame {
        final Open open;

        Frame(Open open) {
            this.open = open;
        }

        abstract void accept(SceneNode value);

        abstract SceneNode build();
    }

    private final class ObjectFrame extends Frame {
        final String className;
        final String label;
        final Position position;
        final Position labelPosition;
        final Position bodyPosition;
        final Map<String, Field> fields = new LinkedHashMap<>();
        String pendingName;
        Position pendingPosition;

        ObjectFrame(String className, String label, Position position, Position labelPosition, Position bodyPosition) {
            super(new Open("object", className, position));
            this.className = className;
            this.label = label;
            this.position = position;
            this.labelPosition = labelPosition;
            this.bodyPosition = bodyPosition;
        }

        @Override
        void accept(SceneNode value) {
            Field before = fields.remove(pendingName);
            if (before != null && completion != null) {
                completion.dropped(before.value());
            }
            fields.put(pendingName, new Field(pendingName, pendingPosition, value));
        }

        @Override
        SceneNode build() {
            return complete(new ObjectNode(className, label, fields, List.of(), position, labelPosition, bodyPosition));
        }
    }

    private final class ListFrame extends Frame {
        final List<SceneNode> items = new ArrayList<>();
        boolean started;

        ListFrame(Position position) {
            super(new Open("list", null, position));
        }

        @Override
        void accept(SceneNode value) {
            items.add(value);
        }

        @Override
        SceneNode build() {
            return new ListNode(items, open.at());
        }
    }

    private final SceneLexer lexer;
    private final Options options;
    /** Told of each complete object, or null to build the whole tree. */
    private final Completion completion;
    private final Deque<Frame> stack = new ArrayDeque<>();
    /** A container read without a frame (a positional body or a graph), or null. */
    private Open inline;

    private SceneParser(String text, String file, Options options) {
        this(new SceneLexer(text, file, options.maxNameLength()), options, null);
    }

    private SceneParser(SceneLexer lexer, Options options, Completion completion) {
        this.options = options;
        this.lexer = lexer;
        this.completion = completion;
    }

    /**
     * Parses a stream of UTF-8 bytes, handing each object to {@code completion} as soon as its
     * closing brace is read; the tree returned holds what {@code completion} returned in place of
     * each object. The same errors as {@link #parse(String, String, Options)} are reported for the
     * same text, except that an invalid byte sequence is reported only when the parser reaches it.
     *
     * @param in         the bytes
     * @param file       the file name for positions
     * @param options    the options
     * @param completion told of each object
     * @return the top-level value
     */
    static SceneNode parse(java.io.InputStream in, String file, Options options, Completion completion) {
        return new SceneParser(new SceneLexer(in, file, options.maxNameLength()), options, completion).run();
    }

    private ObjectNode complete(ObjectNode object) {
        return completion == null ? object : completion.completed(object);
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
        return new SceneParser(text, fileName == null ? DEFAULT_FILE_NAME : fileName, options).run();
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
     * Reads and parses a scene file in UTF-8; see {@link #parse(Path)}.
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
        byte[] bytes;
        try {
            if (Files.size(path) > MAX_TREE_FILE_BYTES) {
                // No Java array holds it, whatever the heap: say so rather than run out of memory.
                throw new SceneException(file, 0, 0, "cannot read file: too large to parse as a tree ("
                        + Files.size(path) + " bytes, more than " + MAX_TREE_FILE_BYTES
                        + "); SceneReader.read(Path) streams it");
            }
            bytes = Files.readAllBytes(path);
        } catch (IOException e) {
            throw new SceneException(file, 0, 0, "cannot read file: " + reason(e), e);
        }
        return parse(decode(bytes, file), file, options);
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

    /** Decodes strict UTF-8, reporting the first malformed sequence at its line and column. */
    private static String decode(byte[] bytes, String file) {
        CharsetDecoder decoder = StandardCharsets.UTF_8.newDecoder()
                .onMalformedInput(CodingErrorAction.REPORT)
                .onUnmappableCharacter(CodingErrorAction.REPORT);
        ByteBuffer in = ByteBuffer.wrap(bytes);
        CharBuffer out = CharBuffer.allocate(bytes.length + 1);
        CoderResult result = decoder.decode(in, out, true);
        if (!result.isError()) {
            result = decoder.flush(out);
        }
        out.flip();
        if (result.isError()) {
            StringBuilder hex = new StringBuilder();
            for (int i = 0; i < result.length() && in.position() + i < bytes.length; i++) {
                hex.append(i == 0 ? "" : " ").append(String.format("0x%02X", bytes[in.position() + i] & 0xff));
            }
            Position p = SceneLexer.endOf(out, file);
            throw new SceneException(p, "invalid UTF-8 byte sequence " + hex);
        }
        return out.toString();
    }

    // ---------------------------------------------------------------- parsing

    private SceneNode run() {
        SceneNode value = startValue();
        while (true) {
            if (value != null) {
                Frame top = stack.peek();
                if (top == null) {
                    break;
                }
                top.accept(value);
            }
            Frame top = stack.peek();
            boolean wantsValue = top instanceof ObjectFrame o ? continueObject(o) : continueList((ListFrame) top);
            if (wantsValue) {
                value = startValue();
            } else {
                stack.pop();
                value = top.build();
            }
        }
        if (options.strictTrailingText()) {
            SceneLexer.Token t = lexer.peek();
            if (t.kind() != SceneLexer.Kind.EOF) {
                throw new SceneException(t.position(),
                        "expected end of file after the top-level value, found " + t.describe());
            }
        }
        return value;
    }

    /** Reads a value; returns it, or null after pushing a frame for an object or list left open. */
    private SceneNode startValue() {
        SceneLexer.Token t = lexer.peek();
        switch (t.kind()) {
            case NUMBER:
                lexer.next();
                return number(t);
            case LABEL:
                lexer.next();
                return new ReferenceNode(t.label(), t.position());
            case NAME:
                return startObject();
            case LBRACKET:
                return startList();
            case LBRACKET2:
                return graph();
            default:
                throw expected("a value (number, object, @label, list or graph)", t);
        }
    }

    private static NumberNode number(SceneLexer.Token t) {
        return new NumberNode(t.value(), t.text(), t.position());
    }

    private void checkDepth(SceneLexer.Token opening) {
        if (stack.size() >= options.maxNesting()) {
            throw new SceneException(opening.position(), "nesting deeper than " + options.maxNesting());
        }
    }

    private SceneNode startObject() {
        SceneLexer.Token name = lexer.next();
        String className = name.text();
        SceneLexer.Token after = lexer.peek();
        boolean opens = after.kind() == SceneLexer.Kind.LBRACE || after.kind() == SceneLexer.Kind.LPAREN;
        if (!opens && (className.equals("NaN") || className.equals("Infinity"))) {
            throw new SceneException(name.position(), "bad number " + Syntax.quote(className));
        }
        if (!Syntax.isClassName(className)) {
            throw new SceneException(name.position(), "bad class name " + Syntax.quote(className));
        }
        if (!opens) {
            throw expected("'{' or '(' after class name " + Syntax.quote(className), after);
        }
        checkDepth(name);
        String label = null;
        Position labelPosition = null;
        if (after.kind() == SceneLexer.Kind.LPAREN) {
            lexer.next();
            SceneLexer.Token l = lexer.peek();
            if (l.kind() != SceneLexer.Kind.LABEL) {
                throw expected("'@label' after '(' in " + className, l);
            }
            lexer.next();
            label = l.label();
            labelPosition = l.position();
            SceneLexer.Token r = lexer.peek();
            if (r.kind() != SceneLexer.Kind.RPAREN) {
                throw expected("')' after " + l.describe(), r);
            }
            lexer.next();
            after = lexer.peek();
            if (after.kind() != SceneLexer.Kind.LBRACE) {
                throw expected("'{' after (" + l.text() + ") in " + className, after);
            }
        }
        SceneLexer.Token brace = lexer.next();
        Open open = new Open("object", className, name.position());
        inline = open;
        SceneLexer.Token first = lexer.peek();
        switch (first.kind()) {
            case RBRACE:
                lexer.next();
                inline = null;
                return complete(new ObjectNode(className, label, Map.of(), List.of(), name.position(), labelPosition,
                        brace.position()));
            case NUMBER:
                List<NumberNode> numbers = positional(open);
                inline = null;
                return complete(new ObjectNode(className, label, Map.of(), numbers, name.position(), labelPosition,
                        brace.position()));
            case NAME:
                if (Syntax.isFieldName(first.text())) {
                    inline = null;
                    stack.push(new ObjectFrame(className, label, name.position(), labelPosition, brace.position()));
                    return null;
                }
                break;
            default:
                break;
        }
        throw expected("a field name, a number or '}' in " + open.describe(), first);
    }

    /** Reads {@code number { ; number } }} after the opening brace. */
    private List<NumberNode> positional(Open open) {
        List<NumberNode> numbers = new ArrayList<>();
        while (true) {
            numbers.add(number(lexer.next()));
            SceneLexer.Token sep = lexer.peek();
            if (sep.kind() == SceneLexer.Kind.RBRACE) {
                lexer.next();
                return numbers;
            }
            if (sep.kind() != SceneLexer.Kind.SEMICOLON) {
                throw expected("';' or '}' after a number in " + open.describe(), sep);
            }
            lexer.next();
            SceneLexer.Token next = lexer.peek();
            if (next.kind() != SceneLexer.Kind.NUMBER) {
                throw expected("a number after ';' in " + open.describe(), next);
            }
        }
    }

    /** Reads the next field name and '=' (returning true) or the closing brace (returning false). */
    private boolean continueObject(ObjectFrame o) {
        SceneLexer.Token t = lexer.peek();
        if (t.kind() == SceneLexer.Kind.NAME && Syntax.isFieldName(t.text())) {
            lexer.next();
            SceneLexer.Token eq = lexer.peek();
            if (eq.kind() != SceneLexer.Kind.EQUALS) {
                throw expected("'=' after field name " + Syntax.quote(t.text()), eq);
            }
            lexer.next();
            o.pendingName = t.text();
            o.pendingPosition = t.position();
            return true;
        }
        if (t.kind() == SceneLexer.Kind.RBRACE) {
            lexer.next();
            return false;
        }
        throw expected("a field name or '}' in " + o.open.describe(), t);
    }

    private SceneNode startList() {
        SceneLexer.Token bracket = lexer.peek();
        checkDepth(bracket);
        lexer.next();
        SceneLexer.Token t = lexer.peek();
        if (t.kind() == SceneLexer.Kind.RBRACKET2) {
            lexer.splitDoubleBracket();
            t = lexer.peek();
        }
        if (t.kind() == SceneLexer.Kind.RBRACKET) {
            lexer.next();
            return new ListNode(List.of(), bracket.position());
        }
        stack.push(new ListFrame(bracket.position()));
        return null;
    }

    /** Asks for the first item, or reads ',' (returning true) or the closing bracket (returning false). */
    private boolean continueList(ListFrame l) {
        if (!l.started) {
            l.started = true;
            return true;
        }
        SceneLexer.Token t = lexer.peek();
        if (t.kind() == SceneLexer.Kind.COMMA) {
            lexer.next();
            return true;
        }
        if (t.kind() == SceneLexer.Kind.RBRACKET2) {
            lexer.splitDoubleBracket();
            t = lexer.peek();
        }
        if (t.kind() == SceneLexer.Kind.RBRACKET) {
            lexer.next();
            return false;
        }
        throw expected("',' or ']' in " + l.open.describe(), t);
    }

    private GraphNode graph() {
        SceneLexer.Token opening = lexer.peek();
        checkDepth(opening);
        lexer.next();
        Open open = new Open("graph", null, opening.position());
        inline = open;
        List<Edge> edges = new ArrayList<>();
        SceneLexer.Token t = lexer.peek();
        if (t.kind() == SceneLexer.Kind.RBRACKET2) {
            lexer.next();
        } else {
            if (t.kind() != SceneLexer.Kind.LABEL) {
                throw expected("'@label' or ']]' in " + open.describe(), t);
            }
            while (true) {
                SceneLexer.Token a = lexer.next();
                SceneLexer.Token arrow = lexer.peek();
                if (arrow.kind() != SceneLexer.Kind.ARROW) {
                    throw expected("'>>' after " + a.describe() + " in " + open.describe(), arrow);
                }
                lexer.next();
                SceneLexer.Token b = lexer.peek();
                if (b.kind() != SceneLexer.Kind.LABEL) {
                    throw expected("'@label' after '>>' in " + open.describe(), b);
                }
                lexer.next();
                edges.add(new Edge(new ReferenceNode(a.label(), a.position()), new ReferenceNode(b.label(), b.position())));
                SceneLexer.Token sep = lexer.peek();
                if (sep.kind() == SceneLexer.Kind.RBRACKET2) {
                    lexer.next();
                    break;
                }
                if (sep.kind() != SceneLexer.Kind.COMMA) {
                    throw expected("',' or ']]' in " + open.describe(), sep);
                }
                lexer.next();
                SceneLexer.Token next = lexer.peek();
                if (next.kind() != SceneLexer.Kind.LABEL) {
                    throw expected("'@label' after ',' in " + open.describe(), next);
                }
            }
        }
        inline = null;
        return new GraphNode(edges, opening.position());
    }

    /**
     * An error at the found token: "expected WHAT, found X", or "unterminated C opened at L:C" at
     * the end of the file inside an open container C.
     */
    private SceneException expected(String what, SceneLexer.Token found) {
        if (found.kind() == SceneLexer.Kind.EOF) {
            Open open = inline != null ? inline : stack.isEmpty() ? null : stack.peek().open;
            if (open != null) {
                return new SceneException(found.position(), "unterminated " + open.describe());
            }
        }
        return new SceneException(found.position(), "expected " + what + ", found " + found.describe());
    }
}
