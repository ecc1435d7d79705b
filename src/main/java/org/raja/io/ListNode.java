package org.raja.io;

import java.util.List;

/**
 * A list, written {@code [ a, b, c ]}; {@code [ ]} is the empty list.
 *
 * <p>In the original notation lists hold objects and labels; the syntax layer accepts any value
 * and leaves the check to the binding layer. A list whose first item is a list must be written
 * with a space, {@code [ [}, since {@code [[} always starts a graph.
 *
 * <p>Equality compares the items in order, not the positions.
 *
 * @param items    the items in source order (an unmodifiable copy)
 * @param position where the {@code [} is
 */
public record ListNode(List<SceneNode> items, Position position) implements SceneNode {

    /**
     * Copies the items; a {@code null} position becomes {@link Position#NONE}.
     *
     * @param items    the items in source order
     * @param position where the {@code [} is
     * @throws NullPointerException if {@code items} or one of them is {@code null}
     */
    public ListNode {
        items = List.copyOf(items);
        position = position == null ? Position.NONE : position;
    }

    /**
     * Creates a list with no position.
     *
     * @param items the items
     */
    public ListNode(List<? extends SceneNode> items) {
        this(List.copyOf(items), Position.NONE);
    }

    /**
     * Compares the items (deeply, without recursion), ignoring positions.
     *
     * @param o the other object
     * @return {@code true} if {@code o} is a list with equal items in the same order
     */
    @Override
    public boolean equals(Object o) {
        return o instanceof ListNode l && NodeEquality.equal(this, l);
    }

    /**
     * Hashes the size and a shallow summary of the items.
     *
     * @return the hash code
     */
    @Override
    public int hashCode() {
        return NodeEquality.hash(this);
    }

    /**
     * Returns the list in the notation.
     *
     * @return the text {@link SceneNodeWriter#write(SceneNode)} gives, without the final line break
     */
    @Override
    public String toString() {
        return SceneNodeWriter.writeInline(this);
    }
}
