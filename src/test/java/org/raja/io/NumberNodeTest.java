package org.raja.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

class NumberNodeTest {

    @Test
    void keepsValueTextAndPosition() {
        Position p = new Position("f", 2, 3);
        NumberNode n = new NumberNode("-.5", p);
        assertEquals(-0.5, n.value());
        assertEquals("-.5", n.text());
        assertEquals(p, n.position());
        assertEquals("-.5", n.toString());
    }

    @Test
    void equalityIgnoresPositionButNotText() {
        NumberNode a = new NumberNode("1.0", new Position("f", 1, 1));
        NumberNode b = new NumberNode("1.0", new Position("g", 9, 9));
        assertEquals(a, b);
        assertEquals(a.hashCode(), b.hashCode());
        assertNotEquals(a, new NumberNode("1", Position.NONE));
        assertNotEquals(new NumberNode("0", null), new NumberNode("-0", null));
    }

    @Test
    void factoriesWriteCanonicalText() {
        assertEquals("1.0", NumberNode.of(1.0).text());
        assertEquals("1.0E-9", NumberNode.of(1e-9).text());
        assertEquals("-0.0", NumberNode.of(-0.0).text());
        assertEquals("30", NumberNode.of(30L).text());
        assertEquals(30.0, NumberNode.of(30L).value());
        assertEquals("-9223372036854775808", NumberNode.of(Long.MIN_VALUE).text());
        assertEquals(Position.NONE, NumberNode.of(2.0).position());
        assertThrows(IllegalArgumentException.class, () -> NumberNode.of(Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> NumberNode.of(Double.POSITIVE_INFINITY));
    }

    @Test
    void tellsIntegerLiterals() {
        assertTrue(new NumberNode("30", null).isIntegerLiteral());
        assertTrue(new NumberNode("-007", null).isIntegerLiteral());
        assertFalse(new NumberNode("30.", null).isIntegerLiteral());
        assertFalse(new NumberNode("3e1", null).isIntegerLiteral());
        assertFalse(new NumberNode("-.5", null).isIntegerLiteral());
    }

    @ParameterizedTest
    @ValueSource(strings = {"", "-", ".", "+1", "1e", "1e999", "NaN", "Infinity", "0x1", "1f", " 1", "1 ", "1.2.3"})
    void rejectsTextsThatAreNotNumbersOfTheNotation(String text) {
        assertThrows(IllegalArgumentException.class, () -> new NumberNode(text, null));
    }

    @Test
    void rejectsAValueThatDoesNotMatchTheText() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> new NumberNode(2.0, "1", Position.NONE));
        assertEquals("number text '1' does not denote 2.0", e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> new NumberNode(0.0, "-0", Position.NONE));
        assertThrows(NullPointerException.class, () -> new NumberNode(1.0, null, Position.NONE));
        assertEquals(0.1, new NumberNode(0.1, "0.1", null).value());
    }
}
