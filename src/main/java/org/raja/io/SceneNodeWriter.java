package org.raja.io;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.ArrayDeque;
import java.util.Deque;
import java.util.List;
import java.util.Objects;

/**
 * Prints a tree of {@link SceneNode}s in the Raja object notation, the inverse of {@link
 * SceneParser}: for every node {@code n}, {@code SceneParser.parse(SceneNodeWriter.write(n), f)}
 * equals {@code n} (equality ignores positions), provided the tree is within the parser's limits.
 *
 * <p>The layout is two-space indentation, one field per line, one list item per line:
 * <pre>{@code
 * raja.shape.BasicSolid (@glass) {
 *   texturedForm = raja.shape.BasicTexturedForm {
 *     form = raja.shape.Sphere {
 *       center = raja.Point3D { 0.0 ; 0.0 ; 0.0 }
 *       radius = 1.5
 *     }
 *     texture = @red
 *   }
 *   volume = raja.shape.IsotropicVolume { 1.5 }
 * }
 * }</pre>
 * Lists are written {@code [} then their items, one per line followed by {@code ,} except the
 * last, then {@code ]} on its own line ({@code [ ]} when empty); graphs on one line as {@code [[
 * @a >> @b, @c >> @d ]]} ({@code [[ ]]} when empty); empty objects as {@code Name { }}. Numbers are
 * written with their {@linkplain NumberNode#text() text}. A list item always starts on its own
 * line, so a list of lists never prints {@code [[}.
 *
 * <p>The writer does not recurse on the Java stack, so any depth can be written.
 */
public final class SceneNodeWriter {

    private static final String INDENT = "  ";

    private SceneNodeWriter() {
    }

    /** A node waiting to be written at an indentation level. */
    private record Pending(SceneNode node, int level) {
    }

    /**
     * Writes a node in the notation, followed by a line break.
     *
     * @param node the node
     * @return the text
     * @throws NullPointerException if {@code node} is {@code null}
     */
    public static String write(SceneNode node) {
        StringBuilder sb = new StringBuilder();
        try {
            write(node, sb);
        } catch (IOException e) {
            throw new UncheckedIOException(e); // cannot happen with a StringBuilder
        }
        return sb.toString();
    }

    /**
     * Writes a node in the notation, followed by a line break, to an appendable.
     *
     * @param node the node
     * @param out  where to write
     * @throws IOException          if {@code out} fails
     * @throws NullPointerException if an argument is {@code null}
     */
    public static void write(SceneNode node, Appendable out) throws IOException {
        writeTo(node, out);
        out.append('\n');
    }

    /** The text of {@link #write(SceneNode)} without the final line break. */
    static String writeInline(SceneNode node) {
        StringBuilder sb = new StringBuilder();
        try {
            writeTo(node, sb);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return sb.toString();
    }

    private static void writeTo(SceneNode root, Appendable out) throws IOException {
        Objects.requireNonNull(root, "node");
        Objects.requireNonNull(out, "out");
        Deque<Object> work = new ArrayDeque<>();
        work.push(new Pending(root, 0));
        while (!work.isEmpty()) {
            Object task = work.pop();
            if (task instanceof CharSequence s) {
                out.append(s);
                continue;
            }
            Pending p = (Pending) task;
            SceneNode node = p.node();
            int level = p.level();
            if (node instanceof NumberNode n) {
                out.append(n.text());
            } else if (node instanceof ReferenceNode r) {
                out.append('@').append(r.label());
            } else if (node instanceof GraphNode g) {
                writeGraph(g, out);
            } else if (node instanceof ListNode l) {
                List<SceneNode> items = l.items();
                if (items.isEmpty()) {
                    out.append("[ ]");
                    continue;
                }
                out.append("[\n");
                work.push(indent(level) + "]");
                for (int i = items.size() - 1; i >= 0; i--) {
                    work.push(i == items.size() - 1 ? "\n" : ",\n");
                    work.push(new Pending(items.get(i), level + 1));
                    work.push(indent(level + 1));
                }
            } else {
                ObjectNode o = (ObjectNode) node;
                out.append(o.className());
                if (o.label() != null) {
                    out.append(" (@").append(o.label()).append(')');
                }
                out.append(" {");
                if (o.isPositional()) {
                    String sep = " ";
                    for (NumberNode n : o.numbers()) {
                        out.append(sep).append(n.text());
                        sep = " ; ";
                    }
                    out.append(" }");
                } else if (o.fields().isEmpty()) {
                    out.append(" }");
                } else {
                    out.append('\n');
                    work.push(indent(level) + "}");
                    Field[] fields = o.fields().values().toArray(new Field[0]);
                    for (int i = fields.length - 1; i >= 0; i--) {
                        work.push("\n");
                        work.push(new Pending(fields[i].value(), level + 1));
                        work.push(indent(level + 1) + fields[i].name() + " = ");
                    }
                }
            }
        }
    }

    private static void writeGraph(GraphNode g, Appendable out) throws IOException {
        if (g.edges().isEmpty()) {
            out.append("[[ ]]");
            return;
        }
        out.append("[[ ");
        String sep = "";
        for (Edge e : g.edges()) {
            out.append(sep).append('@').append(e.major().label()).append(" >> @").append(e.minor().label());
            sep = ", ";
        }
        out.append(" ]]");
    }

    private static String indent(int level) {
        return INDENT.repeat(level);
    }
}
