package org.raja.io;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Supplier;
import org.raja.RGB;
import org.raja.solid.DirectedGraph;

/**
 * The parser's target that binds: each object is made (its type's read function called) at its
 * closing brace, from the values of its fields, with no node or tree in between. An object that
 * cannot be made there (it uses a label defined later, or making it fails) is kept as a node
 * and bound on first use, as a tree is bound, so the values and every message are the tree's;
 * a label defined twice is reported once the file is read, before any binding error.
 */
final class Binder implements ParserTarget<SceneNode> {

    /** Thrown by {@link BodyReader} when an object cannot be made at its brace; carries nothing. */
    private static final RuntimeException DEFER = new RuntimeException("bound on use", null, false, false) {
        private static final long serialVersionUID = 1L;
    };

    /** A value read: a number, a reference, an object, a list or a graph. */
    private static final class Item {
        static final byte NUMBER = 1;
        static final byte REFERENCE = 2;
        static final byte OBJECT = 3;
        static final byte LIST = 4;
        static final byte GRAPH = 5;

        byte kind;
        int line;
        int column;
        double number;
        /** A reference's label, an object's class name (a number's text, once asked for). */
        String text;
        /** A number's text in {@link Binder#texts}, until its object closes. */
        int textAt;
        int textLength;
        /** The value made (an object, a resolved reference, a list of values), or null. */
        Object value;
        /** The node standing for a value not made (an object, a list, a graph), or null. */
        SceneNode node;
        /** An object's '{'. */
        int braceLine;
        int braceColumn;
        /** A list's items. */
        List<Item> items;
        /** The labels defined inside the value: from this index of {@link #defined} to {@link #labelsTo}. */
        int labelsFrom;
        int labelsTo;

        /** Clears every field, for reuse. */
        void reset() {
            kind = 0;
            line = column = textAt = textLength = braceLine = braceColumn = labelsFrom = labelsTo = 0;
            number = 0;
            text = null;
            value = null;
            node = null;
            items = null;
        }
    }

    /** An object or list being read. */
    private static final class Frame {
        Item item;
        String label;
        int labelLine;
        int labelColumn;
        /** Fields in order (names, positions, values), or positional numbers (null names). */
        int count;
        String[] names = new String[8];
        Item[] values = new Item[8];
        int[] nameLines = new int[8];
        int[] nameColumns = new int[8];

        void add(String name, int line, int column, Item v) {
            if (count == names.length) {
                int n = count * 2;
                names = java.util.Arrays.copyOf(names, n);
                values = java.util.Arrays.copyOf(values, n);
                nameLines = java.util.Arrays.copyOf(nameLines, n);
                nameColumns = java.util.Arrays.copyOf(nameColumns, n);
            }
            names[count] = name;
            values[count] = v;
            nameLines[count] = line;
            nameColumns[count] = column;
            count++;
        }

        /** The index of a field, or -1. */
        int indexOf(String name) {
            // Names are interned by the lexer, as are the types' field names: identity first.
            for (int i = 0; i < count; i++) {
                if (name == names[i]) {
                    return i;
                }
            }
            for (int i = 0; i < count; i++) {
                if (name.equals(names[i])) {
                    return i;
                }
            }
            return -1;
        }

        void remove(int i) {
            int tail = count - i - 1;
            System.arraycopy(names, i + 1, names, i, tail);
            System.arraycopy(values, i + 1, values, i, tail);
            System.arraycopy(nameLines, i + 1, nameLines, i, tail);
            System.arraycopy(nameColumns, i + 1, nameColumns, i, tail);
            count--;
        }

        void clear() {
            java.util.Arrays.fill(values, 0, count, null);
            count = 0;
        }
        String pendingName;
        int pendingLine;
        int pendingColumn;
        int pendingLabels;
    }

    private final SceneRegistry registry;
    private final SceneReader.Context context;
    private final String file;
    private final List<Frame> stack = new ArrayList<>();
    private int depth;
    private final Map<String, ObjectType<?>> types = new HashMap<>();
    /** Every label defined so far, in the order of the text (null once dropped). */
    private final List<String> defined = new ArrayList<>();
    /** The texts of the numbers of the open objects, which an object's node would need. */
    private byte[] texts = new byte[1 << 12];
    private int textEnd;
    /** Where each open frame's texts start: closing it frees them. */
    private int[] textMarks = new int[64];
    /** The first label defined twice, or null. */
    private SceneException duplicate;
    private Item result;
    private final BodyReader bodyReader = new BodyReader();
    /** Items of closed objects, for reuse: once an object is made or has its node, its values are dead. */
    private Item[] spare = new Item[64];
    private int spares;

    Binder(SceneRegistry registry, SceneReader.Context context, String file) {
        this.registry = registry;
        this.context = context;
        this.file = file;
    }

    private Item newItem() {
        if (spares == 0) {
            return new Item();
        }
        Item it = spare[--spares];
        spare[spares] = null;
        return it;
    }

    /** Returns an item, and those of its lists at any depth, to the spares (without recursion). */
    private void release(Item it) {
        int k = spares;
        spare(it);
        while (k < spares) {
            Item x = spare[k++];
            if (x.kind == Item.LIST) {
                for (Item i : x.items) {
                    spare(i);
                }
            }
            x.reset();
        }
    }

    private void spare(Item it) {
        if (spares == spare.length) {
            spare = java.util.Arrays.copyOf(spare, 2 * spares);
        }
        spare[spares++] = it;
    }

    private Position at(int line, int column) {
        return new Position(file, line, column);
    }

    private Frame push() {
        if (depth == stack.size()) {
            stack.add(new Frame());
        }
        if (depth == textMarks.length) {
            textMarks = java.util.Arrays.copyOf(textMarks, depth * 2);
        }
        textMarks[depth] = textEnd;
        Frame f = stack.get(depth++);
        f.clear();
        f.pendingName = null;
        f.label = null;
        f.item = newItem();
        f.item.labelsFrom = defined.size();
        return f;
    }

    /** Hands a complete value to the open object or list, or makes it the result. */
    private void value(Item v) {
        v.labelsTo = defined.size();
        if (depth == 0) {
            result = v;
            return;
        }
        Frame top = stack.get(depth - 1);
        if (top.item.kind == Item.LIST) {
            top.item.items.add(v);
            return;
        }
        String name = top.pendingName;
        if (name != null) {
            v.labelsFrom = top.pendingLabels;
            int i = top.indexOf(name);
            if (i >= 0) {
                drop(top.values[i]);
                top.remove(i);
            }
            top.pendingName = null;
            top.add(name, top.pendingLine, top.pendingColumn, v);
        } else {
            top.add(null, 0, 0, v);
        }
    }

    /** A field given twice drops its first value: the labels defined in it are no longer defined. */
    private void drop(Item v) {
        for (int i = v.labelsFrom; i < v.labelsTo; i++) {
            String label = defined.get(i);
            if (label != null) {
                context.forget(label);
                defined.set(i, null);
            }
        }
    }

    @Override
    public void startObject(String className, int line, int column, String label, int labelLine, int labelColumn,
            int braceLine, int braceColumn) {
        Frame f = push();
        Item it = f.item;
        it.kind = Item.OBJECT;
        it.text = className;
        it.line = line;
        it.column = column;
        it.braceLine = braceLine;
        it.braceColumn = braceColumn;
        f.label = label;
        f.labelLine = labelLine;
        f.labelColumn = labelColumn;
    }

    @Override
    public void field(String name, int line, int column) {
        Frame f = stack.get(depth - 1);
        f.pendingName = name;
        f.pendingLine = line;
        f.pendingColumn = column;
        f.pendingLabels = defined.size();
    }

    @Override
    public void number(double value, SceneLexer token, int line, int column) {
        Item it = newItem();
        it.kind = Item.NUMBER;
        it.number = value;
        int n = token.length();
        if (textEnd + n > texts.length) {
            texts = java.util.Arrays.copyOf(texts, Math.max(texts.length * 2, textEnd + n));
        }
        token.copyText(texts, textEnd);
        it.textAt = textEnd;
        it.textLength = n;
        textEnd += n;
        it.line = line;
        it.column = column;
        it.labelsFrom = defined.size();
        value(it);
    }

    @Override
    public void reference(String label, int line, int column) {
        Item it = newItem();
        it.kind = Item.REFERENCE;
        it.text = label;
        it.line = line;
        it.column = column;
        it.value = context.boundValue(label);
        it.labelsFrom = defined.size();
        value(it);
    }

    @Override
    public void startList(int line, int column) {
        Frame f = push();
        Item it = f.item;
        it.kind = Item.LIST;
        it.line = line;
        it.column = column;
        it.items = new ArrayList<>();
    }

    @Override
    public void endList() {
        Frame f = stack.get(--depth); // its numbers' texts stay: the enclosing object may need them
        Item it = f.item;
        List<Object> values = new ArrayList<>(it.items.size());
        for (Item i : it.items) {
            if (i.value == null || i.kind == Item.NUMBER || i.kind == Item.LIST) {
                values = null;
                break;
            }
            values.add(i.value);
        }
        it.value = values;
        value(it);
    }

    @Override
    public void graph(GraphNode graph) {
        Item it = newItem();
        it.kind = Item.GRAPH;
        it.node = graph;
        it.line = graph.position().line();
        it.column = graph.position().column();
        it.labelsFrom = defined.size();
        value(it);
    }

    @Override
    public void endObject() {
        Frame f = stack.get(--depth);
        try {
            close(f);
            for (int i = 0; i < f.count; i++) {
                release(f.values[i]);
            }
        } finally {
            textEnd = textMarks[depth];
        }
    }

    private void close(Frame f) {
        Item it = f.item;
        String label = f.label;
        Position first = label == null ? null : context.definedAt(label);
        if (first != null) {
            if (duplicate == null) {
                duplicate = new SceneException(at(f.labelLine, f.labelColumn), "duplicate label @" + label
                        + " (first defined at " + first.lineColumn() + ")");
            }
            it.node = node(f);
        } else {
            Object v = tryBind(f);
            if (v != null) {
                it.value = v;
                if (label != null) {
                    context.defineBound(label, v, at(f.labelLine, f.labelColumn));
                }
            } else {
                ObjectNode n = node(f);
                it.node = n;
                if (label != null) {
                    context.defineNode(label, n);
                }
            }
            if (label != null) {
                defined.add(label);
            }
        }
        value(it);
    }

    /** Makes an object at its brace, or returns null when it must wait (or fails: its node reports it). */
    private Object tryBind(Frame f) {
        ObjectType<?> type = types.get(f.item.text);
        if (type == null) {
            try {
                type = registry.find(f.item.text);
            } catch (IllegalArgumentException e) {
                return null;
            }
            if (type == null) {
                return null;
            }
            types.put(f.item.text, type);
        }
        if (type.getPositional() > 0) {
            if (f.count != type.getPositional() || f.names[0] != null) {
                return null;
            }
        } else {
            List<String> known = type.getFields();
            for (int i = 0; i < f.count; i++) {
                String n = f.names[i];
                if (n == null || !isField(known, n)) {
                    return null;
                }
            }
        }
        try {
            return type.read(bodyReader.of(f, type));
        } catch (RuntimeException e) {
            return null;
        }
    }

    /** Whether {@code name} is one of {@code known}: by identity first (both are interned). */
    private static boolean isField(List<String> known, String name) {
        for (int i = 0, n = known.size(); i < n; i++) {
            if (known.get(i) == name) {
                return true;
            }
        }
        return known.contains(name);
    }

    /** The node standing for an object not made at its brace; its parts made are stubs of their values. */
    private ObjectNode node(Frame f) {
        Map<String, Field> fields = new LinkedHashMap<>();
        List<NumberNode> numbers = new ArrayList<>();
        for (int i = 0; i < f.count; i++) {
            String name = f.names[i];
            SceneNode v = node(f.values[i]);
            if (name == null) {
                numbers.add((NumberNode) v);
            } else {
                fields.put(name, new Field(name, at(f.nameLines[i], f.nameColumns[i]), v));
            }
        }
        Item it = f.item;
        return new ObjectNode(it.text, f.label, fields, numbers, at(it.line, it.column),
                f.label == null ? null : at(f.labelLine, f.labelColumn), at(it.braceLine, it.braceColumn));
    }

    private SceneNode node(Item it) {
        Position p = at(it.line, it.column);
        switch (it.kind) {
            case Item.NUMBER:
                if (it.text == null) {
                    it.text = new String(texts, it.textAt, it.textLength, java.nio.charset.StandardCharsets.ISO_8859_1);
                }
                return new NumberNode(it.number, it.text, p);
            case Item.REFERENCE:
                return new ReferenceNode(it.text, p);
            case Item.OBJECT:
                if (it.node == null) {
                    it.node = context.stub(it.text, p, at(it.braceLine, it.braceColumn), it.value);
                }
                return it.node;
            case Item.LIST:
                if (it.node == null) {
                    List<SceneNode> items = new ArrayList<>(it.items.size());
                    for (Item i : it.items) {
                        items.add(node(i));
                    }
                    it.node = new ListNode(items, p);
                }
                return it.node;
            default:
                return it.node;
        }
    }

    /** @return the top-level value as a node (a stub of its value when it is made), for the final binding */
    @Override
    public SceneNode result() {
        if (duplicate != null) {
            throw duplicate;
        }
        return node(result);
    }

    /**
     * The {@link ObjectReader} of an object at its closing brace: it answers from the values
     * read, and any question without a plain answer (a part not made yet, a value of another
     * kind, a number out of range, a failing constructor) defers the object to its node.
     */
    private final class BodyReader implements ObjectReader {
        private Frame frame;
        private ObjectType<?> type;

        /** Points this reader at a closed object (one reader serves every object, in turn). */
        BodyReader of(Frame frame, ObjectType<?> type) {
            this.frame = frame;
            this.type = type;
            return this;
        }

        private Item item(String field) {
            int i = frame.indexOf(field);
            return i < 0 ? null : frame.values[i];
        }

        private Item required(String field, byte kind) {
            Item it = item(field);
            if (it == null || it.kind != kind && !(kind == Item.OBJECT && it.kind == Item.REFERENCE)) {
                throw DEFER;
            }
            return it;
        }

        private static double inRange(double v) {
            if (!(Math.abs(v) <= MAX_MAGNITUDE)) {
                throw DEFER;
            }
            return v;
        }

        private static <U> U instance(Object o, Class<U> expected) {
            if (!expected.isInstance(o)) {
                throw DEFER;
            }
            return expected.cast(o);
        }

        @Override
        public String label() {
            return frame.label;
        }

        @Override
        public Position position() {
            return at(frame.item.line, frame.item.column);
        }

        @Override
        public boolean has(String field) {
            return item(field) != null;
        }

        @Override
        public Position position(String field) {
            Item it = item(field);
            return it == null ? position() : at(it.line, it.column);
        }

        @Override
        public double number(String field) {
            return inRange(required(field, Item.NUMBER).number);
        }

        @Override
        public int integer(String field) {
            double d = required(field, Item.NUMBER).number;
            if (!(Math.abs(d) < 2147483648.0)) {
                throw DEFER;
            }
            return (int) d;
        }

        @Override
        public <U> U object(String field, Class<U> expected) {
            return instance(required(field, Item.OBJECT).value, expected);
        }

        @Override
        public RGB colourOrGrey(String field, RGB defaultValue) {
            Item it = item(field);
            if (it == null) {
                return defaultValue;
            }
            if (it.kind == Item.NUMBER) {
                double n = inRange(it.number);
                if (!(n >= 0)) {
                    throw DEFER;
                }
                return RGB.grey(n);
            }
            return object(field, RGB.class);
        }

        @Override
        public <U> List<U> list(String field, Class<U> expected) {
            List<?> values = (List<?>) required(field, Item.LIST).value;
            if (values == null) {
                throw DEFER;
            }
            List<U> out = new ArrayList<>(values.size());
            for (Object o : values) {
                out.add(instance(o, expected));
            }
            return out;
        }

        @Override
        public <U> DirectedGraph<U> graph(String field, Class<U> expected) {
            Item it = item(field);
            if (it == null) {
                return DirectedGraph.empty();
            }
            if (it.kind != Item.GRAPH) {
                throw DEFER;
            }
            List<Edge> written = ((GraphNode) it.node).edges();
            List<DirectedGraph.Edge<U>> edges = new ArrayList<>(written.size());
            for (Edge e : written) {
                edges.add(new DirectedGraph.Edge<>(instance(context.boundValue(e.major().label()), expected),
                        instance(context.boundValue(e.minor().label()), expected)));
            }
            return new DirectedGraph<>(edges, context::name); // a failure defers: the node gives the message
        }

        @Override
        public double[] numbers() {
            if (type.getPositional() == 0) {
                throw DEFER;
            }
            double[] out = new double[frame.count];
            for (int i = 0; i < out.length; i++) {
                out[i] = inRange(frame.values[i].number);
            }
            return out;
        }

        @Override
        public <U> U build(Supplier<U> constructor) {
            return constructor.get(); // a failure defers the object: its node gives the message
        }
    }
}
