package org.raja.solid;

import java.util.ArrayDeque;
import java.util.Collections;
import java.util.Deque;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Set;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.texturedform.Complement;
import org.raja.texturedform.CompositeForm;
import org.raja.texturedform.TexturedForm;

/**
 * The one walk of a graph of solids and textured forms: each object visited once, depth first,
 * members in reverse of their order (a stack), so that a graph of shared parts is walked in
 * the number of its objects, not of its uses.
 */
public final class SceneGraph {
    private SceneGraph() {
    }

    /** What the walk tells of each object it meets; every method may end the walk by returning false. */
    public interface Visitor {
        /**
         * @param aggregate an aggregate, before its members
         * @return whether to go on
         */
        default boolean aggregate(Aggregate aggregate) {
            return true;
        }

        /**
         * @param solid a basic solid, before its textured form
         * @return whether to go on
         */
        default boolean basicSolid(BasicSolid solid) {
            return true;
        }

        /**
         * @param solid a solid of another kind, whose parts are not known
         * @return whether to go on
         */
        default boolean otherSolid(Solid solid) {
            return true;
        }

        /**
         * @param leaf a leaf: a form with its textures
         * @param in the basic solid the walk met it in, or null when it started at a textured form
         * @return whether to go on
         */
        default boolean leaf(BasicTexturedForm leaf, BasicSolid in) {
            return true;
        }

        /**
         * @param form a textured form of another kind than a leaf, complement or composite,
         *     whose parts are not known
         * @param in the basic solid the walk met it in, or null
         * @return whether to go on
         */
        default boolean otherForm(TexturedForm form, BasicSolid in) {
            return true;
        }
    }

    /**
     * Walks a solid's graph.
     *
     * @param root a solid
     * @param visitor what to tell of each object
     * @return false when the visitor ended the walk
     */
    public static boolean walk(Solid root, Visitor visitor) {
        return walk((Object) root, null, visitor);
    }

    /**
     * Walks a textured form's graph.
     *
     * @param root a textured form
     * @param visitor what to tell of each object (its solid is null)
     * @return false when the visitor ended the walk
     */
    public static boolean walk(TexturedForm root, Visitor visitor) {
        return walk(root, null, visitor);
    }

    /** An object to visit and the basic solid it was met in. */
    private record Item(Object object, BasicSolid in) {
    }

    private static boolean walk(Object root, BasicSolid rootIn, Visitor v) {
        Set<Object> seen = Collections.newSetFromMap(new IdentityHashMap<>());
        Deque<Item> todo = new ArrayDeque<>();
        todo.push(new Item(root, rootIn));
        while (!todo.isEmpty()) {
            Item item = todo.pop();
            Object o = item.object();
            if (!seen.add(o)) {
                continue;
            }
            boolean go;
            if (o instanceof Aggregate a) {
                go = v.aggregate(a);
                push(todo, a.getSolids(), null);
            } else if (o instanceof BasicSolid s) {
                go = v.basicSolid(s);
                todo.push(new Item(s.getTexturedForm(), s));
            } else if (o instanceof CompositeForm c) {
                go = true;
                push(todo, c.getTexturedForms(), item.in());
            } else if (o instanceof Complement c) {
                go = true;
                todo.push(new Item(c.getTexturedForm(), item.in()));
            } else if (o instanceof BasicTexturedForm f) {
                go = v.leaf(f, item.in());
            } else if (o instanceof Solid s) {
                go = v.otherSolid(s);
            } else {
                go = v.otherForm((TexturedForm) o, item.in());
            }
            if (!go) {
                return false;
            }
        }
        return true;
    }

    private static void push(Deque<Item> todo, List<?> members, BasicSolid in) {
        for (Object m : members) {
            todo.push(new Item(m, in));
        }
    }
}
