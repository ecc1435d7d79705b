package org.raja.io;

import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.IdentityHashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import org.raja.form.Torus;
import org.raja.math.QuarticSolver;
import org.raja.scene.Scene;

/**
 * Chooses the quartic solver of every torus of a scene, whatever the file says: the
 * command line's {@code raja render --solver fast|robust}. It works on the parsed file,
 * before binding, so that no global setting is involved and the scene's objects (shared
 * forms, labelled solids, priorities) are built exactly once, as from the file: each object
 * of the tree whose class resolves to {@code raja.shape.Torus} gets its {@code solver}
 * field set (added or replaced), everything else is left as it was, positions included.
 *
 * <pre>{@code
 * SceneReader reader = SceneReader.standard();
 * Scene s = TorusSolverOverride.read(reader, Path.of("scenes/torus.raj"), QuarticSolver.ROBUST);
 * }</pre>
 */
public final class TorusSolverOverride {
    private TorusSolverOverride() {
    }

    /**
     * Reads a scene file, every torus solved by {@code solver}.
     *
     * @param reader the reader (its registry resolves the class names)
     * @param file a scene file
     * @param solver the solver of every torus
     * @return the scene
     * @throws SceneException on any error in the file
     */
    public static Scene read(SceneReader reader, Path file, QuarticSolver solver) {
        return reader.bind(apply(SceneParser.parse(file), reader.getRegistry(), solver), Scene.class);
    }

    /**
     * Reads a scene text, every torus solved by {@code solver}.
     *
     * @param reader the reader (its registry resolves the class names)
     * @param text the text of a scene file
     * @param fileName the name errors give
     * @param solver the solver of every torus
     * @return the scene
     * @throws SceneException on any error in the text
     */
    public static Scene read(SceneReader reader, String text, String fileName, QuarticSolver solver) {
        return reader.bind(apply(SceneParser.parse(text, fileName), reader.getRegistry(), solver), Scene.class);
    }

    /**
     * @param root a parsed file
     * @param registry the names the file may use
     * @param solver the solver of every torus
     * @return the tree with the {@code solver} field of every torus set; nodes without a
     *         torus below them are the same objects as in {@code root}
     */
    public static SceneNode apply(SceneNode root, SceneRegistry registry, QuarticSolver solver) {
        Objects.requireNonNull(root, "root");
        Objects.requireNonNull(registry, "registry");
        NumberNode code = NumberNode.of((long) solver.code());
        // Post-order over an explicit stack: files may nest thousands of levels deep.
        Map<SceneNode, SceneNode> done = new IdentityHashMap<>();
        Deque<SceneNode> todo = new ArrayDeque<>();
        todo.push(root);
        while (!todo.isEmpty()) {
            SceneNode n = todo.peek();
            if (done.containsKey(n)) {
                todo.pop();
                continue;
            }
            boolean ready = true;
            for (SceneNode c : children(n)) {
                if (!done.containsKey(c)) {
                    todo.push(c);
                    ready = false;
                }
            }
            if (ready) {
                todo.pop();
                done.put(n, rebuild(n, done, registry, code));
            }
        }
        return done.get(root);
    }

    private static List<SceneNode> children(SceneNode n) {
        if (n instanceof ObjectNode o) {
            List<SceneNode> out = new ArrayList<>(o.fields().size());
            for (Field f : o.fields().values()) {
                out.add(f.value());
            }
            return out;
        }
        if (n instanceof ListNode l) {
            return l.items();
        }
        return List.of(); // numbers, references and graphs hold no objects
    }

    private static SceneNode rebuild(SceneNode n, Map<SceneNode, SceneNode> done, SceneRegistry registry,
            NumberNode code) {
        if (n instanceof ListNode l) {
            List<SceneNode> items = new ArrayList<>(l.items().size());
            boolean changed = false;
            for (SceneNode c : l.items()) {
                SceneNode r = done.get(c);
                changed |= r != c;
                items.add(r);
            }
            return changed ? new ListNode(items, l.position()) : l;
        }
        if (!(n instanceof ObjectNode o)) {
            return n;
        }
        Map<String, Field> fields = new LinkedHashMap<>();
        boolean changed = false;
        for (Map.Entry<String, Field> e : o.fields().entrySet()) {
            Field f = e.getValue();
            SceneNode r = done.get(f.value());
            if (r != f.value()) {
                changed = true;
                f = new Field(f.name(), f.position(), r);
            }
            fields.put(e.getKey(), f);
        }
        if (isTorus(o, registry)) {
            Field old = fields.get("solver");
            fields.put("solver", new Field("solver", old == null ? o.bodyPosition() : old.position(),
                    new NumberNode(code.value(), code.text(), old == null ? o.bodyPosition() : old.value().position())));
            changed = true;
        }
        return changed ? new ObjectNode(o.className(), o.label(), fields, o.numbers(), o.position(),
                o.labelPosition(), o.bodyPosition()) : o;
    }

    private static boolean isTorus(ObjectNode o, SceneRegistry registry) {
        if (o.isPositional()) {
            return false;
        }
        ObjectType<?> t;
        try {
            t = registry.find(o.className());
        } catch (IllegalArgumentException ambiguous) {
            return false; // binding reports it
        }
        return t != null && t.getJavaClass() == Torus.class && t.getFields().contains("solver");
    }
}
