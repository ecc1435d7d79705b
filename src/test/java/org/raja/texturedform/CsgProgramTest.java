package org.raja.texturedform;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.raja.TestGeometry.randomPoint;
import static org.raja.TestGeometry.randomUnit;
import static org.raja.texturedform.CsgFixtures.leaf;
import static org.raja.texturedform.CsgFixtures.randomForm;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.form.BasicForm;
import org.raja.form.FormSet;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.form.Torus;
import org.raja.intersection.Hit;
import org.raja.intersection.IntersectionState;

/**
 * The compiled tree against the object tree: the same hits (distance, form, textures, flip)
 * and the same containment answers, on random trees of the four built-in forms with shared
 * and twin forms, from free points and from points of the trees' own surfaces.
 */
class CsgProgramTest {
    private static final int TREES = 800;
    private static final int RAYS = 300;

    /** A random tree: forms drawn from a small pool so that leaves share forms and twins. */
    private static TexturedForm tree(Random rnd, List<BasicForm> pool, int depth) {
        if (depth == 0 || rnd.nextInt(3) == 0) {
            BasicForm f = pool.get(rnd.nextInt(pool.size()));
            TexturedForm l = leaf(f, rnd.nextInt(100), rnd.nextInt(100));
            return rnd.nextInt(4) == 0 ? new Complement(l) : l;
        }
        int n = 1 + rnd.nextInt(rnd.nextInt(4) == 0 ? 10 : 4);
        List<TexturedForm> members = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            members.add(tree(rnd, pool, depth - 1));
        }
        TexturedForm c = rnd.nextBoolean() ? new Union(members) : new Intersection(members);
        return rnd.nextInt(5) == 0 ? new Complement(c) : c;
    }

    private static List<BasicForm> pool(Random rnd) {
        List<BasicForm> pool = new ArrayList<>();
        for (int i = 0; i < 6; i++) {
            pool.add(randomForm(rnd, rnd.nextInt(4)));
        }
        // twins: the same surface as a form of the pool, another object
        Sphere s = new Sphere(new Point3D(0.5, 0.25, 0), 2);
        pool.add(s);
        pool.add(new Sphere(new Point3D(0.5, 0.25, 0), 2));
        Plane p = new Plane(new Point3D(0, 0, 0.5), new Vector3D(0, 0, 1));
        pool.add(p);
        pool.add(new Plane(new Point3D(3, -1, 0.5), new Vector3D(0, 0, -1)));
        return pool;
    }

    private static void assertSameHit(boolean expected, Hit e, boolean actual, Hit a, String where) {
        assertEquals(expected, actual, where);
        if (expected) {
            assertEquals(e.getT(), a.getT(), where);
            assertSame(e.getForm(), a.getForm(), where);
            assertSame(e.getInnerTexture(), a.getInnerTexture(), where);
            assertSame(e.getOuterTexture(), a.getOuterTexture(), where);
            assertEquals(e.isFlipped(), a.isFlipped(), where);
        }
    }

    @Test
    void compiledTreesAnswerAsTheObjectTree() {
        Random rnd = new Random(20261222);
        IntersectionState state = new IntersectionState();
        Hit expected = new Hit();
        Hit actual = new Hit();
        int compiled = 0;
        int hits = 0;
        int fromSurface = 0;
        for (int k = 0; k < TREES; k++) {
            List<BasicForm> pool = pool(rnd);
            TexturedForm root = tree(rnd, pool, 4);
            while (root instanceof Complement) {
                root = ((Complement) root).getTexturedForm();
            }
            if (!(root instanceof CompositeForm)) {
                continue;
            }
            CompositeForm c = (CompositeForm) root;
            CsgProgram p = c.program();
            if (p == null) {
                continue;
            }
            compiled++;
            for (int r = 0; r < RAYS; r++) {
                Ray ray = new Ray(randomPoint(rnd, 8), randomPoint(rnd, 2)); // towards the forms
                double tMax = rnd.nextInt(4) == 0 ? 1 + 10 * rnd.nextDouble() : Double.POSITIVE_INFINITY;
                boolean e = c.objectNearestHit(ray, tMax, state, expected);
                int answer = p.nearestHit(ray, tMax, state, actual);
                if (answer == CsgProgram.UNDECIDED) {
                    continue;
                }
                assertSameHit(e, expected, answer == 1, actual, "tree " + k + " ray " + r);
                if (!e) {
                    continue;
                }
                hits++;
                // from the hit, on its own surface, both ways
                Point3D at = ray.pointAt(expected.getT());
                BasicForm f = expected.getForm();
                Vector3D n = f.normal(at.getX(), at.getY(), at.getZ());
                for (Vector3D d : new Vector3D[] {ray.getDirection(), randomUnit(rnd)}) {
                    Ray next = new Ray(at, d, f, n);
                    boolean e2 = c.objectNearestHit(next, Double.POSITIVE_INFINITY, state, expected);
                    int a2 = p.nearestHit(next, Double.POSITIVE_INFINITY, state, actual);
                    if (a2 != CsgProgram.UNDECIDED) {
                        fromSurface++;
                        assertSameHit(e2, expected, a2 == 1, actual, "tree " + k + " ray " + r + " from its hit");
                    }
                }
                // containment at the hit point, on the form hit, on a twin, on none
                for (FormSet on : new FormSet[] {f, null, pool.get(pool.size() - 1), pool.get(6)}) {
                    assertEquals(reference(c, at, on, false), c.contains(at.getX(), at.getY(), at.getZ(), on));
                    assertEquals(reference(c, at, on, true), c.strictlyContains(at.getX(), at.getY(), at.getZ(), on));
                }
            }
        }
        System.out.printf("CsgProgramTest: %d trees compiled, %d hits, %d rays from a surface%n", compiled, hits,
                fromSurface);
        assertTrue(compiled > TREES / 4, "compiled trees: " + compiled);
        assertTrue(hits > 10_000, "hits: " + hits);
        assertTrue(fromSurface > 10_000, "rays from a surface: " + fromSurface);
    }

    /** Containment by the set rules, leaf by leaf, from the basic forms alone. */
    private static boolean reference(TexturedForm f, Point3D p, FormSet on, boolean strict) {
        if (f instanceof BasicTexturedForm) {
            BasicForm b = (BasicForm) ((BasicTexturedForm) f).getForm();
            return strict ? b.strictlyContains(p.getX(), p.getY(), p.getZ(), on) : b.contains(p.getX(), p.getY(), p.getZ(), on);
        }
        if (f instanceof Complement) {
            return !reference(((Complement) f).getTexturedForm(), p, on, !strict);
        }
        boolean union = f instanceof Union;
        for (TexturedForm m : ((CompositeForm) f).getTexturedForms()) {
            if (reference(m, p, on, strict) == union) {
                return union;
            }
        }
        return !union;
    }

    @Test
    void onlyTreesOfTheFourBuiltInFormsAreCompiled() {
        Sphere s = new Sphere(new Point3D(0, 0, 0), 1);
        Plane p = new Plane(new Point3D(0, 0, 0), new Vector3D(0, 0, 1));
        assertNotNull(new Intersection(List.of(leaf(s, 1, 2), new Complement(leaf(p, 3, 4)))).program());
        Torus t = new Torus(new Point3D(0, 0, 0), new Vector3D(0, 0, 1), 2, 0.5);
        assertNull(new Union(List.of(leaf(s, 1, 2), leaf(t, 3, 4))).program(), "a torus keeps the object tree");
        BasicTexturedForm shared = leaf(s, 1, 2);
        assertNull(new Union(List.of(shared, shared)).program(), "a member twice keeps the object tree");
        List<TexturedForm> many = new ArrayList<>();
        for (int i = 0; i < CsgProgram.MAX_LEAVES + 1; i++) {
            many.add(leaf(new Plane(new Point3D(0, 0, i), new Vector3D(0, 0, 1)), 1, 2));
        }
        assertNull(new Intersection(many).program(), "more leaves than a mask holds");
        assertNotNull(new Intersection(many.subList(0, CsgProgram.MAX_LEAVES)).program());
        List<TexturedForm> wide = new ArrayList<>();
        for (int i = 0; i < CompositeForm.INDEX_THRESHOLD; i++) {
            wide.add(leaf(new Sphere(new Point3D(3 * i, 0, 0), 1), 1, 2));
        }
        assertNull(new Union(wide).program(), "a union with a member index keeps it");
    }
}
