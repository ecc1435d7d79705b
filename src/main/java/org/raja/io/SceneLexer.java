package org.raja.io;

/**
 * Splits a scene text into tokens, lazily, with one token of lookahead.
 *
 * <p>Whitespace is space, tab, form feed and line breaks ({@code \n}, {@code \r\n}, lone
 * {@code \r}); {@code //} starts a comment running to the end of the line; a byte order mark at
 * the very start is skipped. Any other character that starts no token is an error naming it.
 */
final class SceneLexer {

    /** Token kinds. */
    enum Kind {
        /** A class or field name: letter or {@code _}, then letters, digits, {@code _} and {@code .}. */
        NAME,
        /** A number. */
        NUMBER,
        /** {@code @label}. */
        LABEL,
        /** {@code {}. */
        LBRACE,
        /** {@code }}. */
        RBRACE,
        /** {@code (}. */
        LPAREN,
        /** {@code )}. */
        RPAREN,
        /** {@code [} not followed by {@code [}. */
        LBRACKET,
        /** {@code [[}. */
        LBRACKET2,
        /** {@code ]} not followed by {@code ]}. */
        RBRACKET,
        /** {@code ]]}. */
        RBRACKET2,
        /** {@code ,}. */
        COMMA,
        /** {@code ;}. */
        SEMICOLON,
        /** {@code =}. */
        EQUALS,
        /** {@code >>}. */
        ARROW,
        /** The end of the text. */
        EOF
    }

    /**
     * A token.
     *
     * @param kind     its kind
     * @param text     its source text ({@code ""} for the end of file)
     * @param position where it starts
     * @param value    the value of a NUMBER token (NaN for other kinds)
     */
    record Token(Kind kind, String text, Position position, double value) {

        /**
         * A token other than a number.
         *
         * @param kind     its kind
         * @param text     its source text
         * @param position where it starts
         */
        Token(Kind kind, String text, Position position) {
            this(kind, text, position, Double.NaN);
        }

        /** Describes the token for "found ..." in messages. */
        String describe() {
            return kind == Kind.EOF ? "end of file" : Syntax.quote(text);
        }

        /** The label of a LABEL token, without its '@'. */
        String label() {
            return text.substring(1);
        }
    }

    /** Characters kept in memory when reading from a stream; the buffer grows only for longer tokens. */
    static final int BUFFER = 1 << 16;

    private final String file;
    private final int maxNameLength;
    /** The source when streaming, or null when the whole text is in {@link #buf}. */
    private final Decoder source;
    /** The characters from {@link #offset} (and the token being read) on; indices are relative to it. */
    private char[] buf;
    /** The end of the characters held in {@link #buf}. */
    private int limit;
    private int offset;
    private int line = 1;
    private int column = 1;
    private Token peeked;

    /**
     * Creates a lexer of a text held in memory.
     *
     * @param text          the text
     * @param file          the file name for positions
     * @param maxNameLength the longest name, label or number accepted
     */
    SceneLexer(String text, String file, int maxNameLength) {
        this.file = file;
        this.maxNameLength = maxNameLength;
        this.source = null;
        this.buf = text.toCharArray();
        this.limit = buf.length;
        if (limit > 0 && buf[0] == '\uFEFF') {
            offset = 1;
        }
    }

    /**
     * Creates a lexer of a stream of UTF-8 bytes, holding only a window of the text in memory.
     * An invalid byte sequence is reported where the lexer reaches it, at the line and column just
     * after the last valid character.
     *
     * @param in            the bytes (not closed by the lexer)
     * @param file          the file name for positions
     * @param maxNameLength the longest name, label or number accepted
     */
    SceneLexer(java.io.InputStream in, String file, int maxNameLength) {
        this.file = file;
        this.maxNameLength = maxNameLength;
        this.source = new Decoder(in, file);
        this.buf = new char[BUFFER];
        if (has(0) && buf[0] == '\uFEFF') {
            offset = 1;
        }
    }

    /** Returns the next token without consuming it. */
    Token peek() {
        if (peeked == null) {
            peeked = lex();
        }
        return peeked;
    }

    /** Returns and consumes the next token. */
    Token next() {
        Token t = peek();
        peeked = null;
        return t;
    }

    /**
     * Replaces a peeked {@code ]]} by its first {@code ]}, so that the second one is read again
     * (closing nested lists as in {@code [ [ @a ]]}).
     */
    void splitDoubleBracket() {
        Token t = peek();
        if (t.kind() != Kind.RBRACKET2) {
            throw new IllegalStateException("not at ']]'");
        }
        Position p = t.position();
        peeked = new Token(Kind.RBRACKET, "]", p);
        offset = offset - 1;
        line = p.line();
        column = p.column() + 1;
    }

    private SceneException error(int line, int column, String detail) {
        return new SceneException(file, line, column, detail);
    }

    /** Whether there is a character at index {@code i} of the buffer, reading more if needed. */
    private boolean has(int i) {
        return i < limit || fill(i);
    }

    /**
     * Reads more characters until index {@code i} is held, first dropping those before
     * {@link #offset} (so indices from {@code offset} on keep their distance to it). The caller's
     * own indices must be {@code offset + k}, recomputed after the call.
     */
    private boolean fill(int i) {
        if (source == null) {
            return false;
        }
        int k = i - offset;
        while (k >= limit - offset) {
            if (offset > 0) {
                System.arraycopy(buf, offset, buf, 0, limit - offset);
                limit -= offset;
                offset = 0;
            }
            if (limit == buf.length) {
                buf = java.util.Arrays.copyOf(buf, buf.length * 2);
            }
            int n;
            try {
                n = source.read(buf, limit, buf.length - limit);
            } catch (Decoder.Malformed e) {
                // The lexer reads ahead only within a line: the bad bytes follow the last
                // character held, on the current line.
                throw error(line, column + (limit - offset), "invalid UTF-8 byte sequence " + e.getMessage());
            }
            if (n < 0) {
                return false;
            }
            limit += n;
        }
        if (Math.max(line, column) > Integer.MAX_VALUE - buf.length) {
            // Lines and columns are ints, and the characters held are not counted yet: past this
            // point a position could overflow, so the file is too large to report errors in.
            throw error(line, column, "file too large: its lines or columns pass " + (Integer.MAX_VALUE - buf.length)
                    + ", beyond which no position can be given");
        }
        return true;
    }

    private void skipBlanks() {
        while (has(offset)) {
            char c = buf[offset];
            if (c == ' ' || c == '\t' || c == '\f') {
                offset++;
                column++;
            } else if (c == '\n') {
                offset++;
                line++;
                column = 1;
            } else if (c == '\r') {
                offset++;
                line++;
                column = 1;
                if (has(offset) && buf[offset] == '\n') {
                    offset++;
                }
            } else if (c == '/' && has(offset + 1) && buf[offset + 1] == '/') {
                offset += 2;
                column += 2;
                while (has(offset) && buf[offset] != '\n' && buf[offset] != '\r') {
                    offset++;
                    column++;
                }
            } else {
                return;
            }
        }
    }

    private Token lex() {
        skipBlanks();
        Position start = new Position(file, line, column);
        if (!has(offset)) {
            return new Token(Kind.EOF, "", start);
        }
        char c = buf[offset];
        char d = has(offset + 1) ? buf[offset + 1] : '\0';
        switch (c) {
            case '{':
                return simple(Kind.LBRACE, "{", start);
            case '}':
                return simple(Kind.RBRACE, "}", start);
            case '(':
                return simple(Kind.LPAREN, "(", start);
            case ')':
                return simple(Kind.RPAREN, ")", start);
            case ',':
                return simple(Kind.COMMA, ",", start);
            case ';':
                return simple(Kind.SEMICOLON, ";", start);
            case '=':
                return simple(Kind.EQUALS, "=", start);
            case '[':
                return d == '[' ? simple(Kind.LBRACKET2, "[[", start) : simple(Kind.LBRACKET, "[", start);
            case ']':
                return d == ']' ? simple(Kind.RBRACKET2, "]]", start) : simple(Kind.RBRACKET, "]", start);
            case '>':
                if (d == '>') {
                    return simple(Kind.ARROW, ">>", start);
                }
                throw error(line, column, "unexpected character '>' (expected '>>')");
            case '@':
                return label(start);
            default:
                break;
        }
        if (Syntax.isNameStart(c)) {
            int k = 1;
            while (has(offset + k) && Syntax.isWordChar(buf[offset + k])) {
                k++;
                if (k > maxNameLength) {
                    throw error(line, column, "name too long (more than " + maxNameLength + " characters)");
                }
            }
            return word(Kind.NAME, name(k), start);
        }
        if (Syntax.isDigit(c) || c == '-' || c == '.') {
            return number(start);
        }
        throw error(line, column, "unexpected character " + describeChar());
    }

    /** Describes the character at {@link #offset} as {@link Syntax#describeChar} does. */
    private String describeChar() {
        has(offset + 1);
        return Syntax.describeChar(java.nio.CharBuffer.wrap(buf, 0, limit), offset);
    }

    /** Recent names by hash of their characters: a file names few classes and fields, many times. */
    private final String[] names = new String[256];

    /** The name of {@code length} characters at {@link #offset}, the same String for the same name. */
    private String name(int length) {
        int h = 0;
        for (int i = 0; i < length; i++) {
            h = 31 * h + buf[offset + i];
        }
        int slot = (h ^ (h >>> 8)) & (names.length - 1);
        String known = names[slot];
        if (known != null && known.length() == length) {
            int i = 0;
            while (i < length && known.charAt(i) == buf[offset + i]) {
                i++;
            }
            if (i == length) {
                return known;
            }
        }
        String s = new String(buf, offset, length);
        names[slot] = s;
        return s;
    }

    private Token simple(Kind kind, String s, Position start) {
        offset += s.length();
        column += s.length();
        return new Token(kind, s, start);
    }

    private Token word(Kind kind, String s, Position start) {
        column += s.length();
        offset += s.length();
        return new Token(kind, s, start);
    }

    private Token label(Position start) {
        int k = 1;
        while (has(offset + k) && Syntax.isWordChar(buf[offset + k])) {
            k++;
            if (k - 1 > maxNameLength) {
                throw error(line, column, "label too long (more than " + maxNameLength + " characters)");
            }
        }
        if (k == 1) {
            int saved = offset;
            offset += 1;
            String found = describeChar();
            offset = saved;
            throw error(line, column, "expected a label after '@', found " + found);
        }
        return word(Kind.LABEL, new String(buf, offset, k), start);
    }

    /**
     * Reads a number, taking in any letters, digits, dots and underscores glued to it (and a sign
     * right after an exponent letter) so that {@code 1.2.3} or {@code 4abc} is one bad number.
     */
    private Token number(Position start) {
        int k = 0;
        if (buf[offset] == '-') {
            k++;
        }
        while (has(offset + k)) {
            char c = buf[offset + k];
            boolean sign = (c == '+' || c == '-') && k > 0
                    && (buf[offset + k - 1] == 'e' || buf[offset + k - 1] == 'E');
            if (!Syntax.isWordChar(c) && !sign) {
                break;
            }
            k++;
            if (k > maxNameLength) {
                throw error(line, column, "number too long (more than " + maxNameLength + " characters)");
            }
        }
        String s = new String(buf, offset, k);
        double value = Syntax.parseNumber(s);
        if (Double.isNaN(value)) {
            throw error(line, column, "bad number " + Syntax.quote(s));
        }
        column += k;
        offset += k;
        return new Token(Kind.NUMBER, s, start, value);
    }

    /**
     * Returns the position just after a text, counting lines and columns as the lexer does
     * (line breaks {@code \n}, {@code \r\n} and {@code \r}; a leading byte order mark not counted).
     */
    static Position endOf(CharSequence text, String file) {
        int line = 1;
        int column = 1;
        int n = text.length();
        for (int i = n > 0 && text.charAt(0) == '\uFEFF' ? 1 : 0; i < n; i++) {
            char c = text.charAt(i);
            if (c == '\n') {
                line++;
                column = 1;
            } else if (c == '\r') {
                if (i + 1 < n && text.charAt(i + 1) == '\n') {
                    i++;
                }
                line++;
                column = 1;
            } else {
                column++;
            }
        }
        return new Position(file, line, column);
    }

    /** Strict UTF-8 decoding of a byte stream, in chunks. */
    static final class Decoder {

        /** An invalid byte sequence; the message gives its bytes in hex ({@code 0xC3 0x28}). */
        static final class Malformed extends Exception {
            private static final long serialVersionUID = 1L;

            Malformed(String hex) {
                super(hex, null, false, false);
            }
        }

        private final java.io.InputStream in;
        private final java.nio.charset.CharsetDecoder decoder = java.nio.charset.StandardCharsets.UTF_8.newDecoder()
                .onMalformedInput(java.nio.charset.CodingErrorAction.REPORT)
                .onUnmappableCharacter(java.nio.charset.CodingErrorAction.REPORT);
        private final java.nio.ByteBuffer bytes = java.nio.ByteBuffer.allocate(BUFFER);
        private boolean endOfInput;
        private boolean flushed;
        private String malformed;

        Decoder(java.io.InputStream in, String file) {
            this.in = in;
            bytes.flip();
        }

        /**
         * Decodes up to {@code length} characters into {@code out} from {@code from}.
         *
         * @return the count decoded (at least 1), or -1 at the end of the stream
         * @throws Malformed at an invalid byte sequence, once every character before it is returned
         */
        int read(char[] out, int from, int length) throws Malformed {
            if (malformed != null) {
                throw new Malformed(malformed);
            }
            java.nio.CharBuffer chars = java.nio.CharBuffer.wrap(out, from, length);
            while (chars.position() == from) {
                if (flushed) {
                    return -1;
                }
                java.nio.charset.CoderResult r = decoder.decode(bytes, chars, endOfInput);
                if (r.isError()) {
                    StringBuilder hex = new StringBuilder();
                    for (int i = 0; i < r.length() && bytes.position() + i < bytes.limit(); i++) {
                        hex.append(i == 0 ? "" : " ")
                                .append(String.format("0x%02X", bytes.get(bytes.position() + i) & 0xff));
                    }
                    malformed = hex.toString();
                    if (chars.position() == from) {
                        throw new Malformed(malformed);
                    }
                    break;
                }
                if (r.isOverflow()) {
                    break;
                }
                if (endOfInput) {
                    r = decoder.flush(chars);
                    if (r.isError()) {
                        throw new Malformed("");
                    }
                    flushed = true;
                    continue;
                }
                bytes.compact();
                try {
                    int n = in.read(bytes.array(), bytes.position(), bytes.remaining());
                    if (n < 0) {
                        endOfInput = true;
                    } else {
                        bytes.position(bytes.position() + n);
                    }
                } catch (java.io.IOException e) {
                    throw new java.io.UncheckedIOException(e);
                } finally {
                    bytes.flip();
                }
            }
            return chars.position() - from;
        }
    }
}
