package org.raja.io;

/** Character classes and well-formedness checks of the notation, shared by the lexer and the nodes. */
final class Syntax {

    /** Longest text quoted in a message before it is cut with "...". */
    private static final int QUOTE_LIMIT = 40;

    private Syntax() {
    }

    /** Letter or underscore: may start a class or field name. */
    static boolean isNameStart(int c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    }

    /** ASCII digit. */
    static boolean isDigit(int c) {
        return c >= '0' && c <= '9';
    }

    /** Letter, digit, underscore or dot: may continue a name and makes up labels. */
    static boolean isWordChar(int c) {
        return isNameStart(c) || isDigit(c) || c == '.';
    }

    /** A field name: a letter or underscore, then letters, digits and underscores. */
    static boolean isFieldName(String s) {
        if (s == null || s.isEmpty() || !isNameStart(s.charAt(0))) {
            return false;
        }
        for (int i = 1; i < s.length(); i++) {
            char c = s.charAt(i);
            if (!isNameStart(c) && !isDigit(c)) {
                return false;
            }
        }
        return true;
    }

    /** A class name: one or more field-name-like segments separated by single dots. */
    static boolean isClassName(String s) {
        if (s == null || s.isEmpty()) {
            return false;
        }
        boolean segmentStart = true;
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            if (segmentStart) {
                if (!isNameStart(c)) {
                    return false;
                }
                segmentStart = false;
            } else if (c == '.') {
                segmentStart = true;
            } else if (!isNameStart(c) && !isDigit(c)) {
                return false;
            }
        }
        return !segmentStart;
    }

    /** A label (without its '@'): one or more letters, digits, underscores and dots. */
    static boolean isLabel(String s) {
        if (s == null || s.isEmpty()) {
            return false;
        }
        for (int i = 0; i < s.length(); i++) {
            if (!isWordChar(s.charAt(i))) {
                return false;
            }
        }
        return true;
    }

    /**
     * The number syntax: optional '-', digits, optional '.', digits (at least one digit in all),
     * then optionally 'e' or 'E', an optional sign and at least one digit.
     */
    static boolean isNumberText(String s) {
        if (s == null) {
            return false;
        }
        int n = s.length();
        int i = 0;
        if (i < n && s.charAt(i) == '-') {
            i++;
        }
        int digits = 0;
        while (i < n && isDigit(s.charAt(i))) {
            i++;
            digits++;
        }
        if (i < n && s.charAt(i) == '.') {
            i++;
            while (i < n && isDigit(s.charAt(i))) {
                i++;
                digits++;
            }
        }
        if (digits == 0) {
            return false;
        }
        if (i < n && (s.charAt(i) == 'e' || s.charAt(i) == 'E')) {
            i++;
            if (i < n && (s.charAt(i) == '+' || s.charAt(i) == '-')) {
                i++;
            }
            int exponentDigits = 0;
            while (i < n && isDigit(s.charAt(i))) {
                i++;
                exponentDigits++;
            }
            if (exponentDigits == 0) {
                return false;
            }
        }
        return i == n;
    }

    /**
     * Parses a well-formed number text, or returns NaN if it is not well formed or overflows.
     */
    static double parseNumber(String s) {
        if (!isNumberText(s)) {
            return Double.NaN;
        }
        try {
            double v = Double.parseDouble(s);
            return Double.isInfinite(v) ? Double.NaN : v;
        } catch (NumberFormatException e) {
            return Double.NaN;
        }
    }

    /** Quotes a piece of source text for a message, cutting it if long. */
    static String quote(String s) {
        if (s.length() > QUOTE_LIMIT) {
            return "'" + s.substring(0, QUOTE_LIMIT) + "...'";
        }
        return "'" + s + "'";
    }

    /** Describes the character at an offset of a text (or the end of the file) for a message. */
    static String describeChar(CharSequence text, int offset) {
        if (offset >= text.length()) {
            return "end of file";
        }
        char c = text.charAt(offset);
        if (c == '\n' || c == '\r') {
            return "end of line";
        }
        if (c == ' ' || c == '\t' || c == '\f') {
            return "whitespace";
        }
        int cp = Character.codePointAt(text, offset);
        return describeCodePoint(cp);
    }

    /** Names a code point: printable ASCII quoted, anything else as U+XXXX (with its glyph if any). */
    static String describeCodePoint(int cp) {
        if (cp > 0x20 && cp < 0x7f) {
            return "'" + (char) cp + "'";
        }
        String code = String.format("U+%04X", cp);
        if (cp > 0x7f && Character.isDefined(cp) && !Character.isISOControl(cp)
                && !Character.isWhitespace(cp) && !Character.isSpaceChar(cp)
                && Character.getType(cp) != Character.FORMAT
                && Character.getType(cp) != Character.SURROGATE
                && Character.getType(cp) != Character.PRIVATE_USE) {
            return code + " '" + new String(Character.toChars(cp)) + "'";
        }
        return code;
    }
}
