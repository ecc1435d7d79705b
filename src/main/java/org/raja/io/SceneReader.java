package org.raja.io;

import java.io.IOException;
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
     * Reads any registered object from a file, in one pass over its bytes: the lexer holds a
     * window of them, and each object is bound at its closing brace ({@link Binder}), so that
     * memory holds the bound values rather than the text or its tree. The result and any error
     * are those of {@link #bind(SceneNode, Class) binding} the tree of the file. Any file will
     * do: a regular file, a pipe, a FIFO or {@code /dev/stdin}; none is opened twice.
     *
     * @param <T> the expected type
     * @param file a scene file
     * @param expected the expected Java type of the top-level value
     * @return the object
     * @throws SceneException on any error in the file (or when it cannot be read)
     */
    public <T> T read(Path file, Class<T> expected) {
        return read(file, expected, null);
    }

    /**
     * As {@link #read(Path, Class)}, and digests the bytes read: {@code digest} sees every byte
     * of the file once, as the reader reads it (the rest of the file after the top-level value
     * too), so that the digest is that of the bytes parsed and bound.
     *
     * @param <T> the expected type
     * @param file a scene file
     * @param expected the expected Java type of the top-level value
     * @param digest sees the file's bytes, or null
     * @return the object
     * @throws SceneException on any error in the file (or when it cannot be read)
     */
    public <T> T read(Path file, Class<T> expected, java.security.MessageDigest digest) {
        Objects.requireNonNull(expected, "expected");
        String name = file.toString();
        return expected.cast(onBindingThread(() -> SceneParser.read(file, in -> {
            SceneLexer lexer = new SceneLexer(in, name, options.maxNameLength(), digest);
            Object value = bind(lexer, expected);
            if (digest != null) {
                lexer.drain();
            }
            return value;
        }), new Position(name, 1, 1)));
    }

    /**
     * Reads any registered object from a stream of UTF-8 bytes, in one pass, as
     * {@link #read(Path, Class, java.security.MessageDigest)} reads a file.
     *
     * @param <T> the expected type
     * @param in the bytes (not closed here)
     * @param fileName the name errors give
     * @param expected the expected Java type of the top-level value
     * @param digest sees every byte of the stream, or null
     * @return the object
     * @throws SceneException on any error in the bytes (or when they cannot be read)
     */
    public <T> T read(java.io.InputStream in, String fileName, Class<T> expected, java.security.MessageDigest digest) {
        Objects.requireNonNull(in, "in");
        Objects.requireNonNull(expected, "expected");
        String name = fileName == null ? SceneParser.DEFAULT_FILE_NAME : fileName;
        return expected.cast(onBindingThread(() -> {
            try {
                SceneLexer lexer = new SceneLexer(in, name, options.maxNameLength(), digest);
                Object value = bind(lexer, expected);
                if (digest != null) {
                    lexer.drain();
                }
                return value;
            } catch (java.io.UncheckedIOException e) {
                throw new SceneException(name, 0, 0, "cannot read file: " + SceneParser.reasonOf(e.getCause()),
                        e.getCause());
            }
        }, new Position(name, 1, 1)));
    }

    /** The one pass: parses with a {@link Binder}, then binds what waited, from the top-level value. */
    private Object bind(SceneLexer lexer, Class<?> expected) {
        Context c = new Context(registry);
        SceneNode root = SceneParser.run(lexer, options, new Binder(registry, c, lexer.file()));
        return c.resolve(root, expected, "the top-level value");
    }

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
        Objects.requireNonNull(text, "text");
        Objects.requireNonNull(expected, "expected");
        String name = fileName == null ? SceneParser.DEFAULT_FILE_NAME : fileName;
        return expected.cast(onBindingThread(() -> bind(new SceneLexer(text, name, options.maxNameLength()), expected),
                new Position(name, 1, 1)));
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

    /** A labelled object bound already, and where its label is defined. */
    private record BoundLabel(Object value, Position at) {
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
        /** Labelled values bound at their brace, in order: put in {@link #names} when a name is first asked for. */
        private final List<Object> unnamed = new java.util.ArrayList<>();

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

        /** The value of a label bound already, or null. */
        Object boundValue(String label) {
            BoundLabel b = boundLabels.get(label);
            return b == null ? null : b.value();
        }

        /** Records a labelled object bound at its brace. */
        void defineBound(String label, Object value, Position at) {
            boundLabels.put(label, new BoundLabel(value, at));
            unnamed.add(value);
            unnamed.add(label);
        }

        /** Records a labelled object whose binding waits, as a node. */
        void defineNode(String label, ObjectNode node) {
            labelled.put(label, node);
        }

        /** Forgets a label whose object a field given twice dropped. */
        void forget(String label) {
            boundLabels.remove(label);
            labelled.remove(label);
        }

        /** A node without fields standing for a value bound already. */
        ObjectNode stub(String className, Position at, Position bodyAt, Object value) {
            ObjectNode stub = new ObjectNode(className, null, Map.of(), List.of(), at, null, bodyAt);
            bound.put(stub, value);
            return stub;
        }

        String name(Object o) {
            for (int i = 0; i < unnamed.size(); i += 2) {
                names.putIfAbsent(unnamed.get(i), (String) unnamed.get(i + 1));
            }
            unnamed.clear();
            String n = names.get(o);
            return n != null ? "@" + n : String.valueOf(o);
        }

        <U> U resolve(SceneNode v, Class<U> expected, String what) {
            return resolve(v, expected, () -> what);
        }

        /** As {@link #resolve(SceneNode, Class, String)}, building the description only for an error. */
        <U> U resolve(SceneNode v, Class<U> expected, java.util.function.Supplier<String> what) {
            Object o;
            if (v instanceof ObjectNode) {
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
                throw new SceneException(v.position(), what.get() + " expects " + describe(expected) + ", found "
                        + describe(v));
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
                        + (s != null ? " (did you mean " + s + "?)" : ": no standard type, and no extension "
                                + "registered with this reader names it (is the extension's jar on the class path? "
                                + "docs/extending.md, \"Joining scene files\")"));
            }
            checkShape(node, type);
            if (binding.size() >= MAX_BINDING_NESTING) {
                // Labels let objects nest beyond the parser's limit; binding recurses along them.
                throw new SceneException(node.position(), "objects nested more than " + MAX_BINDING_NESTING
                        + " deep through labels (a scene graph may be " + ShapeDepth.MAX + " deep)");
            }
            binding.put(node, Boolean.TRUE);
            Object value = type.read(new NodeReader(node, type, this));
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
