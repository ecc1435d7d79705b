package org.raja.io;

import java.util.Objects;

/**
 * An edge {@code @major >> @minor} of a {@link GraphNode}: in a priority graph, the solid labelled
 * {@code major} takes precedence over the one labelled {@code minor}.
 *
 * <p>Equality compares the two labels, not the positions.
 *
 * @param major the reference before {@code >>}
 * @param minor the reference after {@code >>}
 */
public record Edge(ReferenceNode major, ReferenceNode minor) {

    /**
     * Checks that both references are given.
     *
     * @param major the reference before {@code >>}
     * @param minor the reference after {@code >>}
     * @throws NullPointerException if either reference is {@code null}
     */
    public Edge {
        Objects.requireNonNull(major, "major");
        Objects.requireNonNull(minor, "minor");
    }

    /**
     * Creates an edge between two labels, with no positions.
     *
     * @param major the label before {@code >>}
     * @param minor the label after {@code >>}
     */
    public Edge(String major, String minor) {
        this(new ReferenceNode(major), new ReferenceNode(minor));
    }

    /**
     * Returns where the edge starts.
     *
     * @return the position of the major reference
     */
    public Position position() {
        return major.position();
    }

    /**
     * Returns {@code @major >> @minor}.
     *
     * @return the edge in the notation
     */
    @Override
    public String toString() {
        return major + " >> " + minor;
    }
}
