package org.raja.io;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/** The parser's target that makes the tree of {@link SceneNode}s, for the writer and tools. */
final class TreeBuilder implements ParserTarget<SceneNode> {

    /** An object or list being built. */
    private static final class Frame {
        final List<SceneNode> list;
        final String className;
        final String label;
        final Position at;
        final Position labelAt;
        final Position bodyAt;
        final Map<String, Field> fields;
        final List<NumberNode> numbers;
        String pendingName;
        Position pendingAt;

        Frame(String className, String label, Position at, Position labelAt, Position bodyAt) {
            this.list = null;
            this.className = className;
            this.label = label;
            this.at = at;
            this.labelAt = labelAt;
            this.bodyAt = bodyAt;
            this.fields = new LinkedHashMap<>();
            this.numbers = new ArrayList<>();
        }

        Frame(Position at) {
            this.list = new ArrayList<>();
            this.className = null;
            this.label = null;
            this.at = at;
            this.labelAt = null;
            this.bodyAt = null;
            this.fields = null;
            this.numbers = null;
        }
    }

    private final String file;
    private final Deque<Frame> stack = new ArrayDeque<>();
    private SceneNode result;

    TreeBuilder(String file) {
        this.file = file;
    }

    private Position at(int line, int column) {
        return new Position(file, line, column);
    }

    private void value(SceneNode v) {
        Frame top = stack.peek();
        if (top == null) {
            result = v;
        } else if (top.list != null) {
            top.list.add(v);
        } else if (top.pendingName == null && v instanceof NumberNode n) {
            top.numbers.add(n);
        } else {
            top.fields.remove(top.pendingName); // a field given twice keeps its last value, last in order
            top.fields.put(top.pendingName, new Field(top.pendingName, top.pendingAt, v));
            top.pendingName = null;
        }
    }

    @Override
    public void startObject(String className, int line, int column, String label, int labelLine, int labelColumn,
            int braceLine, int braceColumn) {
        stack.push(new Frame(className, label, at(line, column), label == null ? null : at(labelLine, labelColumn),
                at(braceLine, braceColumn)));
    }

    @Override
    public void field(String name, int line, int column) {
        Frame top = stack.peek();
        top.pendingName = name;
        top.pendingAt = at(line, column);
    }

    @Override
    public void number(double value, SceneLexer token, int line, int column) {
        value(new NumberNode(value, token.text(), at(line, column)));
    }

    @Override
    public void reference(String label, int line, int column) {
        value(new ReferenceNode(label, at(line, column)));
    }

    @Override
    public void endObject() {
        Frame f = stack.pop();
        value(new ObjectNode(f.className, f.label, f.fields, f.numbers, f.at, f.labelAt, f.bodyAt));
    }

    @Override
    public void startList(int line, int column) {
        stack.push(new Frame(at(line, column)));
    }

    @Override
    public void endList() {
        Frame f = stack.pop();
        value(new ListNode(f.list, f.at));
    }

    @Override
    public void graph(GraphNode graph) {
        value(graph);
    }

    @Override
    public SceneNode result() {
        return result;
    }
}
