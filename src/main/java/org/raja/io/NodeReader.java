package org.raja.io;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Supplier;
import org.raja.InvalidArgumentException;
import org.raja.RGB;
import org.raja.solid.DirectedGraph;
import org.raja.solid.InvalidPriorityException;

/** The {@link ObjectReader} of an object held as a node: a tree's, or one whose binding waited. */
final class NodeReader implements ObjectReader {
    private final ObjectNode node;
    private final ObjectType<?> type;
    private final SceneReader.Context context;

    NodeReader(ObjectNode node, ObjectType<?> type, SceneReader.Context context) {
        this.node = node;
        this.type = type;
        this.context = context;
    }

    @Override
    public String label() {
        return node.label();
    }

    @Override
    public Position position() {
        return node.position();
    }

    @Override
    public boolean has(String field) {
        return node.field(field) != null;
    }

    private SceneNode required(String field) {
        Field f = node.field(field);
        if (f == null) {
            throw new FieldException(node.position(), type.getName() + " is missing required field '" + field + "'",
                    field, type.getName(), null);
        }
        return f.value();
    }

    @Override
    public Position position(String field) {
        Field f = node.field(field);
        return f == null ? node.position() : f.value().position();
    }

    @Override
    public double number(String field) {
        SceneNode v = required(field);
        if (!(v instanceof NumberNode)) {
            throw wrongType(field, "a number", v);
        }
        return checkMagnitude((NumberNode) v, field);
    }

    /** A number in range, or an error naming the field (null: a positional number, named by {@code what}). */
    private double checkMagnitude(NumberNode n, String field) {
        return checkMagnitude(n, field, () -> "field '" + field + "' of " + type.getName());
    }

    private double checkMagnitude(NumberNode n, String field, Supplier<String> what) {
        double v = n.value();
        if (!(Math.abs(v) <= MAX_MAGNITUDE)) {
            String detail = what.get() + ": " + n.text() + " is out of range (numbers in a scene must lie within ±1e100)";
            throw field == null ? new SceneException(n.position(), detail)
                    : new FieldException(n.position(), detail, field, type.getName(), null);
        }
        return v;
    }

    @Override
    public int integer(String field) {
        SceneNode v = required(field);
        if (!(v instanceof NumberNode)) {
            throw wrongType(field, "an integer", v);
        }
        double d = ((NumberNode) v).value();
        if (!(Math.abs(d) < 2147483648.0)) {
            throw new FieldException(position(field), "field '" + field + "' of " + type.getName()
                    + " expects an integer, found " + ((NumberNode) v).text() + ", out of range", field, type.getName(),
                    null);
        }
        return (int) d;
    }

    @Override
    public <U> U object(String field, Class<U> expected) {
        return context.resolve(required(field), expected, () -> "field '" + field + "' of " + type.getName());
    }

    @Override
    public RGB colourOrGrey(String field, RGB defaultValue) {
        if (!has(field)) {
            return defaultValue;
        }
        SceneNode v = required(field);
        if (v instanceof NumberNode) {
            double n = checkMagnitude((NumberNode) v, field);
            if (!(n >= 0)) {
                throw new FieldException(v.position(), "field '" + field + "' of " + type.getName()
                        + " must be a non-negative grey level, found " + ((NumberNode) v).text(), field, type.getName(),
                        null);
            }
            return RGB.grey(n);
        }
        return object(field, RGB.class);
    }

    @Override
    public <U> List<U> list(String field, Class<U> expected) {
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

    @Override
    public <U> DirectedGraph<U> graph(String field, Class<U> expected) {
        if (!has(field)) {
            return DirectedGraph.empty();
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

    @Override
    public double[] numbers() {
        List<NumberNode> ns = node.numbers();
        double[] out = new double[ns.size()];
        for (int i = 0; i < out.length; i++) {
            int index = i + 1;
            out[i] = checkMagnitude(ns.get(i), null, () -> type.getName() + " number " + index);
        }
        return out;
    }

    @Override
    public <U> U build(Supplier<U> constructor) {
        try {
            return constructor.get();
        } catch (SceneException e) {
            throw e;
        } catch (IllegalArgumentException e) {
            // A refused argument that names itself is at the file's field of that name, if written.
            String m = String.valueOf(e.getMessage());
            String f = e instanceof InvalidArgumentException ? ((InvalidArgumentException) e).getArgument() : null;
            if (f != null && type.getFields().contains(f) && has(f)) {
                throw new FieldException(position(f), "invalid " + type.getName() + ": " + m, f, type.getName(), e);
            }
            throw new SceneException(node.position(), "invalid " + type.getName() + ": " + m, e);
        }
    }

    private SceneException wrongType(String field, String expected, SceneNode found) {
        return new FieldException(found.position(), "field '" + field + "' of " + type.getName() + " expects "
                + expected + ", found " + SceneReader.describe(found), field, type.getName(), null);
    }
}
