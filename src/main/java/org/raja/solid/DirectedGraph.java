package org.raja.solid;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collection;
import java.util.Collections;
import java.util.Comparator;
import java.util.Deque;
import java.util.IdentityHashMap;
import java.util.Iterator;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.function.Function;

/**
 * An immutable directed graph of priorities between objects (compared by identity):
 * an edge {@code major >> minor} says that where both overlap the region belongs to
 * {@code major}. Self-edges and opposite edges are rejected. Cycles are accepted, as the
 * original accepted them: priority is pairwise, and a cycle is ambiguous only at a point
 * that all its solids contain, which the aggregate reports when a ray meets one
 * ({@link AmbiguousPriorityException}).
 *
 * @param <T> the type of the nodes
 */
public final class DirectedGraph<T> {
    /**
     * An edge {@code major >> minor}.
     *
     * @param <T> the type of the nodes
     */
    public static final class Edge<T> {
        private final T major;
        private final T minor;

        /**
         * @param major the node with priority
         * @param minor the node it has priority over
         */
        public Edge(T major, T minor) {
            this.major = Objects.requireNonNull(major, "major");
            this.minor = Objects.requireNonNull(minor, "minor");
        }

        /** @return the node with priority */
        public T getMajor() {
            return major;
        }

        /** @return the node it has priority over */
        public T getMinor() {
            return minor;
        }
    }

    private final List<Edge<T>> edges;
    // The minors of each major, as identity sets: hasEdge is a lookup, not a scan, so that
    // building a graph of many edges from one node is linear in the edges.
    private final Map<T, Set<T>> successors = new IdentityHashMap<>();

    /**
     * @param edges the edges
     * @param name how to name a node in error messages
     * @throws InvalidPriorityException on a self-edge or opposite edges: the first edge, in
     *         order, that is one or makes one
     */
    public DirectedGraph(List<Edge<T>> edges, Function<? super T, String> name) {
        this.edges = List.copyOf(edges);
        for (int i = 0; i < this.edges.size(); i++) {
            Edge<T> e = this.edges.get(i);
            if (e.major == e.minor) {
                throw new InvalidPriorityException(i, "priority of " + name.apply(e.major) + " over itself");
            }
            if (hasEdge(e.minor, e.major)) {
                throw new InvalidPriorityException(i, "opposite priorities " + name.apply(e.major) + " >> "
                        + name.apply(e.minor) + " and " + name.apply(e.minor) + " >> " + name.apply(e.major));
            }
            successors.computeIfAbsent(e.major, k -> Collections.newSetFromMap(new IdentityHashMap<>(2)))
                    .add(e.minor);
        }
    }

    /**
     * @param edges the edges
     * @throws IllegalArgumentException on a self-edge or opposite edges
     */
    public DirectedGraph(List<Edge<T>> edges) {
        this(edges, String::valueOf);
    }

    /**
     * A graph of subtypes seen as a graph of their supertype, e.g. a graph built from
     * {@code BasicSolid}s as a {@code DirectedGraph<Solid>}: safe, because a graph is
     * immutable and only answers questions about the nodes it holds.
     *
     * @param <T> the supertype
     * @param graph a graph
     * @return the same graph
     */
    @SuppressWarnings("unchecked")
    public static <T> DirectedGraph<T> widen(DirectedGraph<? extends T> graph) {
        return (DirectedGraph<T>) graph;
    }

    /**
     * @param <T> the type of the nodes
     * @return the graph without edges
     */
    public static <T> DirectedGraph<T> empty() {
        return new DirectedGraph<>(List.of());
    }

    /** @return the edges, in the order given */
    public List<Edge<T>> getEdges() {
        return edges;
    }

    /**
     * @param major a node
     * @param minor another node
     * @return whether {@code major >> minor} is an edge
     */
    public boolean hasEdge(T major, T minor) {
        Set<T> s = successors.get(major);
        return s != null && s.contains(minor);
    }

    /**
     * Whether {@code major} has priority over every node of {@code minors}, the original's
     * {@code hasEdges}: the question the Aggregate asks of the main solid at a point. True
     * for an empty collection; false when {@code minors} holds {@code major} itself, since
     * self-edges are rejected.
     *
     * @param major a node
     * @param minors other nodes
     * @return whether {@code major >> m} is an edge for every {@code m} of {@code minors}
     */
    public boolean hasEdges(T major, Collection<? extends T> minors) {
        for (T m : minors) {
            if (!hasEdge(major, m)) {
                return false;
            }
        }
        return true;
    }

    /**
     * The edges, in the order given, the original's {@code edges()}; the same as
     * {@code getEdges().iterator()}, which does not support removal.
     *
     * @return an iterator over the edges
     */
    public Iterator<Edge<T>> edges() {
        return edges.iterator();
    }

    /**
     * The cycles of the graph: its strongly connected components of more than one node
     * (Tarjan's algorithm, without recursion, so a long chain cannot overflow the stack).
     *
     * @param nodes every node of the graph, in the order the result follows (a node listed
     *     twice takes its last place)
     * @return each component's nodes in the order of {@code nodes}, the components in the
     *     order of their first node; empty when the graph has no cycle
     * @throws IllegalArgumentException when an edge names a node not in {@code nodes}
     */
    public List<List<T>> cycles(List<? extends T> nodes) {
        List<List<T>> out = new ArrayList<>();
        if (edges.isEmpty()) {
            return out;
        }
        Map<T, Integer> index = new IdentityHashMap<>();
        for (int i = 0; i < nodes.size(); i++) {
            index.put(nodes.get(i), i);
        }
        int n = nodes.size();
        List<List<Integer>> next = new ArrayList<>(Collections.nCopies(n, null));
        for (Edge<T> e : edges) {
            Integer a = index.get(e.major);
            Integer b = index.get(e.minor);
            if (a == null || b == null) {
                throw new IllegalArgumentException("an edge names a node not in the list: "
                        + (a == null ? e.major : e.minor));
            }
            if (next.get(a) == null) {
                next.set(a, new ArrayList<>());
            }
            next.get(a).add(b);
        }
        int[] order = new int[n];
        int[] low = new int[n];
        Arrays.fill(order, -1);
        boolean[] onStack = new boolean[n];
        Deque<Integer> stack = new ArrayDeque<>();
        int counter = 0;
        List<List<Integer>> components = new ArrayList<>();
        for (int root = 0; root < n; root++) {
            if (order[root] >= 0 || next.get(root) == null) {
                continue;
            }
            Deque<int[]> walk = new ArrayDeque<>(); // {node, next successor to visit}
            walk.push(new int[] {root, 0});
            order[root] = low[root] = counter++;
            stack.push(root);
            onStack[root] = true;
            while (!walk.isEmpty()) {
                int[] top = walk.peek();
                int v = top[0];
                List<Integer> succ = next.get(v);
                if (succ != null && top[1] < succ.size()) {
                    int w = succ.get(top[1]++);
                    if (order[w] < 0) {
                        order[w] = low[w] = counter++;
                        stack.push(w);
                        onStack[w] = true;
                        walk.push(new int[] {w, 0});
                    } else if (onStack[w]) {
                        low[v] = Math.min(low[v], order[w]);
                    }
                    continue;
                }
                walk.pop();
                if (!walk.isEmpty()) {
                    int u = walk.peek()[0];
                    low[u] = Math.min(low[u], low[v]);
                }
                if (low[v] == order[v]) {
                    List<Integer> component = new ArrayList<>();
                    int w;
                    do {
                        w = stack.pop();
                        onStack[w] = false;
                        component.add(w);
                    } while (w != v);
                    if (component.size() > 1) {
                        Collections.sort(component);
                        components.add(component);
                    }
                }
            }
        }
        components.sort(Comparator.comparingInt(c -> c.get(0)));
        for (List<Integer> c : components) {
            List<T> named = new ArrayList<>(c.size());
            for (int i : c) {
                named.add(nodes.get(i));
            }
            out.add(named);
        }
        return out;
    }

    /**
     * A builder that collects edges and makes the graph, in place of the original's
     * {@code new DirectedGraph()} followed by {@code addEdge(major, minor)} calls (the graph
     * is immutable).
     *
     * @param <T> the type of the nodes
     * @return an empty builder
     */
    public static <T> Builder<T> builder() {
        return new Builder<>();
    }

    /**
     * Collects edges for a {@link DirectedGraph}: {@code DirectedGraph.<Solid>builder()
     * .addEdge(glass, water).build()}.
     *
     * @param <T> the type of the nodes
     */
    public static final class Builder<T> {
        private final List<Edge<T>> edges = new ArrayList<>();

        private Builder() {
        }

        /**
         * Adds the edge {@code major >> minor}, the original's {@code addEdge}.
         *
         * @param major the node with priority
         * @param minor the node it has priority over
         * @return this builder
         */
        public Builder<T> addEdge(T major, T minor) {
            edges.add(new Edge<>(major, minor));
            return this;
        }

        /**
         * @return the graph of the edges added so far
         * @throws IllegalArgumentException on a self-edge or opposite edges
         */
        public DirectedGraph<T> build() {
            return new DirectedGraph<>(edges);
        }
    }
}
