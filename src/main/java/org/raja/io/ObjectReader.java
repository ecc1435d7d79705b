package org.raja.io;

import java.util.List;
import java.util.function.Supplier;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Vector3D;
import org.raja.solid.DirectedGraph;

/**
 * Typed access to the fields of one object of a scene file, for {@link ObjectType} readers.
 * Every failure is a {@link SceneException} at the position of the offending value: a missing
 * required field, a value of the wrong type, a bad integer, an undefined label. The reader
 * gives one implementation to each way of binding: at an object's closing brace, and from a
 * node of a tree (or an object whose binding waits for a label defined later). A reader is
 * valid during the read function's call only: keep the values it gives, not the reader.
 */
public interface ObjectReader {

    /**
     * The largest magnitude of a number in a scene file: squares and products of two such
     * numbers stay finite in double precision. The bound of the library's constructors too:
     * {@link org.raja.Limits#MAX_MAGNITUDE}.
     */
    double MAX_MAGNITUDE = org.raja.Limits.MAX_MAGNITUDE;

    /** @return the label of the object, without {@code @}, or null */
    String label();

    /** @return the position of the object */
    Position position();

    /**
     * @param field a field name
     * @return whether the file gives that field
     */
    boolean has(String field);

    /**
     * @param field a field name
     * @return the position of its value (of the object when absent)
     */
    Position position(String field);

    /**
     * @param field a required number field
     * @return its value
     */
    double number(String field);

    /**
     * @param field an optional number field
     * @param defaultValue its value when absent
     * @return its value
     */
    default double number(String field, double defaultValue) {
        return has(field) ? number(field) : defaultValue;
    }

    /**
     * An integer field: as in the original, a number's integer part.
     *
     * @param field a required integer field
     * @return its value
     */
    int integer(String field);

    /**
     * @param field an optional integer field
     * @param defaultValue its value when absent
     * @return its value
     */
    default int integer(String field, int defaultValue) {
        return has(field) ? integer(field) : defaultValue;
    }

    /**
     * @param <U> the expected type
     * @param field a required object field (an object or a {@code @label})
     * @param expected the expected Java type
     * @return the object
     */
    <U> U object(String field, Class<U> expected);

    /**
     * @param <U> the expected type
     * @param field an optional object field
     * @param expected the expected Java type
     * @param defaultValue its value when absent
     * @return the object
     */
    default <U> U object(String field, Class<U> expected, U defaultValue) {
        return has(field) ? object(field, expected) : defaultValue;
    }

    /**
     * @param field a required point field
     * @return the point
     */
    default Point3D point(String field) {
        return object(field, Point3D.class);
    }

    /**
     * @param field a required vector field
     * @return the vector
     */
    default Vector3D vector(String field) {
        return object(field, Vector3D.class);
    }

    /**
     * A colour field that also takes a plain number n for the grey (n, n, n).
     *
     * @param field an optional colour field
     * @param defaultValue its value when absent
     * @return the colour
     */
    RGB colourOrGrey(String field, RGB defaultValue);

    /**
     * @param <U> the expected element type
     * @param field a required list field
     * @param expected the element type
     * @return the elements
     */
    <U> List<U> list(String field, Class<U> expected);

    /**
     * @param <U> the expected element type
     * @param field an optional list field
     * @param expected the element type
     * @param defaultValue its value when absent
     * @return the elements
     */
    default <U> List<U> list(String field, Class<U> expected, List<U> defaultValue) {
        return has(field) ? list(field, expected) : defaultValue;
    }

    /**
     * A priority graph {@code [[ @a >> @b, ... ]]} between labelled objects.
     *
     * @param <U> the node type
     * @param field an optional graph field (absent: no edges)
     * @param expected the node type
     * @return the graph
     */
    <U> DirectedGraph<U> graph(String field, Class<U> expected);

    /** @return the positional numbers of the body (their count is checked against the type) */
    double[] numbers();

    /**
     * Runs a constructor, turning its {@link IllegalArgumentException} into a
     * {@link SceneException}: a {@link FieldException} at the field named by an
     * {@link org.raja.InvalidArgumentException}'s {@linkplain org.raja.InvalidArgumentException#getArgument()
     * argument} when the object writes that field, else at the object. The message is the
     * exception's, never read for a field name.
     *
     * @param <U> the type made
     * @param constructor makes the object
     * @return the object
     */
    <U> U build(Supplier<U> constructor);
}
