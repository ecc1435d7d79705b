package org.raja.solid;

import java.util.ArrayList;
import java.util.Collection;
import java.util.Collections;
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
