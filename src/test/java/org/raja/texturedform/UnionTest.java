package org.raja.texturedform;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.raja.TestGeometry.diff;
import static org.raja.TestGeometry.dot;
import static org.raja.TestGeometry.maxDiff;
import static org.raja.TestGeometry.param;
import static org.raja.TestGeometry.randomOnSide;
import static org.raja.TestGeometry.randomPoint;
import static org.raja.TestGeometry.randomUnit;
import static org.raja.TestGeometry.scale;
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
import org.raja.form.Sphere;
import org.raja.geometry.TexturedLocalGeometry;

class UnionTest {

    @Test
    void constructorAcceptsAnEmptyListAndRejectsNullMembers() {
        BasicTexturedForm a = leaf(new Sphere(Point3D.ORIGIN, 1), 1, 2);
        assertEquals(List.of(), new Union(List.of()).getTexturedForms());
        assertThrows(IllegalArgumentException.class, () -> new Union(null));
        assertThrows(IllegalArgumentException.class, () -> new Union(Arrays.asList(a, null)));
        BasicTexturedForm b = leaf(new Sphere(Point3D.ORIGIN, 2), 1, 2);
        assertEquals(List.of(a, b), new Union(List.of(a, b)).getTexturedForms());
    }

    @Test
    void containmentIsTheSetUnion() {
        Random rnd = new Random(6001);
        for (int i = 0; i < 300; i++) {
            BasicForm fa = randomForm(rnd, i);
            BasicForm fb = randomForm(rnd, i + 1 + rnd.nextInt(3));
            Union u = new Union(List.of(leaf(fa, 1, 2), leaf(fb, 3, 4)));
            for (Point3D p : samplePoints(rnd, 10, fa, fb)) {
                assertEquals(fa.contains(p) || fb.contains(p), u.contains(p));
                assertEquals(fa.strictlyContains(p) || fb.strictlyContains(p), u.strictlyContains(p));
            }
        }
    }

    @Test
    void unionWithItselfIsTheForm() {
        Random rnd = new Random(6002);
        for (int i = 0; i < 400; i++) {
            BasicForm f = randomForm(rnd, i);
            BasicTexturedForm a = leaf(f, 1, 2);
            Union same = new Union(List.of(a, a));
            Union twin = new Union(List.of(a, leaf(f, 1, 2)));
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
                assertEquals(g.getNormal(), h.getNormal());
            }
        }
    }

    @Test
    void deMorganComplementOfUnionIsIntersectionOfComplements() {
        Random rnd = new Random(6003);
        int hits = 0;
        for (int i = 0; i < 300; i++) {
            BasicForm fa = randomForm(rnd, i);
            BasicForm fb = randomForm(rnd, i + 1 + rnd.nextInt(3));
            BasicTexturedForm a = leaf(fa, 1, 2);
            BasicTexturedForm b = leaf(fb, 3, 4);
            TexturedForm left = new Complement(new Union(List.of(a, b)));
            TexturedForm right = new Intersection(List.of(new Complement(a), new Complement(b)));
            for (Point3D p : samplePoints(rnd, 10, fa, fb)) {
                assertEquals(left.contains(p), right.contains(p), "at " + p);
                assertEquals(left.strictlyContains(p), right.strictlyContains(p), "at " + p);
            }
            // the two describe the same boundary, with the same normals and textures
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
        assertTrue(hits > 300);
    }

    @Test
    void unionOfTwoSpheresByHand() {
        // A: centre 0, radius 1; B: centre (1, 0, 0), radius 1.
        Sphere sa = new Sphere(Point3D.ORIGIN, 1);
        Sphere sb = new Sphere(new Point3D(1, 0, 0), 1);
        Union u = new Union(List.of(leaf(sa, 1, 2), leaf(sb, 3, 4)));
        Vector3D x = new Vector3D(1, 0, 0);
        // along the x axis: in at x = -1 (on A), out at x = 2 (on B); A's far side x = 1 and
        // B's near side x = 0 are inside the union
        TexturedLocalGeometry in = u.intersection(new Ray(new Point3D(-5, 0, 0), x));
        assertEquals(-1, in.getX(), 1e-15);
        assertSame(sa, in.getSurface());
        assertEquals(2, id(in.getOutLocalTexture()));
        TexturedLocalGeometry out = u.intersection(in.spawnRay(x));
        assertEquals(2, out.getX(), 1e-15);
        assertSame(sb, out.getSurface());
        assertEquals(0, maxDiff(out.getNormal(), x), 1e-15);
        assertEquals(3, id(out.getInLocalTexture()));
        assertNull(u.intersection(out.spawnRay(x)));
        // along y at x = 0.25: A's surface at y = -sqrt(1 - 0.0625) is outside B
        TexturedLocalGeometry side = u.intersection(new Ray(new Point3D(0.25, -5, 0), new Vector3D(0, 1, 0)));
        assertEquals(-Math.sqrt(1 - 0.0625), side.getY(), 1e-15);
        assertSame(sa, side.getSurface());
        // shadows: A's far side x = 1 is hidden inside B; B's far side x = 2 is not
        assertFalse(u.intersects(new LightRay(Point3D.ORIGIN, x, RGB.WHITE, 1.5)));
        assertTrue(u.intersects(new LightRay(Point3D.ORIGIN, x, RGB.WHITE, 2.5)));
    }

    @Test
    void nearestHitOfTwoOverlappingSpheresIsTheAnalyticOne() {
        Random rnd = new Random(6004);
        int hits = 0;
        int misses = 0;
        for (int i = 0; i < 3000; i++) {
            Sphere[] s = overlappingSpheres(rnd);
            BasicTexturedForm[] leaves = {leaf(s[0], 10, 11), leaf(s[1], 20, 21)};
            Union u = new Union(List.of(leaves));
            Ray ray = i % 3 == 0 ? new Ray(randomPoint(rnd, 8), randomUnit(rnd))
                    : rayAt(rnd, s);
            CsgFixtures.Expected e = nearest(ray, s, true, -1);
            if (e == CsgFixtures.Expected.AMBIGUOUS) {
                continue;
            }
            TexturedLocalGeometry g = u.intersection(ray);
            if (e == CsgFixtures.Expected.NONE) {
                misses++;
                assertNull(g);
                continue;
            }
            hits++;
            checkHit(ray, s, leaves, e, g, 1e-12 * 30);
        }
        assertTrue(hits > 1500 && misses > 50, hits + " " + misses);
    }

    static void checkHit(Ray ray, Sphere[] s, BasicTexturedForm[] leaves, CsgFixtures.Expected e,
            TexturedLocalGeometry g, double tol) {
        assertNotNull(g, "expected a hit at " + e.t);
        assertEquals(e.t, param(ray.getOrigin(), ray.getDirection(), g), tol);
        Sphere hit = s[e.sphere];
        assertSame(hit, g.getSurface());
        assertEquals(0, maxDiff(g.getNormal(), scale(1 / hit.getRadius(), diff(g, hit.getCenter()))), 1e-12);
        assertEquals(id(leaves[e.sphere].getTextureIn().getLocalTexture(g)), id(g.getInLocalTexture()));
        assertEquals(id(leaves[e.sphere].getTextureOut().getLocalTexture(g)), id(g.getOutLocalTexture()));
    }

    @Test
    void reintersectionFromAUnionHitNeverFindsTheStartingPoint() {
        Random rnd = new Random(6005);
        int checked = 0;
        for (int i = 0; i < 1500; i++) {
            Sphere[] s = overlappingSpheres(rnd);
            BasicTexturedForm[] leaves = {leaf(s[0], 10, 11), leaf(s[1], 20, 21)};
            Union u = new Union(List.of(leaves));
            TexturedLocalGeometry start = u.intersection(rayAt(rnd, s));
            if (start == null) {
                continue;
            }
            int from = start.getSurface() == s[0] ? 0 : 1;
            for (int k = 0; k < 4; k++) {
                Ray ray = start.spawnRay(randomOnSide(rnd, start.getNormal(), k % 2 == 0 ? 1 : -1));
                TexturedLocalGeometry g = u.intersection(ray);
                if (g != null) {
                    assertTrue(param(start, ray.getDirection(), g) > 1e-9, "the start found again");
                }
                CsgFixtures.Expected e = nearest(ray, s, true, from);
                if (e == CsgFixtures.Expected.AMBIGUOUS) {
                    continue;
                }
                checked++;
                if (e == CsgFixtures.Expected.NONE) {
                    assertNull(g);
                } else {
                    // a nearly tangent chord of the starting sphere is known to ε scale / cos
                    double cos = Math.abs(dot(start.getNormal(), ray.getDirection()));
                    checkHit(ray, s, leaves, e, g, 1e-12 * 30 + 2e-15 * 30 / cos);
                }
            }
        }
        assertTrue(checked > 3000, "" + checked);
    }

    @Test
    void boundsHoldTheUnion() {
        Random rnd = new Random(6006);
        for (int i = 0; i < 500; i++) {
            BasicForm fa = new Sphere(randomPoint(rnd, 4), 0.3 + 2 * rnd.nextDouble());
            BasicForm fb = i % 2 == 0 ? new Sphere(randomPoint(rnd, 4), 0.3 + 2 * rnd.nextDouble())
                    : new org.raja.form.Cylinder(randomPoint(rnd, 4), new Vector3D(0, 0, 1), 0.3 + rnd.nextDouble());
            Union shape = new Union(List.of(leaf(fa, 1, 2), leaf(fb, 3, 4)));
            org.raja.shape.Bounds b = shape.bounds();
            for (int k = 0; k < 40; k++) {
                Point3D p = randomPoint(rnd, 7);
                if (shape.contains(p)) {
                    assertTrue(b.contains(p.getX(), p.getY(), p.getZ()), "a point of the shape outside its bounds");
                }
            }
        }
        // two spheres: the union's box is the union of the boxes, the lens' box their common part
        Union two = new Union(List.of(leaf(new Sphere(Point3D.ORIGIN, 1), 1, 2),
                leaf(new Sphere(new Point3D(1, 0, 0), 1), 3, 4)));
        assertEquals(-1, two.bounds().getMinX(), 0);
        assertEquals(2, two.bounds().getMaxX(), 0);
        assertEquals(1, two.bounds().getMaxY(), 0);
    }
}
