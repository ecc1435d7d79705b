package org.raja.io;

import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;

/**
 * An object: a class name, an optional label and a body, written {@code ClassName (@label) { body
 * }}.
 *
 * <p>The body is either named fields in any order ({@code raja.shape.Sphere { center = ...
 * radius = 1.2 }}) or positional numbers separated by {@code ;} ({@code raja.Point3D { 1 ; 2 ; 3
 * }}, {@code raja.shape.IsotropicVolume { 1.5 }}), never both; an empty body {@code { }} has
 * neither. The class name is a dotted name ({@code raja.shape.Sphere}) or a short one ({@code
 * Sphere}); the syntax layer does not interpret it.
 *
 * <p>Equality compares class name, label, the numbers in order and the fields as a map (their
 * order does not matter), deeply and without recursion; positions are ignored.
 *
 * @param className     the class name: segments (a letter or {@code _}, then letters, digits and
 *                      {@code _}) separated by single dots
 * @param label         the label defined by {@code (@label)}, without the {@code @}, or {@code null}
 * @param fields        the named fields by name, in source order (an unmodifiable copy); when a
 *                      field was repeated in the source only its last value is kept, at the place
 *                      of its last occurrence
 * @param numbers       the positional numbers in order (an unmodifiable copy)
 * @param position      where the class name starts
 * @param labelPosition where the {@code @} of the label is, or {@code null} when there is no label
 * @param bodyPosition  where the <code>&#123;</code> opening the body is
 */
public record ObjectNode(String className, String label, Map<String, Field> fields,
        List<NumberNode> numbers, Position position, Position labelPosition, Position bodyPosition)
        implements SceneNode {

    /**
     * Checks and copies the components; {@code null} positions become {@link Position#NONE} (the
     * label position stays {@code null} when there is no label).
     *
     * @param className     the class name
     * @param label         the label without its {@code @}, or {@code null}
     * @param fields        the named fields by name
     * @param numbers       the positional numbers
     * @param position      where the class name starts
     * @param labelPosition where the {@code @} of the label is, or {@code null}
     * @param bodyPosition  where the opening brace is
     * @throws NullPointerException     if the class name, the maps or lists, or an element of
     *                                  them is {@code null}
     * @throws IllegalArgumentException if the class name or label is malformed, a map key differs
     *                                  from its field's name, or there are both fields and numbers
     */
    public ObjectNode {
        Objects.requireNonNull(className, "className");
        if (!Syntax.isClassName(className)) {
            throw new IllegalArgumentException("bad class name " + Syntax.quote(className));
        }
        if (label != null && !Syntax.isLabel(label)) {
            throw new IllegalArgumentException("bad label " + Syntax.quote(label));
        }
        Map<String, Field> copy = new LinkedHashMap<>();
        for (Map.Entry<String, Field> e : fields.entrySet()) {
            Field f = Objects.requireNonNull(e.getValue(), "field");
            if (!f.name().equals(e.getKey())) {
                throw new IllegalArgumentException("field " + Syntax.quote(f.name())
                        + " stored under the name " + Syntax.quote(String.valueOf(e.getKey())));
            }
            copy.put(e.getKey(), f);
        }
        fields = copy.isEmpty() ? Collections.emptyMap() : Collections.unmodifiableMap(copy);
        numbers = List.copyOf(numbers);
        if (!fields.isEmpty() && !numbers.isEmpty()) {
            throw new IllegalArgumentException("object " + className
                    + " has both named fields and positional numbers");
        }
        position = position == null ? Position.NONE : position;
        labelPosition = label == null ? null : labelPosition == null ? Position.NONE : labelPosition;
        bodyPosition = bodyPosition == null ? Position.NONE : bodyPosition;
    }

    /**
     * Creates an object with no positions.
     *
     * @param className the class name
     * @param label     the label, or {@code null}
     * @param fields    the named fields by name
     * @param numbers   the positional numbers
     */
    public ObjectNode(String className, String label, Map<String, Field> fields, List<NumberNode> numbers) {
        this(className, label, fields, numbers, Position.NONE, null, Position.NONE);
    }

    /**
     * Creates an object with named fields and no positions.
     *
     * @param className the class name
     * @param label     the label, or {@code null}
     * @param values    the field values by field name, in the order to keep
     * @return the object
     */
    public static ObjectNode withFields(String className, String label, Map<String, ? extends SceneNode> values) {
        Map<String, Field> fields = new LinkedHashMap<>();
        for (Map.Entry<String, ? extends SceneNode> e : values.entrySet()) {
            fields.put(e.getKey(), new Field(e.getKey(), e.getValue()));
        }
        return new ObjectNode(className, label, fields, List.of());
    }

    /**
     * Creates an object with positional numbers and no positions, each number written as by
     * {@link NumberNode#of(double)}.
     *
     * @param className the class name
     * @param label     the label, or {@code null}
     * @param values    the numbers, finite
     * @return the object
     */
    public static ObjectNode withNumbers(String className, String label, double... values) {
        List<NumberNode> numbers = new ArrayList<>(values.length);
        for (double v : values) {
            numbers.add(NumberNode.of(v));
        }
        return new ObjectNode(className, label, Map.of(), numbers);
    }

    /**
     * Returns a field by name.
     *
     * @param name the field name
     * @return the field, or {@code null} if the object has no field of that name
     */
    public Field field(String name) {
        return fields.get(name);
    }

    /**
     * Returns the value of a field.
     *
     * @param name the field name
     * @return the value, or {@code null} if the object has no field of that name
     */
    public SceneNode value(String name) {
        Field f = fields.get(name);
        return f == null ? null : f.value();
    }

    /**
     * Tells whether the body holds positional numbers.
     *
     * @return {@code true} if there is at least one positional number
     */
    public boolean isPositional() {
        return !numbers.isEmpty();
    }

    /**
     * Returns where the class name starts; the same as {@link #position()}.
     *
     * @return the position of the class name
     */
    public Position namePosition() {
        return position;
    }

    /**
     * Compares deeply, ignoring positions (see the class comment).
     *
     * @param o the other object
     * @return {@code true} if {@code o} is an equal object
     */
    @Override
    public boolean equals(Object o) {
        return o instanceof ObjectNode n && NodeEquality.equal(this, n);
    }

    /**
     * Hashes class name, label, field names and numbers (not the field values' insides).
     *
     * @return the hash code
     */
    @Override
    public int hashCode() {
        return NodeEquality.hash(this);
    }

    /**
     * Returns the object in the notation.
     *
     * @return the text {@link SceneNodeWriter#write(SceneNode)} gives, without the final line break
     */
    @Override
    public String toString() {
        return SceneNodeWriter.writeInline(this);
    }
}
