package org.raja.io;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.concurrent.atomic.AtomicReference;
import org.raja.form.ShapeDepth;
import org.raja.scene.Scene;

/**
 * Reads scene files in the Raja object notation into {@link Scene}s, through a
 * {@link SceneRegistry}: every class name resolves through the registry, never by
 * reflection. Errors are {@link SceneException}s whose message reads
 * {@code FILE:LINE:COL: message}. Thread-safe.
 *
 * <pre>{@code
 * Scene scene = SceneReader.standard().read(Path.of("scenes/csg.raj"));
 * }</pre>
 */
public final class SceneReader {
    /** The stack size of the thread that binds a parsed file (deeply nested files recurse). */
    private static final long BINDING_STACK = 512L << 20;
    /** The deepest nesting of objects, through labels, that binding follows: the graph's limit and a margin. */
    static final int MAX_BINDING_NESTING = ShapeDepth.MAX + 64;

    private final SceneRegistry registry;
    private final SceneParser.Options options;

    /**
     * @param registry the names files may use
     * @param options the parser options
     */
    public SceneReader(SceneRegistry registry, SceneParser.Options options) {
        this.registry = Objects.requireNonNull(registry, "registry");
        this.options = Objects.requireNonNull(options, "options");
    }

    /** @param registry the names files may use */
    public SceneReader(SceneRegistry registry) {
        this(registry, SceneParser.Options.DEFAULTS);
    }

    /** @return a reader of the original's classes */
    public static SceneReader standard() {
        return new SceneReader(SceneRegistry.standard());
    }

    /** @return the registry */
    public SceneRegistry getRegistry() {
        return registry;
    }

    /**
     * @param file a scene file
     * @return the scene
     * @throws SceneException on any error in the file (or when it cannot be read)
     */
    public Scene read(Path file) {
        return read(file, Scene.class);
    }

    /**
     * Reads any registered object from a file, in one streaming pass: the text is decoded and
     * parsed in a window of a few tens of kilobytes, and each object is bound as soon as its
     * closing brace is read, so that memory holds the bound values rather than the text or its
     * tree. The result, and any error, are those of {@link #bind(SceneNode, Class) binding} the
     * tree of {@link SceneParser#parse(Path, SceneParser.Options)}: an object whose binding cannot
     * be done yet (it refers to a label defined later, or it has an error) is kept as a node and
     * bound on first use, as in the tree; and a file with an error, a label defined twice or a
     * field holding an object given twice is read again as a tree, for the same message, unless
     * it is too large for that (then a syntax error is the first one in the text).
     *
     * @param <T> the expected type
     * @param file a scene file
     * @param expected the expected Java type of the top-level value
     * @return the object
     * @throws SceneException on any error in the file (or when it cannot be read)
     */
    public <T> T read(Path file, Class<T> expected) {
        Objects.requireNonNull(expected, "expected");
        String name = file.toString();
        return expected.cast(onBindingThread(() -> {
            Object value = onePass ? onePass(file, name, expected) : null;
            return value != null ? value : stream(file, name, expected);
        }, new Position(name, 1, 1)));
    }

    /** Whether {@link #read(Path, Class)} tries {@link OnePassReader} first (false for tests of the general way). */
    private boolean onePass = true;

    /** Returns a reader that reads files the general way only, never by {@link OnePassReader}; for tests. */
    SceneReader generalOnly() {
        SceneReader r = new SceneReader(registry, options);
        r.onePass = false;
        r.neverReread = neverReread;
        return r;
    }

    /**
     * Reads a regular file in one pass over its bytes ({@link OnePassReader}); returns null for a
     * file that is not regular (or that cannot be read), which the general way reads again.
     */
    private <T> T onePass(Path file, String name, Class<T> expected) {
        try (InputStream in = Files.newInputStream(file)) {
            return new OnePassReader(registry, options, name, in).read(expected);
        } catch (OnePassReader.Bail | IOException | java.io.UncheckedIOException | StackOverflowError e) {
            return null;
        }
    }

    /** Files larger than this fraction of the heap are not read again as a tree to report an error. */
    private static final int TREE_BYTES_PER_FILE_BYTE = 32;

    /** When true, an error is always the streaming pass's own (for tests of that pass). */
    private boolean neverReread;

    /**
     * Returns a reader that reports the errors of the streaming pass itself, never reading a file
     * again as a tree; for tests.
     */
    SceneReader streamingErrorsOnly() {
        SceneReader r = new SceneReader(registry, options);
        r.neverReread = true;
        r.onePass = onePass;
        return r;
    }

    /** Whether a file is small enough to be read again as a tree. */
    private boolean treeFits(Path file) {
        if (neverReread) {
            return false;
        }
        try {
            long size = Files.size(file);
            return size <= Runtime.getRuntime().maxMemory() / TREE_BYTES_PER_FILE_BYTE
                    && size <= SceneParser.MAX_TREE_FILE_BYTES;
        } catch (IOException e) {
            return true;
        }
    }

    private <T> Object stream(Path file, String name, Class<T> expected) {
        Streaming streaming = new Streaming(new Context(registry));
        SceneException error;
        try (InputStream in = Files.newInputStream(file)) {
            SceneNode root = SceneParser.parse(in, name, options, streaming);
            if (!streaming.regular()) {
                return readAsTree(file, expected, streaming.duplicate);
            }
            return streaming.context.resolve(root, expected, "the top-level value");
        } catch (IOException | java.io.UncheckedIOException e) {
            return readAsTree(file, expected, null);
        } catch (SceneException e) {
            error = e;
        } catch (StackOverflowError e) {
            error = new SceneException(new Position(name, 1, 1), "scene nested too deeply to bind");
        }
        return readAsTree(file, expected, error);
    }

    /**
     * Reads a file as a tree, then binds it, to report an error as the tree reports it; if the
     * file is too large for its tree, throws {@code error} instead (when there is one).
     */
    private Object readAsTree(Path file, Class<?> expected, SceneException error) {
        if (error != null && !treeFits(file)) {
            throw error;
        }
        SceneNode root = SceneParser.parse(file, options);
        Context c = new Context(registry);
        c.collectLabels(root);
        return c.resolve(root, expected, "the top-level value");
    }

    /**
     * Binds each object as soon as it is complete, replacing it in the tree by a node without
     * fields that stands for its value; an object that cannot be bound yet stays as it is.
     */
    private static final class Streaming implements SceneParser.Completion {
        final Context context;
        /** The first label defined twice, in the order of the text, or null. */
        SceneException duplicate;
        private boolean droppedObject;

        Streaming(Context context) {
            this.context = context;
        }

        boolean regular() {
            return duplicate == null && !droppedObject;
        }

        @Override
        public ObjectNode completed(ObjectNode o) {
            String label = o.label();
            if (label != null) {
                Position first = context.definedAt(label);
                if (first != null) {
                    if (duplicate == null) {
                        duplicate = new SceneException(o.labelPosition(), "duplicate label @" + label
                                + " (first defined at " + first.lineColumn() + ")");
                    }
                    return o;
                }
            }
            Object value = context.tryBind(o);
            if (value == null) {
                if (label != null) {
                    context.labelled.put(label, o);
                }
                return o;
            }
            context.forgetParts(o);
            if (label != null) {
                context.boundLabels.put(label, new BoundLabel(value, o.labelPosition()));
                context.names.putIfAbsent(value, label);
            }
            ObjectNode stub = new ObjectNode(o.className(), null, Map.of(), List.of(), o.position(), null,
                    o.bodyPosition());
            context.bound.put(stub, value);
            return stub;
        }

        @Override
        public void dropped(SceneNode value) {
            if (value instanceof ObjectNode || value instanceof ListNode) {
                droppedObject = true;
            }
        }
    }

    /** A labelled object already bound, and where its label is defined. */
    private record BoundLabel(Object value, Position at) {
    }

    /** Thrown while binding an object ahead of time when a part of it is not bound yet. */
    private static final RuntimeException NOT_YET = new RuntimeException("not bound yet", null, false, false) {
        private static final long serialVersionUID = 1L;
    };

    /**
     * @param text the text of a scene file
     * @param fileName the name errors give
     * @return the scene
     * @throws SceneException on any error in the text
     */
    public Scene read(String text, String fileName) {
        return read(text, fileName, Scene.class);
    }

    /**
     * Reads any registered object (a form, a texture...) from text.
     *
     * @param <T> the expected type
     * @param text the text
     * @param fileName the name errors give
     * @param expected the expected Java type of the top-level value
     * @return the object
     * @throws SceneException on any error in the text
     */
    public <T> T read(String text, String fileName, Class<T> expected) {
        return bind(SceneParser.parse(text, fileName, options), expected);
    }

    /**
     * Binds a parsed tree to objects.
     *
     * @param <T> the expected type
     * @param root the tree
     * @param expected the expected Java type of the top-level value
     * @return the object
     * @throws SceneException on any error
     */
    public <T> T bind(SceneNode root, Class<T> expected) {
        return expected.cast(onBindingThread(() -> {
            Context c = new Context(registry);
            c.collectLabels(root);
            return c.resolve(root, expected, "the top-level value");
        }, root.position()));
    }

    /**
     * Runs a binding on a thread with a stack deep enough for the nesting limit (binding
     * recurses along the nesting of the file); a stack overflow is reported at {@code at}.
     */
    private static Object onBindingThread(java.util.function.Supplier<Object> binding, Position at) {
        AtomicReference<Object> result = new AtomicReference<>();
        AtomicReference<Throwable> failure = new AtomicReference<>();
        Thread t = new Thread(null, () -> {
            try {
                result.set(binding.get());
            } catch (Throwable e) {
                failure.set(e);
            }
        }, "raja-scene-reader", BINDING_STACK);
        t.start();
        try {
            t.join();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while reading a scene", e);
        }
        Throwable f = failure.get();
        if (f instanceof RuntimeException) {
            throw (RuntimeException) f;
        } else if (f instanceof StackOverflowError) {
            throw new SceneException(at, "scene nested too deeply to bind");
        } else if (f instanceof Error) {
            throw (Error) f;
        }
        return result.get();
    }

    static String describe(SceneNode n) {
        if (n instanceof NumberNode) {
            return "the number " + ((NumberNode) n).text();
        } else if (n instanceof ObjectNode) {
            return "an object " + ((ObjectNode) n).className();
        } else if (n instanceof ReferenceNode) {
            return "the label @" + ((ReferenceNode) n).label();
        } else if (n instanceof ListNode) {
            return "a list";
        } else {
            return "a priority graph";
        }
    }

    static String describe(Class<?> c) {
        String n = c.getSimpleName();
        return ("AEIOU".indexOf(n.charAt(0)) >= 0 || n.equals("RGB") ? "an " : "a ") + n;
    }

    /**
     * The state of one binding. Labels are global to the file: a first pass records every
     * labelled object (rejecting duplicates), and a reference binds its object on demand,
     * once, whatever the order in which fields are read.
     */
    static final class Context {
        private final SceneRegistry registry;
        private final Map<String, ObjectNode> labelled = new HashMap<>();
        /** Labelled objects bound while streaming, by label. */
        private final Map<String, BoundLabel> boundLabels = new HashMap<>();
        private final Map<ObjectNode, Object> bound = new IdentityHashMap<>();
        private final Map<ObjectNode, Boolean> binding = new IdentityHashMap<>();
        private final Map<Object, String> names = new IdentityHashMap<>();
        /** While binding ahead of time: resolving anything not bound yet throws {@link #NOT_YET}. */
        private boolean ahead;

        Context(SceneRegistry registry) {
            this.registry = registry;
        }

        void collectLabels(SceneNode root) {
            java.util.ArrayDeque<SceneNode> todo = new java.util.ArrayDeque<>();
            todo.push(root);
            while (!todo.isEmpty()) {
                SceneNode n = todo.pop();
                if (n instanceof ObjectNode) {
                    ObjectNode o = (ObjectNode) n;
                    if (o.label() != null) {
                        ObjectNode first = labelled.putIfAbsent(o.label(), o);
                        if (first != null) {
                            ObjectNode[] pair = before(first, o);
                            throw new SceneException(labelPosition(pair[1]), "duplicate label @" + o.label()
                                    + " (first defined at " + labelPosition(pair[0]).lineColumn() + ")");
                        }
                    }
                    for (Field f : o.fields().values()) {
                        todo.push(f.value());
                    }
                } else if (n instanceof ListNode) {
                    for (SceneNode i : ((ListNode) n).items()) {
                        todo.push(i);
                    }
                }
            }
        }

        private static Position labelPosition(ObjectNode o) {
            return o.labelPosition() != null ? o.labelPosition() : o.position();
        }

        private static ObjectNode[] before(ObjectNode a, ObjectNode b) {
            Position pa = labelPosition(a);
            Position pb = labelPosition(b);
            boolean aFirst = pa.line() < pb.line() || (pa.line() == pb.line() && pa.column() <= pb.column());
            return aFirst ? new ObjectNode[] {a, b} : new ObjectNode[] {b, a};
        }

        /** Where a label is defined, or null if it is not (yet). */
        Position definedAt(String label) {
            BoundLabel b = boundLabels.get(label);
            if (b != null) {
                return b.at();
            }
            ObjectNode o = labelled.get(label);
            return o == null ? null : labelPosition(o);
        }

        /**
         * Binds an object whose parts are all bound, without recording it; returns null if a part
         * is not bound yet or the binding fails (the error is reported when it is bound on use).
         */
        Object tryBind(ObjectNode node) {
            ahead = true;
            try {
                ObjectType<?> type = registry.find(node.className());
                if (type == null) {
                    return null;
                }
                checkShape(node, type);
                return type.read(new ObjectReader(node, type, this));
            } catch (RuntimeException e) {
                return null;
            } finally {
                ahead = false;
            }
        }

        /** Forgets the values of the nodes standing for bound parts of a bound object: only it held them. */
        void forgetParts(ObjectNode node) {
            for (Field f : node.fields().values()) {
                forget(f.value());
            }
        }

        private void forget(SceneNode v) {
            if (v instanceof ObjectNode o) {
                bound.remove(o);
            } else if (v instanceof ListNode l) {
                for (SceneNode item : l.items()) {
                    forget(item);
                }
            }
        }

        String name(Object o) {
            String n = names.get(o);
            return n != null ? "@" + n : String.valueOf(o);
        }

        <U> U resolve(SceneNode v, Class<U> expected, String what) {
            return resolve(v, expected, () -> what);
        }

        /** As {@link #resolve(SceneNode, Class, String)}, building the description only for an error. */
        <U> U resolve(SceneNode v, Class<U> expected, java.util.function.Supplier<String> what) {
            Object o;
            if (ahead) {
                o = v instanceof ObjectNode n ? bound.get(n)
                        : v instanceof ReferenceNode r && boundLabels.get(r.label()) != null
                        ? boundLabels.get(r.label()).value() : null;
                if (o == null) {
                    throw NOT_YET;
                }
            } else if (v instanceof ObjectNode) {
                o = read((ObjectNode) v);
            } else if (v instanceof ReferenceNode && boundLabels.containsKey(((ReferenceNode) v).label())) {
                o = boundLabels.get(((ReferenceNode) v).label()).value();
            } else if (v instanceof ReferenceNode) {
                ReferenceNode r = (ReferenceNode) v;
                ObjectNode target = labelled.get(r.label());
                if (target == null) {
                    throw new SceneException(v.position(), "undefined label @" + r.label()
                            + " (no object is labelled (@" + r.label() + ") in the file)");
                }
                if (binding.containsKey(target)) {
                    throw new SceneException(v.position(), "label @" + r.label()
                            + " is used inside the object it labels");
                }
                o = read(target);
            } else {
                throw new SceneException(v.position(), what.get() + " expects " + describe(expected) + ", found " + describe(v));
            }
            if (!expected.isInstance(o)) {
                throw new SceneException(v.position(), what.get() + " expects " + describe(expected) + ", found "
                        + describe(v) + " (" + describe(o.getClass()) + ")");
            }
            return expected.cast(o);
        }

        private Object read(ObjectNode node) {
            Object done = bound.get(node);
            if (done != null) {
                return done;
            }
            ObjectType<?> type;
            try {
                type = registry.find(node.className());
            } catch (IllegalArgumentException e) {
                throw new SceneException(node.position(), e.getMessage());
            }
            if (type == null) {
                String s = registry.suggest(node.className());
                throw new SceneException(node.position(), "unknown class " + node.className()
                        + (s != null ? " (did you mean " + s + "?)" : ""));
            }
            checkShape(node, type);
            if (binding.size() >= MAX_BINDING_NESTING) {
                // Labels let objects nest beyond the parser's limit; binding recurses along them.
                throw new SceneException(node.position(), "objects nested more than " + MAX_BINDING_NESTING
                        + " deep through labels (a scene graph may be " + ShapeDepth.MAX + " deep)");
            }
            binding.put(node, Boolean.TRUE);
            Object value = type.read(new ObjectReader(node, type, this));
            binding.remove(node);
            bound.put(node, value);
            if (node.label() != null) {
                names.putIfAbsent(value, node.label());
            }
            return value;
        }

        private static void checkShape(ObjectNode node, ObjectType<?> type) {
            if (type.getPositional() > 0) {
                if (!node.fields().isEmpty()) {
                    Field f = node.fields().values().iterator().next();
                    throw new SceneException(f.position(), type.getName() + " takes " + type.getPositional()
                            + " number" + (type.getPositional() > 1 ? "s separated by ';'" : "") + ", found field '"
                            + f.name() + "'");
                }
                if (node.numbers().size() != type.getPositional()) {
                    throw new SceneException(node.bodyPosition(), type.getName() + " takes " + type.getPositional()
                            + " number" + (type.getPositional() > 1 ? "s" : "") + ", found " + node.numbers().size());
                }
                return;
            }
            if (!node.numbers().isEmpty()) {
                throw new SceneException(node.numbers().get(0).position(), type.getName()
                        + " takes named fields (" + String.join(", ", type.getFields()) + "), found a number");
            }
            for (Field f : node.fields().values()) {
                if (!type.getFields().contains(f.name())) {
                    throw new SceneException(f.position(), "unknown field '" + f.name() + "' of " + type.getName()
                            + " (expected one of " + String.join(", ", type.getFields()) + ")");
                }
            }
        }
    }
}
