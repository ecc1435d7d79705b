package org.raja.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.IOException;
import org.junit.jupiter.api.Test;

class SceneExceptionTest {

    @Test
    void formatsFileLineColumnAndMessage() {
        SceneException e = new SceneException("scene.raj", 12, 7, "expected '=' after field name 'radius', found '{'");
        assertEquals("scene.raj:12:7: expected '=' after field name 'radius', found '{'", e.getMessage());
        assertEquals("scene.raj", e.getFile());
        assertEquals(12, e.getLine());
        assertEquals(7, e.getColumn());
        assertEquals("expected '=' after field name 'radius', found '{'", e.getDetail());
        assertEquals(new Position("scene.raj", 12, 7), e.getPosition());
        assertNull(e.getCause());
    }

    @Test
    void takesAPosition() {
        IOException cause = new IOException("x");
        SceneException e = new SceneException(new Position("a.raj", 3, 11), "bad", cause);
        assertEquals("a.raj:3:11: bad", e.getMessage());
        assertSame(cause, e.getCause());
        assertEquals("a.raj:1:2: m", new SceneException(new Position("a.raj", 1, 2), "m").getMessage());
    }

    @Test
    void omitsAnUnknownPosition() {
        SceneException e = new SceneException("a.raj", 0, 0, "cannot read file: no such file");
        assertEquals("a.raj: cannot read file: no such file", e.getMessage());
        assertEquals(Position.NONE.line(), e.getPosition().line());
        assertEquals("a.raj: m", new SceneException(new Position("a.raj", 0, 0), "m").getMessage());
    }

    @Test
    void isAnUncheckedIllegalArgumentException() {
        IllegalArgumentException e = new SceneException("f", 1, 1, "m");
        assertEquals("f:1:1: m", e.getMessage());
        assertThrows(NullPointerException.class, () -> new SceneException(null, 1, 1, "m"));
        assertThrows(NullPointerException.class, () -> new SceneException("f", 1, 1, null));
    }
}
