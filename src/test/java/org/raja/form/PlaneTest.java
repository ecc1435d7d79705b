package org.raja.form;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.raja.TestGeometry.diff;
import static org.raja.TestGeometry.dot;
import static org.raja.TestGeometry.maxDiff;
import static org.raja.TestGeometry.norm;
import static org.raja.TestGeometry.param;
import static org.raja.TestGeometry.randomOnSide;
import static org.raja.TestGeometry.randomPoint;
import static org.raja.TestGeometry.randomUnit;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.raja.LightRay;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.geometry.LocalGeometry;

class PlaneTest {

    @Test
    void constructorRejectsInvalidArguments() {
        Point3D o = new Point3D(1, 2, 3);
        assertThrows(IllegalArgumentException.class, () -> new Plane(o, Vector3D.ZERO));
        assertThrows(IllegalArgumentException.class, () -> new Plane(o, new Vector3D(Double.NaN, 0, 1)));
        assertThrows(IllegalArgumentException.class, () -> new Plane(o, new Vector3D(Double.POSITIVE_INFINITY, 0, 0)));
        assertThrows(IllegalArgumentException.class, () -> new Plane(new Point3D(Double.NaN, 0, 0), new Vector3D(0, 0, 1)));
        assertThrows(IllegalArgumentException.class, () -> new Plane(null, new Vector3D(0, 0, 1)));
        assertThrows(IllegalArgumentException.class, () -> new Plane(o, null));
    }

    @Test
    void normalIsNormalised() {
        Plane p = new Plane(Point3D.ORIGIN, new Vector3D(0, 3, 4));
        assertEquals(0, maxDiff(p.getNormal(), new Vector3D(0, 0.6, 0.8)), 1e-16);
        // a tiny and a huge normal keep their direction
        assertEquals(0, maxDiff(new Plane(Point3D.ORIGIN, new Vector3D(0, 3e-300, 4e-300)).getNormal(),
                new Vector3D(0, 0.6, 0.8)), 1e-15);
        assertEquals(0, maxDiff(new Plane(Point3D.ORIGIN, new Vector3D(0, 3e300, 4e300)).getNormal(),
                new Vector3D(0, 0.6, 0.8)), 1e-15);
    }

    @Test
    void containmentClosedAndOpen() {
        Plane p = new Plane(new Point3D(0, 0, 2), new Vector3D(0, 0, 5));
        assertTrue(p.contains(new Point3D(7, -3, 1)));
        assertTrue(p.strictlyContains(new Point3D(7, -3, 1)));
        assertTrue(p.contains(new Point3D(7, -3, 2))); // on the boundary
        assertFalse(p.strictlyContains(new Point3D(7, -3, 2)));
        assertFalse(p.contains(new Point3D(7, -3, 2.0000001)));
        assertFalse(p.strictlyContains(new Point3D(7, -3, 2.0000001)));
        assertTrue(p.strictlyContains(new Point3D(1e300, 0, -1e300)));
    }

    @Test
    void hitsFromBothSidesAtTheAnalyticDistance() {
        Random rnd = new Random(1001);
        int outside = 0;
        int inside = 0;
        for (int i = 0; i < 2000; i++) {
            Point3D o = randomPoint(rnd, 10);
            Vector3D n = randomUnit(rnd);
            Plane plane = new Plane(o, n.scale(0.1 + 10 * rnd.nextDouble()));
            Point3D start = randomPoint(rnd, 20);
            Vector3D d = randomUnit(rnd);
            double h = dot(diff(start, o), n); // signed height above the plane
            double nd = dot(n, d);
            LocalGeometry hit = plane.intersection(new Ray(start, d));
            if (Math.abs(nd) < 1e-3 || Math.abs(h) < 1e-6) {
                continue;
            }
            if (h * nd > 0) {
                assertNull(hit, "ray moving away from the plane");
                continue;
            }
            assertNotNull(hit);
            double expected = -h / nd;
            double t = param(start, d, hit);
            assertEquals(expected, t, 1e-10 * Math.max(1, expected));
            assertEquals(0, dot(diff(hit, o), n), 1e-14 * (40 + expected));
            Vector3D normal = hit.getNormal();
            assertEquals(0, maxDiff(normal, n), 1e-15);
            assertEquals(1, norm(normal), 1e-15);
            if (h > 0) {
                outside++;
                assertTrue(dot(normal, d) < 0);
            } else {
                inside++;
                assertTrue(dot(normal, d) > 0);
            }
        }
        assertTrue(outside > 300 && inside > 300, outside + " " + inside);
    }

    @Test
    void parallelRayMissesAndLightRayStopsAtTheLight() {
        Plane plane = new Plane(Point3D.ORIGIN, new Vector3D(0, 0, 1));
        assertNull(plane.intersection(new Ray(new Point3D(0, 0, 1), new Vector3D(1, 1, 0))));
        assertNull(plane.intersection(new Ray(new Point3D(0, 0, -1), new Vector3D(1, 0, 0))));
        // a light ray down to z = 0 from z = 2: the plane lies at distance 2
        Point3D from = new Point3D(0, 0, 2);
        assertTrue(plane.intersects(new LightRay(from, new Vector3D(0, 0, -1), RGB.WHITE, 2.5)));
        assertFalse(plane.intersects(new LightRay(from, new Vector3D(0, 0, -1), RGB.WHITE, 1.5)));
        assertFalse(plane.intersects(new LightRay(from, new Vector3D(0, 0, -1), RGB.WHITE, 2.0)), "strictly before");
        assertTrue(plane.intersects(new LightRay(from, new Vector3D(0, 0, -1), RGB.WHITE, Double.POSITIVE_INFINITY)));
    }

    @Test
    void hitPointsAreContainedButNotStrictlyWhateverRoundingSays() {
        Random rnd = new Random(1002);
        int arithmeticDisagrees = 0;
        int hits = 0;
        for (int i = 0; i < 3000; i++) {
            Point3D o = randomPoint(rnd, 100);
            Vector3D n = randomUnit(rnd);
            Plane plane = new Plane(o, n);
            LocalGeometry hit = plane.intersection(new Ray(randomPoint(rnd, 100), randomUnit(rnd)));
            if (hit == null) {
                continue;
            }
            hits++;
            assertTrue(plane.contains(hit));
            assertFalse(plane.strictlyContains(hit));
            Point3D plain = new Point3D(hit.getX(), hit.getY(), hit.getZ());
            if (!plane.contains(plain) || plane.strictlyContains(plain)) {
                arithmeticDisagrees++;
            }
        }
        assertTrue(hits > 1000);
        // rounding really puts the plain points off the plane: identity is what decides
        assertTrue(arithmeticDisagrees > hits / 10, arithmeticDisagrees + " of " + hits);
    }

    @Test
    void aRayStartingOnAPlaneNeverHitsThatPlane() {
        Random rnd = new Random(1003);
        for (int i = 0; i < 2000; i++) {
            Point3D o = randomPoint(rnd, 1000);
            Vector3D n = randomUnit(rnd);
            Plane plane = new Plane(o, n);
            Point3D start = randomPoint(rnd, 1000);
            Vector3D d = randomUnit(rnd);
            LocalGeometry hit = plane.intersection(new Ray(start, d));
            if (hit == null) {
                continue;
            }
            for (int k = 0; k < 4; k++) {
                Vector3D dir = randomOnSide(rnd, n, k % 2 == 0 ? 1 : -1);
                Ray again = hit.spawnRay(dir);
                assertNull(plane.intersection(again), "from " + hit + " towards " + dir);
                assertFalse(plane.intersects(hit.spawnLightRay(dir, RGB.WHITE, Double.POSITIVE_INFINITY)));
            }
            // a parallel plane one unit above is still found, at the analytic distance
            Plane above = new Plane(new Point3D(o.getX() + n.getX(), o.getY() + n.getY(), o.getZ() + n.getZ()), n);
            Vector3D up = randomOnSide(rnd, n, 1);
            double c = dot(up, n);
            if (c > 1e-3) {
                LocalGeometry h2 = above.intersection(hit.spawnRay(up));
                assertNotNull(h2);
                assertEquals(1 / c, param(hit, up, h2), 1e-9 / c * 1000);
            }
        }
    }

    @Test
    void boundsHoldTheHalfSpace() {
        Random rnd = new Random(1004);
        Vector3D[] axes = {new Vector3D(0, 0, 2), new Vector3D(0, 0, -1), new Vector3D(0, 3, 0),
            new Vector3D(0, -1, 0), new Vector3D(1, 0, 0), new Vector3D(-1, 0, 0), new Vector3D(1, 1, 0)};
        for (int i = 0; i < 3000; i++) {
            Vector3D n = axes[i % axes.length];
            Plane plane = new Plane(randomPoint(rnd, 10), n);
            org.raja.shape.Bounds b = plane.bounds();
            Point3D p = randomPoint(rnd, 1e6);
            if (plane.contains(p)) {
                assertTrue(b.contains(p.getX(), p.getY(), p.getZ()), p + " in " + plane + " but not in " + b);
            }
            LocalGeometry hit = plane.intersection(new Ray(randomPoint(rnd, 20), randomUnit(rnd)));
            if (hit != null) {
                assertTrue(org.raja.TestGeometry.nearlyInside(b, hit, 1e-13), hit + " outside " + b);
            }
        }
        // an axis-aligned half-space is bounded on one side
        org.raja.shape.Bounds up = new Plane(new Point3D(0, 0, 2), new Vector3D(0, 0, 1)).bounds();
        assertEquals(2, up.getMaxZ(), 0);
        assertFalse(up.contains(0, 0, 2.5));
        assertTrue(up.contains(0, 0, -1e300));
    }

    @Test
    void keepsTheBasicFormContract() {
        BasicFormContract.verify(new Plane(new Point3D(0.5, -1, 2), new Vector3D(1, 2, -2)), new Point3D(0.5, -1, 2), 1);
        BasicFormContract.verify(new Plane(new Point3D(1e6, 0, 0), new Vector3D(0, 0, 1)), new Point3D(1e6, 0, 0), 1e3);
    }
}
