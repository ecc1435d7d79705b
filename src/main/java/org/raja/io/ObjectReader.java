package org.raja.io;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Supplier;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Vector3D;
import org.raja.solid.DirectedGraph;
import org.raja.solid.InvalidPriorityException;

/**
 * Typed access to the fields of one object of a scene file, for {@link ObjectType} readers.
 * Every failure is a {@link SceneException} at the position of the offending value: a
 * missing required field, a value of the wrong type, a bad integer, an undefined label.
 */
public final class ObjectReader {
    private final ObjectNode node;
    private final ObjectType<?> type;
    private final SceneReader.Context context;

    /** The fields of an object read in one pass ({@link OnePassReader}), or null when reading a node. */
    private final OnePassReader.Body body;

    ObjectReader(ObjectNode node, ObjectType<?> type, SceneReader.Context context) {
        this.node = node;
        this.type = type;
        this.context = context;
        this.body = null;
    }

    /**
     * A reader of an object read in one pass: every question without a regular answer throws
     * {@link OnePassReader.Bail}, and the file is then read again the general way.
     */
    ObjectReader(OnePassReader.Body body, ObjectType<?> type) {
        this.node = null;
        this.type = type;
        this.context = null;
        this.body = body;
    }

    /** @return the label of the object, without {@code @}, or null */
    public String label() {
        if (body != null) {
            return body.label;
        }
        return node.label();
    }

    /** @return the position of the object */
    public Position position() {
        if (body != null) {
            return body.position();
        }
        return node.position();
    }

    /**
     * @param field a field name
     * @return whether the file gives that field
     */
    public boolean has(String field) {
        if (body != null) {
            return body.has(field);
        }
        return node.field(field) != null;
    }

    private SceneNode required(String field) {
        Field f = node.field(field);
        if (f == null) {
            throw new SceneException(node.position(), type.getName() + " is missing required field '" + field + "'");
        }
        return f.value();
    }

    /**
     * @param field a field name
     * @return the position of its value (of the object when absent)
     */
    public Position position(String field) {
        if (body != null) {
            return body.position();
        }
        Field f = node.field(field);
        return f == null ? node.position() : f.value().position();
    }

    /**
     * @param field a required number field
     * @return its value
     */
    public double number(String field) {
        if (body != null) {
            return body.number(field);
        }
        return number(field, required(field));
    }

    /**
     * @param field an optional number field
     * @param defaultValue its value when absent
     * @return its value
     */
    public double number(String field, double defaultValue) {
        return has(field) ? number(field) : defaultValue;
    }

    private double number(String field, SceneNode v) {
        if (!(v instanceof NumberNode)) {
            throw wrongType(field, "a number", v);
        }
        return checkMagnitude((NumberNode) v, () -> "field '" + field + "' of " + type.getName());
    }

    /**
     * The largest magnitude of a number in a scene file: squares and products of two
     * such numbers stay finite in double precision. The bound of the library's constructors
     * too: {@link org.raja.Limits#MAX_MAGNITUDE}.
     */
    public static final double MAX_MAGNITUDE = org.raja.Limits.MAX_MAGNITUDE;

    private static double checkMagnitude(NumberNode n, java.util.function.Supplier<String> what) {
        double v = n.value();
        if (!(Math.abs(v) <= MAX_MAGNITUDE)) {
            throw new SceneException(n.position(), what.get() + ": " + n.text() + " is out of range (numbers in a scene "
                    + "must lie within ±1e100)");
        }
        return v;
    }

    /**
     * An integer field: as in the original, a number's integer part.
     *
     * @param field a required integer field
     * @return its value
     */
    public int integer(String field) {
        if (body != null) {
            return body.integer(field);
        }
        SceneNode v = required(field);
        if (!(v instanceof NumberNode)) {
            throw wrongType(field, "an integer", v);
        }
        double d = ((NumberNode) v).value();
        if (!(Math.abs(d) < 2147483648.0)) {
            throw new SceneException(position(field), "field '" + field + "' of " + type.getName()
                    + " expects an integer, found " + ((NumberNode) required(field)).text() + ", out of range");
        }
        return (int) d;
    }

    /**
     * @param field an optional integer field
     * @param defaultValue its value when absent
     * @return its value
     */
    public int integer(String field, int defaultValue) {
        return has(field) ? integer(field) : defaultValue;
    }

    /**
     * @param <U> the expected type
     * @param field a required object field (an object or a {@code @label})
     * @param expected the expected Java type
     * @return the object
     */
    public <U> U object(String field, Class<U> expected) {
        if (body != null) {
            return body.object(field, expected);
        }
        return context.resolve(required(field), expected, () -> "field '" + field + "' of " + type.getName());
    }

    /**
     * @param <U> the expected type
     * @param field an optional object field
     * @param expected the expected Java type
     * @param defaultValue its value when absent
     * @return the object
     */
    public <U> U object(String field, Class<U> expected, U defaultValue) {
        return has(field) ? object(field, expected) : defaultValue;
    }

    /**
     * @param field a required point field
     * @return the point
     */
    public Point3D point(String field) {
        return object(field, Point3D.class);
    }

    /**
     * @param field a required vector field
     * @return the vector
     */
    public Vector3D vector(String field) {
        return object(field, Vector3D.class);
    }

    /**
     * A colour field that also takes a plain number n for the grey (n, n, n).
     *
     * @param field an optional colour field
     * @param defaultValue its value when absent
     * @return the colour
     */
    public RGB colourOrGrey(String field, RGB defaultValue) {
        if (!has(field)) {
            return defaultValue;
        }
        if (body != null && body.kind(field) == OnePassReader.NUMBER) {
            double n = body.number(field);
            if (!(n >= 0)) {
                throw OnePassReader.BAIL;
            }
            return RGB.grey(n);
        }
        if (body != null) {
            return body.object(field, RGB.class);
        }
        SceneNode v = required(field);
        if (v instanceof NumberNode) {
            double n = checkMagnitude((NumberNode) v, () -> "field '" + field + "' of " + type.getName());
            if (!(n >= 0)) {
                throw new SceneException(v.position(), "field '" + field + "' of " + type.getName()
                        + " must be a non-negative grey level, found " + ((NumberNode) v).text());
            }
            return RGB.grey(n);
        }
        return object(field, RGB.class);
    }

    /**
     * @param <U> the expected element type
     * @param field a required list field
     * @param expected the element type
     * @return the elements
     */
    public <U> List<U> list(String field, Class<U> expected) {
        if (body != null) {
            return body.list(field, expected);
        }
        SceneNode v = required(field);
        if (!(v instanceof ListNode)) {
            throw wrongType(field, "a list [ ... ]", v);
        }
        List<U> out = new ArrayList<>();
        int i = 0;
        for (SceneNode item : ((ListNode) v).items()) {
            i++;
            int index = i;
            out.add(context.resolve(item, expected,
                    () -> "element " + index + " of field '" + field + "' of " + type.getName()));
        }
        return out;
    }

    /**
     * @param <U> the expected element type
     * @param field an optional list field
     * @param expected the element type
     * @param defaultValue its value when absent
     * @return the elements
     */
    public <U> List<U> list(String field, Class<U> expected, List<U> defaultValue) {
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
    public <U> DirectedGraph<U> graph(String field, Class<U> expected) {
        if (!has(field)) {
            return DirectedGraph.empty();
        }
        if (body != null) {
            return body.graph(field, expected);
        }
        SceneNode v = required(field);
        if (!(v instanceof GraphNode)) {
            throw wrongType(field, "a priority graph [[ @a >> @b, ... ]]", v);
        }
        List<Edge> written = ((GraphNode) v).edges();
        List<DirectedGraph.Edge<U>> edges = new ArrayList<>(written.size());
        for (Edge e : written) {
            String what = "priority in field '" + field + "' of " + type.getName();
            edges.add(new DirectedGraph.Edge<>(context.resolve(e.major(), expected, what),
                    context.resolve(e.minor(), expected, what)));
        }
        try {
            return new DirectedGraph<>(edges, context::name);
        } catch (InvalidPriorityException ex) {
            // The graph states the rule (no self-edge, no opposite edges); the file says where.
            throw new SceneException(written.get(ex.getEdgeIndex()).position(), ex.getMessage(), ex);
        }
    }

    /**
     * @return the positional numbers of the body (their count is checked against the type)
     */
    public double[] numbers() {
        if (body != null) {
            return body.numbers();
        }
        List<NumberNode> ns = node.numbers();
        double[] out = new double[ns.size()];
        for (int i = 0; i < out.length; i++) {
            int index = i + 1;
            out[i] = checkMagnitude(ns.get(i), () -> type.getName() + " number " + index);
        }
        return out;
    }

    /**
     * Runs a constructor, turning its {@link IllegalArgumentException} into a
     * {@link SceneException} at the position of the field the message names (or of the
     * object).
     *
     * @param <U> the type made
     * @param constructor makes the object
     * @return the object
     */
    public <U> U build(Supplier<U> constructor) {
        if (body != null) {
            return constructor.get(); // any failure: the file is read again, for the message
        }
        try {
            return constructor.get();
        } catch (SceneException e) {
            throw e;
        } catch (IllegalArgumentException e) {
            String m = String.valueOf(e.getMessage());
            Position at = node.position();
            for (String f : type.getFields()) {
                if (m.startsWith(f + " ") && has(f)) {
                    at = position(f);
                    break;
                }
            }
            throw new SceneException(at, "invalid " + type.getName() + ": " + m, e);
        }
    }

    private SceneException wrongType(String field, String expected, SceneNode found) {
        return new SceneException(found.position(), "field '" + field + "' of " + type.getName() + " expects "
                + expected + ", found " + SceneReader.describe(found));
    }
}
