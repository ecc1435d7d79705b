package org.raja.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class PositionTest {

    @Test
    void printsFileLineAndColumn() {
        Position p = new Position("scene.raj", 3, 11);
        assertEquals("scene.raj:3:11", p.toString());
        assertEquals("3:11", p.lineColumn());
        assertTrue(p.isKnown());
    }

    @Test
    void noneIsUnknown() {
        assertFalse(Position.NONE.isKnown());
        assertEquals(0, Position.NONE.line());
        assertEquals(0, Position.NONE.column());
        assertEquals("<none>", Position.NONE.toString());
    }

    @Test
    void comparesAllComponents() {
        assertEquals(new Position("a", 1, 2), new Position("a", 1, 2));
        assertNotEquals(new Position("a", 1, 2), new Position("a", 1, 3));
        assertNotEquals(new Position("a", 1, 2), new Position("b", 1, 2));
    }

    @Test
    void rejectsBadComponents() {
        assertThrows(NullPointerException.class, () -> new Position(null, 1, 1));
        assertThrows(IllegalArgumentException.class, () -> new Position("a", -1, 1));
        assertThrows(IllegalArgumentException.class, () -> new Position("a", 1, -1));
    }
}
