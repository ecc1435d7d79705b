package org.raja.io;

import java.util.Objects;

/**
 * A named field {@code name = value} of an {@link ObjectNode}.
 *
 * <p>Equality compares the name and the value (deeply), not the positions.
 *
 * @param name     the field name: a letter or {@code _}, then letters, digits and {@code _}
 * @param position where the field name starts
 * @param value    the value
 */
public record Field(String name, Position position, SceneNode value) {

    /**
     * Checks the name and value; a {@code null} position becomes {@link Position#NONE}.
     *
     * @param name     the field name
     * @param position where the field name starts
     * @param value    the value
     * @throws NullPointerException     if {@code name} or {@code value} is {@code null}
     * @throws IllegalArgumentException if the name is not a field name of the notation
     */
    public Field {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(value, "value");
        if (!Syntax.isFieldName(name)) {
            throw new IllegalArgumentException("bad field name " + Syntax.quote(name));
        }
        position = position == null ? Position.NONE : position;
    }

    /**
     * Creates a field with no position.
     *
     * @param name  the field name
     * @param value the value
     */
    public Field(String name, SceneNode value) {
        this(name, Position.NONE, value);
    }

    /**
     * Compares name and value, ignoring positions.
     *
     * @param o the other object
     * @return {@code true} if {@code o} is a field with the same name and an equal value
     */
    @Override
    public boolean equals(Object o) {
        return o instanceof Field f && name.equals(f.name) && NodeEquality.equal(value, f.value);
    }

    /**
     * Hashes the name and a shallow summary of the value.
     *
     * @return the hash code
     */
    @Override
    public int hashCode() {
        return 31 * name.hashCode() + NodeEquality.shallowHash(value);
    }

    /**
     * Returns {@code name = value} in the notation.
     *
     * @return the field as written inside an object body
     */
    @Override
    public String toString() {
        return name + " = " + SceneNodeWriter.writeInline(value);
    }
}
