package org.raja.fuzz;

import java.util.ArrayList;
import java.util.List;

/**
 * A rough, forgiving tokenizer of scene texts for the mutation operators: it finds names, labels,
 * numbers and punctuation (skipping comments) in any text, well-formed or not, and never fails.
 * It is deliberately independent of {@code org.raja.io}, so that a bug there cannot hide itself.
 */
final class SceneText {

    enum Kind { NAME, LABEL, NUMBER, PUNCT }

    /** A token: its kind and its span [start, end) in the text. */
    record Token(Kind kind, int start, int end) {
        String in(String text) {
            return text.substring(start, end);
        }
    }

    private SceneText() {
    }

    static boolean isNameStart(char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    }

    static boolean isWordChar(char c) {
        return isNameStart(c) || (c >= '0' && c <= '9') || c == '.';
    }

    /** @return the tokens of a text */
    static List<Token> tokens(String s) {
        List<Token> out = new ArrayList<>();
        int n = s.length();
        int i = 0;
        while (i < n) {
            char c = s.charAt(i);
            if (c == '/' && i + 1 < n && s.charAt(i + 1) == '/') {
                while (i < n && s.charAt(i) != '\n' && s.charAt(i) != '\r') {
                    i++;
                }
            } else if (Character.isWhitespace(c)) {
                i++;
            } else if (c == '@') {
                int e = i + 1;
                while (e < n && isWordChar(s.charAt(e))) {
                    e++;
                }
                out.add(new Token(e > i + 1 ? Kind.LABEL : Kind.PUNCT, i, e));
                i = e;
            } else if (isNameStart(c)) {
                int e = i + 1;
                while (e < n && isWordChar(s.charAt(e))) {
                    e++;
                }
                out.add(new Token(Kind.NAME, i, e));
                i = e;
            } else if ((c >= '0' && c <= '9') || c == '-' || c == '.') {
                int e = i + 1;
                while (e < n && (isWordChar(s.charAt(e))
                        || ((s.charAt(e) == '+' || s.charAt(e) == '-') && (s.charAt(e - 1) == 'e' || s.charAt(e - 1) == 'E')))) {
                    e++;
                }
                out.add(new Token(Kind.NUMBER, i, e));
                i = e;
            } else if ((c == '[' || c == ']' || c == '>') && i + 1 < n && s.charAt(i + 1) == c) {
                out.add(new Token(Kind.PUNCT, i, i + 2));
                i += 2;
            } else {
                out.add(new Token(Kind.PUNCT, i, i + 1));
                i++;
            }
        }
        return out;
    }

    /** @return the tokens of a kind */
    static List<Token> ofKind(List<Token> tokens, Kind kind) {
        List<Token> out = new ArrayList<>();
        for (Token t : tokens) {
            if (t.kind() == kind) {
                out.add(t);
            }
        }
        return out;
    }

    /** @return the indexes (in {@code tokens}) of field names: names followed by '=' */
    static List<Integer> fieldNames(String s, List<Token> tokens) {
        List<Integer> out = new ArrayList<>();
        for (int i = 0; i + 1 < tokens.size(); i++) {
            if (tokens.get(i).kind() == Kind.NAME && tokens.get(i + 1).in(s).equals("=")) {
                out.add(i);
            }
        }
        return out;
    }

    /** @return the indexes of label definitions: '(' LABEL ')' (the index of the '(') */
    static List<Integer> labelDefinitions(String s, List<Token> tokens) {
        List<Integer> out = new ArrayList<>();
        for (int i = 0; i + 2 < tokens.size(); i++) {
            if (tokens.get(i).in(s).equals("(") && tokens.get(i + 1).kind() == Kind.LABEL
                    && tokens.get(i + 2).in(s).equals(")")) {
                out.add(i);
            }
        }
        return out;
    }

    /**
     * The end of the value starting at token {@code i}: a number or label, a list or graph up to its
     * matching bracket, or an object {@code Name [(@l)] { ... }} up to its matching brace. When the
     * brackets do not match (a mutated text), the end of the text.
     *
     * @return the end offset (exclusive) of the value, and the index of the token after it
     */
    static int[] valueEnd(String s, List<Token> tokens, int i) {
        if (i >= tokens.size()) {
            return new int[] {s.length(), tokens.size()};
        }
        Token t = tokens.get(i);
        String x = t.in(s);
        if (x.equals("[") || x.equals("[[")) {
            return matching(s, tokens, i);
        }
        if (t.kind() == Kind.NAME) {
            int j = i + 1;
            if (j + 2 < tokens.size() && tokens.get(j).in(s).equals("(")) {
                j += 3;
            }
            if (j < tokens.size() && tokens.get(j).in(s).equals("{")) {
                return matching(s, tokens, j);
            }
        }
        return new int[] {t.end(), i + 1};
    }

    private static int[] matching(String s, List<Token> tokens, int open) {
        int depth = 0;
        for (int j = open; j < tokens.size(); j++) {
            String x = tokens.get(j).in(s);
            switch (x) {
                case "{", "[" -> depth++;
                case "[[" -> depth += 2;
                case "}", "]" -> depth--;
                case "]]" -> depth -= 2;
                default -> {
                }
            }
            if (depth <= 0) {
                return new int[] {tokens.get(j).end(), j + 1};
            }
        }
        return new int[] {s.length(), tokens.size()};
    }

    /** Replaces the span [start, end) of a text. */
    static String replace(String s, int start, int end, String by) {
        return new StringBuilder(s.length() - (end - start) + by.length())
                .append(s, 0, start).append(by).append(s, end, s.length()).toString();
    }

    /** @return a text shortened for a message: its head and tail around "[... N chars ...]" */
    static String shorten(String s, int max) {
        if (s.length() <= max) {
            return s;
        }
        int head = max * 2 / 3;
        int tail = max - head;
        return s.substring(0, head) + "\n[... " + (s.length() - head - tail) + " chars ...]\n"
                + s.substring(s.length() - tail);
    }

    /** @return a text as a Java string literal, control characters escaped, shortened */
    static String literal(String s, int max) {
        String t = shorten(s, max);
        StringBuilder b = new StringBuilder("\"");
        for (int i = 0; i < t.length(); i++) {
            char c = t.charAt(i);
            switch (c) {
                case '"' -> b.append("\\\"");
                case '\\' -> b.append("\\\\");
                case '\n' -> b.append("\\n");
                case '\r' -> b.append("\\r");
                case '\t' -> b.append("\\t");
                default -> {
                    if (c < 0x20 || c >= 0x7f) {
                        b.append(String.format("\\u%04X", (int) c));
                    } else {
                        b.append(c);
                    }
                }
            }
        }
        return b.append('"').toString();
    }
}
