package org.raja.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

class SyntaxTest {

    @ParameterizedTest
    @ValueSource(strings = {"1", "-1", ".5", "5.", "-.5", "-5.", "1e9", "1E-9", "2.5e+12", "0.33333333333333337", "007"})
    void acceptsNumbers(String text) {
        assertTrue(Syntax.isNumberText(text));
        assertFalse(Double.isNaN(Syntax.parseNumber(text)));
    }

    @ParameterizedTest
    @ValueSource(strings = {"", "-", ".", "-.", "+1", "1e", "e1", "1e+", "1.2.3", "--1", "1-", "NaN", "Infinity", "1_0", "1 "})
    void rejectsNonNumbers(String text) {
        assertFalse(Syntax.isNumberText(text));
        assertTrue(Double.isNaN(Syntax.parseNumber(text)));
    }

    @Test
    void rejectsOverflowButNotUnderflow() {
        assertTrue(Double.isNaN(Syntax.parseNumber("1e999")));
        assertTrue(Double.isNaN(Syntax.parseNumber("-1e309")));
        assertEquals(0.0, Syntax.parseNumber("1e-999"));
    }

    @Test
    void checksNames() {
        assertTrue(Syntax.isClassName("raja.shape.Sphere"));
        assertTrue(Syntax.isClassName("Sphere"));
        assertFalse(Syntax.isClassName("raja..Sphere"));
        assertFalse(Syntax.isClassName("raja.1x"));
        assertTrue(Syntax.isFieldName("_a1"));
        assertFalse(Syntax.isFieldName("a.b"));
        assertTrue(Syntax.isLabel("raja.RGB_edb2fb1e"));
        assertTrue(Syntax.isLabel("1"));
        assertFalse(Syntax.isLabel("a-b"));
        assertFalse(Syntax.isLabel(""));
    }

    @Test
    void describesCharacters() {
        assertEquals("'x'", Syntax.describeChar("x", 0));
        assertEquals("end of file", Syntax.describeChar("x", 1));
        assertEquals("end of line", Syntax.describeChar("\r\n", 0));
        assertEquals("whitespace", Syntax.describeChar("\t", 0));
        assertEquals("U+00E9 '\u00E9'", Syntax.describeChar("\u00E9", 0));
        assertEquals("U+007F", Syntax.describeChar("\u007F", 0));
        assertEquals("U+200B", Syntax.describeChar("\u200B", 0));
        assertEquals("U+1F600 '\uD83D\uDE00'", Syntax.describeChar("\uD83D\uDE00", 0));
        assertEquals("U+DE00", Syntax.describeChar("\uDE00", 0));
    }

    @Test
    void quotesAndCuts() {
        assertEquals("'abc'", Syntax.quote("abc"));
        assertEquals("'" + "a".repeat(40) + "...'", Syntax.quote("a".repeat(41)));
    }
}
