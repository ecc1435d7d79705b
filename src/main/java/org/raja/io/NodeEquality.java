package org.raja.io;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.List;
import java.util.Map;
import java.util.Objects;

/** Deep comparison of nodes with an explicit work stack, and shallow hashing; positions are ignored. */
final class NodeEquality {

    private NodeEquality() {
    }

    /** Compares two trees deeply without recursing on the Java stack. */
    static boolean equal(SceneNode a, SceneNode b) {
        if (a == null || b == null) {
            return a == b;
        }
        Deque<SceneNode> work = new ArrayDeque<>();
        work.push(a);
        work.push(b);
        while (!work.isEmpty()) {
            SceneNode y = work.pop();
            SceneNode x = work.pop();
            if (x == y) {
                continue;
            }
            if (x == null || y == null || x.getClass() != y.getClass()) {
                return false;
            }
            if (x instanceof NumberNode || x instanceof ReferenceNode || x instanceof GraphNode) {
                if (!x.equals(y)) {
                    return false;
                }
            } else if (x instanceof ListNode lx) {
                List<SceneNode> ix = lx.items();
                List<SceneNode> iy = ((ListNode) y).items();
                if (ix.size() != iy.size()) {
                    return false;
                }
                for (int i = ix.size() - 1; i >= 0; i--) {
                    work.push(ix.get(i));
                    work.push(iy.get(i));
                }
            } else {
                ObjectNode ox = (ObjectNode) x;
                ObjectNode oy = (ObjectNode) y;
                if (!ox.className().equals(oy.className()) || !Objects.equals(ox.label(), oy.label())
                        || !ox.numbers().equals(oy.numbers()) || ox.fields().size() != oy.fields().size()) {
                    return false;
                }
                for (Map.Entry<String, Field> e : ox.fields().entrySet()) {
                    Field fy = oy.fields().get(e.getKey());
                    if (fy == null) {
                        return false;
                    }
                    work.push(e.getValue().value());
                    work.push(fy.value());
                }
            }
        }
        return true;
    }

    /** A hash of a list or object from its own content and a shallow summary of its children. */
    static int hash(SceneNode node) {
        if (node instanceof ListNode l) {
            int h = 31 * l.items().size() + 3;
            for (SceneNode item : l.items()) {
                h = 31 * h + shallowHash(item);
            }
            return h;
        }
        if (node instanceof ObjectNode o) {
            int h = o.className().hashCode();
            h = 31 * h + Objects.hashCode(o.label());
            h = 31 * h + o.fields().keySet().hashCode();
            h = 31 * h + o.numbers().hashCode();
            return h;
        }
        return node.hashCode();
    }

    /** A hash that looks at a node but not into its children, consistent with {@link #equal}. */
    static int shallowHash(SceneNode node) {
        if (node instanceof ListNode l) {
            return 31 * l.items().size() + 3;
        }
        if (node instanceof ObjectNode o) {
            return 31 * o.className().hashCode() + Objects.hashCode(o.label());
        }
        return node.hashCode();
    }
}
