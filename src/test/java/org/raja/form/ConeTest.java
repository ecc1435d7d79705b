package org.raja.form;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.raja.TestGeometry.diff;
import static org.raja.TestGeometry.dot;
import static org.raja.TestGeometry.exactConeRoots;
import static org.raja.TestGeometry.maxDiff;
import static org.raja.TestGeometry.norm;
import static org.raja.TestGeometry.param;
import static org.raja.TestGeometry.plus;
import static org.raja.TestGeometry.randomOnSide;
import static org.raja.TestGeometry.randomPoint;
import static org.raja.TestGeometry.randomUnit;
import static org.raja.TestGeometry.scale;
import static org.raja.TestGeometry.sub;
import static org.raja.TestGeometry.unit;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.geometry.LocalGeometry;

class ConeTest {
    private static final Vector3D Z = new Vector3D(0, 0, 1);

    private static Cone randomCone(Random rnd) {
        return new Cone(randomPoint(rnd, 10), randomUnit(rnd).scale(0.5 + rnd.nextDouble()),
                0.15 + 1.2 * rnd.nextDouble());
    }

    /** |f·a| - cos |f|: positive strictly inside the double cone. */
    private static double excess(Cone c, Point3D p) {
        Vector3D f = diff(p, c.getOrigin());
        return Math.abs(dot(f, c.getDirection())) - Math.cos(c.getAngle()) * norm(f);
    }

    /** The original's outer normal of the cone: cot α û ∓ csc α a, minus where û·a ≥ 0. */
    private static Vector3D modelNormal(Cone c, Point3D p) {
        double alpha = c.getAngle();
        Vector3D a = c.getDirection();
        Vector3D u = unit(diff(p, c.getOrigin()));
        double sign = dot(u, a) >= 0 ? -1 : 1;
        return plus(scale(1 / Math.tan(alpha), u), scale(sign / Math.sin(alpha), a));
    }

    /** The gradient of cos²|f|² - (f·a)² (positive outside), normalised: the analytic outer normal. */
    private static Vector3D gradientNormal(Cone c, Point3D p) {
        Vector3D f = diff(p, c.getOrigin());
        Vector3D a = c.getDirection();
        double cos = Math.cos(c.getAngle());
        return unit(sub(scale(cos * cos, f), scale(dot(f, a), a)));
    }

    private static void checkNormal(Cone c, LocalGeometry hit) {
        Vector3D n = hit.getNormal();
        Vector3D f = diff(hit, c.getOrigin());
        Vector3D u = unit(f);
        assertEquals(1, norm(n), 1e-12, "unit up to rounding");
        assertEquals(0, dot(n, u), 1e-10, "perpendicular to the generator");
        assertEquals(0, maxDiff(n, modelNormal(c, hit)), 1e-12);
        assertEquals(0, maxDiff(n, gradientNormal(c, hit)), 1e-9);
        Vector3D away = sub(f, scale(dot(f, c.getDirection()), c.getDirection()));
        assertTrue(dot(n, away) > 0, "pointing away from the axis");
    }

    @Test
    void constructorRejectsInvalidArguments() {
        Point3D o = new Point3D(1, 2, 3);
        for (double bad : new double[] {0, -0.0, -0.3, Math.PI / 2, 2, Math.PI, Double.NaN,
            Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY}) {
            assertThrows(IllegalArgumentException.class, () -> new Cone(o, Z, bad), "angle " + bad);
        }
        assertThrows(IllegalArgumentException.class, () -> new Cone(o, Vector3D.ZERO, 0.5));
        assertThrows(IllegalArgumentException.class, () -> new Cone(o, new Vector3D(Double.NaN, 0, 1), 0.5));
        assertThrows(IllegalArgumentException.class, () -> new Cone(new Point3D(0, 0, Double.NaN), Z, 0.5));
        assertThrows(IllegalArgumentException.class, () -> new Cone(null, Z, 0.5));
        // the open interval's inner edges are accepted
        new Cone(o, Z, Math.nextUp(0.0));
        new Cone(o, Z, Math.nextDown(Math.PI / 2));
    }

    @Test
    void containmentOfTheDoubleCone() {
        Cone c = new Cone(new Point3D(1, 1, 1), new Vector3D(0, 0, 2), 0.5);
        assertTrue(c.strictlyContains(new Point3D(1, 1, 5)), "upper nappe");
        assertTrue(c.strictlyContains(new Point3D(1, 1, -5)), "lower nappe");
        assertTrue(c.contains(new Point3D(1, 1, 1)), "the apex is a boundary point");
        assertFalse(c.strictlyContains(new Point3D(1, 1, 1)));
        assertFalse(c.contains(new Point3D(2, 1, 1)), "beside the apex");
        double r = 4 * Math.tan(0.5); // the radius of the upper nappe 4 above the apex
        assertTrue(c.strictlyContains(new Point3D(1 + 0.99 * r, 1, 5)));
        assertFalse(c.contains(new Point3D(1 + 1.01 * r, 1, 5)));
        assertFalse(c.contains(new Point3D(1, 1 - 1.01 * r, -3)));
    }

    @Test
    void horizontalRayCrossesOneNappeAtTheAnalyticPoints() {
        for (double alpha : new double[] {0.2, Math.PI / 6, Math.PI / 4, 1.0, 1.4}) {
            double h = 2;
            Cone c = new Cone(Point3D.ORIGIN, Z, alpha);
            double x = h * Math.tan(alpha);
            double far = x + 10;
            Ray ray = new Ray(new Point3D(-far, 0, h), new Vector3D(1, 0, 0));
            LocalGeometry in = c.intersection(ray);
            assertNotNull(in);
            assertEquals(10, param(ray.getOrigin(), ray.getDirection(), in), 1e-13 * far);
            assertEquals(0, maxDiff(in.getNormal(), new Vector3D(-Math.cos(alpha), 0, -Math.sin(alpha))), 1e-12);
            checkNormal(c, in);
            LocalGeometry out = c.intersection(in.spawnRay(ray.getDirection()));
            assertNotNull(out);
            assertEquals(2 * x, param(in, ray.getDirection(), out), 1e-13 * far);
            assertEquals(0, maxDiff(out.getNormal(), new Vector3D(Math.cos(alpha), 0, -Math.sin(alpha))), 1e-12);
            assertNull(c.intersection(out.spawnRay(ray.getDirection())));
            // the same ray below the apex crosses the lower nappe: normals point up there
            LocalGeometry low = c.intersection(new Ray(new Point3D(-far, 0, -h), new Vector3D(1, 0, 0)));
            assertEquals(0, maxDiff(low.getNormal(), new Vector3D(-Math.cos(alpha), 0, Math.sin(alpha))), 1e-12);
            checkNormal(c, low);
        }
    }

    @Test
    void steepRayLeavesOneNappeAndEntersTheOther() {
        // The line (x0 + s sinβ, 0, s cosβ) with β < α: leaves the lower nappe at
        // s = -x0 / (cosβ tanα + sinβ) and enters the upper one at s = x0 / (cosβ tanα - sinβ).
        for (double alpha : new double[] {0.3, 0.7, 1.2}) {
            double beta = alpha / 3;
            double x0 = 1.5;
            Cone c = new Cone(Point3D.ORIGIN, Z, alpha);
            double sLow = -x0 / (Math.cos(beta) * Math.tan(alpha) + Math.sin(beta));
            double sUp = x0 / (Math.cos(beta) * Math.tan(alpha) - Math.sin(beta));
            double start = -10;
            Vector3D d = new Vector3D(Math.sin(beta), 0, Math.cos(beta));
            Ray ray = new Ray(new Point3D(x0 + start * d.getX(), 0, start * d.getZ()), d);
            assertTrue(c.strictlyContains(ray.getOrigin()));
            LocalGeometry leave = c.intersection(ray);
            assertNotNull(leave);
            assertEquals(sLow - start, param(ray.getOrigin(), ray.getDirection(), leave), 1e-13 * 10);
            assertTrue(dot(leave.getNormal(), ray.getDirection()) > 0, "leaving the lower nappe");
            checkNormal(c, leave);
            LocalGeometry enter = c.intersection(leave.spawnRay(ray.getDirection()));
            assertNotNull(enter);
            assertEquals(sUp - sLow, param(leave, ray.getDirection(), enter), 1e-13 * 10);
            assertTrue(dot(enter.getNormal(), ray.getDirection()) < 0, "entering the upper nappe");
            checkNormal(c, enter);
            assertNull(c.intersection(enter.spawnRay(ray.getDirection())), "inside the upper nappe for ever");
        }
    }

    @Test
    void rayParallelToAGeneratorCrossesOnce() {
        // (x0 + t sinα, 0, t cosα): F(t) = -cos²α (x0² + 2 x0 t sinα), one root t = -x0 / (2 sinα);
        // the quadratic coefficient is zero only up to rounding.
        for (double alpha : new double[] {0.3, Math.PI / 4, 1.1}) {
            Cone c = new Cone(Point3D.ORIGIN, Z, alpha);
            double x0 = -2;
            Ray ray = new Ray(new Point3D(x0, 0, 0), new Vector3D(Math.sin(alpha), 0, Math.cos(alpha)));
            LocalGeometry hit = c.intersection(ray);
            assertNotNull(hit, "alpha " + alpha);
            assertEquals(-x0 / (2 * Math.sin(alpha)), param(ray.getOrigin(), ray.getDirection(), hit), 1e-12);
            checkNormal(c, hit);
        }
    }

    @Test
    void distantConeKeepsItsDigits() {
        // The same set-up as SphereTest.distantSphereKeepsItsDigits: a horizontal ray at height
        // 2 across the cone of axis z from x = -D; it meets the cone at x = -2 tan(alpha).
        // The textbook discriminant b² - ac cancels like D² here; solved from the point of the
        // line nearest the apex, the hit keeps its digits.
        for (double alpha : new double[] {0.2, 0.5, 1.0}) {
            Cone c = new Cone(Point3D.ORIGIN, Z, alpha);
            for (double far : new double[] {1e3, 1e4, 1e6}) {
                LocalGeometry hit = c.intersection(new Ray(new Point3D(-far, 0, 2), new Vector3D(1, 0, 0)));
                assertNotNull(hit);
                assertEquals(-2 * Math.tan(alpha), hit.getX(), 8 * Math.ulp(far), "alpha " + alpha + " at " + far);
            }
        }
    }

    @Test
    void rayMissingTheConeFindsNothing() {
        Cone c = new Cone(Point3D.ORIGIN, Z, 0.5);
        // a horizontal line through the apex's plane, beside the apex: only the apex is on the cone there
        assertNull(c.intersection(new Ray(new Point3D(-5, 1, 0), new Vector3D(1, 0, 0))));
        // a steep line outside, moving away
        assertNull(c.intersection(new Ray(new Point3D(10, 0, 1), new Vector3D(1, 0, 0.1))));
    }

    @Test
    void randomHitsAtTheAnalyticRootsWithAnalyticNormals() {
        Random rnd = new Random(4001);
        int checked = 0;
        int fromInside = 0;
        for (int i = 0; i < 6000; i++) {
            Cone c = randomCone(rnd);
            Point3D start = plus3(c.getOrigin(), randomPoint(rnd, 15));
            Ray ray = new Ray(start, randomUnit(rnd));
            double[] roots = exactConeRoots(start, ray.getDirection(), c.getOrigin(), c.getDirection(),
                    Math.cos(c.getAngle()));
            double ex = excess(c, start);
            LocalGeometry hit = c.intersection(ray);
            Vector3D f = diff(start, c.getOrigin());
            if (norm(sub(f, scale(dot(f, ray.getDirection()), ray.getDirection()))) < 1) {
                continue; // the line passes near the apex: ill-conditioned
            }
            if (roots == null || roots.length < 2 || Math.abs(roots[1] - roots[0]) < 1e-3 || Math.abs(ex) < 1e-6) {
                continue;
            }
            double expected = roots[0] > 1e-6 ? roots[0] : roots[1] > 1e-6 ? roots[1] : Double.NaN;
            if (Math.abs(roots[0]) <= 1e-6 || Math.abs(roots[1]) <= 1e-6 || Math.abs(expected) > 1e6) {
                continue;
            }
            if (Double.isNaN(expected)) {
                assertNull(hit, "both roots behind the origin");
                continue;
            }
            assertNotNull(hit);
            if (dist(hit, c.getOrigin()) < 1e-3) {
                continue; // at the apex the normal is arbitrary
            }
            checked++;
            assertEquals(expected, param(start, ray.getDirection(), hit), 1e-12 * Math.max(30, expected));
            checkNormal(c, hit);
            if (ex > 0) {
                fromInside++;
                assertTrue(dot(hit.getNormal(), ray.getDirection()) > 0, "leaving");
            } else {
                assertTrue(dot(hit.getNormal(), ray.getDirection()) < 0, "entering");
            }
            assertTrue(c.contains(hit));
            assertFalse(c.strictlyContains(hit));
        }
        assertTrue(checked > 1000 && fromInside > 200, checked + " " + fromInside);
    }

    private static Point3D plus3(Point3D p, Point3D q) {
        return new Point3D(p.getX() + q.getX(), p.getY() + q.getY(), p.getZ() + q.getZ());
    }

    private static double dist(Point3D p, Point3D q) {
        return norm(diff(p, q));
    }

    @Test
    void hitPointsAreContainedButNotStrictlyWhateverRoundingSays() {
        Random rnd = new Random(4002);
        int hits = 0;
        int off = 0;
        for (int i = 0; i < 6000; i++) {
            Cone c = randomCone(rnd);
            LocalGeometry hit = c.intersection(new Ray(plus3(c.getOrigin(), randomPoint(rnd, 15)), randomUnit(rnd)));
            if (hit == null) {
                continue;
            }
            hits++;
            assertTrue(c.contains(hit));
            assertFalse(c.strictlyContains(hit));
            Point3D plain = new Point3D(hit.getX(), hit.getY(), hit.getZ());
            if (!c.contains(plain) || c.strictlyContains(plain)) {
                off++;
            }
        }
        assertTrue(hits > 2000 && off > hits / 10, hits + " " + off);
    }

    @Test
    void reintersectionFromAHitFindsOnlyTheOtherRoot() {
        Random rnd = new Random(4003);
        int found = 0;
        int none = 0;
        for (int i = 0; i < 6000 && found + none < 8000; i++) {
            Cone c = randomCone(rnd);
            Ray first = new Ray(plus3(c.getOrigin(), randomPoint(rnd, 15)), randomUnit(rnd));
            Vector3D f0 = diff(first.getOrigin(), c.getOrigin());
            if (norm(sub(f0, scale(dot(f0, first.getDirection()), first.getDirection()))) < 1) {
                continue; // the line passes near the apex: keep the starting points accurate
            }
            LocalGeometry hit = c.intersection(first);
            if (hit == null || dist(hit, c.getOrigin()) < 0.1) {
                continue;
            }
            Vector3D n = hit.getNormal();
            for (int k = 0; k < 4; k++) {
                Ray again = hit.spawnRay(randomOnSide(rnd, n, k % 2 == 0 ? 1 : -1));
                Vector3D d = again.getDirection();
                double[] roots = exactConeRoots(hit, d, c.getOrigin(), c.getDirection(), Math.cos(c.getAngle()));
                // one root is the starting point (|t| tiny), the other is what may be found
                double other = Math.abs(roots[0]) > Math.abs(roots[1]) ? roots[0] : roots[1];
                double small = Math.abs(roots[0]) > Math.abs(roots[1]) ? roots[1] : roots[0];
                // the start is a root, up to its distance from the surface over |n·d|
                assertTrue(Math.abs(small) * Math.abs(dot(n, d)) < 1e-13 * 40, "the start is a root: " + small);
                LocalGeometry next = c.intersection(again);
                boolean lit = c.intersects(hit.spawnLightRay(d, RGB.WHITE, Double.POSITIVE_INFINITY));
                double fd = norm(diff(hit, c.getOrigin()));
                if (next != null) {
                    // whatever the conditioning, the start is never found again
                    assertTrue(param(hit, d, next) > 1e-9 * fd, "found the start again: " + param(hit, d, next));
                }
                // conditioning: the code's discriminant loses digits like |f|²/|g|² (g the
                // perpendicular from the apex to the line), and the root like 1/|A|
                Vector3D f = diff(hit, c.getOrigin());
                double g = norm(sub(f, scale(dot(f, d), d)));
                double cos = Math.cos(c.getAngle());
                double qa = dot(d, c.getDirection()) * dot(d, c.getDirection()) - cos * cos;
                if (Math.abs(other) < 1e-3 || Math.abs(other) > 1e4 || Math.abs(qa) < 1e-2 || g < 0.01 * fd) {
                    continue; // ill-conditioned: nearly tangent or nearly parallel to a generator
                }
                if (other < 0) {
                    none++;
                    assertNull(next, "from " + hit + " along " + d + ": other root " + other);
                    assertFalse(lit);
                } else {
                    found++;
                    assertNotNull(next, "from " + hit + " along " + d + ": other root " + other);
                    double t = param(hit, d, next);
                    // rounding of the start point (|f|² ε in the constant term) moves this root
                    // by about |f|² ε / (|A| t)
                    assertEquals(other, t, 1e-9 * Math.max(1, other) + 1e-15 * (fd * fd + 1) / (Math.abs(qa) * other));
                    assertTrue(lit);
                    assertTrue(dot(next.getNormal(), d) * dot(n, d) < 0, "crossings alternate in orientation");
                }
            }
        }
        assertTrue(found > 1000 && none > 1000, found + " " + none);
    }

    @Test
    void boundsHoldTheCone() {
        Random rnd = new Random(4004);
        for (int i = 0; i < 2000; i++) {
            Cone c = randomCone(rnd);
            org.raja.shape.Bounds b = c.bounds();
            Point3D p = plus3(c.getOrigin(), randomPoint(rnd, 100));
            if (c.contains(p)) {
                assertTrue(b.contains(p.getX(), p.getY(), p.getZ()));
            }
        }
    }

    @Test
    void keepsTheBasicFormContract() {
        BasicFormContract.verify(new Cone(new Point3D(0, 0, 0), new Vector3D(0, 1, 1), 0.4), new Point3D(0, 0, 0), 1);
        BasicFormContract.verify(new Cone(new Point3D(2, 0, 0), new Vector3D(0, 0, 1), 1.2), new Point3D(2, 0, 1), 2);
    }
}
