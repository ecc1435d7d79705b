package org.raja.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class ListNodeTest {

    @Test
    void copiesItsItems() {
        List<SceneNode> items = new ArrayList<>(List.of(NumberNode.of(1L)));
        ListNode l = new ListNode(items, new Position("f", 3, 4));
        items.add(NumberNode.of(2L));
        assertEquals(List.of(NumberNode.of(1L)), l.items());
        assertThrows(UnsupportedOperationException.class, () -> l.items().add(NumberNode.of(3L)));
        assertEquals(new Position("f", 3, 4), l.position());
        assertEquals(Position.NONE, new ListNode(List.of(new ReferenceNode("a"))).position());
    }

    @Test
    void equalityIsDeepAndIgnoresPositions() {
        ListNode a = (ListNode) TestSupport.parse("[ A { b = [ 1, @c ] }, 2 ]");
        ListNode b = (ListNode) SceneParser.parse("\n\n[A{b=[1,@c]},2]", "other.raj");
        assertEquals(a, b);
        assertEquals(a.hashCode(), b.hashCode());
        assertNotEquals(a, TestSupport.parse("[ A { b = [ 1, @d ] }, 2 ]"));
        assertNotEquals(a, TestSupport.parse("[ A { b = [ 1, @c ] } ]"));
        assertNotEquals(a, TestSupport.parse("[ 2, A { b = [ 1, @c ] } ]"));
    }

    @Test
    void printsInTheNotation() {
        assertEquals("[\n  1,\n  @a\n]", new ListNode(List.of(NumberNode.of(1L), new ReferenceNode("a"))).toString());
        assertEquals("[ ]", new ListNode(List.of()).toString());
    }

    @Test
    void rejectsNullItems() {
        List<SceneNode> withNull = new ArrayList<>();
        withNull.add(null);
        assertThrows(NullPointerException.class, () -> new ListNode(withNull));
    }
}
