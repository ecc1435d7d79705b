package org.raja.io;

import java.util.List;

/**
 * A graph of labels, written {@code [[ @a >> @b, @c >> @d ]]}; the Aggregate's priority graph.
 * {@code [[ ]]} is the empty graph.
 *
 * <p>Equality compares the edges in order, not the positions.
 *
 * @param edges    the edges in source order (an unmodifiable copy)
 * @param position where the {@code [[} is
 */
public record GraphNode(List<Edge> edges, Position position) implements SceneNode {

    /**
     * Copies the edges; a {@code null} position becomes {@link Position#NONE}.
     *
     * @param edges    the edges in source order
     * @param position where the {@code [[} is
     * @throws NullPointerException if {@code edges} or one of them is {@code null}
     */
    public GraphNode {
        edges = List.copyOf(edges);
        position = position == null ? Position.NONE : position;
    }

    /**
     * Creates a graph with no position.
     *
     * @param edges the edges
     */
    public GraphNode(List<Edge> edges) {
        this(edges, Position.NONE);
    }

    /**
     * Compares the edges, ignoring positions.
     *
     * @param o the other object
     * @return {@code true} if {@code o} is a graph with the same edges in the same order
     */
    @Override
    public boolean equals(Object o) {
        return o instanceof GraphNode g && edges.equals(g.edges);
    }

    /**
     * Hashes the edges.
     *
     * @return the hash code
     */
    @Override
    public int hashCode() {
        return 31 * edges.hashCode() + 5;
    }

    /**
     * Returns the graph in the notation.
     *
     * @return {@code [[ @a >> @b, ... ]]}
     */
    @Override
    public String toString() {
        return SceneNodeWriter.writeInline(this);
    }
}
