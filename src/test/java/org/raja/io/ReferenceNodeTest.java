package org.raja.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

class ReferenceNodeTest {

    @Test
    void keepsLabelAndPosition() {
        ReferenceNode r = new ReferenceNode("raja.RGB_edb2fb1e", new Position("f", 4, 5));
        assertEquals("raja.RGB_edb2fb1e", r.label());
        assertEquals(new Position("f", 4, 5), r.position());
        assertEquals("@raja.RGB_edb2fb1e", r.toString());
        assertEquals(Position.NONE, new ReferenceNode("a").position());
    }

    @Test
    void equalityIgnoresPosition() {
        assertEquals(new ReferenceNode("a", new Position("f", 1, 1)), new ReferenceNode("a"));
        assertEquals(new ReferenceNode("a", new Position("f", 1, 1)).hashCode(), new ReferenceNode("a").hashCode());
        assertNotEquals(new ReferenceNode("a"), new ReferenceNode("b"));
        assertNotEquals(new ReferenceNode("a"), new ListNode(java.util.List.of()));
    }

    @ParameterizedTest
    @ValueSource(strings = {"", "a b", "@a", "a-b", "\u00E9"})
    void rejectsBadLabels(String label) {
        assertThrows(IllegalArgumentException.class, () -> new ReferenceNode(label));
    }
}
