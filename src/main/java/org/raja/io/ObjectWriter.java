package org.raja.io;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.raja.solid.DirectedGraph;

/** Collects the fields of one object being written, for {@link ObjectType} writers. */
public final class ObjectWriter {
    private final SceneWriter.Context context;
    private final Map<String, SceneNode> fields = new LinkedHashMap<>();
    private final List<Double> numbers = new ArrayList<>();

    ObjectWriter(SceneWriter.Context context) {
        this.context = context;
    }

    /**
     * @param field a field name
     * @param value a finite number
     * @return this writer
     */
    public ObjectWriter number(String field, double value) {
        fields.put(field, NumberNode.of(value));
        return this;
    }

    /**
     * @param field a field name
     * @param value an integer
     * @return this writer
     */
    public ObjectWriter integer(String field, long value) {
        fields.put(field, NumberNode.of(value));
        return this;
    }

    /**
     * @param field a field name
     * @param value an object of a registered type
     * @return this writer
     */
    public ObjectWriter object(String field, Object value) {
        SceneNode n = context.write(value);
        if (!context.isCounting()) {
            fields.put(field, n);
        }
        return this;
    }

    /**
     * @param field a field name
     * @param values objects of registered types
     * @return this writer
     */
    public ObjectWriter list(String field, List<?> values) {
        List<SceneNode> items = new ArrayList<>();
        for (Object v : values) {
            items.add(context.write(v));
        }
        if (!context.isCounting()) {
            fields.put(field, new ListNode(items));
        }
        return this;
    }

    /**
     * @param field a field name
     * @param graph a graph between objects written elsewhere in the file
     * @return this writer
     */
    public ObjectWriter graph(String field, DirectedGraph<?> graph) {
        List<Edge> edges = new ArrayList<>();
        for (DirectedGraph.Edge<?> e : graph.getEdges()) {
            ReferenceNode major = context.reference(e.getMajor());
            ReferenceNode minor = context.reference(e.getMinor());
            if (!context.isCounting()) {
                edges.add(new Edge(major, minor));
            }
        }
        if (!context.isCounting()) {
            fields.put(field, new GraphNode(edges));
        }
        return this;
    }

    /**
     * @param values the positional numbers of the body
     * @return this writer
     */
    public ObjectWriter numbers(double... values) {
        for (double v : values) {
            numbers.add(v);
        }
        return this;
    }

    ObjectNode toNode(String className, String label) {
        if (!numbers.isEmpty()) {
            double[] ns = new double[numbers.size()];
            for (int i = 0; i < ns.length; i++) {
                ns[i] = numbers.get(i);
            }
            return ObjectNode.withNumbers(className, label, ns);
        }
        return ObjectNode.withFields(className, label, fields);
    }
}
