package org.raja.form;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.util.Random;
import org.raja.LightRay;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.geometry.LocalGeometry;
import org.raja.shape.Bounds;

/**
 * The contract every {@link BasicForm} subclass must keep, as a check any test can run on
 * its own form: {@code BasicFormContract.verify(form, centre, radius)} throws an
 * {@link AssertionError} naming the ray and the rule when the form breaks it.
 *
 * <p>It shoots seeded random rays from the ball of radius {@code 3 radius} around
 * {@code centre} towards points of the ball of radius {@code radius} (so that a form lying
 * in or across that ball is hit often), and checks on each:
 * <ol>
 * <li><b>Roots agree with containment.</b> {@link BasicForm#roots} gives every crossing of
 * the whole line, in ascending order; at a point of the line away from the crossings,
 * {@code contains} and {@code strictlyContains} (that is, {@code closedContains} and
 * {@code openContains}) agree, and the answer changes at each crossing: between two
 * consecutive well-separated crossings the midpoint is inside exactly when the number of
 * crossings before it and the state at the far start say so.</li>
 * <li><b>Normals are unit and outward.</b> At a crossing, {@link BasicForm#normal} has
 * length one, faces the way the ray crosses (against the direction where the ray enters,
 * along it where it leaves, and {@link BasicForm#normalDot} agrees), and a small step along
 * it leaves the form while a small step against it is strictly inside. Crossings where the
 * surface is not smooth (an apex, an edge) are assumed to be met with probability zero.</li>
 * <li><b>The intersection is the first positive root.</b> {@link BasicForm#intersection}
 * returns the point of the first root {@code t > 0} (or null), a local geometry on this
 * form, which the form contains but not strictly.</li>
 * <li><b>The acne rule.</b> A ray spawned from a hit ({@link LocalGeometry#spawnRay},
 * {@link LocalGeometry#spawnLightRay}) never finds its start again, in any direction not
 * nearly tangent to the surface (where a genuine chord may be shorter than the resolution), and,
 * going on along the original ray, finds exactly the crossings that lie beyond the hit.</li>
 * <li><b>Bounds.</b> When {@link BasicForm#bounds} is finite, it holds every crossing and
 * every inside point sampled.</li>
 * </ol>
 * Distances are judged at a resolution of {@code 1e-6 radius} (but never under 256 ulps of
 * the coordinates, for forms far from the origin): crossings closer than that to each other
 * (nearly tangent rays) are not separated, normals are probed that far away, and a re-found
 * start is a hit within that distance of it. The default seed and ray count make the check reproducible.
 *
 * <p>This class is shipped in the library's test jar ({@code raja-<version>-tests.jar},
 * classifier {@code tests}), so that a project defining its own form can run it from its
 * own tests.
 */
public final class BasicFormContract {
    /** The rays {@link #verify(BasicForm, Point3D, double)} shoots. */
    public static final int DEFAULT_RAYS = 2000;
    /** The seed {@link #verify(BasicForm, Point3D, double)} uses. */
    public static final long DEFAULT_SEED = 20010L;

    private static final double RELATIVE_STEP = 1e-6;

    private BasicFormContract() {
    }

    /**
     * Checks the contract on {@link #DEFAULT_RAYS} rays of seed {@link #DEFAULT_SEED}.
     *
     * @param form the form under test
     * @param centre the centre of the region the rays aim at
     * @param radius the radius of that region, positive: the size of the form's features
     *        there (a sphere's radius, a torus's major plus minor radius)
     * @throws AssertionError when the form breaks the contract
     */
    public static void verify(BasicForm form, Point3D centre, double radius) {
        verify(form, centre, radius, DEFAULT_SEED, DEFAULT_RAYS);
    }

    /**
     * Checks the contract on {@code rays} random rays of the given seed.
     *
     * @param form the form under test
     * @param centre the centre of the region the rays aim at
     * @param radius the radius of that region, positive
     * @param seed the seed of the random rays
     * @param rays how many rays to shoot
     * @throws AssertionError when the form breaks the contract
     */
    public static void verify(BasicForm form, Point3D centre, double radius, long seed, int rays) {
        if (!(radius > 0)) {
            throw new IllegalArgumentException("radius must be positive, was " + radius);
        }
        Random rnd = new Random(seed);
        int crossings = 0;
        for (int i = 0; i < rays; i++) {
            Point3D origin = inBall(rnd, centre, 3 * radius);
            Point3D target = inBall(rnd, centre, radius);
            if (origin.distance(target) < 1e-3 * radius) {
                continue;
            }
            Ray ray = new Ray(origin, target);
            String where = form + ", seed " + seed + ", ray " + i + " " + ray;
            crossings += checkRay(form, ray, radius, rnd, where);
        }
        assertTrue(crossings > 0, form + ": no ray of the contract crossed the form; centre "
                + centre + " and radius " + radius + " should name a region the form crosses");
    }

    private static int checkRay(BasicForm form, Ray ray, double radius, Random rnd, String where) {
        Point3D o = ray.getOrigin();
        double gap = resolution(o, radius);
        Vector3D d = ray.getDirection();
        double[] roots = new double[form.maxRoots()];
        int n = form.roots(o.getX(), o.getY(), o.getZ(), d.getX(), d.getY(), d.getZ(), roots);
        assertTrue(n >= 0 && n <= form.maxRoots(), where + ": " + n + " roots, more than maxRoots()");
        for (int k = 0; k < n; k++) {
            assertTrue(Double.isFinite(roots[k]), where + ": root " + roots[k]);
            if (k > 0) {
                assertTrue(roots[k - 1] <= roots[k], where + ": roots not in ascending order");
            }
        }
        boolean separated = true;
        for (int k = 1; k < n; k++) {
            separated &= roots[k] - roots[k - 1] > gap;
        }
        checkContainment(form, ray, roots, n, radius, where);
        if (separated) {
            for (int k = 0; k < n; k++) {
                checkNormal(form, ray, roots[k], radius, where + ", root " + roots[k]);
            }
        }
        checkIntersection(form, ray, roots, n, separated, radius, rnd, where);
        return n;
    }

    /** The state along the line changes at each crossing, and closed and open agree off the boundary. */
    private static void checkContainment(BasicForm form, Ray ray, double[] roots, int n, double radius,
            String where) {
        double gap = resolution(ray.getOrigin(), radius);
        double far = 8 * radius;
        double first = n == 0 ? 0 : roots[0];
        Boolean reference = null;
        for (int k = 0; k <= n; k++) {
            // The sample k lies after the roots 0 .. k-1 and before the root k.
            double t;
            if (k == 0) {
                t = first - far;
            } else if (k == n) {
                t = roots[n - 1] + far;
            } else if (roots[k] - roots[k - 1] > gap) {
                t = 0.5 * (roots[k - 1] + roots[k]);
            } else {
                continue; // two crossings too close to put a sample between them
            }
            Point3D p = ray.pointAt(t);
            boolean closed = form.contains(p);
            boolean open = form.strictlyContains(p);
            assertEquals(closed, open, where + ": at t = " + t + ", between crossings, contains says " + closed
                    + " and strictlyContains " + open);
            if (reference == null) {
                reference = closed;
            }
            boolean expected = reference ^ (k % 2 == 1);
            assertEquals(expected, closed, where + ": at t = " + t + ", after " + k
                    + " crossings, the point should be " + (expected ? "inside" : "outside"));
            checkInBounds(form, p, closed, radius, where + ", sample t = " + t);
        }
    }

    private static void checkNormal(BasicForm form, Ray ray, double t, double radius, String where) {
        Point3D p = ray.pointAt(t);
        Vector3D d = ray.getDirection();
        Vector3D normal = form.normal(p.getX(), p.getY(), p.getZ());
        assertNotNull(normal, where + ": null normal");
        assertEquals(1, normal.norm(), 1e-9, where + ": the normal " + normal + " is not of unit length");
        double dot = normal.dot(d);
        assertEquals(dot, form.normalDot(p.getX(), p.getY(), p.getZ(), d.getX(), d.getY(), d.getZ()),
                1e-12, where + ": normalDot disagrees with normal");
        double step = resolution(p, radius);
        Point3D before = ray.pointAt(t - 2 * step);
        Point3D after = ray.pointAt(t + 2 * step);
        boolean entering = !form.contains(before) && form.strictlyContains(after);
        boolean leaving = form.strictlyContains(before) && !form.contains(after);
        if (Math.abs(dot) > 1e-3) {
            if (entering) {
                assertTrue(dot < 0, where + ": entering, but the normal " + normal + " faces along the ray");
            } else if (leaving) {
                assertTrue(dot > 0, where + ": leaving, but the normal " + normal + " faces against the ray");
            }
            Point3D out = p.add(step, normal);
            Point3D in = p.add(-step, normal);
            assertFalse(form.contains(out), where + ": a step along the normal " + normal + " is still inside");
            assertTrue(form.strictlyContains(in), where + ": a step against the normal " + normal + " is outside");
        }
        checkInBounds(form, p, true, radius, where);
    }

    private static void checkIntersection(BasicForm form, Ray ray, double[] roots, int n, boolean separated,
            double radius, Random rnd, String where) {
        int firstPositive = -1;
        for (int k = 0; k < n; k++) {
            if (roots[k] > 0) {
                firstPositive = k;
                break;
            }
        }
        LocalGeometry hit = form.intersection(ray);
        if (firstPositive < 0) {
            assertNull(hit, where + ": no root t > 0, but a hit " + hit);
            return;
        }
        double t = roots[firstPositive];
        assertNotNull(hit, where + ": no hit, but a root t = " + t);
        assertSame(form, hit.getSurface(), where + ": the hit does not lie on the form");
        double tol = resolution(hit, radius);
        assertEquals(0, hit.distance(ray.pointAt(t)), tol, where + ": the hit " + hit
                + " is not the point of the first positive root " + t);
        assertTrue(form.contains(hit), where + ": the form does not contain its own hit point");
        assertFalse(form.strictlyContains(hit), where + ": the form contains its own hit point strictly");

        Vector3D d = ray.getDirection();
        Vector3D normal = hit.getNormal();
        Vector3D mirror = d.add(-2 * d.dot(normal), normal);
        Vector3D[] directions = {d, d.negate(), mirror, normal, normal.negate(), unit(rnd), unit(rnd)};
        for (Vector3D dir : directions) {
            if (Math.abs(dir.dot(normal)) < 1e-3) {
                continue; // nearly tangent: a genuine chord may be shorter than the resolution
            }
            LocalGeometry again = form.intersection(hit.spawnRay(dir));
            if (again != null) {
                assertTrue(again.distance(hit) > tol, where + ": a ray spawned from the hit " + hit
                        + " towards " + dir + " finds its start again at " + again);
            }
            LightRay shadow = hit.spawnLightRay(dir, RGB.WHITE, tol);
            assertFalse(form.intersects(shadow), where + ": a light ray spawned from the hit " + hit
                    + " towards " + dir + " is shadowed by its start");
        }
        if (separated && hit.distance(ray.pointAt(t)) == 0) {
            int beyond = n - firstPositive - 1;
            double[] out = new double[form.maxRoots()];
            int k = form.intersections(hit.spawnRay(d), Double.POSITIVE_INFINITY, out);
            assertEquals(beyond, k, where + ": going on from the hit " + hit + ", " + k
                    + " crossings instead of the " + beyond + " beyond it");
        }
    }

    private static void checkInBounds(BasicForm form, Point3D p, boolean inside, double radius, String where) {
        Bounds b = form.bounds();
        if (!inside || !b.isFinite()) {
            return;
        }
        double tol = 1e-9 * radius;
        boolean in = p.getX() >= b.getMinX() - tol && p.getX() <= b.getMaxX() + tol
                && p.getY() >= b.getMinY() - tol && p.getY() <= b.getMaxY() + tol
                && p.getZ() >= b.getMinZ() - tol && p.getZ() <= b.getMaxZ() + tol;
        if (!in) {
            fail(where + ": the point " + p + " of the form lies outside its bounds " + b);
        }
    }

    /**
     * The smallest distance the contract resolves near {@code p}: {@code 1e-6 radius}, but
     * never under 256 ulps of the coordinates, so that a form far from the origin is probed
     * above the resolution of its points.
     */
    private static double resolution(Point3D p, double radius) {
        double m = Math.max(Math.abs(p.getX()), Math.max(Math.abs(p.getY()), Math.abs(p.getZ())));
        return Math.max(RELATIVE_STEP * radius, 256 * Math.ulp(m));
    }

    private static Point3D inBall(Random rnd, Point3D c, double r) {
        while (true) {
            double x = 2 * rnd.nextDouble() - 1;
            double y = 2 * rnd.nextDouble() - 1;
            double z = 2 * rnd.nextDouble() - 1;
            if (x * x + y * y + z * z <= 1) {
                return new Point3D(c.getX() + r * x, c.getY() + r * y, c.getZ() + r * z);
            }
        }
    }

    private static Vector3D unit(Random rnd) {
        while (true) {
            double x = 2 * rnd.nextDouble() - 1;
            double y = 2 * rnd.nextDouble() - 1;
            double z = 2 * rnd.nextDouble() - 1;
            double n2 = x * x + y * y + z * z;
            if (n2 > 1e-4 && n2 <= 1) {
                return new Vector3D(x, y, z).normalize();
            }
        }
    }
}
