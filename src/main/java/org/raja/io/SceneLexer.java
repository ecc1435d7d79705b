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
     */
    record Token(Kind kind, String text, Position position) {

        /** Describes the token for "found ..." in messages. */
        String describe() {
            return kind == Kind.EOF ? "end of file" : Syntax.quote(text);
        }

        /** The label of a LABEL token, without its '@'. */
        String label() {
            return text.substring(1);
        }
    }

    private final String text;
    private final String file;
    private final int maxNameLength;
    private int offset;
    private int line = 1;
    private int column = 1;
    private Token peeked;

    /**
     * Creates a lexer.
     *
     * @param text          the text
     * @param file          the file name for positions
     * @param maxNameLength the longest name, label or number accepted
     */
    SceneLexer(String text, String file, int maxNameLength) {
        this.text = text;
        this.file = file;
        this.maxNameLength = maxNameLength;
        if (!text.isEmpty() && text.charAt(0) == '\uFEFF') {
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

    private void skipBlanks() {
        int n = text.length();
        while (offset < n) {
            char c = text.charAt(offset);
            if (c == ' ' || c == '\t' || c == '\f') {
                offset++;
                column++;
            } else if (c == '\n') {
                offset++;
                line++;
                column = 1;
            } else if (c == '\r') {
                offset++;
                if (offset < n && text.charAt(offset) == '\n') {
                    offset++;
                }
                line++;
                column = 1;
            } else if (c == '/' && offset + 1 < n && text.charAt(offset + 1) == '/') {
                int end = offset + 2;
                while (end < n && text.charAt(end) != '\n' && text.charAt(end) != '\r') {
                    end++;
                }
                column += end - offset;
                offset = end;
            } else {
                return;
            }
        }
    }

    private Token lex() {
        skipBlanks();
        Position start = new Position(file, line, column);
        int n = text.length();
        if (offset >= n) {
            return new Token(Kind.EOF, "", start);
        }
        char c = text.charAt(offset);
        char d = offset + 1 < n ? text.charAt(offset + 1) : '\0';
        switch (c) {
            case '{':
                return simple(Kind.LBRACE, 1, start);
            case '}':
                return simple(Kind.RBRACE, 1, start);
            case '(':
                return simple(Kind.LPAREN, 1, start);
            case ')':
                return simple(Kind.RPAREN, 1, start);
            case ',':
                return simple(Kind.COMMA, 1, start);
            case ';':
                return simple(Kind.SEMICOLON, 1, start);
            case '=':
                return simple(Kind.EQUALS, 1, start);
            case '[':
                return d == '[' ? simple(Kind.LBRACKET2, 2, start) : simple(Kind.LBRACKET, 1, start);
            case ']':
                return d == ']' ? simple(Kind.RBRACKET2, 2, start) : simple(Kind.RBRACKET, 1, start);
            case '>':
                if (d == '>') {
                    return simple(Kind.ARROW, 2, start);
                }
                throw error(line, column, "unexpected character '>' (expected '>>')");
            case '@':
                return label(start);
            default:
                break;
        }
        if (Syntax.isNameStart(c)) {
            int end = offset + 1;
            while (end < n && Syntax.isWordChar(text.charAt(end))) {
                end++;
                if (end - offset > maxNameLength) {
                    throw error(line, column, "name too long (more than " + maxNameLength + " characters)");
                }
            }
            return word(Kind.NAME, end, start);
        }
        if (Syntax.isDigit(c) || c == '-' || c == '.') {
            return number(start);
        }
        throw error(line, column, "unexpected character " + Syntax.describeChar(text, offset));
    }

    private Token simple(Kind kind, int length, Position start) {
        String s = text.substring(offset, offset + length);
        offset += length;
        column += length;
        return new Token(kind, s, start);
    }

    private Token word(Kind kind, int end, Position start) {
        String s = text.substring(offset, end);
        column += end - offset;
        offset = end;
        return new Token(kind, s, start);
    }

    private Token label(Position start) {
        int n = text.length();
        int end = offset + 1;
        while (end < n && Syntax.isWordChar(text.charAt(end))) {
            end++;
            if (end - offset - 1 > maxNameLength) {
                throw error(line, column, "label too long (more than " + maxNameLength + " characters)");
            }
        }
        if (end == offset + 1) {
            throw error(line, column, "expected a label after '@', found " + Syntax.describeChar(text, end));
        }
        return word(Kind.LABEL, end, start);
    }

    /**
     * Reads a number, taking in any letters, digits, dots and underscores glued to it (and a sign
     * right after an exponent letter) so that {@code 1.2.3} or {@code 4abc} is one bad number.
     */
    private Token number(Position start) {
        int n = text.length();
        int end = offset;
        if (text.charAt(end) == '-') {
            end++;
        }
        while (end < n) {
            char c = text.charAt(end);
            boolean sign = (c == '+' || c == '-') && end > offset
                    && (text.charAt(end - 1) == 'e' || text.charAt(end - 1) == 'E');
            if (!Syntax.isWordChar(c) && !sign) {
                break;
            }
            end++;
            if (end - offset > maxNameLength) {
                throw error(line, column, "number too long (more than " + maxNameLength + " characters)");
            }
        }
        String s = text.substring(offset, end);
        if (Double.isNaN(Syntax.parseNumber(s))) {
            throw error(line, column, "bad number " + Syntax.quote(s));
        }
        return word(Kind.NUMBER, end, start);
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
}
