package org.raja.io;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CoderResult;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.util.Arrays;

/**
 * The one lexer of the notation: reads bytes (a stream or an array) in a window and gives one
 * token of lookahead. ASCII is the fast path; any other byte is checked as UTF-8, which only a
 * comment may hold. Blanks, {@code \r\n}, comments and a leading byte order mark are skipped.
 *
 * <p>A {@link MessageDigest}, when given, sees every byte read from the stream, as it is read:
 * {@link #drain()} reads the rest, so that it digests the whole input, read once.
 */
final class SceneLexer {

    /** Token kinds. */
    enum Kind {
        /** A class or field name. */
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
        /** The end of the input. */
        EOF
    }

    /** The bytes read at a time; the window grows only for a token longer than it. */
    static final int WINDOW = 1 << 16;

    private static final double[] POWERS_OF_TEN = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
        1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

    /** Word characters ({@link Syntax#isWordChar}) by byte value, ASCII only. */
    private static final boolean[] WORD = new boolean[128];

    static {
        for (int c = 0; c < 128; c++) {
            WORD[c] = Syntax.isWordChar(c);
        }
    }

    private final String file;
    private final int maxNameLength;
    private final InputStream in;
    private final MessageDigest digest;
    /** Input from a Java string: lone surrogates arrive encoded as three bytes, and are characters. */
    private final boolean fromText;
    private byte[] buf;
    private int pos;
    private int limit;
    private boolean eof;
    /** The absolute offset of {@code buf[0]}. */
    private long base;
    private int line = 1;
    /** The absolute offset where the current line starts. */
    private long lineStart;
    /** Bytes on the current line beyond its UTF-16 characters (multi-byte characters in a comment). */
    private long extraBytes;

    /** The peeked token, or null. */
    private Kind kind;
    private int tokenLine;
    private int tokenColumn;
    private int tokenLength;
    private String tokenText;
    private double tokenValue;

    /** Recent names by hash of their bytes: a file names few classes and fields, many times. */
    private final String[] names = new String[512];
    /** Recent labels, apart: a file may define thousands, which would push its names out. */
    private final String[] labels = new String[512];
    /** The bytes of each cached name and label. */
    private final byte[][] nameBytes = new byte[512][];
    private final byte[][] labelBytes = new byte[512][];
    /** The hash of the bytes {@link #word} read last. */
    private int wordHash;

    /**
     * @param in the bytes (not closed here)
     * @param file the file name for positions
     * @param maxNameLength the longest name, label or number accepted
     * @param digest sees every byte read, or null
     */
    SceneLexer(InputStream in, String file, int maxNameLength, MessageDigest digest) {
        this(in, new byte[WINDOW], 0, false, file, maxNameLength, digest);
    }

    /**
     * A lexer of a text held in memory.
     *
     * @param text the text
     * @param file the file name for positions
     * @param maxNameLength the longest name, label or number accepted
     */
    SceneLexer(String text, String file, int maxNameLength) {
        this(null, encode(text), -1, true, file, maxNameLength, null);
    }

    private SceneLexer(InputStream in, byte[] bytes, int held, boolean fromText, String file, int maxNameLength,
            MessageDigest digest) {
        this.in = in;
        this.file = file;
        this.maxNameLength = maxNameLength;
        this.digest = digest;
        this.fromText = fromText;
        this.buf = bytes;
        this.limit = held < 0 ? bytes.length : held;
        this.eof = in == null;
        if (has(2) && (buf[0] & 0xff) == 0xEF && (buf[1] & 0xff) == 0xBB && (buf[2] & 0xff) == 0xBF) {
            pos = 3;
            lineStart = 3;
        }
    }

    /** UTF-8, a lone surrogate as the three bytes of its code unit (read back by the lexer). */
    private static byte[] encode(String text) {
        int n = text.length();
        boolean ascii = true;
        for (int i = 0; i < n && ascii; i++) {
            ascii = text.charAt(i) < 0x80;
        }
        if (ascii) {
            return text.getBytes(StandardCharsets.ISO_8859_1);
        }
        java.io.ByteArrayOutputStream out = new java.io.ByteArrayOutputStream(n + 16);
        for (int i = 0; i < n; i++) {
            char c = text.charAt(i);
            int cp = c;
            if (Character.isHighSurrogate(c) && i + 1 < n && Character.isLowSurrogate(text.charAt(i + 1))) {
                cp = Character.toCodePoint(c, text.charAt(++i));
            }
            if (cp < 0x80) {
                out.write(cp);
            } else if (cp < 0x800) {
                out.write(0xC0 | cp >> 6);
                out.write(0x80 | cp & 0x3F);
            } else if (cp < 0x10000) {
                out.write(0xE0 | cp >> 12);
                out.write(0x80 | cp >> 6 & 0x3F);
                out.write(0x80 | cp & 0x3F);
            } else {
                out.write(0xF0 | cp >> 18);
                out.write(0x80 | cp >> 12 & 0x3F);
                out.write(0x80 | cp >> 6 & 0x3F);
                out.write(0x80 | cp & 0x3F);
            }
        }
        return out.toByteArray();
    }

    /** @return the file name of positions */
    String file() {
        return file;
    }

    // ---------------------------------------------------------------- the token

    /** Returns the kind of the next token, reading it if needed, without consuming it. */
    Kind peek() {
        if (kind == null) {
            lex();
        }
        return kind;
    }

    /** Consumes the peeked token. */
    void next() {
        peek();
        pos += tokenLength;
        kind = null;
    }

    /** @return the line of the peeked token */
    int line() {
        peek();
        return tokenLine;
    }

    /** @return the column of the peeked token */
    int column() {
        peek();
        return tokenColumn;
    }

    /** @return where the peeked token starts */
    Position position() {
        peek();
        return new Position(file, tokenLine, tokenColumn);
    }

    /** @return the position at that line and column of this lexer's file */
    Position position(int line, int column) {
        return new Position(file, line, column);
    }

    /** @return the text of the peeked token ({@code ""} at the end of the input) */
    String text() {
        peek();
        if (tokenText == null) {
            tokenText = new String(buf, pos, tokenLength, StandardCharsets.ISO_8859_1);
        }
        return tokenText;
    }

    /** @return the length of the peeked token's text */
    int length() {
        peek();
        return tokenLength;
    }

    /** Copies the peeked token's text (its bytes, ASCII) to {@code to} from {@code at}. */
    void copyText(byte[] to, int at) {
        System.arraycopy(buf, pos, to, at, tokenLength);
    }

    /** @return the label of a peeked LABEL, without {@code @} */
    String label() {
        return text().substring(1);
    }

    /** @return the value of a peeked NUMBER */
    double value() {
        peek();
        return tokenValue;
    }

    /** Describes the peeked token for "found ..." in messages. */
    String describe() {
        peek();
        return kind == Kind.EOF ? "end of file" : Syntax.quote(text());
    }

    /** Makes a peeked {@code ]]} its first {@code ]}, so that the second is read again ({@code [ [ @a ]]}). */
    void splitDoubleBracket() {
        if (peek() != Kind.RBRACKET2) {
            throw new IllegalStateException("not at ']]'");
        }
        kind = Kind.RBRACKET;
        tokenLength = 1;
        tokenText = "]";
    }

    /** Reads the rest of the input, for the digest only; returns how many bytes it held. */
    long drain() {
        long n = limit - pos;
        pos = limit;
        kind = null;
        while (!eof) {
            pos = 0;
            limit = 0;
            base = 0;
            n += readMore();
        }
        return n;
    }

    // ---------------------------------------------------------------- bytes

    private SceneException error(int atLine, int atColumn, String detail) {
        return new SceneException(file, atLine, atColumn, detail);
    }

    /** The column of {@code pos}, from 1. */
    private int columnHere() {
        return (int) (base + pos - lineStart - extraBytes) + 1;
    }

    /** Whether the byte at {@code pos + k} is held, reading more if needed (which may move the window). */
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
                buf = Arrays.copyOf(buf, buf.length * 2);
            }
            readMore();
            long column = base + pos - lineStart - extraBytes + 1;
            if (Math.max(line, column) > Integer.MAX_VALUE - buf.length) {
                // Positions are ints: past this point one could overflow, so no error could be placed.
                throw error(line, (int) column, "file too large: its lines or columns pass "
                        + (Integer.MAX_VALUE - buf.length) + ", beyond which no position can be given");
            }
        }
        return true;
    }

    /** Reads once into the window after {@code limit}; returns the count read (0 at the end). */
    private int readMore() {
        int n;
        try {
            n = in.read(buf, limit, buf.length - limit);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        if (n < 0) {
            eof = true;
            return 0;
        }
        if (digest != null) {
            digest.update(buf, limit, n);
        }
        limit += n;
        return n;
    }

    private void newLine() {
        line++;
        lineStart = base + pos;
        extraBytes = 0;
    }

    private void skipBlanks() {
        while (true) {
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
            if (!has(0)) {
                return;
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
            } else if (c == '/' && has(1) && buf[pos + 1] == '/') {
                pos += 2;
                comment();
            } else {
                return;
            }
        }
    }

    /** Skips a comment's text to the end of its line, checking its UTF-8. */
    private void comment() {
        while (has(0)) {
            int c = buf[pos];
            if (c == '\n' || c == '\r') {
                return;
            }
            if (c >= 0) {
                pos++;
            } else {
                int cp = codePoint();
                int length = sequenceLength(cp);
                extraBytes += length - Character.charCount(cp);
                pos += length;
            }
        }
    }

    // ---------------------------------------------------------------- UTF-8

    /** The code point of the multi-byte sequence at {@code pos}; an invalid one is an error here. */
    private int codePoint() {
        has(3);
        int b0 = buf[pos] & 0xff;
        int n = Math.min(4, limit - pos);
        int cp = -1;
        if (b0 >= 0xC2 && b0 <= 0xDF && n >= 2 && cont(1)) {
            cp = (b0 & 0x1F) << 6 | buf[pos + 1] & 0x3F;
        } else if (b0 >= 0xE0 && b0 <= 0xEF && n >= 3 && cont(1) && cont(2)) {
            int b1 = buf[pos + 1] & 0xff;
            boolean ok = b0 == 0xE0 ? b1 >= 0xA0 : b0 != 0xED || b1 <= 0x9F || fromText;
            if (ok) {
                cp = (b0 & 0x0F) << 12 | (b1 & 0x3F) << 6 | buf[pos + 2] & 0x3F;
            }
        } else if (b0 >= 0xF0 && b0 <= 0xF4 && n >= 4 && cont(1) && cont(2) && cont(3)) {
            int b1 = buf[pos + 1] & 0xff;
            boolean ok = b0 == 0xF0 ? b1 >= 0x90 : b0 != 0xF4 || b1 <= 0x8F;
            if (ok) {
                cp = (b0 & 0x07) << 18 | (b1 & 0x3F) << 12 | (buf[pos + 2] & 0x3F) << 6 | buf[pos + 3] & 0x3F;
            }
        }
        if (cp < 0) {
            throw error(line, columnHere(), "invalid UTF-8 byte sequence " + malformed(n));
        }
        return cp;
    }

    private boolean cont(int k) {
        return (buf[pos + k] & 0xC0) == 0x80;
    }

    private static int sequenceLength(int cp) {
        return cp < 0x800 ? 2 : cp < 0x10000 ? 3 : 4;
    }

    /** The bytes of the invalid sequence at {@code pos}, as the JDK's decoder delimits them. */
    private String malformed(int n) {
        CharsetDecoder d = StandardCharsets.UTF_8.newDecoder().onMalformedInput(CodingErrorAction.REPORT)
                .onUnmappableCharacter(CodingErrorAction.REPORT);
        ByteBuffer bytes = ByteBuffer.wrap(buf, pos, n);
        CoderResult r = d.decode(bytes, CharBuffer.allocate(8), eof && pos + n >= limit);
        int length = r.isError() ? r.length() : n;
        StringBuilder hex = new StringBuilder();
        for (int i = 0; i < length && i < n; i++) {
            hex.append(i == 0 ? "" : " ").append(String.format("0x%02X", buf[pos + i] & 0xff));
        }
        return hex.toString();
    }

    /** Describes the character at {@code pos + k} as {@link Syntax#describeChar} does. */
    private String describeChar(int k) {
        if (!has(k)) {
            return "end of file";
        }
        int c = buf[pos + k];
        if (c >= 0) {
            return Syntax.describeChar(String.valueOf((char) c), 0);
        }
        int saved = pos;
        pos += k;
        try {
            int cp = codePoint();
            return Syntax.describeChar(new String(Character.toChars(cp)), 0);
        } finally {
            pos = saved;
        }
    }

    // ---------------------------------------------------------------- tokens

    private void lex() {
        skipBlanks();
        tokenLine = line;
        tokenColumn = columnHere();
        tokenText = null;
        tokenValue = Double.NaN;
        if (!has(0)) {
            token(Kind.EOF, 0, "");
            return;
        }
        int c = buf[pos];
        switch (c) {
            case '{' -> token(Kind.LBRACE, 1, "{");
            case '}' -> token(Kind.RBRACE, 1, "}");
            case '(' -> token(Kind.LPAREN, 1, "(");
            case ')' -> token(Kind.RPAREN, 1, ")");
            case ',' -> token(Kind.COMMA, 1, ",");
            case ';' -> token(Kind.SEMICOLON, 1, ";");
            case '=' -> token(Kind.EQUALS, 1, "=");
            case '[' -> {
                if (has(1) && buf[pos + 1] == '[') {
                    token(Kind.LBRACKET2, 2, "[[");
                } else {
                    token(Kind.LBRACKET, 1, "[");
                }
            }
            case ']' -> {
                if (has(1) && buf[pos + 1] == ']') {
                    token(Kind.RBRACKET2, 2, "]]");
                } else {
                    token(Kind.RBRACKET, 1, "]");
                }
            }
            case '>' -> {
                if (has(1) && buf[pos + 1] == '>') {
                    token(Kind.ARROW, 2, ">>");
                } else {
                    throw error(tokenLine, tokenColumn, "unexpected character '>' (expected '>>')");
                }
            }
            case '@' -> lexLabel();
            default -> {
                if (Syntax.isNameStart(c)) {
                    int k = word(1, 0, "name too long");
                    token(Kind.NAME, k, name(k, true));
                } else if (Syntax.isDigit(c) || c == '-' || c == '.') {
                    number();
                } else {
                    throw error(tokenLine, tokenColumn, "unexpected character " + describeChar(0));
                }
            }
        }
    }

    private void token(Kind k, int length, String text) {
        kind = k;
        tokenLength = length;
        tokenText = text;
    }

    /**
     * {@code from} plus the count of word characters from {@code pos + from}; {@code prefix} of
     * them not counted in the limit. Leaves the hash of those bytes in {@link #wordHash}.
     */
    private int word(int from, int prefix, String tooLong) {
        int h = 0;
        for (int i = 0; i < from; i++) {
            h = 31 * h + buf[pos + i];
        }
        int k = from;
        while (true) {
            if (pos + k >= limit && !has(k)) {
                break;
            }
            int c = buf[pos + k];
            if (c < 0 || !WORD[c]) {
                break;
            }
            h = 31 * h + c;
            k++;
            if (k - prefix > maxNameLength) {
                throw error(tokenLine, tokenColumn, tooLong + " (more than " + maxNameLength + " characters)");
            }
        }
        wordHash = h;
        return k;
    }

    /**
     * The name of the {@code length} bytes at {@code pos} that {@link #word} just read, the same
     * String for the same bytes; a class or field name is interned, so that it is the very String
     * of the types' field lists.
     */
    private String name(int length, boolean intern) {
        String[] cache = intern ? names : labels;
        byte[][] bytes = intern ? nameBytes : labelBytes;
        int h = wordHash;
        int slot = (h ^ (h >>> 9)) & (cache.length - 1);
        byte[] known = bytes[slot];
        if (known != null && known.length == length && Arrays.equals(known, 0, length, buf, pos, pos + length)) {
            return cache[slot];
        }
        String s = new String(buf, pos, length, StandardCharsets.ISO_8859_1);
        if (intern) {
            s = s.intern();
        }
        cache[slot] = s;
        bytes[slot] = Arrays.copyOfRange(buf, pos, pos + length);
        return s;
    }

    private void lexLabel() {
        int k = word(1, 1, "label too long");
        if (k == 1) {
            throw error(tokenLine, tokenColumn, "expected a label after '@', found " + describeChar(1));
        }
        token(Kind.LABEL, k, name(k, false));
    }

    /**
     * A number, taking in any word characters glued to it (and a sign after an exponent letter)
     * so that {@code 1.2.3} or {@code 4abc} is one bad number. Decimals of at most 15 significant
     * digits and 22 decimals are one correctly rounded division, the value of
     * {@link Double#parseDouble}; other numbers go through {@link Syntax#parseNumber}.
     */
    private void number() {
        int k = 0;
        boolean negative = buf[pos] == '-';
        if (negative) {
            k++;
        }
        long mantissa = 0;
        int digits = 0;
        int significant = 0;
        int fraction = 0;
        boolean dot = false;
        boolean simple = true;
        while (true) {
            if (pos + k >= limit && !has(k)) {
                break;
            }
            int c = buf[pos + k];
            if (c >= '0' && c <= '9') {
                mantissa = mantissa * 10 + (c - '0');
                if (mantissa != 0) {
                    significant++;
                }
                digits++;
                if (dot) {
                    fraction++;
                }
            } else if (c == '.' && !dot) {
                dot = true;
            } else if (Syntax.isWordChar(c) || (c == '+' || c == '-') && k > 0
                    && (buf[pos + k - 1] == 'e' || buf[pos + k - 1] == 'E')) {
                simple = false;
            } else {
                break;
            }
            k++;
            if (k > maxNameLength) {
                throw error(tokenLine, tokenColumn, "number too long (more than " + maxNameLength + " characters)");
            }
        }
        double v;
        if (simple && digits > 0 && significant <= 15 && fraction <= 22) {
            v = mantissa / POWERS_OF_TEN[fraction];
            v = negative ? -v : v;
        } else {
            String s = new String(buf, pos, k, StandardCharsets.ISO_8859_1);
            v = Syntax.parseNumber(s);
            if (Double.isNaN(v)) {
                throw error(tokenLine, tokenColumn, "bad number " + Syntax.quote(s));
            }
            tokenText = s;
        }
        kind = Kind.NUMBER;
        tokenLength = k;
        tokenValue = v;
    }
}
