package org.raja.io;

import java.nio.file.Path;
import java.util.HashMap;
import java.util.IdentityHashMap;
import java.util.Map;
import java.util.Objects;
import java.util.concurrent.atomic.AtomicReference;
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
        return bind(SceneParser.parse(file, options), Scene.class);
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
        // Binding recurses along the nesting of the file (bounded by the parser's limit):
        // run it on a thread with a stack deep enough for that limit.
        AtomicReference<Object> result = new AtomicReference<>();
        AtomicReference<Throwable> failure = new AtomicReference<>();
        Thread t = new Thread(null, () -> {
            try {
                Context c = new Context(registry);
                c.collectLabels(root);
                result.set(c.resolve(root, expected, "the top-level value"));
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
            throw new SceneException(root.position(), "scene nested too deeply to bind");
        } else if (f instanceof Error) {
            throw (Error) f;
        }
        return expected.cast(result.get());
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
        private final Map<ObjectNode, Object> bound = new IdentityHashMap<>();
        private final Map<ObjectNode, Boolean> binding = new IdentityHashMap<>();
        private final Map<Object, String> names = new IdentityHashMap<>();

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

        String name(Object o) {
            String n = names.get(o);
            return n != null ? "@" + n : String.valueOf(o);
        }

        <U> U resolve(SceneNode v, Class<U> expected, String what) {
            Object o;
            if (v instanceof ObjectNode) {
                o = read((ObjectNode) v);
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
                throw new SceneException(v.position(), what + " expects " + describe(expected) + ", found " + describe(v));
            }
            if (!expected.isInstance(o)) {
                throw new SceneException(v.position(), what + " expects " + describe(expected) + ", found "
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
