package org.raja.io;

import java.util.Objects;

/**
 * A reference to a labelled object, written {@code @label} (as {@code @raja.RGB_edb2fb1e}).
 *
 * <p>Equality compares the label, not the position.
 *
 * @param label    the label, without the {@code @}: letters, digits, {@code _} and {@code .}
 * @param position where the {@code @} is
 */
public record ReferenceNode(String label, Position position) implements SceneNode {

    /**
     * Checks the label; a {@code null} position becomes {@link Position#NONE}.
     *
     * @param label    the label, without the {@code @}
     * @param position where the {@code @} is
     * @throws NullPointerException     if {@code label} is {@code null}
     * @throws IllegalArgumentException if the label is empty or has other characters than letters,
     *                                  digits, {@code _} and {@code .}
     */
    public ReferenceNode {
        Objects.requireNonNull(label, "label");
        if (!Syntax.isLabel(label)) {
            throw new IllegalArgumentException("bad label " + Syntax.quote(label));
        }
        position = position == null ? Position.NONE : position;
    }

    /**
     * Creates a reference with no position.
     *
     * @param label the label, without the {@code @}
     */
    public ReferenceNode(String label) {
        this(label, Position.NONE);
    }

    /**
     * Compares the label, ignoring the position.
     *
     * @param o the other object
     * @return {@code true} if {@code o} is a reference to the same label
     */
    @Override
    public boolean equals(Object o) {
        return o instanceof ReferenceNode r && label.equals(r.label);
    }

    /**
     * Hashes the label.
     *
     * @return the hash code
     */
    @Override
    public int hashCode() {
        return 31 * label.hashCode() + 1;
    }

    /**
     * Returns {@code @label}.
     *
     * @return the reference in the notation
     */
    @Override
    public String toString() {
        return "@" + label;
    }
}
