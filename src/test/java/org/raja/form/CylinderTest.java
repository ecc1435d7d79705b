package org.raja.form;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.raja.TestGeometry.diff;
import static org.raja.TestGeometry.dot;
import static org.raja.TestGeometry.exactCylinderRoots;
import static org.raja.TestGeometry.maxDiff;
import static org.raja.TestGeometry.norm;
import static org.raja.TestGeometry.param;
import static org.raja.TestGeometry.randomOnSide;
import static org.raja.TestGeometry.randomPoint;
import static org.raja.TestGeometry.randomUnit;
import static org.raja.TestGeometry.scale;
import static org.raja.TestGeometry.sub;
import static org.raja.TestGeometry.tangent;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.geometry.LocalGeometry;

class CylinderTest {

    private static Cylinder randomCylinder(Random rnd) {
        return new Cylinder(randomPoint(rnd, 10), randomUnit(rnd).scale(0.5 + rnd.nextDouble()),
                0.1 + 4.9 * rnd.nextDouble());
    }

    /** The part of {@code v} perpendicular to the unit axis {@code a}. */
    private static Vector3D perp(Vector3D v, Vector3D a) {
        return sub(v, scale(dot(v, a), a));
    }

    /** A ray from outside aimed at a point well inside, not nearly parallel to the axis. */
    private static Ray rayFromOutside(Random rnd, Cylinder c) {
        Vector3D a = c.getDirection();
        double r = c.getRadius();
        Point3D o = c.getOrigin();
        Vector3D side = tangent(rnd, a);
        double k = r * (1.5 + 8.5 * rnd.nextDouble());
        double along = 20 * (2 * rnd.nextDouble() - 1);
        Point3D start = new Point3D(o.getX() + k * side.getX() + along * a.getX(),
                o.getY() + k * side.getY() + along * a.getY(), o.getZ() + k * side.getZ() + along * a.getZ());
        Vector3D w = tangent(rnd, a);
        double inR = 0.9 * r * rnd.nextDouble();
        double along2 = along + 5 * (2 * rnd.nextDouble() - 1);
        Point3D target = new Point3D(o.getX() + inR * w.getX() + along2 * a.getX(),
                o.getY() + inR * w.getY() + along2 * a.getY(), o.getZ() + inR * w.getZ() + along2 * a.getZ());
        return new Ray(start, diff(target, start));
    }

    private static Ray rayFromInside(Random rnd, Cylinder c) {
        Vector3D a = c.getDirection();
        Point3D o = c.getOrigin();
        Vector3D w = tangent(rnd, a);
        double inR = 0.95 * c.getRadius() * rnd.nextDouble();
        double along = 20 * (2 * rnd.nextDouble() - 1);
        Point3D start = new Point3D(o.getX() + inR * w.getX() + along * a.getX(),
                o.getY() + inR * w.getY() + along * a.getY(), o.getZ() + inR * w.getZ() + along * a.getZ());
        Vector3D d;
        do {
            d = randomUnit(rnd);
        } while (norm(perp(d, a)) < 0.05);
        return new Ray(start, d);
    }

    @Test
    void constructorRejectsInvalidArguments() {
        Point3D o = new Point3D(1, 2, 3);
        Vector3D z = new Vector3D(0, 0, 1);
        assertThrows(IllegalArgumentException.class, () -> new Cylinder(o, z, 0));
        assertThrows(IllegalArgumentException.class, () -> new Cylinder(o, z, -2));
        assertThrows(IllegalArgumentException.class, () -> new Cylinder(o, z, Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> new Cylinder(o, z, Double.POSITIVE_INFINITY));
        assertThrows(IllegalArgumentException.class, () -> new Cylinder(o, Vector3D.ZERO, 1));
        assertThrows(IllegalArgumentException.class, () -> new Cylinder(o, new Vector3D(0, Double.NaN, 1), 1));
        assertThrows(IllegalArgumentException.class, () -> new Cylinder(new Point3D(Double.NaN, 0, 0), z, 1));
        assertThrows(IllegalArgumentException.class, () -> new Cylinder(null, z, 1));
        assertEquals(1, norm(new Cylinder(o, new Vector3D(0, 0, 7), 1).getDirection()), 1e-16);
    }

    @Test
    void containmentClosedAndOpen() {
        Cylinder c = new Cylinder(new Point3D(0, 0, 0), new Vector3D(0, 0, 3), 1);
        assertTrue(c.strictlyContains(new Point3D(0.5, 0, 100)));
        assertTrue(c.strictlyContains(new Point3D(0, 0, -1e10)));
        assertTrue(c.contains(new Point3D(1, 0, 5)));
        assertFalse(c.strictlyContains(new Point3D(1, 0, 5)));
        assertTrue(c.contains(new Point3D(0, -1, -7)));
        assertFalse(c.strictlyContains(new Point3D(0, -1, -7)));
        assertFalse(c.contains(new Point3D(1.0000001, 0, 0)));
        assertFalse(c.contains(new Point3D(0.8, 0.8, 0)));
    }

    @Test
    void hitsFromOutsideAndInsideAtTheAnalyticRoots() {
        Random rnd = new Random(3001);
        for (int i = 0; i < 2000; i++) {
            Cylinder c = randomCylinder(rnd);
            boolean fromOutside = i % 2 == 0;
            Ray ray = fromOutside ? rayFromOutside(rnd, c) : rayFromInside(rnd, c);
            double[] roots = exactCylinderRoots(ray.getOrigin(), ray.getDirection(), c.getOrigin(), c.getDirection(),
                    c.getRadius());
            LocalGeometry hit = c.intersection(ray);
            assertNotNull(hit);
            double t = param(ray.getOrigin(), ray.getDirection(), hit);
            double sin = norm(perp(ray.getDirection(), c.getDirection()));
            double tol = 1e-13 * 40 / sin;
            assertEquals(fromOutside ? roots[0] : roots[1], t, tol);
            Vector3D n = hit.getNormal();
            assertEquals(1, norm(n), 1e-15);
            Vector3D w = perp(diff(hit, c.getOrigin()), c.getDirection());
            assertEquals(c.getRadius(), norm(w), 1e-12 * 40);
            assertEquals(0, maxDiff(n, scale(1 / norm(w), w)), 1e-12);
            assertEquals(0, dot(n, c.getDirection()), 4e-15 * 40 / c.getRadius(), "normal perpendicular to the axis");
            if (fromOutside) {
                assertTrue(dot(n, ray.getDirection()) < 0);
            } else {
                assertTrue(dot(n, ray.getDirection()) > 0);
            }
            assertTrue(c.contains(hit));
            assertFalse(c.strictlyContains(hit));
        }
    }

    @Test
    void rayParallelToTheAxisMisses() {
        Cylinder c = new Cylinder(new Point3D(1, 2, 3), new Vector3D(0, 0, 1), 2);
        assertNull(c.intersection(new Ray(new Point3D(1.5, 2, 0), new Vector3D(0, 0, 1)))); // inside
        assertNull(c.intersection(new Ray(new Point3D(1.5, 2, 0), new Vector3D(0, 0, -1))));
        assertNull(c.intersection(new Ray(new Point3D(10, 2, 0), new Vector3D(0, 0, 1)))); // outside
        assertNull(c.intersection(new Ray(new Point3D(3, 2, 0), new Vector3D(0, 0, 1)))); // on the surface
    }

    @Test
    void slantedRayThroughTheAxisHitsAtTheAnalyticDistance() {
        // axis z, radius 2; from (-10, 0, 0) towards (1, 0, 1): the wall x = -2 is 8 away in x
        Cylinder c = new Cylinder(Point3D.ORIGIN, new Vector3D(0, 0, 1), 2);
        Ray ray = new Ray(new Point3D(-10, 0, 0), new Vector3D(1, 0, 1));
        LocalGeometry hit = c.intersection(ray);
        assertEquals(8 * Math.sqrt(2), param(ray.getOrigin(), ray.getDirection(), hit), 1e-13);
        assertEquals(0, maxDiff(hit.getNormal(), new Vector3D(-1, 0, 0)), 1e-15);
        LocalGeometry exit = c.intersection(hit.spawnRay(ray.getDirection()));
        assertEquals(4 * Math.sqrt(2), param(hit, ray.getDirection(), exit), 1e-13);
        assertEquals(0, maxDiff(exit.getNormal(), new Vector3D(1, 0, 0)), 1e-15);
        assertNull(c.intersection(exit.spawnRay(ray.getDirection())));
    }

    @Test
    void tangentAndGrazingRays() {
        Cylinder c = new Cylinder(Point3D.ORIGIN, new Vector3D(0, 0, 1), 1);
        LocalGeometry touch = c.intersection(new Ray(new Point3D(-5, 1, 3), new Vector3D(1, 0, 0.5)));
        if (touch != null) {
            assertEquals(0, touch.getX(), 1e-15);
            assertEquals(1, touch.getY(), 1e-15);
        }
        assertNull(c.intersection(new Ray(new Point3D(-5, 1 + 0x1p-40, 3), new Vector3D(1, 0, 0))));
        for (int k = 20; k <= 50; k += 5) {
            double h = 1 - Math.scalb(1.0, -k);
            double half = Math.sqrt((1 - h) * (1 + h));
            LocalGeometry hit = c.intersection(new Ray(new Point3D(-5, h, 7), new Vector3D(1, 0, 0)));
            assertNotNull(hit, "h = 1 - 2^-" + k);
            double tol = 0.6e-16 / half + 4e-15;
            assertEquals(-half, hit.getX(), tol);
            LocalGeometry exit = c.intersection(hit.spawnRay(new Vector3D(1, 0, 0)));
            assertNotNull(exit);
            assertEquals(half, exit.getX(), 2 * tol);
        }
    }

    @Test
    void hitPointsAreContainedButNotStrictlyWhateverRoundingSays() {
        Random rnd = new Random(3002);
        int off = 0;
        for (int i = 0; i < 3000; i++) {
            Cylinder c = randomCylinder(rnd);
            LocalGeometry hit = c.intersection(i % 2 == 0 ? rayFromOutside(rnd, c) : rayFromInside(rnd, c));
            assertTrue(c.contains(hit));
            assertFalse(c.strictlyContains(hit));
            Point3D plain = new Point3D(hit.getX(), hit.getY(), hit.getZ());
            if (!c.contains(plain) || c.strictlyContains(plain)) {
                off++;
            }
        }
        assertTrue(off > 300, "rounding puts hit points off the surface: " + off);
    }

    @Test
    void reintersectionFromAHitNeverFindsTheStartingPoint() {
        Random rnd = new Random(3003);
        for (int i = 0; i < 2000; i++) {
            Cylinder c = randomCylinder(rnd);
            LocalGeometry hit = c.intersection(i % 2 == 0 ? rayFromOutside(rnd, c) : rayFromInside(rnd, c));
            Vector3D n = hit.getNormal();
            for (int k = 0; k < 4; k++) {
                Vector3D out = randomOnSide(rnd, n, 1);
                assertNull(c.intersection(hit.spawnRay(out)), "outwards: the cylinder is convex");
                assertFalse(c.intersects(hit.spawnLightRay(out, RGB.WHITE, Double.POSITIVE_INFINITY)));
                Ray in = hit.spawnRay(randomOnSide(rnd, n, -1));
                Vector3D d = in.getDirection();
                LocalGeometry again = c.intersection(in);
                assertNotNull(again);
                double t = param(hit, d, again);
                double[] exact = exactCylinderRoots(hit, d, c.getOrigin(), c.getDirection(), c.getRadius());
                double sin = norm(perp(d, c.getDirection()));
                double cos = -dot(n, d);
                double tol = 1e-13 / sin + 2e-15 * 60 / (cos * sin);
                assertEquals(exact[1], t, tol);
                // and that far root is the chord 2 r cos / sin^2 of the analytic surface
                assertEquals(2 * c.getRadius() * cos / (sin * sin), t, 10 * tol);
                assertTrue(t > 0);
            }
        }
    }

    @Test
    void boundsHoldTheCylinder() {
        Random rnd = new Random(3004);
        Vector3D[] axes = {new Vector3D(0, 0, 1), new Vector3D(0, -2, 0), new Vector3D(3, 0, 0), new Vector3D(1, 1, 0),
            new Vector3D(1, 2, 3)};
        for (int i = 0; i < 3000; i++) {
            Cylinder c = new Cylinder(randomPoint(rnd, 10), axes[i % axes.length], 0.1 + 3 * rnd.nextDouble());
            org.raja.shape.Bounds b = c.bounds();
            Point3D p = randomPoint(rnd, 20);
            if (c.contains(p)) {
                assertTrue(b.contains(p.getX(), p.getY(), p.getZ()), p + " in " + c + " but not in " + b);
            }
            LocalGeometry hit = c.intersection(i % 2 == 0 ? rayFromOutside(rnd, c) : rayFromInside(rnd, c));
            assertTrue(org.raja.TestGeometry.nearlyInside(b, hit, 1e-13), hit + " outside " + b);
        }
        org.raja.shape.Bounds z = new Cylinder(new Point3D(1, 2, 3), new Vector3D(0, 0, 5), 2).bounds();
        assertEquals(-1, z.getMinX(), 0);
        assertEquals(4, z.getMaxY(), 0);
        assertEquals(Double.POSITIVE_INFINITY, z.getMaxZ());
    }

    @Test
    void keepsTheBasicFormContract() {
        BasicFormContract.verify(new Cylinder(new Point3D(0, 1, 0), new Vector3D(1, 1, 3), 0.75), new Point3D(0, 1, 0), 1);
    }
}
