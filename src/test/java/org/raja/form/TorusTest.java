package org.raja.form;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.Locale;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.geometry.LocalGeometry;
import org.raja.math.QuarticSolver;
import org.raja.shape.Bounds;

/**
 * The torus: its contract as a basic form, its crossings against a 100-digit reference
 * ({@link TorusReference}: Commons Math's Laguerre solver polished in BigDecimal) with both
 * solvers, the hard lines (grazing the tube, tangent to the inner equator, near the axis,
 * inside the tube, through the hole), and the generalised acne rule (deflation).
 */
class TorusTest {
    private static final Point3D O = Point3D.ORIGIN;
    private static final Vector3D Z = new Vector3D(0, 0, 1);
    /** Allowed error of a simple, well-separated crossing, in units of R (measured: ~6e-15). */
    private static final double TOL = 1e-12;

    private static Vector3D gaussian(Random rnd) {
        return new Vector3D(rnd.nextGaussian(), rnd.nextGaussian(), rnd.nextGaussian());
    }

    /** @return every root the torus reports for the line of the ray, ascending */
    private static double[] roots(Torus t, Point3D o, Vector3D d) {
        Vector3D u = new Ray(o, d).getDirection();
        double[] out = new double[t.maxRoots()];
        int n = t.roots(o.getX(), o.getY(), o.getZ(), u.getX(), u.getY(), u.getZ(), out);
        return Arrays.copyOf(out, n);
    }

    private static double[] crossings(Torus t, Ray ray) {
        double[] out = new double[t.maxRoots()];
        return Arrays.copyOf(out, t.intersections(ray, Double.POSITIVE_INFINITY, out));
    }

    private static TorusReference.Roots reference(Torus t, Point3D o, Vector3D d) {
        return TorusReference.crossings(t, o, new Ray(o, d).getDirection());
    }

    private static void assertRoots(double[] expected, double[] got, double tol, String what) {
        assertEquals(expected.length, got.length, () -> what + ": expected " + Arrays.toString(expected) + ", got "
                + Arrays.toString(got));
        for (int i = 0; i < got.length; i++) {
            assertEquals(expected[i], got[i], tol, what + ": expected " + Arrays.toString(expected) + ", got "
                    + Arrays.toString(got));
        }
    }

    // ------------------------------------------------------------------ construction

    @Test
    void rejectsWhatIsNotARingTorus() {
        Vector3D z = Z;
        assertThrows(IllegalArgumentException.class, () -> new Torus(O, z, 1, 1), "r = R: a horn torus");
        assertThrows(IllegalArgumentException.class, () -> new Torus(O, z, 1, 2), "r > R: a spindle torus");
        assertThrows(IllegalArgumentException.class, () -> new Torus(O, z, 1, 0));
        assertThrows(IllegalArgumentException.class, () -> new Torus(O, z, 0, 0.5));
        assertThrows(IllegalArgumentException.class, () -> new Torus(O, z, -1, 0.5));
        assertThrows(IllegalArgumentException.class, () -> new Torus(O, z, Double.POSITIVE_INFINITY, 0.5));
        assertThrows(IllegalArgumentException.class, () -> new Torus(O, z, Double.NaN, 0.5));
        assertThrows(IllegalArgumentException.class, () -> new Torus(O, Vector3D.ZERO, 1, 0.5));
        assertThrows(IllegalArgumentException.class, () -> new Torus(new Point3D(Double.NaN, 0, 0), z, 1, 0.5));
        assertThrows(IllegalArgumentException.class, () -> new Torus(O, z, 1, 0.5, null));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> new Torus(O, z, 1, 1.5));
        assertTrue(e.getMessage().startsWith("minorRadius must be less than majorRadius"), e.getMessage());
    }

    @Test
    void keepsItsFieldsAndDefaultsToTheFastSolver() {
        Torus t = new Torus(new Point3D(1, 2, 3), new Vector3D(0, 0, 2), 2, 0.5);
        assertEquals(new Point3D(1, 2, 3), t.getCenter());
        assertEquals(Z, t.getAxis());
        assertEquals(new Vector3D(0, 0, 2), t.getGivenAxis());
        assertEquals(2, t.getMajorRadius());
        assertEquals(0.5, t.getMinorRadius());
        assertSame(QuarticSolver.FAST, t.getSolver());
        assertEquals(4, t.maxRoots());
        Torus robust = t.withSolver(QuarticSolver.ROBUST);
        assertSame(QuarticSolver.ROBUST, robust.getSolver());
        assertEquals(t.getGivenAxis(), robust.getGivenAxis());
        assertSame(t, t.withSolver(QuarticSolver.FAST));
        assertTrue(t.toString().contains("solver=fast"), t.toString());
    }

    // ------------------------------------------------------------------ the contract

    @ParameterizedTest
    @EnumSource(QuarticSolver.class)
    void theEquatorialLineThroughTheCentreCrossesAtTheFourRadii(QuarticSolver s) {
        Torus t = new Torus(O, Z, 2, 0.5, s);
        assertRoots(new double[] {7.5, 8.5, 11.5, 12.5}, roots(t, new Point3D(-10, 0, 0), new Vector3D(1, 0, 0)),
                1e-14, "along x");
        assertRoots(new double[] {-12.5, -11.5, -8.5, -7.5}, roots(t, new Point3D(0, -10, 0), new Vector3D(0, -1, 0)),
                1e-14, "along -y, the roots behind the origin included");
        assertRoots(new double[] {}, roots(t, new Point3D(0, 0, -10), Z), 0, "the axis passes through the hole");
        assertRoots(new double[] {}, roots(t, new Point3D(-10, 0, 0.6), new Vector3D(1, 0, 0)), 0, "above the tube");
        assertRoots(new double[] {}, roots(t, new Point3D(-10, 3, 0), new Vector3D(1, 0, 0)), 0, "outside the ring");
    }

    @Test
    void theNormalIsTheUnitVectorFromTheCoreCircle() {
        Torus t = new Torus(new Point3D(1, 1, 1), new Vector3D(0, 0, 3), 2, 0.5);
        assertArrayEquals(new double[] {1, 0, 0}, xyz(t.normal(3.5, 1, 1)), 1e-15, "outer equator");
        assertArrayEquals(new double[] {-1, 0, 0}, xyz(t.normal(2.5, 1, 1)), 1e-15, "inner equator faces the axis");
        assertArrayEquals(new double[] {0, 0, 1}, xyz(t.normal(1, 3, 1.5)), 1e-15, "top of the tube");
        assertArrayEquals(new double[] {0, 0, -1}, xyz(t.normal(1, -1, 0.5)), 1e-15, "bottom of the tube");
        Random rnd = new Random(3);
        Torus u = new Torus(new Point3D(-3, 2, 7), gaussian(rnd), 1.7, 0.6);
        for (int i = 0; i < 200; i++) {
            Point3D p = surfacePoint(u, rnd);
            Vector3D n = u.normal(p.getX(), p.getY(), p.getZ());
            assertEquals(1, n.norm(), 1e-15);
            // Outward: a step along the normal leaves the region, a step against it enters.
            Point3D out = p.add(1e-6, n);
            Point3D in = p.add(-1e-6, n);
            assertFalse(u.contains(out), "outside along the normal at " + p);
            assertTrue(u.strictlyContains(in), "inside against the normal at " + p);
            Vector3D d = gaussian(rnd).normalize();
            assertEquals(n.dot(d), u.normalDot(p.getX(), p.getY(), p.getZ(), d.getX(), d.getY(), d.getZ()), 1e-15);
        }
    }

    private static double[] xyz(Vector3D v) {
        return new double[] {v.getX(), v.getY(), v.getZ()};
    }

    /** A point of the surface: c + (R + r cos v) e(u) + r sin v a. */
    private static Point3D surfacePoint(Torus t, Random rnd) {
        Vector3D a = t.getAxis();
        Vector3D e1 = (Math.abs(a.getX()) < 0.9 ? new Vector3D(1, 0, 0) : new Vector3D(0, 1, 0)).cross(a).normalize();
        Vector3D e2 = a.cross(e1);
        double u = 2 * Math.PI * rnd.nextDouble();
        double v = 2 * Math.PI * rnd.nextDouble();
        double w = t.getMajorRadius() + t.getMinorRadius() * Math.cos(v);
        return t.getCenter().add(w * Math.cos(u), e1).add(w * Math.sin(u), e2).add(t.getMinorRadius() * Math.sin(v), a);
    }

    @Test
    void theBoundsHoldTheTorusAndLittleMore() {
        Random rnd = new Random(5);
        for (int i = 0; i < 20; i++) {
            Torus t = new Torus(new Point3D(rnd.nextGaussian() * 100, 0, rnd.nextGaussian()), gaussian(rnd),
                    1 + rnd.nextDouble(), 0.1 + 0.8 * rnd.nextDouble());
            Bounds b = t.bounds();
            assertTrue(b.isFinite());
            double[] max = {Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY};
            for (int k = 0; k < 2000; k++) {
                Point3D p = surfacePoint(t, rnd);
                assertTrue(b.contains(p.getX(), p.getY(), p.getZ()), p + " outside " + b);
                max[0] = Math.max(max[0], p.getX());
                max[1] = Math.max(max[1], p.getY());
                max[2] = Math.max(max[2], p.getZ());
            }
            assertTrue(b.getMaxX() - max[0] < 0.05 && b.getMaxY() - max[1] < 0.05 && b.getMaxZ() - max[2] < 0.05,
                    "tight: " + b + " vs " + Arrays.toString(max));
        }
        Bounds flat = new Torus(O, Z, 2, 0.5).bounds();
        assertEquals(2.5, flat.getMaxX(), 1e-14);
        assertEquals(0.5, flat.getMaxZ(), 1e-14);
        assertEquals(-0.5, flat.getMinZ(), 1e-14);
    }

    @ParameterizedTest
    @EnumSource(QuarticSolver.class)
    void containmentAgreesWithTheRoots(QuarticSolver s) {
        Random rnd = new Random(7);
        int lines = 0;
        for (int i = 0; i < 400; i++) {
            Torus t = new Torus(new Point3D(rnd.nextGaussian(), rnd.nextGaussian(), rnd.nextGaussian()), gaussian(rnd),
                    1.5, 0.2 + 1.2 * rnd.nextDouble(), s);
            Point3D o = t.getCenter().add(5, gaussian(rnd).normalize());
            Vector3D d = t.getCenter().add(1.8 * rnd.nextDouble(), gaussian(rnd).normalize()).subtract(o);
            Ray ray = new Ray(o, d);
            double[] r = roots(t, o, d);
            if (r.length == 0) {
                continue;
            }
            lines++;
            assertEquals(0, r.length % 2, "a line enters as often as it leaves");
            assertFalse(t.contains(ray.pointAt(r[0] - 0.01)), "before the first crossing");
            assertFalse(t.contains(ray.pointAt(r[r.length - 1] + 0.01)), "after the last crossing");
            for (int k = 0; k + 1 < r.length; k++) {
                if (r[k + 1] - r[k] < 1e-9) {
                    continue;
                }
                Point3D mid = ray.pointAt((r[k] + r[k + 1]) / 2);
                assertEquals(k % 2 == 0, t.strictlyContains(mid), "between crossings " + k + " and " + (k + 1));
            }
            // The hit point is on the form: contained, not strictly, whatever rounding says.
            LocalGeometry g = t.intersection(ray);
            assertNotNull(g);
            assertTrue(t.contains(g));
            assertFalse(t.strictlyContains(g));
        }
        assertTrue(lines > 200, "lines that cross: " + lines);
    }

    // ------------------------------------------------------------------ against the reference

    @ParameterizedTest
    @EnumSource(QuarticSolver.class)
    void randomLinesMatchTheReference(QuarticSolver s) {
        Random rnd = new Random(11);
        double worst = 0;
        int compared = 0;
        for (int i = 0; i < 1500; i++) {
            double scale = Math.pow(10, rnd.nextInt(9) - 4);
            Point3D c = new Point3D(scale * rnd.nextGaussian(), scale * rnd.nextGaussian(), scale * rnd.nextGaussian());
            double bigR = scale * (0.5 + rnd.nextDouble());
            double r = bigR * (0.02 + 0.95 * rnd.nextDouble());
            Torus t = new Torus(c, gaussian(rnd), bigR, r, s);
            Point3D o = c.add(3 * (bigR + r), gaussian(rnd).normalize());
            Vector3D d = c.add((bigR + r) * rnd.nextDouble(), gaussian(rnd).normalize()).subtract(o);
            TorusReference.Roots ref = reference(t, o, d);
            if (ref.touching.length > 0 || ref.separation() < 1e-6 * bigR) {
                continue; // grazing lines are tested below
            }
            double[] got = roots(t, o, d);
            assertRoots(ref.simple, got, TOL * bigR, s + " line " + i);
            for (int k = 0; k < got.length; k++) {
                worst = Math.max(worst, Math.abs(got[k] - ref.simple[k]) / bigR);
                compared++;
            }
        }
        System.out.printf(Locale.ROOT, "torus %s: %d crossings, max |t - t_ref| / R = %.2e%n", s, compared, worst);
        assertTrue(compared > 2000, "crossings compared: " + compared);
    }

    @ParameterizedTest
    @EnumSource(QuarticSolver.class)
    void raysThroughTheHole(QuarticSolver s) {
        Random rnd = new Random(13);
        Torus t = new Torus(new Point3D(3, -1, 2), new Vector3D(0.2, 0.3, 1), 2, 0.6, s);
        for (int i = 0; i < 200; i++) {
            // Through a point of the hole's disc, in any direction.
            Vector3D a = t.getAxis();
            Vector3D w = gaussian(rnd);
            w = w.subtract(a.scale(w.dot(a))).normalize();
            Point3D through = t.getCenter().add(1.3 * rnd.nextDouble(), w);
            Vector3D d = gaussian(rnd).normalize();
            Point3D o = through.add(-6, d);
            TorusReference.Roots ref = reference(t, o, d);
            if (ref.touching.length > 0 || ref.separation() < 1e-6) {
                continue;
            }
            assertRoots(ref.simple, roots(t, o, d), TOL * 2, s + " through the hole, line " + i);
        }
    }

    @ParameterizedTest
    @EnumSource(QuarticSolver.class)
    void raysInsideTheTubeFindTheirExit(QuarticSolver s) {
        Random rnd = new Random(17);
        Torus t = new Torus(new Point3D(-1, 4, 0.5), new Vector3D(1, 1, 1), 1.2, 0.45, s);
        int inside = 0;
        for (int i = 0; i < 400; i++) {
            Point3D o = surfacePoint(t, rnd);
            // Move the surface point towards the core circle: strictly inside.
            Vector3D n = t.normal(o.getX(), o.getY(), o.getZ());
            o = o.add(-t.getMinorRadius() * (0.01 + 0.98 * rnd.nextDouble()), n);
            assertTrue(t.strictlyContains(o));
            Vector3D d = gaussian(rnd);
            Ray ray = new Ray(o, d);
            TorusReference.Roots ref = reference(t, o, d);
            if (ref.touching.length > 0 || ref.separation() < 1e-6) {
                continue;
            }
            double[] ahead = Arrays.stream(ref.simple).filter(x -> x > 0).toArray();
            double[] got = crossings(t, ray);
            assertEquals(1, ahead.length % 2, "an odd number of crossings ahead from inside");
            assertRoots(ahead, got, TOL * 1.2, s + " from inside, ray " + i);
            LocalGeometry exit = t.intersection(ray);
            assertTrue(t.normal(exit).dot(ray.getDirection()) > 0, "the first crossing leaves the tube");
            inside++;
        }
        assertTrue(inside > 350);
    }

    @ParameterizedTest
    @EnumSource(QuarticSolver.class)
    void nearAxisRays(QuarticSolver s) {
        Torus t = new Torus(O, Z, 2, 0.5, s);
        for (int k = 0; k <= 15; k++) {
            double tilt = k == 15 ? 0 : Math.pow(10, -k);
            // Down the axis: through the hole, never crossing.
            Vector3D d = new Vector3D(tilt, 0.5 * tilt, -1);
            assertRoots(new double[] {}, roots(t, new Point3D(0, 0, 10), d), 0, "down the axis, tilt " + tilt);
            // Down through the core circle: through the tube, at z = 0.5 and -0.5.
            Point3D o = new Point3D(2, 0, 10);
            TorusReference.Roots ref = reference(t, o, d);
            assertEquals(0, ref.touching.length);
            double[] got = roots(t, o, d);
            assertRoots(ref.simple, got, TOL * 2, s + " down the core circle, tilt " + tilt);
            if (tilt <= 1e-3) {
                assertEquals(2, got.length);
            }
        }
    }

    /**
     * A horizontal line at height z over the core circle's diameter grazes the top of the tube
     * twice at z = r: just below, four crossings in two close pairs; just above, none.
     */
    @ParameterizedTest
    @EnumSource(QuarticSolver.class)
    void grazingTheTopOfTheTube(QuarticSolver s) {
        Torus t = new Torus(O, Z, 2, 0.5, s);
        Vector3D d = new Vector3D(1, 1e-3, 0);
        StringBuilder log = new StringBuilder();
        for (int k = 1; k <= 14; k++) {
            double delta = Math.pow(10, -k);
            Point3D below = new Point3D(-10, 0, 0.5 * (1 - delta));
            TorusReference.Roots ref = reference(t, below, d);
            double[] got = roots(t, below, d);
            assertEquals(4, ref.simple.length);
            double sep = ref.separation();
            if (k <= 10) {
                // Each root moves by rounding/|n·d|, |n·d| ~ sqrt(2 delta): well within the pair.
                assertRoots(ref.simple, got, 1e-11 / Math.sqrt(delta), s + " below the top by " + delta);
            } else {
                // Rounding may merge a pair into a tangent contact: 4 crossings or 2 or none, never 1 or 3.
                assertEquals(0, got.length % 2, s + " " + Arrays.toString(got));
            }
            log.append(String.format(Locale.ROOT, " %.0e:%d/%.1e", delta, got.length, sep));
            Point3D above = new Point3D(-10, 0, 0.5 * (1 + delta));
            double[] none = roots(t, above, d);
            if (k <= 8) {
                assertEquals(0, none.length, s + " above the top by " + delta + ": " + Arrays.toString(none));
            } else {
                assertEquals(0, none.length % 2);
                for (double x : none) {
                    assertTrue(Math.abs(Math.abs(x - 10) - 2) < 1e-3, "only tangent contacts: " + Arrays.toString(none));
                }
            }
        }
        System.out.println("grazing the top, " + s + ":" + log);
    }

    /**
     * A line in the equatorial plane at distance R - r from the centre touches the inner
     * equator: closer to the centre it crosses the hole (four crossings, the inner two close
     * together), farther it stays in the tube (two).
     */
    @ParameterizedTest
    @EnumSource(QuarticSolver.class)
    void tangentToTheInnerEquator(QuarticSolver s) {
        Torus t = new Torus(O, Z, 2, 0.5, s);
        Vector3D d = new Vector3D(1, 0, 0);
        for (int k = 1; k <= 14; k++) {
            double delta = Math.pow(10, -k);
            Point3D closer = new Point3D(-10, 1.5 * (1 - delta), 0);
            Point3D farther = new Point3D(-10, 1.5 * (1 + delta), 0);
            TorusReference.Roots in = reference(t, closer, d);
            TorusReference.Roots out = reference(t, farther, d);
            assertEquals(4, in.simple.length);
            assertEquals(2, out.simple.length);
            double[] gotIn = roots(t, closer, d);
            double[] gotOut = roots(t, farther, d);
            if (k <= 10) {
                assertRoots(in.simple, gotIn, 1e-11 / Math.sqrt(delta), s + " inside the hole by " + delta);
                assertRoots(out.simple, gotOut, TOL * 2, s + " in the tube by " + delta);
            } else {
                assertEquals(0, gotIn.length % 2);
                assertEquals(0, gotOut.length % 2);
                assertEquals(out.simple[0], gotOut[0], TOL * 2, "the outer crossings stay exact");
                assertEquals(out.simple[1], gotOut[gotOut.length - 1], TOL * 2);
            }
        }
    }

    // ------------------------------------------------------------------ acne: deflation

    /**
     * From the inner equator out into the hole: the ray crosses the far side of the ring twice,
     * entering (facing the other way) and leaving (facing the same way as the start). The
     * original orientation rule would have dropped the last crossing; deflation keeps it.
     */
    @ParameterizedTest
    @EnumSource(QuarticSolver.class)
    void aCrossingAheadThatFacesLikeTheStartIsKept(QuarticSolver s) {
        Torus t = new Torus(O, Z, 2, 0.5, s);
        LocalGeometry start = LocalGeometry.of(1.5, 0, 0, t, false);
        Ray ray = start.spawnRay(new Vector3D(-1, 0, 0));
        assertSame(t, ray.getOriginSurface());
        assertTrue(ray.getOriginDot() > 0, "leaving the tube into the hole");
        double[] got = crossings(t, ray);
        assertRoots(new double[] {3, 4}, got, 1e-14, "the far side of the ring");
        assertTrue(t.normalDot(-2.5, 0, 0, -1, 0, 0) * ray.getOriginDot() > 0,
                "the last crossing faces like the start: the plain rule would drop it");
        // What the default rule of BasicForm gives for the same roots: the last one is lost.
        double[] all = roots(t, start, ray.getDirection());
        int kept = 0;
        for (double x : all) {
            if (x > 0 && !(ray.getOriginDot() * t.normalDot(1.5 - x, 0, 0, -1, 0, 0) > 0)) {
                kept++;
            }
        }
        assertEquals(1, kept, "the orientation rule alone keeps one crossing of the two");
        // A shadow ray through the hole to a light beyond the far side is blocked.
        assertTrue(t.intersects(start.spawnLightRay(new Vector3D(-1, 0, 0), RGB.WHITE, 3.5)));
        assertFalse(t.intersects(start.spawnLightRay(new Vector3D(-1, 0, 0), RGB.WHITE, 3)));
        // Entering the tube at the outer equator: the exit, then the far side (twice).
        Ray in = LocalGeometry.of(-2.5, 0, 0, t, false).spawnRay(new Vector3D(1, 0, 0));
        assertRoots(new double[] {1, 4, 5}, crossings(t, in), 1e-14, "from the outer equator inwards");
        Ray away = LocalGeometry.of(-2.5, 0, 0, t, false).spawnRay(new Vector3D(-1, 0, 0));
        assertRoots(new double[] {}, crossings(t, away), 0, "leaving the outer equator outwards");
    }

    static final double[] COSINES = {1, 0.5, 1e-2, 1e-4, 1e-6, -1e-6, -1e-4, -1e-2, -0.5, -1};

    /**
     * The seeded property: from a hit point, a ray in any direction never finds that point
     * again, and finds exactly the crossings of the reference that lie ahead (the reference's
     * root nearest 0 is the start), at every scale and far from the origin. Directions go
     * from straight out to nearly tangent, on both sides (into the tube: the exit is found).
     */
    @ParameterizedTest
    @EnumSource(QuarticSolver.class)
    void aRayLeavingAHitPointNeverFindsItAgain(QuarticSolver s) {
        Random rnd = new Random(19);
        int checked = 0;
        for (double scale : new double[] {1e-6, 1e-3, 1, 1e3, 1e6, 1e9}) {
            for (double far : new double[] {0, 100}) {
                Point3D c = new Point3D(scale * rnd.nextGaussian(), scale * rnd.nextGaussian(),
                        scale * rnd.nextGaussian()).add(far * scale, new Vector3D(1, 1, 1));
                Torus t = new Torus(c, gaussian(rnd), scale, scale * (0.1 + 0.8 * rnd.nextDouble()), s);
                double size = scale + Math.sqrt(c.getX() * c.getX() + c.getY() * c.getY() + c.getZ() * c.getZ());
                for (int shot = 0; shot < 25; shot++) {
                    Point3D from = c.add(5 * scale, gaussian(rnd).normalize());
                    Point3D aim = c.add(1.5 * scale * rnd.nextDouble(), gaussian(rnd).normalize());
                    LocalGeometry g = t.intersection(new Ray(from, aim.subtract(from)));
                    if (g == null) {
                        continue;
                    }
                    Vector3D n = g.getNormal();
                    Vector3D across = gaussian(rnd);
                    across = across.subtract(n.scale(across.dot(n))).normalize();
                    for (double cos : COSINES) {
                        Ray leaving = g.spawnRay(n.scale(cos).add(Math.sqrt(1 - cos * cos), across));
                        checked += checkLeaving(t, g, leaving, size, cos);
                    }
                }
            }
        }
        assertTrue(checked > 500, "leaving rays checked: " + checked);
    }

    private static int checkLeaving(Torus t, LocalGeometry g, Ray leaving, double size, double cos) {
        TorusReference.Roots ref = TorusReference.crossings(t, g, leaving.getDirection());
        double[] got = crossings(t, leaving);
        String msg = "cos=" + cos + " from " + g + " on " + t + ": exact " + Arrays.toString(ref.simple)
                + " touching " + Arrays.toString(ref.touching) + ", got " + Arrays.toString(got);
        if (ref.touching.length > 0) {
            return 0; // a tangent contact somewhere on the line: either answer is right
        }
        int start = -1;
        for (int i = 0; i < ref.simple.length; i++) {
            if (start < 0 || Math.abs(ref.simple[i]) < Math.abs(ref.simple[start])) {
                start = i;
            }
        }
        assertTrue(start >= 0, "the start is a crossing of the line: " + msg);
        // The hit point is off the surface by rounding (~eps size): its own root is within this of 0.
        double zero = 64 * 0x1p-53 * size / Math.abs(cos);
        double[] ahead = new double[ref.simple.length];
        int m = 0;
        for (int i = 0; i < ref.simple.length; i++) {
            if (i == start) {
                continue;
            }
            if (Math.abs(ref.simple[i]) <= zero) {
                return 0; // a second crossing within rounding of the start: ambiguous
            } else if (ref.simple[i] > 0) {
                ahead[m++] = ref.simple[i];
            }
        }
        for (double x : got) {
            assertTrue(x > zero, () -> "found its starting point again: " + msg);
        }
        assertEquals(m, got.length, () -> "crossings ahead: " + msg);
        for (int i = 0; i < m; i++) {
            // Deflation solves the line from the start, which is off the surface by rounding.
            assertEquals(ahead[i], got[i], 1e-9 * t.getMajorRadius() + zero, msg);
        }
        return 1;
    }

    @ParameterizedTest
    @EnumSource(QuarticSolver.class)
    void reflectedAndRefractedChainsStayOnTheRightSide(QuarticSolver s) {
        // Follow a ray bouncing inside the tube by total internal reflection: every bounce
        // must find a later crossing and stay inside the closed tube.
        Torus t = new Torus(new Point3D(0.3, -0.2, 0.1), new Vector3D(0.1, 0.2, 1), 2, 0.5, s);
        Random rnd = new Random(23);
        for (int i = 0; i < 50; i++) {
            Point3D p = surfacePoint(t, rnd);
            Vector3D n = t.normal(p.getX(), p.getY(), p.getZ());
            LocalGeometry g = LocalGeometry.of(p.getX(), p.getY(), p.getZ(), t, false);
            Vector3D d = gaussian(rnd);
            if (d.dot(n) > 0) {
                d = d.negate();
            }
            Ray ray = g.spawnRay(d);
            for (int bounce = 0; bounce < 20; bounce++) {
                LocalGeometry hit = t.intersection(ray);
                assertNotNull(hit, "a ray inside the tube must leave it (bounce " + bounce + ")");
                assertTrue(t.normal(hit).dot(ray.getDirection()) >= 0, "it leaves at the first crossing");
                double travelled = hit.distance(ray.getOrigin());
                assertTrue(travelled > 0 && travelled <= 2 * (t.getMajorRadius() + t.getMinorRadius()) + 1e-9);
                Vector3D m = t.normal(hit);
                Vector3D dir = ray.getDirection();
                Vector3D mirror = dir.subtract(m.scale(2 * dir.dot(m)));
                ray = hit.spawnRay(mirror);
            }
        }
        assertNull(t.intersection(new Ray(new Point3D(0, 0, 50), new Vector3D(0.1, 0.2, 1))), "along the axis, away");
    }

    @ParameterizedTest
    @EnumSource(QuarticSolver.class)
    void keepsTheBasicFormContract(QuarticSolver solver) {
        BasicFormContract.verify(new Torus(new Point3D(1, 0, -1), new Vector3D(0, 1, 1), 1, 0.3, solver),
                new Point3D(1, 0, -1), 1.3);
    }
}
