package org.raja.io;

import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.IdentityHashMap;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import org.raja.file.TargetFile;
import org.raja.scene.Scene;
import org.raja.solid.Solid;

/**
 * Prints scenes (or any registered object) back in the Raja object notation, with the
 * qualified original class names. An object used in several places (a form shared by two
 * textured forms, a colour, a solid named in a priority graph) is written once with a
 * label and referenced afterwards, so that reading the text back gives the same sharing:
 * read → write → read gives an equal scene.
 */
public final class SceneWriter {
    private final SceneRegistry registry;

    /** @param registry the types that know how to write objects */
    public SceneWriter(SceneRegistry registry) {
        this.registry = Objects.requireNonNull(registry, "registry");
    }

    /** @return a writer of the original's classes */
    public static SceneWriter standard() {
        return new SceneWriter(SceneRegistry.standard());
    }

    /**
     * @param value a scene or any object of a registered type
     * @return the tree of nodes it is written as
     * @throws IllegalArgumentException when an object has no registered, writable type
     */
    public SceneNode toNode(Object value) {
        Context count = new Context(registry, null);
        count.write(value);
        return new Context(registry, count.uses).write(value);
    }

    /**
     * @param value a scene or any object of a registered type
     * @return its text
     */
    public String write(Object value) {
        return SceneNodeWriter.write(toNode(value));
    }

    /**
     * Writes a scene file through a temporary file beside the target ({@link TargetFile#write}):
     * the target is never half-written.
     *
     * @param scene the scene
     * @param file the target
     * @throws UncheckedIOException when the file cannot be written
     */
    public void write(Scene scene, Path file) {
        String text = write(scene);
        TargetFile.write(file, tmp -> Files.writeString(tmp, text, StandardCharsets.UTF_8));
    }

    /** One pass over the object graph: counting uses, or emitting nodes. */
    static final class Context {
        private final SceneRegistry registry;
        private final Map<Object, Integer> counted;
        final Map<Object, Integer> uses = new IdentityHashMap<>();
        private final Map<Object, String> labels = new IdentityHashMap<>();
        private final Set<String> taken = new HashSet<>();
        private int generated;

        Context(SceneRegistry registry, Map<Object, Integer> counted) {
            this.registry = registry;
            this.counted = counted;
            if (counted != null) {
                for (Object o : counted.keySet()) {
                    if (o instanceof Solid && ((Solid) o).getLabel() != null) {
                        taken.add(((Solid) o).getLabel());
                    }
                }
            }
        }

        boolean isCounting() {
            return counted == null;
        }

        SceneNode write(Object value) {
            Objects.requireNonNull(value, "cannot write null");
            if (counted == null) {
                int n = uses.merge(value, 1, Integer::sum);
                if (n == 1) {
                    emit(value, null);
                }
                return null;
            }
            String label = labels.get(value);
            if (label != null) {
                return new ReferenceNode(label);
            }
            return emit(value, labelFor(value));
        }

        ReferenceNode reference(Object value) {
            if (counted == null) {
                uses.merge(value, 1, Integer::sum);
                return null;
            }
            String label = labels.get(value);
            if (label == null) {
                throw new IllegalArgumentException("priority names " + value + ", which is written nowhere before");
            }
            return new ReferenceNode(label);
        }

        private String labelFor(Object value) {
            String own = value instanceof Solid ? ((Solid) value).getLabel() : null;
            String label = null;
            if (own != null && !labels.containsValue(own)) {
                label = own;
            } else if (counted.getOrDefault(value, 0) > 1 || own != null) {
                String base = value.getClass().getSimpleName().toLowerCase(java.util.Locale.ROOT);
                do {
                    label = base + (++generated);
                } while (taken.contains(label));
            }
            if (label != null) {
                labels.put(value, label);
                taken.add(label);
            }
            return label;
        }

        private ObjectNode emit(Object value, String label) {
            ObjectType<?> type = registry.forClass(value.getClass());
            if (type == null) {
                throw new IllegalArgumentException("no scene type writes " + value.getClass().getName());
            }
            ObjectWriter w = new ObjectWriter(this);
            type.write(value, w);
            return counted == null ? null : w.toNode(type.getName(), label);
        }
    }
}
