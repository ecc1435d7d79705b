package org.raja.io;

import java.io.IOException;
import java.io.InputStream;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.raja.solid.DirectedGraph;

/**
 * Reads a regular scene file in one pass over its bytes, binding each object as its closing brace
 * is read, with no token, node or tree in between: what {@link SceneReader#read(java.nio.file.Path,
 * Class)} tries first. It knows only the regular case: ASCII text, every label defined before its
 * use and once, every field given once, every object of a registered class with the fields or the
 * numbers its type takes, every value of the kind its reader asks for, and no error. At anything
 * else it stops with {@link Bail}, and the caller reads the file again the general way, which
 * gives the value or the message the notation defines; so for a file read here, the value is the
 * one the general reader makes (the same types' read functions, called in the same order on the
 * same values), and this class has no messages of its own.
 *
 * <p>Memory: a window of {@value #WINDOW} bytes, the values bound so far that an enclosing
 * object has still to take, and the labels with their values. The nesting of the file is
 * followed on the Java stack, within the nesting limit of the parser's options (the reader
 * runs on a thread with a deep stack).
 */
final class OnePassReader {

    /** The bytes read from the file at a time. */
    static final int WINDOW = 1 << 16;

    /** Thrown at the first thing this reader does not handle; carries nothing. */
    static final class Bail extends RuntimeException {
        private static final long serialVersionUID = 1L;

        private Bail() {
            super("not a regular scene file", null, false, false);
        }
    }

    /** The one instance (no stack trace, no state). */
    static final Bail BAIL = new Bail();

    /** What a field holds. */
    static final byte NUMBER = 1;
    /** A bound object. */
    static final byte OBJECT = 2;
    /** A list of bound objects. */
    static final byte LIST = 3;
    /** A priority graph of bound objects. */
    static final byte GRAPH = 4;

    private final SceneRegistry registry;
    private final SceneParser.Options options;
    private final String file;
    private final InputStream in;
    private byte[] buf = new byte[WINDOW];
    private int pos;
    private int limit;
    private boolean eof;
    /** The line of {@link #pos}, and the absolute offset where that line starts. */
    private int line = 1;
    private long lineStart;
    /** The absolute offset of {@code buf[0]}. */
    private long base;

    private final Map<String, Object> labels = new HashMap<>();
    private final Map<String, ObjectType<?>> types = new HashMap<>();
    /** Recent names by hash of their bytes: a file names few classes and fields, many times. */
    private final String[] nameCache = new String[512];

    OnePassReader(SceneRegistry registry, SceneParser.Options options, String file, InputStream in) {
        this.registry = registry;
        this.options = options;
        this.file = file;
        this.in = in;
    }

    /**
     * Reads the top-level value.
     *
     * @param <T> the expected type
     * @param expected its Java type
     * @return the value
     * @throws Bail at anything but a regular file
     * @throws java.io.UncheckedIOException when the file cannot be read
     */
    <T> T read(Class<T> expected) {
        if (has(2) && (buf[0] & 0xff) == 0xEF && (buf[1] & 0xff) == 0xBB && (buf[2] & 0xff) == 0xBF) {
            pos = 3; // the byte order mark
            lineStart = 3;
        }
        skipBlanks();
        if (!Syntax.isNameStart(peek())) {
            throw BAIL;
        }
        Object top = object(1);
        if (options.strictTrailingText()) {
            skipBlanks();
            if (has(0)) {
                throw BAIL;
            }
        }
        if (!expected.isInstance(top)) {
            throw BAIL;
        }
        return expected.cast(top);
    }

    // ---- bytes

    /** Whether the byte at {@code pos + k} is held, reading more of the file if needed. */
    private boolean has(int k) {
        return pos + k < limit || fill(k);
    }

    private boolean fill(int k) {
        while (pos + k >= limit) {
            if (eof) {
                return false;
            }
            if (pos > 0) {
                System.arraycopy(buf, pos, buf, 0, limit - pos);
                limit -= pos;
                base += pos;
                pos = 0;
            }
            if (limit == buf.length) {
                buf = java.util.Arrays.copyOf(buf, buf.length * 2);
            }
            int n;
            try {
                n = in.read(buf, limit, buf.length - limit);
            } catch (IOException e) {
                throw new java.io.UncheckedIOException(e);
            }
            if (n < 0) {
                eof = true;
            } else {
                limit += n;
            }
        }
        return true;
    }

    /** The byte at {@code pos}, or -1 at the end of the file. */
    private int peek() {
        return has(0) ? buf[pos] : -1;
    }

    /** The byte at {@code pos + k}, or -1 past the end of the file. */
    private int peek(int k) {
        return has(k) ? buf[pos + k] : -1;
    }

    private void skipBlanks() {
        while (true) {
            // the common case inline: a run of spaces, then a token, within the window
            byte[] b = buf;
            int p = pos;
            int end = limit;
            while (p < end && b[p] == ' ') {
                p++;
            }
            pos = p;
            if (p < end && b[p] > ' ' && b[p] != '/') {
                return;
            }
            if (!skipOneBlank()) {
                return;
            }
        }
    }

    /** Skips one blank other than a space run, or a comment; false at anything else or the end. */
    private boolean skipOneBlank() {
        if (!has(0)) {
            return false;
        }
        int c = buf[pos];
        if (c == ' ' || c == '\t' || c == '\f') {
            pos++;
        } else if (c == '\n') {
            pos++;
            newLine();
        } else if (c == '\r') {
            pos++;
            if (has(0) && buf[pos] == '\n') {
                pos++;
            }
            newLine();
        } else if (c == '/' && peek(1) == '/') {
            pos += 2;
            while (has(0) && buf[pos] != '\n' && buf[pos] != '\r') {
                if (buf[pos] < 0) {
                    throw BAIL; // non-ASCII in a comment: the general reader checks its UTF-8
                }
                pos++;
            }
        } else {
            return false;
        }
        return true;
    }

    private void newLine() {
        line++;
        lineStart = base + pos;
    }

    private void expect(char c) {
        skipBlanks();
        if (peek() != c) {
            throw BAIL;
        }
        pos++;
    }

    /** The column of {@code pos}, from 1. */
    private int column() {
        return (int) (base + pos - lineStart) + 1;
    }

    /** A name or label of {@code length} bytes at {@code pos + from}, the same String for the same bytes. */
    private String name(int from, int length) {
        int h = 0;
        for (int i = 0; i < length; i++) {
            h = 31 * h + buf[pos + from + i];
        }
        int slot = (h ^ (h >>> 9)) & (nameCache.length - 1);
        String known = nameCache[slot];
        if (known != null && known.length() == length) {
            int i = 0;
            while (i < length && known.charAt(i) == buf[pos + from + i]) {
                i++;
            }
            if (i == length) {
                return known;
            }
        }
        String s = new String(buf, pos + from, length, java.nio.charset.StandardCharsets.ISO_8859_1);
        nameCache[slot] = s;
        return s;
    }

    /** Reads letters, digits, {@code _} and {@code .} from {@code pos + from}; returns their count. */
    private int word(int from) {
        int k = from;
        int max = from + options.maxNameLength();
        while (true) {
            int p = pos + k;
            if (p >= limit) {
                if (!has(k)) {
                    break; // the window was refilled, or the file ended: pos + k is read again
                }
                continue;
            }
            if (!Syntax.isWordChar(buf[p])) {
                break;
            }
            if (++k > max) {
                throw BAIL;
            }
        }
        return k - from;
    }

    /** A class name at {@code pos} (the caller has seen a name start). */
    private String className() {
        int n = word(0);
        String s = name(0, n);
        pos += n;
        return s;
    }

    /** A label after {@code @} at {@code pos}. */
    private String label() {
        pos++; // '@'
        int n = word(0);
        if (n == 0) {
            throw BAIL;
        }
        String s = name(0, n);
        pos += n;
        return s;
    }

    // ---- numbers

    /**
     * {@code k + 1}, within the length limit of a token: the window never grows past it, whatever
     * the file holds (a gigabyte of digits is a bail, not a gigabyte of buffer).
     */
    private int longer(int k) {
        if (k >= options.maxNameLength()) {
            throw BAIL;
        }
        return k + 1;
    }

    private static final double[] POWERS_OF_TEN = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
        1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

    /**
     * A number at {@code pos}, as {@link Syntax#parseNumber} reads its text. Decimals of at most
     * 15 significant digits with at most 22 digits after the point are one exact division of two
     * doubles, which IEEE 754 rounds correctly (the value {@link Double#parseDouble} gives); any
     * other number is read by {@code Double.parseDouble}.
     */
    private double number() {
        int k = 0;
        boolean negative = peek() == '-';
        if (negative) {
            k++;
        }
        long mantissa = 0;
        int digits = 0;
        int significant = 0;
        int fraction = 0;
        int c;
        while ((c = peek(k)) >= '0' && c <= '9') {
            mantissa = mantissa * 10 + (c - '0');
            if (mantissa != 0) {
                significant++;
            }
            digits++;
            k = longer(k);
        }
        if (c == '.') {
            k++;
            while ((c = peek(k)) >= '0' && c <= '9') {
                mantissa = mantissa * 10 + (c - '0');
                if (mantissa != 0) {
                    significant++;
                }
                digits++;
                fraction++;
                k = longer(k);
            }
        }
        if (digits == 0) {
            throw BAIL;
        }
        boolean simple = significant <= 15 && fraction <= 22;
        if (c == 'e' || c == 'E') {
            k++;
            c = peek(k);
            if (c == '+' || c == '-') {
                k++;
            }
            int exponentDigits = 0;
            while ((c = peek(k)) >= '0' && c <= '9') {
                exponentDigits++;
                k = longer(k);
            }
            if (exponentDigits == 0) {
                throw BAIL;
            }
            simple = false;
        }
        if (c >= 0 && (Syntax.isWordChar(c) || c == '+' || c == '-')) {
            throw BAIL; // glued to a word: a bad number for the general reader
        }
        if (k > options.maxNameLength()) {
            throw BAIL;
        }
        double v;
        if (simple) {
            v = mantissa / POWERS_OF_TEN[fraction];
            v = negative ? -v : v;
        } else {
            v = Syntax.parseNumber(new String(buf, pos, k, java.nio.charset.StandardCharsets.ISO_8859_1));
            if (Double.isNaN(v)) {
                throw BAIL;
            }
        }
        pos += k;
        return v;
    }

    // ---- values

    /** An object at {@code pos} (a name start), nested {@code depth} deep. */
    private Object object(int depth) {
        if (depth > options.maxNesting()) {
            throw BAIL;
        }
        int atLine = line;
        int atColumn = column();
        String className = className();
        skipBlanks();
        String label = null;
        if (peek() == '(') {
            pos++;
            skipBlanks();
            if (peek() != '@') {
                throw BAIL;
            }
            label = label();
            expect(')');
            skipBlanks();
        }
        if (peek() != '{') {
            throw BAIL;
        }
        pos++;
        ObjectType<?> type = type(className);
        Body body = new Body(type, label, atLine, atColumn);
        if (type.getPositional() > 0) {
            positional(body, type.getPositional());
        } else {
            fields(body, type.getFields(), depth);
        }
        Object value;
        try {
            value = type.read(new ObjectReader(body, type));
        } catch (RuntimeException e) {
            throw BAIL;
        }
        if (value == null) {
            throw BAIL;
        }
        if (label != null) {
            if (labels.putIfAbsent(label, value) != null) {
                throw BAIL;
            }
        }
        return value;
    }

    private ObjectType<?> type(String className) {
        ObjectType<?> t = types.get(className);
        if (t == null) {
            try {
                t = registry.find(className);
            } catch (IllegalArgumentException e) {
                throw BAIL;
            }
            if (t == null || !Syntax.isClassName(className)) {
                throw BAIL;
            }
            types.put(className, t);
        }
        return t;
    }

    private void positional(Body body, int count) {
        double[] numbers = new double[count];
        int n = 0;
        while (true) {
            skipBlanks();
            int c = peek();
            if (n >= count || !(Syntax.isDigit(c) || c == '-' || c == '.')) {
                throw BAIL;
            }
            numbers[n++] = number();
            skipBlanks();
            c = peek();
            if (c == '}') {
                pos++;
                break;
            }
            if (c != ';') {
                throw BAIL;
            }
            pos++;
        }
        if (n != count) {
            throw BAIL;
        }
        body.numbers = numbers;
    }

    private void fields(Body body, List<String> known, int depth) {
        while (true) {
            skipBlanks();
            int c = peek();
            if (c == '}') {
                pos++;
                return;
            }
            if (!Syntax.isNameStart(c)) {
                throw BAIL;
            }
            int n = word(0);
            String field = name(0, n);
            pos += n;
            int slot = known.indexOf(field);
            if (slot < 0 || body.kinds[slot] != 0) {
                throw BAIL; // unknown (or dotted), or given twice
            }
            expect('=');
            skipBlanks();
            value(body, slot, depth + 1);
        }
    }

    /** The value of a field at {@code pos}, into {@code body}'s slot. */
    private void value(Body body, int slot, int depth) {
        int c = peek();
        if (Syntax.isDigit(c) || c == '-' || c == '.') {
            body.kinds[slot] = NUMBER;
            body.numbers[slot] = number();
        } else if (c == '@') {
            body.kinds[slot] = OBJECT;
            body.values[slot] = reference();
        } else if (c == '[') {
            if (depth > options.maxNesting()) {
                throw BAIL;
            }
            if (peek(1) == '[') {
                body.kinds[slot] = GRAPH;
                body.values[slot] = graph();
            } else {
                body.kinds[slot] = LIST;
                body.values[slot] = list(depth);
            }
        } else if (Syntax.isNameStart(c)) {
            body.kinds[slot] = OBJECT;
            body.values[slot] = object(depth);
        } else {
            throw BAIL;
        }
    }

    private Object reference() {
        Object v = labels.get(label());
        if (v == null) {
            throw BAIL; // defined later, or not at all
        }
        return v;
    }

    private List<Object> list(int depth) {
        pos++; // '['
        List<Object> items = new ArrayList<>();
        skipBlanks();
        if (peek() == ']') {
            if (peek(1) == ']') {
                throw BAIL;
            }
            pos++;
            return items;
        }
        while (true) {
            skipBlanks();
            int c = peek();
            if (c == '@') {
                items.add(reference());
            } else if (Syntax.isNameStart(c)) {
                items.add(object(depth + 1));
            } else {
                throw BAIL; // a number or a list in a list: the general reader's message
            }
            skipBlanks();
            c = peek();
            if (c == ']' && peek(1) != ']') {
                pos++;
                return items;
            }
            if (c != ',') {
                throw BAIL;
            }
            pos++;
        }
    }

    /** A graph {@code [[ @a >> @b, ... ]]}: its edges as {major, minor} pairs. */
    private List<Object[]> graph() {
        pos += 2; // '[['
        List<Object[]> edges = new ArrayList<>();
        skipBlanks();
        if (peek() == ']' && peek(1) == ']') {
            pos += 2;
            return edges;
        }
        while (true) {
            skipBlanks();
            if (peek() != '@') {
                throw BAIL;
            }
            Object major = reference();
            skipBlanks();
            if (peek() != '>' || peek(1) != '>') {
                throw BAIL;
            }
            pos += 2;
            skipBlanks();
            if (peek() != '@') {
                throw BAIL;
            }
            Object minor = reference();
            edges.add(new Object[] {major, minor});
            skipBlanks();
            int c = peek();
            if (c == ']' && peek(1) == ']') {
                pos += 2;
                return edges;
            }
            if (c != ',') {
                throw BAIL;
            }
            pos++;
        }
    }

    /**
     * The fields or numbers of one object, as its type's reader sees them through an
     * {@link ObjectReader}: every question with no regular answer (a missing required field, a
     * value of another kind, a number out of range) stops the reading with {@link Bail}.
     */
    final class Body {
        final ObjectType<?> type;
        final String label;
        private final int line;
        private final int column;
        final byte[] kinds;
        final Object[] values;
        double[] numbers;

        Body(ObjectType<?> type, String label, int line, int column) {
            this.type = type;
            this.label = label;
            this.line = line;
            this.column = column;
            int n = type.getFields().size();
            this.kinds = new byte[n];
            this.values = new Object[n];
            this.numbers = new double[n];
        }

        /** Where the object's class name starts (only readers' messages use it). */
        Position position() {
            return new Position(file, line, column);
        }

        private int slot(String field) {
            return type.getFields().indexOf(field);
        }

        boolean has(String field) {
            int s = slot(field);
            return s >= 0 && kinds[s] != 0;
        }

        /** The slot of a required field holding a value of this kind. */
        private int required(String field, byte kind) {
            int s = slot(field);
            if (s < 0 || kinds[s] != kind) {
                throw BAIL;
            }
            return s;
        }

        double number(String field) {
            return inRange(numbers[required(field, NUMBER)]);
        }

        int integer(String field) {
            double d = numbers[required(field, NUMBER)];
            if (!(Math.abs(d) < 2147483648.0)) {
                throw BAIL;
            }
            return (int) d;
        }

        /** The kind of a field's value, 0 when absent. */
        byte kind(String field) {
            int s = slot(field);
            return s < 0 ? 0 : kinds[s];
        }

        <U> U object(String field, Class<U> expected) {
            return instance(values[required(field, OBJECT)], expected);
        }

        <U> List<U> list(String field, Class<U> expected) {
            List<?> items = (List<?>) values[required(field, LIST)];
            List<U> out = new ArrayList<>(items.size());
            for (Object o : items) {
                out.add(instance(o, expected));
            }
            return out;
        }

        <U> DirectedGraph<U> graph(String field, Class<U> expected) {
            @SuppressWarnings("unchecked")
            List<Object[]> pairs = (List<Object[]>) values[required(field, GRAPH)];
            List<DirectedGraph.Edge<U>> edges = new ArrayList<>(pairs.size());
            for (Object[] p : pairs) {
                edges.add(new DirectedGraph.Edge<>(instance(p[0], expected), instance(p[1], expected)));
            }
            try {
                // the graph names its nodes only in the messages of its errors, which bail
                return new DirectedGraph<>(edges);
            } catch (IllegalArgumentException e) {
                throw BAIL;
            }
        }

        double[] numbers() {
            if (type.getPositional() == 0) {
                throw BAIL;
            }
            double[] out = numbers.clone();
            for (double v : out) {
                inRange(v);
            }
            return out;
        }
    }

    private static double inRange(double v) {
        if (!(Math.abs(v) <= ObjectReader.MAX_MAGNITUDE)) {
            throw BAIL;
        }
        return v;
    }

    private static <U> U instance(Object o, Class<U> expected) {
        if (!expected.isInstance(o)) {
            throw BAIL;
        }
        return expected.cast(o);
    }
}
