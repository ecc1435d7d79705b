package org.raja.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class GraphNodeTest {

    @Test
    void copiesItsEdges() {
        List<Edge> edges = new ArrayList<>(List.of(new Edge("a", "b")));
        GraphNode g = new GraphNode(edges, new Position("f", 1, 2));
        edges.add(new Edge("c", "d"));
        assertEquals(1, g.edges().size());
        assertThrows(UnsupportedOperationException.class, () -> g.edges().add(new Edge("x", "y")));
        assertEquals(new Position("f", 1, 2), g.position());
        assertEquals(Position.NONE, new GraphNode(List.of()).position());
    }

    @Test
    void equalityComparesEdgesInOrder() {
        GraphNode ab = new GraphNode(List.of(new Edge("a", "b"), new Edge("b", "c")), new Position("f", 1, 1));
        assertEquals(ab, new GraphNode(List.of(new Edge("a", "b"), new Edge("b", "c"))));
        assertEquals(ab.hashCode(), new GraphNode(List.of(new Edge("a", "b"), new Edge("b", "c"))).hashCode());
        assertNotEquals(ab, new GraphNode(List.of(new Edge("b", "c"), new Edge("a", "b"))));
        assertNotEquals(new GraphNode(List.of()), new ListNode(List.of()));
    }

    @Test
    void printsInTheNotation() {
        assertEquals("[[ @a >> @b, @b >> @c ]]",
                new GraphNode(List.of(new Edge("a", "b"), new Edge("b", "c"))).toString());
        assertEquals("[[ ]]", new GraphNode(List.of()).toString());
    }

    @Test
    void rejectsNullEdges() {
        List<Edge> withNull = new ArrayList<>();
        withNull.add(null);
        assertThrows(NullPointerException.class, () -> new GraphNode(withNull));
    }
}
