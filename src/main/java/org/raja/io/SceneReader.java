package org.raja.io;

import java.nio.file.Path;
import java.util.HashMap;
import java.util.IdentityHashMap;
import java.util.Map;
import java.util.Objects;
import java.util.concurrent.atomic.AtomicReference;
import org.raja.renderer.Scene;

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
                result.set(new Context(registry).resolve(root, expected, "the top-level value"));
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
        return ("AEIOU".indexOf(n.charAt(0)) >= 0 ? "an " : "a ") + n;
    }

    /** The state of one binding: the labels defined so far. */
    static final class Context {
        private final SceneRegistry registry;
        private final Map<String, Object> labels = new HashMap<>();
        private final Map<String, Position> labelPositions = new HashMap<>();
        private final Map<Object, String> names = new IdentityHashMap<>();

        Context(SceneRegistry registry) {
            this.registry = registry;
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
                if (!labels.containsKey(r.label())) {
                    throw new SceneException(v.position(), "undefined label @" + r.label()
                            + " (labels must be defined, with (@" + r.label() + "), before they are used)");
                }
                o = labels.get(r.label());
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
            Object value = type.read(new ObjectReader(node, type, this));
            if (node.label() != null) {
                Position first = labelPositions.get(node.label());
                if (first != null) {
                    throw new SceneException(node.labelPosition() != null ? node.labelPosition() : node.position(),
                            "duplicate label @" + node.label() + " (first defined at " + first.lineColumn() + ")");
                }
                labels.put(node.label(), value);
                labelPositions.put(node.label(), node.labelPosition() != null ? node.labelPosition() : node.position());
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
