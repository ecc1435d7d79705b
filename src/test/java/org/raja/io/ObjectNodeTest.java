package org.raja.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

class ObjectNodeTest {

    @Test
    void copiesFieldsInOrder() {
        Map<String, Field> fields = new LinkedHashMap<>();
        fields.put("z", new Field("z", NumberNode.of(1L)));
        fields.put("a", new Field("a", new ReferenceNode("r")));
        ObjectNode o = new ObjectNode("raja.shape.Sphere", "s", fields, List.of());
        fields.put("m", new Field("m", NumberNode.of(2L)));
        assertEquals(List.of("z", "a"), List.copyOf(o.fields().keySet()));
        assertThrows(UnsupportedOperationException.class, () -> o.fields().remove("z"));
        assertEquals(new ReferenceNode("r"), o.value("a"));
        assertEquals("a", o.field("a").name());
        assertNull(o.value("m"));
        assertFalse(o.isPositional());
    }

    @Test
    void normalisesPositions() {
        ObjectNode plain = new ObjectNode("A", null, Map.of(), List.of());
        assertEquals(Position.NONE, plain.position());
        assertEquals(Position.NONE, plain.bodyPosition());
        assertNull(plain.labelPosition());
        ObjectNode labelled = new ObjectNode("A", "l", Map.of(), List.of(), null, null, null);
        assertEquals(Position.NONE, labelled.labelPosition());
        Position p = new Position("f", 1, 1);
        ObjectNode read = new ObjectNode("A", null, Map.of(), List.of(), p, p, new Position("f", 1, 3));
        assertNull(read.labelPosition());
        assertEquals(p, read.namePosition());
        assertEquals(new Position("f", 1, 3), read.bodyPosition());
    }

    @Test
    void buildsPositionalObjects() {
        ObjectNode rgb = ObjectNode.withNumbers("raja.RGB", "black", 0, 0.5, 1);
        assertTrue(rgb.isPositional());
        assertEquals(List.of("0.0", "0.5", "1.0"), rgb.numbers().stream().map(NumberNode::text).toList());
        assertEquals("black", rgb.label());
        assertEquals("raja.RGB (@black) { 0.0 ; 0.5 ; 1.0 }", rgb.toString());
    }

    @Test
    void equalityIsDeepIgnoresPositionsAndFieldOrder() {
        SceneNode a = TestSupport.parse("A (@l) { x = 1 y = B { z = [ @q ] } }");
        SceneNode b = SceneParser.parse("\n A(@l){y=B{z=[@q]}x=1}", "g.raj");
        assertEquals(a, b);
        assertEquals(a.hashCode(), b.hashCode());
        assertNotEquals(a, TestSupport.parse("A (@m) { x = 1 y = B { z = [ @q ] } }"));
        assertNotEquals(a, TestSupport.parse("A { x = 1 y = B { z = [ @q ] } }"));
        assertNotEquals(a, TestSupport.parse("C (@l) { x = 1 y = B { z = [ @q ] } }"));
        assertNotEquals(a, TestSupport.parse("A (@l) { x = 1 y = B { z = [ @r ] } }"));
        assertNotEquals(a, TestSupport.parse("A (@l) { x = 1 w = B { z = [ @q ] } }"));
        assertNotEquals(a, TestSupport.parse("A (@l) { x = 1 }"));
        assertNotEquals(TestSupport.parse("P { 1 ; 2 }"), TestSupport.parse("P { 2 ; 1 }"));
        assertNotEquals(TestSupport.parse("P { }"), TestSupport.parse("P { 1 }"));
    }

    @ParameterizedTest
    @ValueSource(strings = {"", "raja..X", "raja.", ".X", "3d", "a-b", "a b", "\u00E9"})
    void rejectsBadClassNames(String name) {
        assertThrows(IllegalArgumentException.class, () -> new ObjectNode(name, null, Map.of(), List.of()));
    }

    @Test
    void rejectsInconsistentContent() {
        assertThrows(IllegalArgumentException.class, () -> new ObjectNode("A", "a b", Map.of(), List.of()));
        assertThrows(IllegalArgumentException.class,
                () -> new ObjectNode("A", null, Map.of("x", new Field("y", NumberNode.of(1L))), List.of()));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> new ObjectNode("A", null,
                Map.of("x", new Field("x", NumberNode.of(1L))), List.of(NumberNode.of(2L))));
        assertEquals("object A has both named fields and positional numbers", e.getMessage());
        assertThrows(NullPointerException.class, () -> new ObjectNode(null, null, Map.of(), List.of()));
    }
}
