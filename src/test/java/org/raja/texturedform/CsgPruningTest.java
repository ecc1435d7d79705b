package org.raja.texturedform;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.TestGeometry;
import org.raja.Vector3D;
import org.raja.form.BasicForm;
import org.raja.form.Cylinder;
import org.raja.form.FormSet;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.intersection.CoincidentForms;
import org.raja.intersection.Hit;
import org.raja.intersection.IntersectionState;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;

/**
 * Constructive geometry's pruning (members' boxes, the leaf map and the ordered scan of a
 * large intersection) changes the cost of a ray, never its answer: each hit equals the one
 * of the plain definition, every crossing of every leaf sorted and tested in order with
 * the members asked in order.
 */
class CsgPruningTest {
    private static final PlainTexture T = new PlainTexture(LocalTexture.diffuse(RGB.grey(0.5)));
    private static final PlainTexture U = new PlainTexture(LocalTexture.diffuse(RGB.grey(0.2)));

    private static BasicTexturedForm leaf(BasicForm f) {
        return new BasicTexturedForm(f, T, U);
    }

    /** The plain definition: all crossings, sorted, the first on the boundary. */
    private static boolean reference(TexturedForm shape, Ray ray, double tMax, Hit out) {
        IntersectionState s = new IntersectionState();
        List<double[]> all = new ArrayList<>();
        List<BasicForm> forms = new ArrayList<>();
        collectAll(shape, ray, tMax, s, all, forms);
        Integer[] order = new Integer[all.size()];
        for (int i = 0; i < order.length; i++) {
            order[i] = i;
        }
        java.util.Arrays.sort(order, (a, b) -> Double.compare(all.get(a)[0], all.get(b)[0]));
        Point3D o = ray.getOrigin();
        Vector3D d = ray.getDirection();
        for (int i = 0; i < order.length;) {
            double t = all.get(order[i])[0];
            int j = i + 1;
            while (j < order.length && all.get(order[j])[0] == t) {
                j++;
            }
            FormSet on = forms.get(order[i]);
            if (j > i + 1) {
                CoincidentForms g = new CoincidentForms();
                for (int k = i; k < j; k++) {
                    g.add(forms.get(order[k]));
                }
                on = g;
            }
            if (shape.boundary(o.getX() + t * d.getX(), o.getY() + t * d.getY(), o.getZ() + t * d.getZ(), on, out)) {
                out.setT(t);
                return true;
            }
            i = j;
        }
        return false;
    }

    /** Every crossing of every leaf, with no box test (a stable order, as the tracer's sort). */
    private static void collectAll(TexturedForm f, Ray ray, double tMax, IntersectionState s, List<double[]> ts,
            List<BasicForm> forms) {
        if (f instanceof CompositeForm) {
            for (TexturedForm m : ((CompositeForm) f).getTexturedForms()) {
                collectAll(m, ray, tMax, s, ts, forms);
            }
        } else if (f instanceof Complement) {
            collectAll(((Complement) f).getTexturedForm(), ray, tMax, s, ts, forms);
        } else {
            int mark = s.candidateMark();
            f.collectCandidates(ray, tMax, s);
            for (int i = mark; i < s.candidateTop(); i++) {
                ts.add(new double[] {s.candidateT(i)});
                forms.add(s.candidateForm(i));
            }
            s.releaseCandidates(mark);
        }
    }

    private static void assertSameHits(TexturedForm shape, Random rnd, int rays, double spread) {
        IntersectionState state = new IntersectionState();
        int hits = 0;
        for (int r = 0; r < rays; r++) {
            Ray ray = new Ray(TestGeometry.randomPoint(rnd, spread), TestGeometry.randomUnit(rnd));
            double tMax = rnd.nextInt(4) == 0 ? rnd.nextDouble() * spread : Double.POSITIVE_INFINITY;
            Hit a = new Hit();
            Hit b = new Hit();
            boolean fa = shape.nearestHit(ray, tMax, state, a);
            boolean fb = reference(shape, ray, tMax, b);
            assertEquals(fb, fa, "ray " + r);
            if (fa) {
                hits++;
                assertEquals(b.getT(), a.getT(), "ray " + r);
                assertSame(b.getForm(), a.getForm(), "ray " + r);
                assertEquals(b.isFlipped(), a.isFlipped(), "ray " + r);
                assertSame(b.getInnerTexture(), a.getInnerTexture(), "ray " + r);
            }
            assertEquals(0, state.candidateTop(), "candidates released");
        }
        assertTrue(hits > rays / 20, "the rays meet the shape often enough to test it: " + hits);
    }

    @Test
    void aLargeConvexIntersectionOfPlanesInAnyOrderGivesTheSameHits() {
        Random rnd = new Random(22);
        List<TexturedForm> planes = new ArrayList<>();
        for (int i = 0; i < 300; i++) {
            Vector3D n = TestGeometry.randomUnit(rnd);
            Point3D o = new Point3D(2 * n.getX(), 2 * n.getY(), 2 * n.getZ());
            BasicTexturedForm p = leaf(new Plane(o, n));
            planes.add(i % 7 == 0 ? new Complement(new Complement(p)) : p);
        }
        assertSameHits(new Intersection(planes), rnd, 400, 6);
    }

    @Test
    void nestedCsgWithBoundedAndUnboundedMembersGivesTheSameHits() {
        Random rnd = new Random(23);
        List<TexturedForm> parts = new ArrayList<>();
        for (int k = 0; k < 12; k++) {
            Point3D c = TestGeometry.randomPoint(rnd, 4);
            TexturedForm ball = leaf(new Sphere(c, 0.5 + rnd.nextDouble()));
            TexturedForm slab = new Intersection(List.of(leaf(new Plane(c, new Vector3D(0, 0, 1))),
                    leaf(new Plane(new Point3D(c.getX(), c.getY(), c.getZ() - 0.6), new Vector3D(0, 0, -1)))));
            TexturedForm rod = leaf(new Cylinder(c, TestGeometry.randomUnit(rnd), 0.3));
            parts.add(switch (k % 4) {
                case 0 -> new Intersection(List.of(ball, slab));
                case 1 -> new Intersection(List.of(ball, new Complement(rod)));
                case 2 -> new Union(List.of(ball, rod));
                default -> new Intersection(List.of(rod, slab, new Complement(ball)));
            });
        }
        TexturedForm shape = new Union(List.of(new Union(parts.subList(0, 5)), new Intersection(parts.subList(5, 7)),
                new Union(parts.subList(7, 12))));
        assertSameHits(shape, rnd, 3000, 7);
        assertSameHits(new Intersection(List.of(new Union(parts), leaf(new Sphere(new Point3D(0, 0, 0), 5)))), rnd,
                3000, 7);
    }

    /** The same shape with every node made anew: no member object occurs twice. */
    private static TexturedForm expanded(TexturedForm f) {
        if (f instanceof Union) {
            return new Union(((Union) f).getTexturedForms().stream().map(CsgPruningTest::expanded).toList());
        } else if (f instanceof Intersection) {
            return new Intersection(((Intersection) f).getTexturedForms().stream().map(CsgPruningTest::expanded)
                    .toList());
        } else if (f instanceof Complement) {
            return new Complement(expanded(((Complement) f).getTexturedForm()));
        }
        BasicTexturedForm b = (BasicTexturedForm) f;
        return new BasicTexturedForm(b.getForm(), b.getTextureIn(), b.getTextureOut());
    }

    @Test
    void sharedMembersGiveTheHitsOfTheExpandedTree() {
        Random rnd = new Random(24);
        List<TexturedForm> pool = new ArrayList<>();
        for (int k = 0; k < 6; k++) {
            pool.add(leaf(new Sphere(TestGeometry.randomPoint(rnd, 2), 0.6 + rnd.nextDouble())));
            pool.add(leaf(new Plane(TestGeometry.randomPoint(rnd, 1), TestGeometry.randomUnit(rnd))));
        }
        for (int level = 0; level < 24; level++) {
            TexturedForm a = pool.get(rnd.nextInt(pool.size()));
            TexturedForm b = rnd.nextBoolean() ? a : pool.get(rnd.nextInt(pool.size()));
            TexturedForm c = pool.get(pool.size() - 1); // the newest: deep sharing, as Union [@u, @u]
            TexturedForm node = switch (rnd.nextInt(4)) {
                case 0 -> new Union(List.of(a, b, c));
                case 1 -> new Intersection(List.of(c, a, c));
                case 2 -> new Union(List.of(c, c));
                default -> new Intersection(List.of(a, new Complement(b), a));
            };
            pool.add(node);
        }
        IntersectionState state = new IntersectionState();
        int hits = 0;
        for (int k = pool.size() - 8; k < pool.size(); k++) {
            TexturedForm shared = pool.get(k);
            TexturedForm tree = expanded(shared);
            for (int r = 0; r < 300; r++) {
                Ray ray = new Ray(TestGeometry.randomPoint(rnd, 5), TestGeometry.randomUnit(rnd));
                Hit a = new Hit();
                Hit b = new Hit();
                boolean fa = shared.nearestHit(ray, Double.POSITIVE_INFINITY, state, a);
                assertEquals(tree.nearestHit(ray, Double.POSITIVE_INFINITY, state, b), fa, "shape " + k + " ray " + r);
                if (fa) {
                    hits++;
                    assertEquals(b.getT(), a.getT());
                    assertSame(b.getForm(), a.getForm());
                    assertEquals(b.isFlipped(), a.isFlipped());
                }
                Point3D p = TestGeometry.randomPoint(rnd, 3);
                assertEquals(tree.contains(p), shared.contains(p));
                assertEquals(tree.strictlyContains(p), shared.strictlyContains(p));
            }
        }
        assertTrue(hits > 100, "hits: " + hits);
    }

    /** A unit ball at the origin that counts the rays asked of it and its containment tests. */
    private static final class CountingBall extends BasicForm {
        int rays;
        int tests;

        @Override
        public int roots(double ox, double oy, double oz, double dx, double dy, double dz, double[] out) {
            rays++;
            return org.raja.math.Quadratic.halfB(1, ox * dx + oy * dy + oz * dz, ox * ox + oy * oy + oz * oz - 1, out);
        }

        @Override
        public Vector3D normal(double x, double y, double z) {
            return new Vector3D(x, y, z).normalize();
        }

        @Override
        protected boolean closedContains(double x, double y, double z) {
            tests++;
            return x * x + y * y + z * z <= 1;
        }

        @Override
        protected boolean openContains(double x, double y, double z) {
            tests++;
            return x * x + y * y + z * z < 1;
        }
    }

    /**
     * Forty levels of {@code Union [@u, @u]} (2^40 uses of one ball): a ray asks the ball once,
     * and the tests at its crossing grow with the levels, not with the uses.
     */
    @Test
    void aSharedMemberIsAskedOncePerNodeNotOncePerUse() {
        CountingBall ball = new CountingBall();
        TexturedForm u = leaf(ball);
        TexturedForm v = leaf(ball);
        for (int k = 0; k < 40; k++) {
            u = k % 2 == 0 ? new Union(List.of(u, u)) : new Intersection(List.of(u, u));
        }
        Hit h = new Hit();
        assertTrue(u.nearestHit(new Ray(new Point3D(-3, 0.1, 0), new Vector3D(1, 0, 0)), Double.POSITIVE_INFINITY,
                new IntersectionState(), h));
        assertTrue(v.nearestHit(new Ray(new Point3D(-3, 0.1, 0), new Vector3D(1, 0, 0)), Double.POSITIVE_INFINITY,
                new IntersectionState(), new Hit()));
        assertEquals(2, ball.rays, "the ball is asked once for the shape and once alone");
        assertTrue(ball.tests <= 40 * 40, "containment tests at one crossing: " + ball.tests);
        assertSame(ball, h.getForm());
    }
}
