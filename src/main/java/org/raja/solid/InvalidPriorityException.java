package org.raja.solid;

/**
 * Thrown when a {@link DirectedGraph} is built with a self-edge ({@code a >> a}) or with
 * opposite edges ({@code a >> b} and {@code b >> a}). It tells which edge, in the order
 * given, is the first to break the rule, so that a scene reader can point at it.
 */
public class InvalidPriorityException extends IllegalArgumentException {
    private static final long serialVersionUID = 1L;

    private final int edgeIndex;

    /**
     * @param edgeIndex the index of the offending edge in the list given to the graph
     * @param message names the solids
     */
    public InvalidPriorityException(int edgeIndex, String message) {
        super(message);
        this.edgeIndex = edgeIndex;
    }

    /** @return the index of the offending edge in the list given to the graph */
    public int getEdgeIndex() {
        return edgeIndex;
    }
}
