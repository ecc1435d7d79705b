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
import static org.raja.TestGeometry.exactSphereRoots;
import static org.raja.TestGeometry.maxDiff;
import static org.raja.TestGeometry.param;
import static org.raja.TestGeometry.randomInBall;
import static org.raja.TestGeometry.randomOnSide;
import static org.raja.TestGeometry.randomPoint;
import static org.raja.TestGeometry.randomUnit;
import static org.raja.TestGeometry.scale;
import static org.raja.texturedform.CsgFixtures.id;
import static org.raja.texturedform.CsgFixtures.leaf;
import static org.raja.texturedform.CsgFixtures.randomForm;
import static org.raja.texturedform.CsgFixtures.samplePoints;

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
import org.raja.geometry.LocalGeometry;
import org.raja.geometry.TexturedLocalGeometry;

class ComplementTest {

    @Test
    void rejectsNull() {
        assertThrows(NullPointerException.class, () -> new Complement(null));
        BasicTexturedForm a = leaf(new Sphere(Point3D.ORIGIN, 1), 1, 2);
        assertSame(a, new Complement(a).getTexturedForm());
    }

    @Test
    void containmentIsTheClosureOfTheOutside() {
        Random rnd = new Random(8001);
        int boundary = 0;
        for (int i = 0; i < 400; i++) {
            BasicForm f = randomForm(rnd, i);
            BasicTexturedForm a = leaf(f, 1, 2);
            Complement c = new Complement(a);
            for (Point3D p : samplePoints(rnd, 10, f)) {
                assertEquals(!f.strictlyContains(p), c.contains(p));
                assertEquals(!f.contains(p), c.strictlyContains(p));
                if (p instanceof LocalGeometry) {
                    boundary++;
                    // a hit point of the form is on the complement's boundary too
                    assertTrue(c.contains(p));
                    assertFalse(c.strictlyContains(p));
                }
            }
        }
        assertTrue(boundary > 500, "" + boundary);
        Complement outside = new Complement(leaf(new Sphere(Point3D.ORIGIN, 1), 1, 2));
        assertFalse(outside.contains(Point3D.ORIGIN));
        assertTrue(outside.strictlyContains(new Point3D(2, 0, 0)));
        assertTrue(outside.contains(new Point3D(1, 0, 0)));
        assertFalse(outside.strictlyContains(new Point3D(1, 0, 0)));
    }

    @Test
    void complementOfComplementIsTheOriginal() {
        Random rnd = new Random(8002);
        for (int i = 0; i < 400; i++) {
            BasicForm fa = randomForm(rnd, i);
            BasicForm fb = randomForm(rnd, i + 1);
            TexturedForm[] shapes = {leaf(fa, 1, 2), new Union(List.of(leaf(fa, 1, 2), leaf(fb, 3, 4))),
                new Intersection(List.of(leaf(fa, 1, 2), new Complement(leaf(fb, 3, 4))))};
            TexturedForm original = shapes[i % shapes.length];
            Complement twice = new Complement(new Complement(original));
            for (Point3D p : samplePoints(rnd, 10, fa, fb)) {
                assertEquals(original.contains(p), twice.contains(p), "at " + p);
                assertEquals(original.strictlyContains(p), twice.strictlyContains(p), "at " + p);
            }
            Ray ray = new Ray(randomPoint(rnd, 6), randomUnit(rnd));
            TexturedLocalGeometry g = original.intersection(ray);
            TexturedLocalGeometry h = twice.intersection(ray);
            if (g == null) {
                assertNull(h);
                continue;
            }
            assertTrue(g.sameLocation(h));
            assertSame(g.getSurface(), h.getSurface());
            assertEquals(g.getNormal(), h.getNormal());
            assertEquals(id(g.getInLocalTexture()), id(h.getInLocalTexture()));
            assertEquals(id(g.getOutLocalTexture()), id(h.getOutLocalTexture()));
            assertEquals(g.isFlipped(), h.isFlipped());
        }
    }

    @Test
    void complementFlipsNormalsAndSwapsTextures() {
        Random rnd = new Random(8003);
        for (int i = 0; i < 1000; i++) {
            BasicForm f = randomForm(rnd, i);
            BasicTexturedForm a = leaf(f, 1, 2);
            Complement c = new Complement(a);
            Ray ray = new Ray(randomPoint(rnd, 6), randomUnit(rnd));
            TexturedLocalGeometry g = a.intersection(ray);
            TexturedLocalGeometry h = c.intersection(ray);
            if (g == null) {
                assertNull(h);
                continue;
            }
            assertNotNull(h);
            assertTrue(g.sameLocation(h), "same boundary point");
            assertSame(f, h.getSurface());
            assertEquals(0, maxDiff(h.getNormal(), g.getNormal().negate()), 0);
            assertEquals(0, maxDiff(h.getFormNormal(), f.normal(h)), 0);
            assertTrue(h.isFlipped());
            assertEquals(1, id(g.getInLocalTexture()));
            assertEquals(2, id(g.getOutLocalTexture()));
            assertEquals(2, id(h.getInLocalTexture()), "the complement's inside is the form's outside");
            assertEquals(1, id(h.getOutLocalTexture()));
        }
    }

    @Test
    void complementOfASphereByHand() {
        Sphere s = new Sphere(new Point3D(1, 0, 0), 2);
        Complement c = new Complement(leaf(s, 1, 2));
        // from the centre (outside the complement) the first boundary is x = 3, normal -x
        TexturedLocalGeometry g = c.intersection(new Ray(new Point3D(1, 0, 0), new Vector3D(1, 0, 0)));
        assertEquals(3, g.getX(), 1e-15);
        assertEquals(0, maxDiff(g.getNormal(), new Vector3D(-1, 0, 0)), 1e-15);
        // from inside the complement, towards the sphere: entering the sphere = leaving the complement
        TexturedLocalGeometry h = c.intersection(new Ray(new Point3D(10, 0, 0), new Vector3D(-1, 0, 0)));
        assertEquals(3, h.getX(), 1e-15);
        assertTrue(dot(h.getNormal(), new Vector3D(-1, 0, 0)) > 0, "leaving the complement's region");
        assertTrue(c.intersects(new LightRay(new Point3D(10, 0, 0), new Vector3D(-1, 0, 0), RGB.WHITE, 7.5)));
        assertFalse(c.intersects(new LightRay(new Point3D(10, 0, 0), new Vector3D(-1, 0, 0), RGB.WHITE, 6.5)));
        assertFalse(c.intersects(new LightRay(new Point3D(10, 0, 0), new Vector3D(1, 0, 0), RGB.WHITE,
                Double.POSITIVE_INFINITY)));
    }

    @Test
    void reintersectionThroughAComplementNeverFindsTheStartingPoint() {
        Random rnd = new Random(8004);
        for (int i = 0; i < 1500; i++) {
            Point3D centre = randomPoint(rnd, 5);
            double r = 0.2 + 3 * rnd.nextDouble();
            Sphere s = new Sphere(centre, r);
            Complement c = new Complement(leaf(s, 1, 2));
            Ray first = i % 2 == 0 ? new Ray(randomInBall(rnd, centre, 0.9 * r), randomUnit(rnd))
                    : new Ray(randomPoint(rnd, 30), diff(randomInBall(rnd, centre, 0.9 * r), randomPoint(rnd, 30)));
            TexturedLocalGeometry hit = c.intersection(first);
            if (hit == null) {
                assertFalse(s.strictlyContains(first.getOrigin()), "from inside the sphere there is always a hit");
                continue;
            }
            Vector3D sphereNormal = scale(1 / r, diff(hit, centre));
            assertEquals(0, maxDiff(hit.getNormal(), sphereNormal.negate()), 1e-12);
            for (int k = 0; k < 4; k++) {
                // away from the sphere: into the complement's region, which is never left again
                Vector3D away = randomOnSide(rnd, sphereNormal, 1);
                assertNull(c.intersection(hit.spawnRay(away)));
                assertFalse(c.intersects(hit.spawnLightRay(away, RGB.WHITE, Double.POSITIVE_INFINITY)));
                // into the sphere: the far end of the chord, the only other boundary point
                Ray in = hit.spawnRay(randomOnSide(rnd, sphereNormal, -1));
                double cos = -dot(sphereNormal, in.getDirection());
                double[] exact = exactSphereRoots(hit, in.getDirection(), centre, r);
                TexturedLocalGeometry again = c.intersection(in);
                assertNotNull(again);
                double t = param(hit, in.getDirection(), again);
                assertEquals(exact[1], t, 1e-13 + 2e-15 * 40 / cos);
                assertTrue(t > r * cos, "clearly away from the start");
                assertTrue(dot(again.getNormal(), in.getDirection()) < 0, "re-entering the complement");
            }
        }
    }
}
