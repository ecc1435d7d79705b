package org.raja.form;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.raja.TestGeometry.diff;
import static org.raja.TestGeometry.dist;
import static org.raja.TestGeometry.dot;
import static org.raja.TestGeometry.exactSphereRoots;
import static org.raja.TestGeometry.maxDiff;
import static org.raja.TestGeometry.norm;
import static org.raja.TestGeometry.param;
import static org.raja.TestGeometry.randomInBall;
import static org.raja.TestGeometry.randomOnSide;
import static org.raja.TestGeometry.randomPoint;
import static org.raja.TestGeometry.randomUnit;
import static org.raja.TestGeometry.scale;
import static org.raja.TestGeometry.sphereRoots;
import static org.raja.TestGeometry.sub;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.geometry.LocalGeometry;

class SphereTest {

    /** A random sphere: centre in [-10, 10]^3, radius in [0.1, 5]. */
    private static Sphere randomSphere(Random rnd) {
        return new Sphere(randomPoint(rnd, 10), 0.1 + 4.9 * rnd.nextDouble());
    }

    /** A ray from outside the sphere aimed at a point well inside it. */
    private static Ray rayFromOutside(Random rnd, Sphere s) {
        Point3D c = s.getCenter();
        double r = s.getRadius();
        Vector3D u = randomUnit(rnd);
        double k = r * (1.5 + 8.5 * rnd.nextDouble());
        Point3D start = new Point3D(c.getX() + k * u.getX(), c.getY() + k * u.getY(), c.getZ() + k * u.getZ());
        Point3D target = randomInBall(rnd, c, 0.9 * r);
        return new Ray(start, diff(target, start));
    }

    @Test
    void constructorRejectsInvalidArguments() {
        Point3D c = new Point3D(1, 2, 3);
        assertThrows(IllegalArgumentException.class, () -> new Sphere(c, 0));
        assertThrows(IllegalArgumentException.class, () -> new Sphere(c, -0.0));
        assertThrows(IllegalArgumentException.class, () -> new Sphere(c, -1));
        assertThrows(IllegalArgumentException.class, () -> new Sphere(c, Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> new Sphere(c, Double.POSITIVE_INFINITY));
        assertThrows(IllegalArgumentException.class, () -> new Sphere(new Point3D(0, Double.NaN, 0), 1));
        assertThrows(IllegalArgumentException.class, () -> new Sphere(new Point3D(0, 0, Double.NEGATIVE_INFINITY), 1));
        assertThrows(IllegalArgumentException.class, () -> new Sphere(null, 1));
    }

    @Test
    void containmentClosedAndOpen() {
        Sphere s = new Sphere(new Point3D(0, 0, 0), 1);
        assertTrue(s.strictlyContains(Point3D.ORIGIN));
        assertTrue(s.contains(new Point3D(1, 0, 0)));
        assertFalse(s.strictlyContains(new Point3D(1, 0, 0)));
        assertTrue(s.contains(new Point3D(0, 0, -1)));
        assertFalse(s.strictlyContains(new Point3D(0, 0, -1)));
        assertFalse(s.contains(new Point3D(1.0000001, 0, 0)));
        assertTrue(s.strictlyContains(new Point3D(0.9999999, 0, 0)));
        Sphere t = new Sphere(new Point3D(2, 0, 0), 0.5);
        assertTrue(t.contains(new Point3D(2, 0.5, 0)));
        assertFalse(t.strictlyContains(new Point3D(2, 0.5, 0)));
    }

    @Test
    void hitsFromOutsideAtTheNearRoot() {
        Random rnd = new Random(2001);
        for (int i = 0; i < 2000; i++) {
            Sphere s = randomSphere(rnd);
            Ray ray = rayFromOutside(rnd, s);
            double[] roots = sphereRoots(ray.getOrigin(), ray.getDirection(), s.getCenter(), s.getRadius());
            LocalGeometry hit = s.intersection(ray);
            assertNotNull(hit);
            double scale = dist(ray.getOrigin(), s.getCenter()) + s.getRadius();
            assertEquals(roots[0], param(ray.getOrigin(), ray.getDirection(), hit), 1e-13 * scale);
            assertEquals(s.getRadius(), dist(hit, s.getCenter()), 1e-13 * scale);
            checkNormal(s, hit);
            assertTrue(dot(hit.getNormal(), ray.getDirection()) < 0, "outer normal faces the incoming ray");
        }
    }

    @Test
    void hitsFromInsideAtTheFarRoot() {
        Random rnd = new Random(2002);
        for (int i = 0; i < 2000; i++) {
            Sphere s = randomSphere(rnd);
            Point3D start = randomInBall(rnd, s.getCenter(), 0.95 * s.getRadius());
            Ray ray = new Ray(start, randomUnit(rnd));
            double[] roots = sphereRoots(start, ray.getDirection(), s.getCenter(), s.getRadius());
            LocalGeometry hit = s.intersection(ray);
            assertNotNull(hit);
            assertEquals(roots[1], param(start, ray.getDirection(), hit), 1e-13 * 20);
            checkNormal(s, hit);
            assertTrue(dot(hit.getNormal(), ray.getDirection()) > 0, "leaving: the normal points along the ray");
        }
    }

    private static void checkNormal(Sphere s, LocalGeometry hit) {
        Vector3D n = hit.getNormal();
        assertEquals(1, norm(n), 1e-15);
        Vector3D analytic = scale(1 / s.getRadius(), diff(hit, s.getCenter()));
        assertEquals(0, maxDiff(n, analytic), 1e-12);
        assertEquals(0, maxDiff(n, s.normal(hit)), 0);
    }

    @Test
    void rayMovingAwayOrPassingBesideMisses() {
        Sphere s = new Sphere(new Point3D(1, 1, 1), 1);
        assertNull(s.intersection(new Ray(new Point3D(4, 1, 1), new Vector3D(1, 0, 0))));
        assertNull(s.intersection(new Ray(new Point3D(4, 1, 1), new Vector3D(0, 1, 0))));
        assertNull(s.intersection(new Ray(new Point3D(-5, 2.0000001, 1), new Vector3D(1, 0, 0))));
    }

    @Test
    void tangentRayTouchesAtTheContactPointOrMisses() {
        Sphere s = new Sphere(Point3D.ORIGIN, 1);
        LocalGeometry hit = s.intersection(new Ray(new Point3D(-5, 1, 0), new Vector3D(1, 0, 0)));
        if (hit != null) {
            assertEquals(0, hit.getX(), 1e-15);
            assertEquals(1, hit.getY(), 0);
            assertEquals(0, hit.getZ(), 0);
        }
        // just beyond the tangent: a miss
        assertNull(s.intersection(new Ray(new Point3D(-5, 1 + 0x1p-40, 0), new Vector3D(1, 0, 0))));
    }

    @Test
    void grazingRayFindsTheShortChordAccurately() {
        Sphere s = new Sphere(Point3D.ORIGIN, 1);
        for (int k = 20; k <= 50; k += 5) {
            double h = 1 - Math.scalb(1.0, -k);
            double half = Math.sqrt((1 - h) * (1 + h)); // exact factors: 1 - h and 1 + h are exact
            LocalGeometry hit = s.intersection(new Ray(new Point3D(-5, h, 0), new Vector3D(1, 0, 0)));
            assertNotNull(hit, "h = 1 - 2^-" + k);
            // h*h necessarily rounds (by up to 2^-53), so the half chord sqrt(1 - h*h) is known
            // to about 0.6e-16 / half; x = -5 + t also rounds at ulp(5)
            double tol = 0.6e-16 / half + 4e-15;
            assertEquals(-half, hit.getX(), tol);
            // from the first point, the ray finds the other end of the chord
            LocalGeometry exit = s.intersection(hit.spawnRay(new Vector3D(1, 0, 0)));
            assertNotNull(exit);
            assertEquals(half, exit.getX(), 2 * tol);
        }
    }

    @Test
    void distantSphereKeepsItsDigits() {
        // The textbook b^2 - c loses every digit of the discriminant here; the hit must not.
        Sphere s = new Sphere(Point3D.ORIGIN, 1);
        for (double far : new double[] {1e4, 1e6, 1e8}) {
            LocalGeometry hit = s.intersection(new Ray(new Point3D(-far, 0.3, 0.2), new Vector3D(1, 0, 0)));
            assertNotNull(hit);
            double x = -Math.sqrt(1 - 0.3 * 0.3 - 0.2 * 0.2);
            assertEquals(x, hit.getX(), 4 * Math.ulp(far), "at distance " + far);
        }
    }

    @Test
    void hitPointsAreContainedButNotStrictlyWhateverRoundingSays() {
        Random rnd = new Random(2003);
        int outsideByArithmetic = 0;
        int insideByArithmetic = 0;
        for (int i = 0; i < 3000; i++) {
            Sphere s = randomSphere(rnd);
            Ray ray = i % 2 == 0 ? rayFromOutside(rnd, s)
                    : new Ray(randomInBall(rnd, s.getCenter(), s.getRadius() * 0.9), randomUnit(rnd));
            LocalGeometry hit = s.intersection(ray);
            assertNotNull(hit);
            assertTrue(s.contains(hit));
            assertFalse(s.strictlyContains(hit));
            Point3D plain = new Point3D(hit.getX(), hit.getY(), hit.getZ());
            if (!s.contains(plain)) {
                outsideByArithmetic++;
            } else if (s.strictlyContains(plain)) {
                insideByArithmetic++;
            }
        }
        assertTrue(outsideByArithmetic > 100 && insideByArithmetic > 100,
                "rounding puts hit points on both sides: " + outsideByArithmetic + " " + insideByArithmetic);
    }

    @Test
    void reintersectionFromAHitNeverFindsTheStartingPoint() {
        Random rnd = new Random(2004);
        for (int i = 0; i < 2000; i++) {
            Sphere s = randomSphere(rnd);
            Ray ray = i % 2 == 0 ? rayFromOutside(rnd, s)
                    : new Ray(randomInBall(rnd, s.getCenter(), s.getRadius() * 0.9), randomUnit(rnd));
            LocalGeometry hit = s.intersection(ray);
            Vector3D n = hit.getNormal();
            for (int k = 0; k < 4; k++) {
                // outwards: a sphere is convex, nothing more to find
                Vector3D out = randomOnSide(rnd, n, 1);
                assertNull(s.intersection(hit.spawnRay(out)), "outwards from " + hit);
                assertFalse(s.intersects(hit.spawnLightRay(out, RGB.WHITE, Double.POSITIVE_INFINITY)));
                // inwards: the other end of the chord, about 2 r |cos| away; exactly, the far
                // root of the quadratic from the (rounded) starting point
                Vector3D in = randomOnSide(rnd, n, -1);
                Ray inwards = hit.spawnRay(in);
                double cos = -dot(n, inwards.getDirection());
                double[] exact = exactSphereRoots(hit, inwards.getDirection(), s.getCenter(), s.getRadius());
                LocalGeometry again = s.intersection(inwards);
                assertNotNull(again, "inwards from " + hit + " along " + in);
                double t = param(hit, inwards.getDirection(), again);
                double scale = norm(diff(hit, Point3D.ORIGIN)) + s.getRadius();
                assertEquals(exact[1], t, 1e-13 + 2e-15 * scale / cos);
                assertEquals(2 * s.getRadius() * cos, t, 1e-12 + 2e-14 * scale / cos);
                assertTrue(t > s.getRadius() * cos, "clearly away from the start");
            }
        }
    }

    @Test
    void mirrorRayInsideASphereBouncesFromWallToWall() {
        Random rnd = new Random(2005);
        for (int i = 0; i < 300; i++) {
            Sphere s = randomSphere(rnd);
            double r = s.getRadius();
            Ray ray = new Ray(randomInBall(rnd, s.getCenter(), r * 0.9), randomUnit(rnd));
            LocalGeometry hit = s.intersection(ray);
            Vector3D d = ray.getDirection();
            for (int bounce = 0; bounce < 50; bounce++) {
                Vector3D n = hit.getNormal();
                assertTrue(dot(n, d) > 0, "from inside");
                Vector3D m = sub(d, scale(2 * dot(d, n), n)); // the mirror direction, inwards
                Ray mirror = hit.spawnRay(m);
                double expected = exactSphereRoots(hit, mirror.getDirection(), s.getCenter(), r)[1];
                double cos = -dot(n, mirror.getDirection());
                LocalGeometry next = s.intersection(mirror);
                assertNotNull(next, "bounce " + bounce);
                assertEquals(expected, param(hit, mirror.getDirection(), next), 1e-13 + 2e-15 * 30 / cos);
                assertEquals(r, dist(next, s.getCenter()), 1e-12 * 20);
                d = m.normalize();
                hit = next;
            }
        }
    }

    @Test
    void boundsHoldTheBallAndItsHitPoints() {
        Random rnd = new Random(2006);
        for (int i = 0; i < 2000; i++) {
            Sphere s = randomSphere(rnd);
            org.raja.shape.Bounds b = s.bounds();
            assertTrue(b.isFinite());
            Point3D p = randomInBall(rnd, s.getCenter(), s.getRadius());
            assertTrue(b.contains(p.getX(), p.getY(), p.getZ()));
            LocalGeometry hit = s.intersection(rayFromOutside(rnd, s));
            assertTrue(org.raja.TestGeometry.nearlyInside(b, hit, 1e-13), "hit " + hit + " outside " + b);
            // and the box is tight: its corners are at the radius along each axis
            assertEquals(s.getCenter().getX() + s.getRadius(), b.getMaxX(), 1e-14 * 20);
            assertEquals(s.getCenter().getZ() - s.getRadius(), b.getMinZ(), 1e-14 * 20);
        }
    }

    @Test
    void keepsTheBasicFormContract() {
        BasicFormContract.verify(new Sphere(new Point3D(1, -2, 0.5), 1.5), new Point3D(1, -2, 0.5), 1.5);
        BasicFormContract.verify(new Sphere(new Point3D(0, 0, 1e7), 1e-3), new Point3D(0, 0, 1e7), 1e-3);
    }
}
