package org.raja.solid;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.form.Sphere;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.volume.IsotropicVolume;

class DirectedGraphTest {

    private static BasicSolid solid(String label) {
        return new BasicSolid(new BasicTexturedForm(new Sphere(Point3D.ORIGIN, 1),
                new PlainTexture(LocalTexture.diffuse(RGB.WHITE))), IsotropicVolume.VACUUM, label);
    }

    private static <T> DirectedGraph.Edge<T> e(T major, T minor) {
        return new DirectedGraph.Edge<>(major, minor);
    }

    @Test
    void edgesAreKeptInOrderAndQueriedByDirection() {
        BasicSolid a = solid("a");
        BasicSolid b = solid("b");
        BasicSolid c = solid("c");
        List<DirectedGraph.Edge<Solid>> edges = List.of(e(a, b), e(b, c), e(a, c), e(a, b));
        DirectedGraph<Solid> g = new DirectedGraph<>(edges);
        assertEquals(4, g.getEdges().size(), "a repeated edge is accepted");
        assertEquals(a, g.getEdges().get(0).getMajor());
        assertEquals(c, g.getEdges().get(1).getMinor());
        assertTrue(g.hasEdge(a, b));
        assertTrue(g.hasEdge(a, c));
        assertFalse(g.hasEdge(b, a));
        assertFalse(g.hasEdge(c, a), "no transitive closure either way");
        assertFalse(g.hasEdge(a, a));
        assertThrows(UnsupportedOperationException.class, () -> g.getEdges().add(e(c, a)));
        assertTrue(DirectedGraph.empty().getEdges().isEmpty());
        assertThrows(NullPointerException.class, () -> e(a, null));
        assertThrows(NullPointerException.class, () -> e(null, a));
    }

    @Test
    void nodesAreComparedByIdentity() {
        String x1 = new String("x");
        String x2 = new String("x");
        DirectedGraph<String> g = new DirectedGraph<>(List.of(e(x1, x2)));
        assertTrue(g.hasEdge(x1, x2));
        assertFalse(g.hasEdge(x2, x1));
        assertFalse(g.hasEdge("x", "x"));
    }

    @Test
    void selfEdgeIsRejectedNamingTheSolid() {
        BasicSolid glass = solid("glass");
        IllegalArgumentException ex = assertThrows(IllegalArgumentException.class,
                () -> new DirectedGraph<Solid>(List.of(e(glass, glass))));
        assertTrue(ex.getMessage().contains("@glass"), ex.getMessage());
    }

    @Test
    void oppositeEdgesAreRejectedNamingBothSolids() {
        BasicSolid glass = solid("glass");
        BasicSolid water = solid("water");
        BasicSolid other = solid("other");
        IllegalArgumentException ex = assertThrows(IllegalArgumentException.class,
                () -> new DirectedGraph<Solid>(List.of(e(water, glass), e(other, glass), e(glass, water))));
        assertTrue(ex.getMessage().contains("@glass") && ex.getMessage().contains("@water"), ex.getMessage());
        assertFalse(ex.getMessage().contains("@other"), ex.getMessage());
    }

    @Test
    void cyclesAreAcceptedAsTheOriginalAcceptedThem() {
        BasicSolid a = solid("a");
        BasicSolid b = solid("b");
        BasicSolid c = solid("c");
        BasicSolid d = solid("d");
        DirectedGraph<Solid> g = new DirectedGraph<Solid>(List.of(e(d, a), e(a, b), e(b, c), e(c, a)));
        assertTrue(g.hasEdge(a, b) && g.hasEdge(b, c) && g.hasEdge(c, a) && g.hasEdge(d, a));
        assertFalse(g.hasEdge(a, c));
    }

    @Test
    void randomAcyclicGraphsAreAcceptedAndSoIsABackEdgeClosingACycle() {
        Random rnd = new Random(10001);
        for (int trial = 0; trial < 300; trial++) {
            int n = 2 + rnd.nextInt(12);
            List<Integer> nodes = new ArrayList<>();
            for (int i = 0; i < n; i++) {
                nodes.add(Integer.valueOf(1000 + i)); // distinct objects
            }
            // edges from lower to higher rank only: acyclic
            List<Integer> rank = new ArrayList<>(nodes);
            Collections.shuffle(rank, rnd);
            List<DirectedGraph.Edge<Integer>> edges = new ArrayList<>();
            for (int i = 0; i < n; i++) {
                for (int j = i + 1; j < n; j++) {
                    if (rnd.nextInt(3) == 0) {
                        edges.add(e(rank.get(i), rank.get(j)));
                    }
                }
            }
            DirectedGraph<Integer> g = new DirectedGraph<>(edges);
            for (DirectedGraph.Edge<Integer> edge : edges) {
                assertTrue(g.hasEdge(edge.getMajor(), edge.getMinor()));
                assertFalse(g.hasEdge(edge.getMinor(), edge.getMajor()));
            }
            // a path of length >= 2 closed by a back edge is a cycle, accepted
            if (n >= 3) {
                List<DirectedGraph.Edge<Integer>> path = new ArrayList<>(edges);
                int i = rnd.nextInt(n - 2);
                int j = i + 1 + rnd.nextInt(n - i - 2);
                int k = j + 1 + rnd.nextInt(n - j - 1);
                path.add(e(rank.get(i), rank.get(j)));
                path.add(e(rank.get(j), rank.get(k)));
                path.add(e(rank.get(k), rank.get(i)));
                Collections.shuffle(path, rnd);
                boolean opposite = edges.stream()
                        .anyMatch(x -> x.getMajor() == rank.get(i) && x.getMinor() == rank.get(k));
                if (opposite) {
                    assertThrows(IllegalArgumentException.class, () -> new DirectedGraph<>(path));
                } else {
                    assertTrue(new DirectedGraph<>(path).hasEdge(rank.get(k), rank.get(i)));
                }
            }
        }
    }

    @Test
    void longChainsDoNotOverflowTheStack() {
        int n = 50_000;
        List<Integer> nodes = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            nodes.add(Integer.valueOf(i + 10_000_000));
        }
        List<DirectedGraph.Edge<Integer>> edges = new ArrayList<>();
        for (int i = 0; i + 1 < n; i++) {
            edges.add(e(nodes.get(i), nodes.get(i + 1)));
        }
        DirectedGraph<Integer> g = new DirectedGraph<>(edges);
        assertTrue(g.hasEdge(nodes.get(5), nodes.get(6)));
        edges.add(e(nodes.get(n - 1), nodes.get(0)));
        assertTrue(new DirectedGraph<>(edges, x -> "n").hasEdge(nodes.get(n - 1), nodes.get(0)), "a long cycle is accepted");
    }

    @Test
    void fiftyThousandEdgesFromOneNodeAreAllFoundAndTheFirstOppositeEdgeIsNamedByIndex() {
        // The edges of one solid over 50,000 others: each edge's check is a lookup, not a
        // scan of the edges from that solid (measured by hand in docs/reliability.md).
        int n = 50_000;
        Integer hub = Integer.valueOf(-1_000_000);
        List<Integer> others = new ArrayList<>();
        List<DirectedGraph.Edge<Integer>> edges = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            others.add(Integer.valueOf(i + 10_000_000));
            edges.add(e(hub, others.get(i)));
        }
        DirectedGraph<Integer> g = new DirectedGraph<>(edges);
        for (Integer o : others) {
            assertTrue(g.hasEdge(hub, o));
            assertFalse(g.hasEdge(o, hub));
        }
        assertTrue(g.hasEdges(hub, others));
        assertFalse(g.hasEdge(hub, Integer.valueOf(10_000_000)), "identity, not equality");
        edges.add(e(others.get(n / 2), others.get(7)));
        edges.add(e(others.get(n - 1), hub));
        edges.add(e(others.get(3), others.get(3)));
        InvalidPriorityException x = assertThrows(InvalidPriorityException.class,
                () -> new DirectedGraph<>(edges, v -> "#" + v));
        assertEquals(n + 1, x.getEdgeIndex(), x.getMessage());
        assertEquals("opposite priorities #" + (n - 1 + 10_000_000) + " >> #-1000000 and #-1000000 >> #"
                + (n - 1 + 10_000_000), x.getMessage());
    }

    @Test
    void cyclesAreTheComponentsOfMoreThanOneNodeInTheOrderGiven() {
        List<String> nodes = List.of("a", "b", "c", "d", "e", "f", "g");
        DirectedGraph<String> g = DirectedGraph.<String>builder().addEdge("c", "a").addEdge("a", "b")
                .addEdge("b", "c").addEdge("c", "d").addEdge("f", "e").addEdge("e", "g").addEdge("g", "f").build();
        assertEquals(List.of(List.of("a", "b", "c"), List.of("e", "f", "g")), g.cycles(nodes));
        DirectedGraph<String> chain = DirectedGraph.<String>builder().addEdge("a", "b").addEdge("b", "c").build();
        assertEquals(List.of(), chain.cycles(nodes));
        assertEquals(List.of(), DirectedGraph.<String>empty().cycles(nodes));
        assertThrows(IllegalArgumentException.class, () -> g.cycles(List.of("a", "b")));
    }

    @Test
    void aLongCycleIsFoundWithoutRecursion() {
        List<Integer> nodes = new ArrayList<>();
        DirectedGraph.Builder<Integer> b = DirectedGraph.builder();
        int n = 200_000;
        for (int i = 0; i < n; i++) {
            nodes.add(i);
        }
        for (int i = 0; i < n; i++) {
            b.addEdge(nodes.get(i), nodes.get((i + 1) % n));
        }
        List<List<Integer>> cycles = b.build().cycles(nodes);
        assertEquals(1, cycles.size());
        assertEquals(nodes, cycles.get(0));
    }
}
