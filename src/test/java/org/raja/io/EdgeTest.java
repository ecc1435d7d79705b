package org.raja.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

class EdgeTest {

    @Test
    void holdsTwoReferences() {
        Edge e = new Edge(new ReferenceNode("water", new Position("f", 2, 3)), new ReferenceNode("glass"));
        assertEquals("water", e.major().label());
        assertEquals("glass", e.minor().label());
        assertEquals(new Position("f", 2, 3), e.position());
        assertEquals("@water >> @glass", e.toString());
    }

    @Test
    void equalityIgnoresPositionsButNotDirection() {
        assertEquals(new Edge("a", "b"), new Edge(new ReferenceNode("a", new Position("f", 1, 1)), new ReferenceNode("b")));
        assertEquals(new Edge("a", "b").hashCode(), new Edge("a", "b").hashCode());
        assertNotEquals(new Edge("a", "b"), new Edge("b", "a"));
    }

    @Test
    void rejectsMissingReferences() {
        assertThrows(NullPointerException.class, () -> new Edge(null, new ReferenceNode("b")));
        assertThrows(NullPointerException.class, () -> new Edge(new ReferenceNode("a"), null));
    }
}
