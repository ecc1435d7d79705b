package org.raja.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class SceneLexerTest {

    private static List<String> tokens(String text) {
        SceneLexer lexer = new SceneLexer(text, "l.raj", 1024);
        List<String> out = new ArrayList<>();
        while (lexer.peek() != SceneLexer.Kind.EOF) {
            out.add(lexer.peek() + ":" + lexer.text() + "@" + lexer.position().lineColumn());
            lexer.next();
        }
        return out;
    }

    @Test
    void splitsAllTokenKinds() {
        assertEquals(List.of("NAME:raja.RGB@1:1", "LPAREN:(@1:10", "LABEL:@a.b_1@1:11", "RPAREN:)@1:17",
                "LBRACE:{@1:19", "NUMBER:-.5@1:20", "SEMICOLON:;@1:23", "NUMBER:2e3@1:24", "RBRACE:}@1:27"),
                tokens("raja.RGB (@a.b_1) {-.5;2e3}"));
        assertEquals(List.of("LBRACKET2:[[@1:1", "LABEL:@a@1:3", "ARROW:>>@1:5", "LABEL:@b@1:7", "COMMA:,@1:9",
                "RBRACKET2:]]@1:10", "LBRACKET:[@1:13", "RBRACKET:]@1:14", "EQUALS:=@1:15"),
                tokens("[[@a>>@b,]] []="));
    }

    @Test
    void skipsBlanksAndComments() {
        assertEquals(List.of("NAME:a@2:1", "NAME:b@3:2", "NAME:c@6:1"),
                tokens("// x\r\na // y\r\n\tb\r\r// z\nc// end"));
    }

    @Test
    void peekDoesNotConsume() {
        SceneLexer lexer = new SceneLexer("a b", "l.raj", 10);
        assertEquals(SceneLexer.Kind.NAME, lexer.peek());
        String a = lexer.text();
        assertSame(a, lexer.text());
        lexer.peek();
        assertSame(a, lexer.text());
        lexer.next();
        assertEquals("b", lexer.text());
        lexer.next();
        assertEquals(SceneLexer.Kind.EOF, lexer.peek());
        lexer.next();
        assertEquals(SceneLexer.Kind.EOF, lexer.peek());
        assertEquals(new Position("l.raj", 1, 4), lexer.position());
    }

    @Test
    void splitsADoubleBracket() {
        SceneLexer lexer = new SceneLexer(" ]]]", "l.raj", 10);
        assertEquals(SceneLexer.Kind.RBRACKET2, lexer.peek());
        lexer.splitDoubleBracket();
        assertEquals(new Position("l.raj", 1, 2), lexer.position());
        lexer.next();
        assertEquals(SceneLexer.Kind.RBRACKET2, lexer.peek());
        assertEquals(new Position("l.raj", 1, 3), lexer.position());
        lexer.next();
        assertEquals(SceneLexer.Kind.EOF, lexer.peek());
        SceneLexer other = new SceneLexer("]", "l.raj", 10);
        assertThrows(IllegalStateException.class, other::splitDoubleBracket);
    }

    @Test
    void describesTokens() {
        SceneLexer lexer = new SceneLexer("@lab {", "l.raj", 10);
        lexer.peek();
        assertEquals("'@lab'", lexer.describe());
        assertEquals("lab", lexer.label());
        lexer.next();
        assertEquals("'{'", lexer.describe());
        lexer.next();
        assertEquals("end of file", lexer.describe());
    }

    @Test
    void reportsLexicalErrorsAtTheTokenStart() {
        SceneException e = assertThrows(SceneException.class, () -> tokens("a\n  1.5x"));
        assertEquals("l.raj:2:3: bad number '1.5x'", e.getMessage());
        e = assertThrows(SceneException.class, () -> tokens("a\n\t\u00E9"));
        assertEquals("l.raj:2:2: unexpected character U+00E9 'é'", e.getMessage());
    }

    @Test
    void computesEndPositions() {
        assertEquals(new Position("f", 1, 1), endOf("", "f"));
        assertEquals(new Position("f", 1, 1), endOf("\uFEFF", "f"));
        assertEquals(new Position("f", 3, 3), endOf("a\r\nb\rcd", "f"));
        assertEquals(new Position("f", 2, 1), endOf("abc\n", "f"));
    }

    /** The position of the end of the text: where the lexer puts its end of file. */
    private static Position endOf(String text, String file) {
        SceneLexer lexer = new SceneLexer(text, file, 10);
        while (lexer.peek() != SceneLexer.Kind.EOF) {
            lexer.next();
        }
        return lexer.position();
    }
}
