package org.raja.solid;

import java.util.ArrayList;
import java.util.Collection;
import java.util.Collections;
import java.util.IdentityHashMap;
import java.util.Iterator;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.function.Function;

/**
 * An immutable directed graph of priorities between objects (compared by identity):
 * an edge {@code major >> minor} says that where both overlap the region belongs to
 * {@code major}. Self-edges, opposite edges and cycles are rejected.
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
    private final Map<T, List<T>> successors = new IdentityHashMap<>();

    /**
     * @param edges the edges
     * @param name how to name a node in error messages
     * @throws IllegalArgumentException on a self-edge, opposite edges or a cycle
     */
    public DirectedGraph(List<Edge<T>> edges, Function<? super T, String> name) {
        this.edges = List.copyOf(edges);
        for (Edge<T> e : this.edges) {
            if (e.major == e.minor) {
                throw new IllegalArgumentException("priority of " + name.apply(e.major) + " over itself");
            }
            if (hasEdge(e.minor, e.major)) {
                throw new IllegalArgumentException("opposite priorities " + name.apply(e.major) + " >> "
                        + name.apply(e.minor) + " and " + name.apply(e.minor) + " >> " + name.apply(e.major));
            }
            if (!hasEdge(e.major, e.minor)) {
                successors.computeIfAbsent(e.major, k -> new ArrayList<>()).add(e.minor);
            }
        }
        List<T> cycle = findCycle();
        if (cycle != null) {
            StringBuilder b = new StringBuilder("cycle of priorities ");
            for (T t : cycle) {
                b.append(name.apply(t)).append(" >> ");
            }
            b.append(name.apply(cycle.get(0)));
            throw new IllegalArgumentException(b.toString());
        }
    }

    /**
     * @param edges the edges
     * @throws IllegalArgumentException on a self-edge, opposite edges or a cycle
     */
    public DirectedGraph(List<Edge<T>> edges) {
        this(edges, String::valueOf);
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
        List<T> s = successors.get(major);
        if (s == null) {
            return false;
        }
        for (T t : s) {
            if (t == minor) {
                return true;
            }
        }
        return false;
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
         * @throws IllegalArgumentException on a self-edge, opposite edges or a cycle
         */
        public DirectedGraph<T> build() {
            return new DirectedGraph<>(edges);
        }
    }

    private List<T> findCycle() {
        Map<T, Integer> state = new IdentityHashMap<>(); // 1 = on the path, 2 = done
        for (T start : successors.keySet()) {
            if (state.containsKey(start)) {
                continue;
            }
            // Iterative depth-first search, so that long chains cannot overflow the stack.
            List<T> path = new ArrayList<>();
            List<Integer> next = new ArrayList<>();
            path.add(start);
            next.add(0);
            state.put(start, 1);
            while (!path.isEmpty()) {
                int top = path.size() - 1;
                T node = path.get(top);
                List<T> succ = successors.getOrDefault(node, Collections.emptyList());
                int i = next.get(top);
                if (i == succ.size()) {
                    state.put(node, 2);
                    path.remove(top);
                    next.remove(top);
                    continue;
                }
                next.set(top, i + 1);
                T s = succ.get(i);
                Integer st = state.get(s);
                if (st == null) {
                    state.put(s, 1);
                    path.add(s);
                    next.add(0);
                } else if (st == 1) {
                    return new ArrayList<>(path.subList(path.indexOf(s), path.size()));
                }
            }
        }
        return null;
    }
}
