package org.raja.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

class FieldTest {

    @Test
    void holdsNamePositionAndValue() {
        Field f = new Field("radius", new Position("f", 5, 3), NumberNode.of(1.5));
        assertEquals("radius", f.name());
        assertEquals(new Position("f", 5, 3), f.position());
        assertEquals(NumberNode.of(1.5), f.value());
        assertEquals("radius = 1.5", f.toString());
        assertEquals(Position.NONE, new Field("r", NumberNode.of(1L)).position());
    }

    @Test
    void equalityIgnoresPositions() {
        Field a = new Field("c", new Position("f", 1, 1), TestSupport.parse("P { 1 ; 2 }"));
        Field b = new Field("c", TestSupport.parse("P{1;2}"));
        assertEquals(a, b);
        assertEquals(a.hashCode(), b.hashCode());
        assertNotEquals(a, new Field("d", a.value()));
        assertNotEquals(a, new Field("c", TestSupport.parse("P { 1 ; 3 }")));
    }

    @ParameterizedTest
    @ValueSource(strings = {"", "a.b", "1a", "a-b", "a b", "\u00E9"})
    void rejectsBadNames(String name) {
        assertThrows(IllegalArgumentException.class, () -> new Field(name, NumberNode.of(1L)));
    }

    @Test
    void rejectsNulls() {
        assertThrows(NullPointerException.class, () -> new Field(null, NumberNode.of(1L)));
        assertThrows(NullPointerException.class, () -> new Field("a", null));
    }
}
