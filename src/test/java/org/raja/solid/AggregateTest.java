package org.raja.solid;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Random;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.raja.LightRay;
import org.raja.NestedScene;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.TestGeometry;
import org.raja.Vector3D;
import org.raja.form.Cylinder;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.geometry.SolidLocalGeometry;
import org.raja.intersection.Hit;
import org.raja.intersection.IntersectionState;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.texturedform.Intersection;
import org.raja.texturedform.TexturedForm;
import org.raja.texturedform.Union;
import org.raja.volume.IsotropicVolume;

class AggregateTest {
    private static final Vector3D X = new Vector3D(1, 0, 0);

    private static BasicSolid ball(Point3D c, double r, double n, String label) {
        return new BasicSolid(new BasicTexturedForm(new Sphere(c, r),
                new PlainTexture(LocalTexture.diffuse(RGB.grey(0.5)))), new IsotropicVolume(n), label);
    }

    private static DirectedGraph<Solid> graph(Solid... majorMinor) {
        List<DirectedGraph.Edge<Solid>> edges = new ArrayList<>();
        for (int i = 0; i < majorMinor.length; i += 2) {
            edges.add(new DirectedGraph.Edge<>(majorMinor[i], majorMinor[i + 1]));
        }
        return new DirectedGraph<>(edges);
    }

    /** One crossing: where, the solid whose surface it is, and the indices on both sides. */
    private static final class Crossing {
        final double x;
        final Solid solid;
        final double n1;
        final double n2;

        Crossing(double x, Solid solid, double n1, double n2) {
            this.x = x;
            this.solid = solid;
            this.n1 = n1;
            this.n2 = n2;
        }

        @Override
        public String toString() {
            return "x=" + x + " " + solid + " " + n1 + "->" + n2;
        }
    }

    /**
     * Walks a ray through the solid as the tracer's refracted rays would with an index-matched
     * direction: hit, then go on from the hit point in the same direction. The pair is (index
     * on the side the ray comes from, index on the other side), undefined replaced by 1.0.
     */
    private static List<SolidLocalGeometry> walk(Solid solid, Ray ray, List<double[]> pairs) {
        List<SolidLocalGeometry> hits = new ArrayList<>();
        Ray r = ray;
        for (int k = 0; k < 20; k++) {
            SolidLocalGeometry g = solid.intersection(r);
            if (g == null) {
                return hits;
            }
            hits.add(g);
            double in = !g.inVolumeUndefined() ? g.getInRefractiveIndex() : 1.0;
            double out = !g.outVolumeUndefined() ? g.getOutRefractiveIndex() : 1.0;
            boolean fromInside = g.getNormal().dot(r.getDirection()) > 0;
            pairs.add(fromInside ? new double[] {in, out} : new double[] {out, in});
            r = g.spawnRay(ray.getDirection());
        }
        throw new AssertionError("more than 20 crossings");
    }

    private static void assertCrossings(List<Crossing> expected, Solid solid, Ray ray, NestedScene s) {
        List<double[]> pairs = new ArrayList<>();
        List<SolidLocalGeometry> hits = walk(solid, ray, pairs);
        assertEquals(expected.size(), hits.size(), "crossings " + hits);
        for (int i = 0; i < expected.size(); i++) {
            Crossing c = expected.get(i);
            SolidLocalGeometry g = hits.get(i);
            assertEquals(c.x, g.getX(), 1e-12, "crossing " + i + " expected " + c);
            assertSame(((BasicTexturedForm) ((BasicSolid) c.solid).getTexturedForm()).getForm(), g.getSurface(),
                    "crossing " + i + " expected " + c);
            assertEquals(c.n1, pairs.get(i)[0], 0, "crossing " + i + " expected " + c);
            assertEquals(c.n2, pairs.get(i)[1], 0, "crossing " + i + " expected " + c);
        }
    }

    @Test
    void nestedDielectricsThroughTheBubbleInTheWater() {
        NestedScene s = new NestedScene();
        // The ray y = 0.4, z = 0.5 along +x. By hand:
        //  glass  |c| = 0, r 1.5:       y² + z² = 0.41, so x = ±sqrt(2.25 - 0.41) = ±sqrt(1.84)
        //  water  c = (0, 0, -0.2), 1.25: y² + (z + 0.2)² = 0.65, so x = ±sqrt(1.5625 - 0.65) = ±sqrt(0.9125)
        //  bubble c = (-0.5, 0.4, 0.5), 0.45: through its centre, x = -0.5 ± 0.45
        //  floor z = -1.6: parallel, never met.
        // The bubble [-0.95, -0.05] lies inside the water [-0.955, 0.955] on this line, itself
        // inside the glass: air | glass 1.5 | water 1.33 | bubble 1.0 | water | glass | air.
        List<Crossing> expected = List.of(
                new Crossing(-Math.sqrt(1.84), s.glass, 1.0, 1.5),
                new Crossing(-Math.sqrt(0.9125), s.water, 1.5, 1.33),
                new Crossing(-0.95, s.bubble, 1.33, 1.0),
                new Crossing(-0.05, s.bubble, 1.0, 1.33),
                new Crossing(Math.sqrt(0.9125), s.water, 1.33, 1.5),
                new Crossing(Math.sqrt(1.84), s.glass, 1.5, 1.0));
        assertCrossings(expected, s.aggregate, new Ray(new Point3D(-6, 0.4, 0.5), X), s);
    }

    @Test
    void nestedDielectricsWhereTheBubbleHidesTheWatersSurface() {
        NestedScene s = new NestedScene();
        // The ray y = 0.6, z = 0.8 along +x. By hand:
        //  glass:  y² + z² = 1, x = ±sqrt(1.25)
        //  water:  y² + (z + 0.2)² = 1.36, x = ±sqrt(0.2025) = ±0.45
        //  bubble: (y - 0.4)² + (z - 0.5)² = 0.13, x = -0.5 ± sqrt(0.0725)
        // The bubble [-0.769, -0.231] straddles the water's near surface x = -0.45, which is
        // inside the bubble (bubble >> water): hidden. So: air | glass | bubble | water | glass | air.
        double b = Math.sqrt(0.2025 - 0.13);
        List<Crossing> expected = List.of(
                new Crossing(-Math.sqrt(1.25), s.glass, 1.0, 1.5),
                new Crossing(-0.5 - b, s.bubble, 1.5, 1.0),
                new Crossing(-0.5 + b, s.bubble, 1.0, 1.33),
                new Crossing(0.45, s.water, 1.33, 1.5),
                new Crossing(Math.sqrt(1.25), s.glass, 1.5, 1.0));
        assertCrossings(expected, s.aggregate, new Ray(new Point3D(-6, 0.6, 0.8), X), s);
        // and backwards along the same line
        List<Crossing> back = List.of(
                new Crossing(Math.sqrt(1.25), s.glass, 1.0, 1.5),
                new Crossing(0.45, s.water, 1.5, 1.33),
                new Crossing(-0.5 + b, s.bubble, 1.33, 1.0),
                new Crossing(-0.5 - b, s.bubble, 1.0, 1.5),
                new Crossing(-Math.sqrt(1.25), s.glass, 1.5, 1.0));
        assertCrossings(back, s.aggregate, new Ray(new Point3D(6, 0.6, 0.8), X.negate()), s);
    }

    @Test
    void basicSolidHitsLeaveTheOuterIndexUndefined() {
        NestedScene s = new NestedScene();
        SolidLocalGeometry g = s.glass.intersection(new Ray(new Point3D(-6, 0, 0), X));
        assertEquals(-1.5, g.getX(), 1e-15);
        assertEquals(1.5, g.getInRefractiveIndex(), 0);
        assertTrue(Double.isNaN(g.getOutRefractiveIndex()));
        assertTrue(g.outVolumeUndefined());
        assertFalse(g.inVolumeUndefined());
        // the first hit of the aggregate from outside keeps it undefined too
        SolidLocalGeometry h = s.aggregate.intersection(new Ray(new Point3D(-6, 0, 0), X));
        assertEquals(-1.5, h.getX(), 1e-15);
        assertTrue(h.outVolumeUndefined());
        assertEquals(1.5, h.getInRefractiveIndex(), 0);
    }

    @Test
    void refractiveIndexIsThatOfTheMainSolidThere() {
        NestedScene s = new NestedScene();
        Aggregate a = s.aggregate;
        assertEquals(1.0, a.refractiveIndex(new Point3D(-0.5, 0.4, 0.5)), 0, "bubble in the water");
        assertEquals(1.0, a.refractiveIndex(new Point3D(-0.711, 0.569, 0.795)), 0, "bubble out of the water");
        assertEquals(1.33, a.refractiveIndex(new Point3D(0, 0, -0.5)), 0, "water");
        assertEquals(1.5, a.refractiveIndex(new Point3D(0, 0, 1.4)), 0, "glass only");
        assertEquals(1.0, a.refractiveIndex(new Point3D(0, 0, -3)), 0, "under the floor");
        assertTrue(Double.isNaN(a.refractiveIndex(new Point3D(5, 5, 5))), "nowhere: undefined");
        assertTrue(a.contains(new Point3D(0, 0, 1.5)));
        assertFalse(a.strictlyContains(new Point3D(0, 0, 1.5)));
        assertTrue(a.strictlyContains(new Point3D(0, 0, 1.4)));
        assertFalse(a.contains(new Point3D(0, 0, 1.6)));
    }

    private static Point3D pointIn(String message) {
        Matcher m = Pattern.compile("\\(([-0-9.Ee]+), ([-0-9.Ee]+), ([-0-9.Ee]+)\\)").matcher(message);
        assertTrue(m.find(), "no point in: " + message);
        return new Point3D(Double.parseDouble(m.group(1)), Double.parseDouble(m.group(2)),
                Double.parseDouble(m.group(3)));
    }

    @Test
    void unknownPriorityNamesBothSolidsAndThePoint() {
        BasicSolid left = ball(Point3D.ORIGIN, 1, 1.5, "left");
        BasicSolid right = ball(new Point3D(1, 0, 0), 1, 1.3, "right");
        Aggregate a = new Aggregate(List.of(left, right), DirectedGraph.empty());
        // from outside: the first hit, on left at x = -1, is outside right: fine
        SolidLocalGeometry g = a.intersection(new Ray(new Point3D(-5, 0, 0), X));
        assertEquals(-1, g.getX(), 1e-15);
        // going on, right's surface x = 0 lies inside left: who owns the lens?
        UnknownPriorityException e = assertThrows(UnknownPriorityException.class, () -> a.intersection(g.spawnRay(X)));
        assertTrue(e.getMessage().contains("@left"), e.getMessage());
        assertTrue(e.getMessage().contains("@right"), e.getMessage());
        Point3D p = pointIn(e.getMessage());
        assertEquals(0, p.getX(), 1e-12);
        assertEquals(0, p.getY(), 0);
        assertEquals(0, p.getZ(), 0);
        // starting inside both, leaving left at x = 1 (inside right)
        UnknownPriorityException e2 = assertThrows(UnknownPriorityException.class,
                () -> a.intersection(new Ray(new Point3D(0.5, 0, 0), X)));
        assertTrue(e2.getMessage().contains("@left") && e2.getMessage().contains("@right"), e2.getMessage());
        assertEquals(1, pointIn(e2.getMessage()).getX(), 1e-12);
        // shadows meet the same question
        assertThrows(UnknownPriorityException.class,
                () -> a.intersects(new LightRay(new Point3D(0.5, 0, 0), X, RGB.WHITE, 10)));
        // with a priority, the lens belongs to left: right's surface inside it is hidden
        Aggregate ok = new Aggregate(List.of(left, right), graph(left, right));
        SolidLocalGeometry h = ok.intersection(g.spawnRay(X));
        assertEquals(1, h.getX(), 1e-12, "left's far side, where right takes over");
        assertEquals(1.5, h.getInRefractiveIndex(), 0);
        assertEquals(1.3, h.getOutRefractiveIndex(), 0);
    }

    @Test
    void priorityIsNotTransitive() {
        BasicSolid a = ball(Point3D.ORIGIN, 1, 1.1, "a");
        BasicSolid b = ball(new Point3D(5, 0, 0), 1, 1.2, "b");
        BasicSolid c = ball(new Point3D(0.5, 0, 0), 1, 1.3, "c");
        Aggregate agg = new Aggregate(List.of(a, b, c), graph(a, b, b, c));
        UnknownPriorityException e = assertThrows(UnknownPriorityException.class,
                () -> agg.intersection(new Ray(new Point3D(0.2, 0, 0), X)));
        assertTrue(e.getMessage().contains("@a") && e.getMessage().contains("@c"), e.getMessage());
        // an unlabelled solid is named by its position in the list
        Aggregate anon = new Aggregate(List.of(ball(Point3D.ORIGIN, 1, 1.1, null), ball(new Point3D(0.5, 0, 0), 1, 1, null)),
                DirectedGraph.empty());
        UnknownPriorityException e2 = assertThrows(UnknownPriorityException.class,
                () -> anon.intersection(new Ray(new Point3D(0.2, 0, 0), X)));
        assertTrue(e2.getMessage().contains("#1") && e2.getMessage().contains("#2"), e2.getMessage());
    }

    @Test
    void constructorRejectsStrangersAndDuplicates() {
        BasicSolid a = ball(Point3D.ORIGIN, 1, 1.1, "a");
        BasicSolid b = ball(new Point3D(5, 0, 0), 1, 1.2, "b");
        BasicSolid stranger = ball(new Point3D(9, 0, 0), 1, 1.2, "stranger");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> new Aggregate(List.of(a, b), graph(a, stranger)));
        assertTrue(e.getMessage().contains("@stranger"), e.getMessage());
        IllegalArgumentException e2 = assertThrows(IllegalArgumentException.class,
                () -> new Aggregate(List.of(a, b), graph(stranger, b)));
        assertTrue(e2.getMessage().contains("@stranger"), e2.getMessage());
        IllegalArgumentException e3 = assertThrows(IllegalArgumentException.class,
                () -> new Aggregate(List.of(a, b, a), DirectedGraph.empty()));
        assertTrue(e3.getMessage().contains("@a"), e3.getMessage());
        assertThrows(IllegalArgumentException.class,
                () -> new Aggregate(java.util.Arrays.asList(a, null), DirectedGraph.empty()));
        Aggregate agg = new Aggregate(List.of(a, b), graph(a, b), "pair");
        assertEquals("pair", agg.getLabel());
        assertEquals(List.of(a, b), agg.getSolids());
    }

    @Test
    void boundariesHiddenInsideAHigherPrioritySolidCastNoShadow() {
        BasicSolid big = ball(Point3D.ORIGIN, 10, 1.5, "big");
        BasicSolid small = ball(Point3D.ORIGIN, 1, 1.0, "small");
        // from (-5, 0, 0) to a light at (5, 0, 0): small's surface at x = -1 and 1 is on the way,
        // big's surface is not (x = ±10)
        LightRay ray = new LightRay(new Point3D(-5, 0, 0), X, RGB.WHITE, 10);
        assertFalse(new Aggregate(List.of(big, small), graph(big, small)).intersects(ray), "small is hidden in big");
        assertTrue(new Aggregate(List.of(big, small), graph(small, big)).intersects(ray), "small shows through big");
        assertTrue(new Aggregate(List.of(small), DirectedGraph.empty()).intersects(ray));
        assertThrows(UnknownPriorityException.class,
                () -> new Aggregate(List.of(big, small), DirectedGraph.empty()).intersects(ray));
        // a light beyond big's surface is shadowed by it
        assertTrue(new Aggregate(List.of(big, small), graph(big, small))
                .intersects(new LightRay(new Point3D(-5, 0, 0), X, RGB.WHITE, 20)));
        // in the nested scene, the water's surface inside the bubble casts no shadow on the bubble's far wall
        NestedScene s = new NestedScene();
        double b = Math.sqrt(0.2025 - 0.13);
        Point3D inBubble = new Point3D(-0.5 - b + 0.01, 0.6, 0.8);
        assertFalse(s.aggregate.intersects(new LightRay(inBubble, X, RGB.WHITE, (-0.5 + b) - inBubble.getX() - 0.01)));
        assertTrue(s.aggregate.intersects(new LightRay(inBubble, X, RGB.WHITE, (-0.5 + b) - inBubble.getX() + 0.01)));
    }

    @Test
    void aggregateWithoutOverlapsIsTheNearestMember() {
        NestedScene s = new NestedScene();
        // the floor meets nothing else: straight down from above the ball's side
        SolidLocalGeometry g = s.aggregate.intersection(new Ray(new Point3D(3, 0, 5), new Vector3D(0, 0, -1)));
        assertNotNull(g);
        assertEquals(-1.6, g.getZ(), 1e-15);
        assertSame(((BasicTexturedForm) s.floor.getTexturedForm()).getForm(), g.getSurface());
        assertNull(s.aggregate.intersection(new Ray(new Point3D(3, 0, 5), new Vector3D(0, 0, 1))));
    }

    // ------------------------------------------------------------ against the original's rule

    /**
     * The original's priority rule (docs/original.md), written directly: every member's
     * nearest hit, sorted by distance (member order breaks ties); H the nearest; S the members
     * strictly containing H plus H's member if the ray leaves it there; M the member of S over
     * all others; then the walk.
     * Returns the resolved record (outer volume set as the rule says) or null.
     */
    private static Hit reference(Solid[] m, boolean[][] over, Ray ray, double tMax) {
        List<Hit> hits = new ArrayList<>();
        IntersectionState state = new IntersectionState();
        for (int i = 0; i < m.length; i++) {
            Hit h = new Hit();
            if (m[i].nearestHit(ray, tMax, state, h)) {
                h.setMember(i);
                hits.add(h);
            }
        }
        if (hits.isEmpty()) {
            return null;
        }
        hits.sort(Comparator.comparingDouble(Hit::getT).thenComparingInt(Hit::getMember));
        Hit first = hits.get(0);
        Point3D p = ray.pointAt(first.getT());
        Vector3D d = ray.getDirection();
        List<Integer> in = new ArrayList<>();
        for (int j = 0; j < m.length; j++) {
            boolean leaving = j == first.getMember()
                    && first.normalDot(p.getX(), p.getY(), p.getZ(), d.getX(), d.getY(), d.getZ()) > 0;
            if (leaving || j != first.getMember() && m[j].strictlyContains(p.getX(), p.getY(), p.getZ(), first.getForm())) {
                in.add(j);
            }
        }
        if (in.isEmpty()) {
            return first;
        }
        int main = mainOf(in, over);
        for (Hit h : hits) {
            int k = h.getMember();
            Point3D q = ray.pointAt(h.getT());
            if (k == main) {
                if (h.normalDot(q.getX(), q.getY(), q.getZ(), d.getX(), d.getY(), d.getZ()) > 0) {
                    List<Integer> still = new ArrayList<>();
                    for (int j = 0; j < m.length; j++) {
                        if (j != k && m[j].strictlyContains(q.getX(), q.getY(), q.getZ(), h.getForm())) {
                            still.add(j);
                        }
                    }
                    h.setOuter(still.isEmpty() ? null : m[mainOf(still, over)]);
                }
                return h;
            } else if (over[k][main]) {
                h.setOuter(m[main]);
                return h;
            } else if (!over[main][k]) {
                throw new UnknownPriorityException("reference: no priority");
            }
        }
        return null;
    }

    private static int mainOf(List<Integer> in, boolean[][] over) {
        for (int a : in) {
            boolean all = true;
            for (int b : in) {
                all &= a == b || over[a][b];
            }
            if (all) {
                return a;
            }
        }
        throw new UnknownPriorityException("reference: no main solid");
    }

    private static BasicSolid member(TexturedForm f, double n) {
        return new BasicSolid(f, new IsotropicVolume(n));
    }

    private static BasicTexturedForm tf(org.raja.form.BasicForm f) {
        return new BasicTexturedForm(f, new PlainTexture(LocalTexture.diffuse(RGB.grey(0.5))));
    }

    @Test
    void resolutionFollowsTheModelRuleOnRandomCrowdedScenes() {
        // Many overlapping and nested members (enough for a deep hierarchy), some unbounded,
        // with a random total order of priorities over every pair: the aggregate must resolve
        // every hit, and every shadow, as the rule written out above does.
        Random rnd = new Random(13001);
        int resolved = 0;
        int inside = 0;
        for (int scene = 0; scene < 24; scene++) {
            List<Solid> members = new ArrayList<>();
            int spheres = 6 + rnd.nextInt(30);
            for (int i = 0; i < spheres; i++) {
                members.add(member(tf(new Sphere(TestGeometry.randomPoint(rnd, 4), 0.3 + 1.5 * rnd.nextDouble())),
                        1 + rnd.nextDouble()));
            }
            members.add(member(new Union(List.of(tf(new Sphere(TestGeometry.randomPoint(rnd, 4), 1)),
                    tf(new Sphere(TestGeometry.randomPoint(rnd, 4), 0.7)))), 1.2));
            members.add(member(new Intersection(List.of(tf(new Sphere(new Point3D(0, 0, 0), 2)),
                    tf(new Sphere(new Point3D(1.5, 0, 0), 2)))), 1.3));
            if (scene % 3 == 0) {
                // an aggregate as a member: two overlapping spheres, the first over the second
                BasicSolid p = member(tf(new Sphere(TestGeometry.randomPoint(rnd, 3), 0.8)), 1.8);
                BasicSolid q = member(tf(new Sphere(TestGeometry.randomPoint(rnd, 3), 0.8)), 1.9);
                members.add(new Aggregate(List.of(p, q), graph(p, q)));
            }
            if (scene % 2 == 0) {
                members.add(member(tf(new Plane(new Point3D(0, 0, -2 - 2 * rnd.nextDouble()), new Vector3D(0, 0, 1))), 1.4));
                members.add(member(tf(new Cylinder(TestGeometry.randomPoint(rnd, 3), new Vector3D(0, 1, 0), 0.5)), 1.6));
                members.add(member(tf(new Cylinder(TestGeometry.randomPoint(rnd, 3), TestGeometry.randomUnit(rnd), 0.4)), 1.7));
            }
            java.util.Collections.shuffle(members, rnd);
            int n = members.size();
            int[] rank = new int[n];
            for (int i = 0; i < n; i++) {
                rank[i] = i;
            }
            for (int i = n - 1; i > 0; i--) {
                int j = rnd.nextInt(i + 1);
                int t = rank[i];
                rank[i] = rank[j];
                rank[j] = t;
            }
            boolean[][] over = new boolean[n][n];
            List<DirectedGraph.Edge<Solid>> edges = new ArrayList<>();
            for (int a = 0; a < n; a++) {
                for (int b = 0; b < n; b++) {
                    if (rank[a] > rank[b]) {
                        over[a][b] = true;
                        edges.add(new DirectedGraph.Edge<>(members.get(a), members.get(b)));
                    }
                }
            }
            Solid[] m = members.toArray(new Solid[0]);
            Aggregate agg = new Aggregate(members, new DirectedGraph<>(edges));
            IntersectionState state = new IntersectionState();
            for (int r = 0; r < 100; r++) {
                Point3D from = TestGeometry.randomPoint(rnd, 8);
                Ray ray = new Ray(from, TestGeometry.diff(TestGeometry.randomPoint(rnd, 3), from));
                for (int step = 0; step < 12; step++) {
                    Hit expected = reference(m, over, ray, Double.POSITIVE_INFINITY);
                    Hit actual = new Hit();
                    int hitsTop = state.hitTop();
                    boolean found = agg.nearestHit(ray, Double.POSITIVE_INFINITY, state, actual);
                    assertEquals(0, state.openTraversals(), "the member traversals are closed");
                    assertEquals(hitsTop, state.hitTop(), "the hit stack is released");
                    assertEquals(expected != null, found, "scene " + scene + " ray " + r + " step " + step);
                    double limit = 0.5 + 10 * rnd.nextDouble();
                    Hit shadow = reference(m, over, ray, limit);
                    assertEquals(shadow != null, agg.anyHit(ray, limit, state, new Hit()),
                            "shadow: scene " + scene + " ray " + r + " step " + step);
                    if (expected == null) {
                        break;
                    }
                    resolved++;
                    assertEquals(expected.getT(), actual.getT(), 0);
                    assertSame(expected.getForm(), actual.getForm());
                    assertEquals(expected.isFlipped(), actual.isFlipped());
                    assertSame(expected.getInner(), actual.getInner());
                    assertSame(expected.getOuter(), actual.getOuter(), "outer volume");
                    if (expected.getOuter() != null) {
                        inside++;
                    }
                    // go on through the surface, as a refracted ray with matched indices would
                    SolidLocalGeometry g = actual.toSolidLocalGeometry(ray, Double.NaN);
                    ray = g.spawnRay(rnd.nextInt(4) == 0 ? TestGeometry.randomUnit(rnd) : ray.getDirection());
                }
            }
        }
        assertTrue(resolved > 5000 && inside > 1000, resolved + " " + inside);
    }

    @Test
    void sharedSurfaceBelongsToTheSolidWithPriorityWhateverTheMemberOrder() {
        // A glass ball (n 1.5) whose lower half is water (n 1.33): the water is the ball's form
        // itself intersected with the half-space z <= 0, and water >> glass. The ray z = -0.5
        // along +x meets the shared sphere at x = ±sqrt(1 - 0.25) and stays below z = 0, so
        // it goes air | water | air: (1.0, 1.33) then (1.33, 1.0) — whatever the list order.
        Sphere ball = new Sphere(Point3D.ORIGIN, 1);
        BasicSolid glass = member(tf(ball), 1.5);
        BasicSolid water = member(new Intersection(List.of(tf(ball),
                tf(new Plane(Point3D.ORIGIN, new Vector3D(0, 0, 1))))), 1.33);
        for (List<Solid> order : List.<List<Solid>>of(List.of(glass, water), List.of(water, glass))) {
            Aggregate a = new Aggregate(order, graph(water, glass));
            List<double[]> pairs = new ArrayList<>();
            List<SolidLocalGeometry> hits = walk(a, new Ray(new Point3D(-5, 0, -0.5), X), pairs);
            assertEquals(2, hits.size());
            assertEquals(-Math.sqrt(0.75), hits.get(0).getX(), 1e-15);
            assertEquals(1.0, pairs.get(0)[0], 0, "order " + order);
            assertEquals(1.33, pairs.get(0)[1], 0, "entering the water, order " + order);
            assertEquals(1.33, pairs.get(1)[0], 0, "leaving the water, order " + order);
            assertEquals(1.0, pairs.get(1)[1], 0, "order " + order);
        }
    }

    @Test
    void pointQueriesAgreeWithAScanOfEveryMember() {
        // Overlapping spheres and a few half-spaces, priorities on a random subset of the
        // pairs: contains, strictlyContains and refractiveIndex go through the member index
        // and must answer as a scan of every member does, error messages included.
        Random rnd = new Random(13002);
        int defined = 0;
        int unknown = 0;
        for (int scene = 0; scene < 20; scene++) {
            List<Solid> members = new ArrayList<>();
            int n = 4 + rnd.nextInt(40);
            for (int i = 0; i < n; i++) {
                if (rnd.nextInt(10) == 0) {
                    members.add(new BasicSolid(tf(new Plane(new Point3D(0, 0, -2 - 2 * rnd.nextDouble()),
                            TestGeometry.randomUnit(rnd))), new IsotropicVolume(1 + rnd.nextDouble()), "p" + i));
                } else {
                    members.add(ball(TestGeometry.randomPoint(rnd, 4), 0.3 + 1.5 * rnd.nextDouble(),
                            1 + rnd.nextDouble(), "s" + i));
                }
            }
            boolean[][] over = new boolean[n][n];
            List<DirectedGraph.Edge<Solid>> edges = new ArrayList<>();
            int[] rank = new int[n];
            for (int i = 0; i < n; i++) {
                rank[i] = rnd.nextInt(1000);
            }
            for (int a = 0; a < n; a++) {
                for (int b = 0; b < n; b++) {
                    if (rank[a] > rank[b] && (scene % 2 == 0 || rnd.nextInt(8) != 0)) {
                        over[a][b] = true;
                        edges.add(new DirectedGraph.Edge<>(members.get(a), members.get(b)));
                    }
                }
            }
            Aggregate agg = new Aggregate(members, new DirectedGraph<>(edges));
            for (int k = 0; k < 400; k++) {
                Point3D p = TestGeometry.randomPoint(rnd, 6);
                assertEquals(members.stream().anyMatch(m -> m.contains(p)), agg.contains(p), "contains " + p);
                List<Integer> in = new ArrayList<>();
                for (int j = 0; j < n; j++) {
                    if (members.get(j).strictlyContains(p)) {
                        in.add(j);
                    }
                }
                assertEquals(!in.isEmpty(), agg.strictlyContains(p), "strictlyContains " + p);
                String expected;
                try {
                    expected = in.isEmpty() ? "NaN" : Double.toString(members.get(mainOf(in, over)).refractiveIndex(p));
                } catch (UnknownPriorityException e) {
                    StringBuilder names = new StringBuilder();
                    for (int a = 0; a < in.size(); a++) {
                        names.append(a == 0 ? "" : a == in.size() - 1 ? " and " : ", ").append("@")
                                .append(members.get(in.get(a)).getLabel());
                    }
                    expected = "no priority between " + names + ", which overlap at " + p;
                }
                String actual;
                try {
                    actual = Double.toString(agg.refractiveIndex(p));
                    defined += in.isEmpty() ? 0 : 1;
                } catch (UnknownPriorityException e) {
                    actual = e.getMessage();
                    unknown++;
                }
                assertEquals(expected, actual, "refractiveIndex " + p);
            }
        }
        assertTrue(defined > 500 && unknown > 50, defined + " defined, " + unknown + " unknown");
    }

    @Test
    void theBuilderMixesMemberKindsWithoutATypeWitness() {
        BasicSolid big = ball(new Point3D(0, 0, 0), 1, 1.5, "big");
        BasicSolid small = ball(new Point3D(0.5, 0, 0), 0.3, 1.33, "small");
        Aggregate inner = Aggregate.builder().solid(small).build();
        Aggregate a = Aggregate.builder().solid(big).solid(inner).priority(inner, big).label("glass").build();
        assertEquals(List.of(big, inner), a.getSolids());
        assertTrue(a.getPriorities().hasEdge(inner, big));
        assertEquals("glass", a.getLabel());
        assertEquals(1.33, a.refractiveIndex(new Point3D(0.5, 0, 0)), "the inner aggregate has priority");
        assertEquals(1.5, a.refractiveIndex(new Point3D(-0.5, 0, 0)));
        // a graph of BasicSolids, no witness: the constructor takes DirectedGraph<? extends Solid>
        DirectedGraph<BasicSolid> g = DirectedGraph.<BasicSolid>builder().addEdge(small, big).build();
        assertTrue(new Aggregate(List.of(big, small), g).getPriorities().hasEdge(small, big));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> Aggregate.builder().solid(big).priority(small, big).build());
        assertTrue(e.getMessage().contains("small"), e::getMessage);
    }
}
