package org.raja.texturedform;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.raja.TestGeometry.dot;
import static org.raja.TestGeometry.maxDiff;
import static org.raja.TestGeometry.param;
import static org.raja.TestGeometry.randomOnSide;
import static org.raja.TestGeometry.randomPoint;
import static org.raja.TestGeometry.randomUnit;
import static org.raja.texturedform.CsgFixtures.id;
import static org.raja.texturedform.CsgFixtures.leaf;
import static org.raja.texturedform.CsgFixtures.nearest;
import static org.raja.texturedform.CsgFixtures.overlappingSpheres;
import static org.raja.texturedform.CsgFixtures.randomForm;
import static org.raja.texturedform.CsgFixtures.rayAt;
import static org.raja.texturedform.CsgFixtures.samplePoints;

import java.util.Arrays;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.raja.LightRay;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.form.BasicForm;
import org.raja.form.Cylinder;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.geometry.TexturedLocalGeometry;

class IntersectionTest {

    @Test
    void constructorAcceptsAnEmptyListAndRejectsNullMembers() {
        BasicTexturedForm a = leaf(new Sphere(Point3D.ORIGIN, 1), 1, 2);
        assertEquals(List.of(), new Intersection(List.of()).getTexturedForms());
        assertThrows(IllegalArgumentException.class, () -> new Intersection(null));
        assertThrows(IllegalArgumentException.class, () -> new Intersection(Arrays.asList(null, a)));
    }

    @Test
    void containmentIsTheSetIntersection() {
        Random rnd = new Random(7001);
        for (int i = 0; i < 300; i++) {
            BasicForm fa = randomForm(rnd, i);
            BasicForm fb = randomForm(rnd, i + 1 + rnd.nextInt(3));
            Intersection x = new Intersection(List.of(leaf(fa, 1, 2), leaf(fb, 3, 4)));
            for (Point3D p : samplePoints(rnd, 10, fa, fb)) {
                assertEquals(fa.contains(p) && fb.contains(p), x.contains(p));
                assertEquals(fa.strictlyContains(p) && fb.strictlyContains(p), x.strictlyContains(p));
            }
        }
    }

    @Test
    void intersectionWithItselfIsTheForm() {
        Random rnd = new Random(7002);
        for (int i = 0; i < 400; i++) {
            BasicForm f = randomForm(rnd, i);
            BasicTexturedForm a = leaf(f, 1, 2);
            Intersection same = new Intersection(List.of(a, a));
            Intersection twin = new Intersection(List.of(a, leaf(f, 1, 2)));
            for (Point3D p : samplePoints(rnd, 10, f)) {
                assertEquals(a.contains(p), same.contains(p));
                assertEquals(a.strictlyContains(p), same.strictlyContains(p));
                assertEquals(a.contains(p), twin.contains(p));
                assertEquals(a.strictlyContains(p), twin.strictlyContains(p));
            }
            Ray ray = new Ray(randomPoint(rnd, 6), randomUnit(rnd));
            TexturedLocalGeometry g = a.intersection(ray);
            TexturedLocalGeometry h = same.intersection(ray);
            if (g == null) {
                assertNull(h);
            } else {
                assertNotNull(h);
                assertTrue(g.sameLocation(h));
                assertSame(f, h.getSurface());
            }
        }
    }

    @Test
    void deMorganComplementOfIntersectionIsUnionOfComplements() {
        Random rnd = new Random(7003);
        int hits = 0;
        for (int i = 0; i < 300; i++) {
            BasicForm fa = randomForm(rnd, i);
            BasicForm fb = randomForm(rnd, i + 1 + rnd.nextInt(3));
            BasicTexturedForm a = leaf(fa, 1, 2);
            BasicTexturedForm b = leaf(fb, 3, 4);
            TexturedForm left = new Complement(new Intersection(List.of(a, b)));
            TexturedForm right = new Union(List.of(new Complement(a), new Complement(b)));
            for (Point3D p : samplePoints(rnd, 10, fa, fb)) {
                assertEquals(left.contains(p), right.contains(p), "at " + p);
                assertEquals(left.strictlyContains(p), right.strictlyContains(p), "at " + p);
            }
            for (int k = 0; k < 5; k++) {
                Ray ray = new Ray(randomPoint(rnd, 6), randomUnit(rnd));
                TexturedLocalGeometry gl = left.intersection(ray);
                TexturedLocalGeometry gr = right.intersection(ray);
                if (gl == null) {
                    assertNull(gr);
                    continue;
                }
                hits++;
                assertNotNull(gr);
                assertTrue(gl.sameLocation(gr));
                assertSame(gl.getSurface(), gr.getSurface());
                assertEquals(gl.getNormal(), gr.getNormal());
                assertEquals(id(gl.getInLocalTexture()), id(gr.getInLocalTexture()));
                assertEquals(id(gl.getOutLocalTexture()), id(gr.getOutLocalTexture()));
            }
        }
        assertTrue(hits > 100, "" + hits);
    }

    @Test
    void lensOfTwoSpheresByHand() {
        // A: centre 0, radius 1; B: centre (1, 0, 0), radius 1; the lens is 0 <= x <= 1 on the axis.
        Sphere sa = new Sphere(Point3D.ORIGIN, 1);
        Sphere sb = new Sphere(new Point3D(1, 0, 0), 1);
        Intersection lens = new Intersection(List.of(leaf(sa, 1, 2), leaf(sb, 3, 4)));
        Vector3D x = new Vector3D(1, 0, 0);
        TexturedLocalGeometry in = lens.intersection(new Ray(new Point3D(-5, 0, 0), x));
        assertEquals(0, in.getX(), 1e-15);
        assertSame(sb, in.getSurface());
        assertEquals(0, maxDiff(in.getNormal(), new Vector3D(-1, 0, 0)), 1e-15);
        assertEquals(4, id(in.getOutLocalTexture()));
        TexturedLocalGeometry out = lens.intersection(in.spawnRay(x));
        assertEquals(1, out.getX(), 1e-15);
        assertSame(sa, out.getSurface());
        assertEquals(1, id(out.getInLocalTexture()));
        assertNull(lens.intersection(out.spawnRay(x)));
        // along y at x = 0.25: B's surface at y = -sqrt(1 - 0.75²) is inside A
        TexturedLocalGeometry side = lens.intersection(new Ray(new Point3D(0.25, -5, 0), new Vector3D(0, 1, 0)));
        assertEquals(-Math.sqrt(1 - 0.5625), side.getY(), 1e-15);
        assertSame(sb, side.getSurface());
        // shadows from inside the lens
        Point3D mid = new Point3D(0.5, 0, 0);
        assertFalse(lens.intersects(new LightRay(mid, x, RGB.WHITE, 0.4)));
        assertTrue(lens.intersects(new LightRay(mid, x, RGB.WHITE, 0.6)));
        // A ray missing the lens but crossing A and B separately
        assertNull(lens.intersection(new Ray(new Point3D(-0.5, -5, 0.9), new Vector3D(0, 1, 0))));
    }

    @Test
    void finiteCylinderCutByTwoPlanes() {
        // |(x, y)| <= 1 and -2 <= z <= 3, as csg.raj builds its column
        Cylinder wall = new Cylinder(Point3D.ORIGIN, new Vector3D(0, 0, 1), 1);
        Plane top = new Plane(new Point3D(0, 0, 3), new Vector3D(0, 0, 1));
        Plane bottom = new Plane(new Point3D(0, 0, -2), new Vector3D(0, 0, -1));
        Intersection column = new Intersection(List.of(leaf(wall, 1, 2), leaf(top, 3, 4), leaf(bottom, 5, 6)));
        Random rnd = new Random(7004);
        for (int i = 0; i < 2000; i++) {
            Point3D start = randomPoint(rnd, 8);
            Ray ray = new Ray(start, randomUnit(rnd));
            Vector3D d = ray.getDirection();
            // analytic: the entry parameter is the largest of the slab entries, the exit the
            // smallest of the exits (the region is convex)
            double[] cyl = org.raja.TestGeometry.exactCylinderRoots(start, d, Point3D.ORIGIN, new Vector3D(0, 0, 1), 1);
            if (cyl == null || d.getZ() == 0) {
                continue;
            }
            double z1 = (-2 - start.getZ()) / d.getZ();
            double z2 = (3 - start.getZ()) / d.getZ();
            double enter = Math.max(cyl[0], Math.min(z1, z2));
            double exit = Math.min(cyl[1], Math.max(z1, z2));
            TexturedLocalGeometry g = column.intersection(ray);
            if (Math.abs(enter - exit) < 1e-9 || Math.abs(enter) < 1e-9 || Math.abs(exit) < 1e-9
                    || Math.abs(cyl[0] - Math.min(z1, z2)) < 1e-9 || Math.abs(cyl[1] - Math.max(z1, z2)) < 1e-9) {
                continue; // through an edge or from the surface: ambiguous
            }
            double expected = enter >= exit ? Double.NaN : enter > 0 ? enter : exit > 0 ? exit : Double.NaN;
            if (Double.isNaN(expected)) {
                assertNull(g);
                continue;
            }
            assertNotNull(g);
            assertEquals(expected, param(start, d, g), 1e-12 * 20);
            BasicForm f = expected == cyl[0] || expected == cyl[1] ? wall
                    : expected == z1 ? bottom : top;
            assertSame(f, g.getSurface());
            if (g.getSurface() == top) {
                assertEquals(0, maxDiff(g.getNormal(), new Vector3D(0, 0, 1)), 0);
            }
        }
    }

    @Test
    void nearestHitOfTheLensIsTheAnalyticOne() {
        Random rnd = new Random(7005);
        int hits = 0;
        int misses = 0;
        for (int i = 0; i < 3000; i++) {
            Sphere[] s = overlappingSpheres(rnd);
            BasicTexturedForm[] leaves = {leaf(s[0], 10, 11), leaf(s[1], 20, 21)};
            Intersection lens = new Intersection(List.of(leaves));
            Ray ray = i % 3 == 0 ? new Ray(randomPoint(rnd, 8), randomUnit(rnd)) : rayAt(rnd, s);
            CsgFixtures.Expected e = nearest(ray, s, false, -1);
            if (e == CsgFixtures.Expected.AMBIGUOUS) {
                continue;
            }
            TexturedLocalGeometry g = lens.intersection(ray);
            if (e == CsgFixtures.Expected.NONE) {
                misses++;
                assertNull(g);
                continue;
            }
            hits++;
            UnionTest.checkHit(ray, s, leaves, e, g, 1e-12 * 30);
        }
        assertTrue(hits > 500 && misses > 300, hits + " " + misses);
    }

    @Test
    void reintersectionFromALensHitNeverFindsTheStartingPoint() {
        Random rnd = new Random(7006);
        int checked = 0;
        for (int i = 0; i < 2000; i++) {
            Sphere[] s = overlappingSpheres(rnd);
            BasicTexturedForm[] leaves = {leaf(s[0], 10, 11), leaf(s[1], 20, 21)};
            Intersection lens = new Intersection(List.of(leaves));
            TexturedLocalGeometry start = lens.intersection(rayAt(rnd, s));
            if (start == null) {
                continue;
            }
            int from = start.getSurface() == s[0] ? 0 : 1;
            for (int k = 0; k < 4; k++) {
                Ray ray = start.spawnRay(randomOnSide(rnd, start.getNormal(), k % 2 == 0 ? 1 : -1));
                TexturedLocalGeometry g = lens.intersection(ray);
                if (g != null) {
                    assertTrue(param(start, ray.getDirection(), g) > 1e-9, "the start found again");
                }
                CsgFixtures.Expected e = nearest(ray, s, false, from);
                if (e == CsgFixtures.Expected.AMBIGUOUS) {
                    continue;
                }
                checked++;
                if (e == CsgFixtures.Expected.NONE) {
                    assertNull(g);
                } else {
                    double cos = Math.abs(dot(start.getNormal(), ray.getDirection()));
                    UnionTest.checkHit(ray, s, leaves, e, g, 1e-12 * 30 + 2e-15 * 30 / cos);
                }
            }
        }
        assertTrue(checked > 2000, "" + checked);
    }

    @Test
    void boundsHoldTheIntersection() {
        Random rnd = new Random(7007);
        for (int i = 0; i < 500; i++) {
            BasicForm fa = new Sphere(randomPoint(rnd, 4), 0.3 + 2 * rnd.nextDouble());
            BasicForm fb = i % 2 == 0 ? new Sphere(randomPoint(rnd, 4), 0.3 + 2 * rnd.nextDouble())
                    : new org.raja.form.Cylinder(randomPoint(rnd, 4), new Vector3D(0, 0, 1), 0.3 + rnd.nextDouble());
            Intersection shape = new Intersection(List.of(leaf(fa, 1, 2), leaf(fb, 3, 4)));
            org.raja.shape.Bounds b = shape.bounds();
            for (int k = 0; k < 40; k++) {
                Point3D p = randomPoint(rnd, 7);
                if (shape.contains(p)) {
                    assertTrue(b.contains(p.getX(), p.getY(), p.getZ()), "a point of the shape outside its bounds");
                }
            }
        }
        // two spheres: the union's box is the union of the boxes, the lens' box their common part
        Intersection two = new Intersection(List.of(leaf(new Sphere(Point3D.ORIGIN, 1), 1, 2),
                leaf(new Sphere(new Point3D(1, 0, 0), 1), 3, 4)));
        assertEquals(0, two.bounds().getMinX(), 0);
        assertEquals(1, two.bounds().getMaxX(), 0);
        assertEquals(1, two.bounds().getMaxY(), 0);
    }
}
