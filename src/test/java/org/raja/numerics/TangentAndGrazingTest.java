package org.raja.numerics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.util.Arrays;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.form.BasicForm;
import org.raja.form.Cone;
import org.raja.form.Cylinder;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.geometry.LocalGeometry;
import org.raja.scene.HorizontalCamera;
import org.raja.scene.Scene;
import org.raja.scene.World;
import org.raja.solid.BasicSolid;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.volume.IsotropicVolume;

/**
 * Tangent and grazing rays on every form. Each computed root is
 * compared with the exact root of the very doubles the form was given (60-digit arithmetic).
 * The tolerance is what a backward-stable computation owes: the exact answer for a ray whose
 * origin is moved by {@code delta = 64 ε (|origin - form| + size)}. Near a tangent the answer
 * is ill-conditioned, so within that backward error either a hit or a miss is accepted; outside
 * it the answer must be the exact one. Every hit must have a finite point and a unit normal.
 */
class TangentAndGrazingTest {
    static final double[] SCALES = {1e-6, 1e-3, 1, 1e3, 1e6, 1e9};
    private static final double EPS = Exact.EPS;

    // ---------------------------------------------------------------- helpers

    private static double len(double x, double y, double z) {
        return Math.sqrt(x * x + y * y + z * z);
    }

    private static double dist(Point3D a, Point3D b) {
        return len(a.getX() - b.getX(), a.getY() - b.getY(), a.getZ() - b.getZ());
    }

    private static Vector3D unit(Random rnd) {
        while (true) {
            double x = 2 * rnd.nextDouble() - 1;
            double y = 2 * rnd.nextDouble() - 1;
            double z = 2 * rnd.nextDouble() - 1;
            double n = len(x, y, z);
            if (n > 0.1 && n <= 1) {
                return new Vector3D(x / n, y / n, z / n);
            }
        }
    }

    /** @return a unit vector orthogonal to the unit vector {@code n} */
    private static Vector3D across(Random rnd, Vector3D n) {
        while (true) {
            Vector3D r = unit(rnd);
            Vector3D t = r.subtract(n.scale(r.dot(n)));
            if (t.norm() > 0.2) {
                return t.normalize();
            }
        }
    }

    private static Point3D point(Random rnd, double s) {
        return new Point3D(s * (2 * rnd.nextDouble() - 1), s * (2 * rnd.nextDouble() - 1),
                s * (2 * rnd.nextDouble() - 1));
    }

    /** Roots of the form for the ray, as the form computes them (all of them, negatives too). */
    private static double[] roots(BasicForm f, Ray ray) {
        double[] out = new double[f.maxRoots()];
        Point3D o = ray.getOrigin();
        Vector3D d = ray.getDirection();
        int n = f.roots(o.getX(), o.getY(), o.getZ(), d.getX(), d.getY(), d.getZ(), out);
        double[] r = new double[n];
        System.arraycopy(out, 0, r, 0, n);
        for (double t : r) {
            if (Double.isNaN(t)) {
                fail(f + ": NaN root for " + ray);
            }
        }
        return r;
    }

    /** The hit through the public API: finite point, unit finite normal. */
    static LocalGeometry checkedIntersection(BasicForm f, Ray ray) {
        return checkedIntersection(f, ray, true);
    }

    /** The hit through the public API: finite point and normal, unit when {@code unit}. */
    static LocalGeometry checkedIntersection(BasicForm f, Ray ray, boolean unit) {
        LocalGeometry g;
        try {
            g = f.intersection(ray);
        } catch (RuntimeException e) {
            throw new AssertionError(f + ": " + e + " for " + ray, e);
        }
        if (g != null) {
            assertTrue(g.isFinite(), () -> f + ": hit point not finite for " + ray);
            Vector3D n = g.getNormal();
            assertTrue(n.isFinite(), () -> f + ": normal not finite at " + g);
            if (unit) {
                assertEquals(1, n.norm(), 1e-9, () -> f + ": normal not unit at " + g + ": " + n);
            }
        }
        return g;
    }

    /**
     * Judges the computed roots of a quadric against the exact ones.
     *
     * @param h2 the exact squared half-chord and the parameter of the closest point
     * @param r the radius
     * @param delta the backward error allowed on the origin
     * @param scale dt per unit of chord (1 for the sphere, 1/|d⊥| for the cylinder); a
     *        backward error of 64 ε on the direction adds {@code 64 ε |t| scale}
     */
    private static void judgeQuadric(String what, double[] got, double[] exact, double[] h2, double r,
            double delta, double scale) {
        double band = 2 * r * delta + delta * delta;
        double h = h2[0];
        if (h > band) {
            assertEquals(2, got.length, () -> what + ": must hit (exact half-chord^2 " + h + ", band " + band + ")");
            double tol = scale * (delta + Math.sqrt(h + band) - Math.sqrt(h - band));
            for (int i = 0; i < 2; i++) {
                int k = i;
                assertEquals(exact[i], got[i], tol + 64 * EPS * Math.abs(exact[i]) * scale, () -> what + ": root " + k);
            }
        } else if (h < -band) {
            assertEquals(0, got.length, () -> what + ": must miss (exact half-chord^2 " + h + ", band " + band
                    + "), got roots " + Arrays.toString(got));
        } else {
            double tol = scale * (delta + Math.sqrt(Math.max(h, 0) + band));
            for (double t : got) {
                assertEquals(h2[1], t, tol + 64 * EPS * Math.abs(t) * scale, () -> what + ": tangent hit far from the contact");
            }
        }
    }

    // ---------------------------------------------------------------- sphere

    @Test
    void sphereTangentRaysAxisAligned() {
        for (double s : SCALES) {
            Sphere sphere = new Sphere(new Point3D(0, 0, 0), s);
            for (double k : new double[] {1, 1 + 1e-12, 1 - 1e-12}) {
                Ray ray = new Ray(new Point3D(-10 * s, k * s, 0), new Vector3D(1, 0, 0));
                double[] h2 = new double[2];
                double[] exact = Exact.sphereRoots(ray.getOrigin(), ray.getDirection(), sphere.getCenter(), s, h2);
                double delta = 64 * EPS * 11 * s;
                judgeQuadric("sphere s=" + s + " k=" + k, roots(sphere, ray), exact, h2, s, delta, 1);
                LocalGeometry g = checkedIntersection(sphere, ray);
                if (k > 1) {
                    assertNull(g, "closest approach r(1+1e-12) must miss");
                } else if (k < 1) {
                    assertTrue(g != null, "closest approach r(1-1e-12) must hit");
                }
            }
        }
    }

    @Test
    void sphereTangentRaysOblique() {
        Random rnd = new Random(5);
        for (double s : SCALES) {
            for (int trial = 0; trial < 300; trial++) {
                double r = s * (0.5 + rnd.nextDouble());
                Point3D c = trial % 2 == 0 ? point(rnd, s) : point(rnd, 1e3 * s);
                Vector3D d = unit(rnd);
                Vector3D e = across(rnd, d);
                double[] etas = {0, 1e-12, -1e-12, 1e-9, -1e-9, 1e-6, -1e-6};
                double eta = etas[trial % etas.length];
                double lead = trial % 3 == 0 ? 1e3 * r : 10 * r;
                Point3D q = c.add(r * (1 + eta), e);
                Ray ray = new Ray(q.add(-lead, d), d);
                double[] h2 = new double[2];
                double[] exact = Exact.sphereRoots(ray.getOrigin(), ray.getDirection(), c, r, h2);
                double delta = 64 * EPS * (dist(ray.getOrigin(), c) + Exact.norm(c) + r);
                Sphere sphere = new Sphere(c, r);
                String what = "sphere s=" + s + " trial " + trial + " eta=" + eta;
                judgeQuadric(what, roots(sphere, ray), exact, h2, r, delta, 1);
                checkedIntersection(sphere, ray);
            }
        }
    }

    // ---------------------------------------------------------------- cylinder

    @Test
    void cylinderTangentRaysAxisAligned() {
        for (double s : SCALES) {
            Cylinder cyl = new Cylinder(new Point3D(0, 0, 0), new Vector3D(0, 0, 1), s);
            for (double k : new double[] {1, 1 + 1e-12, 1 - 1e-12}) {
                Ray ray = new Ray(new Point3D(-10 * s, k * s, 7 * s), new Vector3D(1, 0, 0.3));
                double[] h2 = new double[2];
                double[] exact = Exact.cylinderRoots(ray.getOrigin(), ray.getDirection(), cyl.getOrigin(),
                        cyl.getDirection(), s, h2);
                double perp = len(ray.getDirection().getX(), ray.getDirection().getY(), 0);
                judgeQuadric("cylinder s=" + s + " k=" + k, roots(cyl, ray), exact, h2, s, 64 * EPS * 11 * s,
                        1 / perp);
                LocalGeometry g = checkedIntersection(cyl, ray);
                if (k > 1) {
                    assertNull(g, "closest approach r(1+1e-12) must miss");
                } else if (k < 1) {
                    assertTrue(g != null, "closest approach r(1-1e-12) must hit");
                }
            }
        }
    }

    @Test
    void cylinderTangentRaysOblique() {
        Random rnd = new Random(6);
        for (double s : SCALES) {
            for (int trial = 0; trial < 300; trial++) {
                double r = s * (0.5 + rnd.nextDouble());
                Point3D p0 = trial % 2 == 0 ? point(rnd, s) : point(rnd, 1e3 * s);
                Vector3D a = unit(rnd);
                Vector3D d = unit(rnd);
                if (Math.abs(a.dot(d)) > 0.95) {
                    continue;
                }
                Vector3D e = a.cross(d).normalize();
                double[] etas = {0, 1e-12, -1e-12, 1e-9, -1e-9, 1e-6, -1e-6};
                double eta = etas[trial % etas.length];
                double lead = trial % 3 == 0 ? 1e3 * r : 10 * r;
                Point3D q = p0.add(r * (1 + eta), e).add(s * (2 * rnd.nextDouble() - 1), a);
                Ray ray = new Ray(q.add(-lead, d), d);
                Cylinder cyl = new Cylinder(p0, a, r);
                double[] h2 = new double[2];
                double[] exact = Exact.cylinderRoots(ray.getOrigin(), ray.getDirection(), p0, cyl.getDirection(), r,
                        h2);
                Vector3D dir = ray.getDirection();
                double perp = dir.subtract(cyl.getDirection().scale(dir.dot(cyl.getDirection()))).norm();
                double delta = 64 * EPS * (dist(ray.getOrigin(), p0) + Exact.norm(p0) + r);
                String what = "cylinder s=" + s + " trial " + trial + " eta=" + eta;
                judgeQuadric(what, roots(cyl, ray), exact, h2, r, delta, 1 / perp);
                checkedIntersection(cyl, ray);
            }
        }
    }

    @Test
    void cylinderRaysParallelToAnAxisAlignedAxisNeverCross() {
        for (double s : SCALES) {
            Cylinder z = new Cylinder(new Point3D(s, -s, 0), new Vector3D(0, 0, 1), s);
            for (double off : new double[] {0, 0.5, 1, 2}) {
                for (int sign : new int[] {1, -1}) {
                    Ray ray = new Ray(new Point3D(s + off * s, -s, 3 * s), new Vector3D(0, 0, sign));
                    assertEquals(0, roots(z, ray).length, "parallel ray at " + off + " r");
                    assertNull(checkedIntersection(z, ray));
                }
            }
        }
    }

    /**
     * A ray whose direction is the cylinder's own (normalised) oblique axis: the exact answer
     * for these doubles is no crossing at all, or one so far away (t > 1e6 r) that it does not
     * matter, and in any case no exception.
     */
    @Test
    void cylinderRaysAlongAnObliqueAxis() {
        Random rnd = new Random(7);
        for (double s : SCALES) {
            for (int trial = 0; trial < 400; trial++) {
                Point3D p0 = point(rnd, s);
                Cylinder cyl = new Cylinder(p0, unit(rnd), s);
                Vector3D e = across(rnd, cyl.getDirection());
                double off = new double[] {0, 0.5, 0.999999, 2}[trial % 4];
                Ray ray = new Ray(p0.add(off * s, e), cyl.getDirection());
                for (double t : roots(cyl, ray)) {
                    assertTrue(Math.abs(t) > 1e6 * s, "parallel ray crossing at t = " + t + " (s = " + s + ")");
                }
                checkedIntersection(cyl, ray);
            }
        }
    }

    @Test
    void cylinderRaysNearlyParallelToTheAxis() {
        Random rnd = new Random(17);
        for (double s : SCALES) {
            for (int trial = 0; trial < 50; trial++) {
                Point3D p0 = point(rnd, s);
                Cylinder cyl = new Cylinder(p0, unit(rnd), s);
                Vector3D e = across(rnd, cyl.getDirection());
                double off = new double[] {0, 0.5, 0.999999, 2}[trial % 4];
                for (double tilt : new double[] {1e-3, 1e-6, 1e-9}) {
                    Ray near = new Ray(p0.add(off * s, e), cyl.getDirection().add(tilt, e));
                    double[] h2 = new double[2];
                    double[] exact = Exact.cylinderRoots(near.getOrigin(), near.getDirection(), p0,
                            cyl.getDirection(), s, h2);
                    Vector3D dir = near.getDirection();
                    double perp = dir.subtract(cyl.getDirection().scale(dir.dot(cyl.getDirection()))).norm();
                    double delta = 64 * EPS * (dist(near.getOrigin(), p0) + Exact.norm(p0) + s);
                    judgeQuadric("near-parallel s=" + s + " off=" + off + " tilt=" + tilt, roots(cyl, near), exact,
                            h2, s, delta, 1 / perp);
                    checkedIntersection(cyl, near);
                }
            }
        }
    }

    // ---------------------------------------------------------------- plane

    @Test
    void planeGrazingRays() {
        Random rnd = new Random(8);
        for (double s : SCALES) {
            for (int trial = 0; trial < 40; trial++) {
                Vector3D n = unit(rnd);
                Point3D p0 = trial % 2 == 0 ? point(rnd, s) : point(rnd, 1e3 * s);
                Plane plane = new Plane(p0, n);
                Vector3D nn = plane.getNormal();
                Vector3D e = across(rnd, nn);
                for (int k = 3; k <= 12; k++) {
                    double theta = Math.pow(10, -k);
                    for (int side : new int[] {1, -1}) {
                        // From height s above (side 1, going down) or below (side -1, going up).
                        Point3D o = p0.add(side * s, nn).add(s * (2 * rnd.nextDouble() - 1), e);
                        Vector3D d = e.scale(Math.cos(theta)).add(-side * Math.sin(theta), nn);
                        Ray ray = new Ray(o, d);
                        double exact = Exact.planeRoot(o, ray.getDirection(), p0, nn);
                        double[] got = roots(plane, ray);
                        assertEquals(1, got.length, "grazing ray at 1e-" + k);
                        double den = Math.abs(nn.dot(ray.getDirection()));
                        double tol = 64 * EPS * (Exact.norm(p0) + Exact.norm(o) + Math.abs(exact)) / den;
                        assertEquals(exact, got[0], tol, "plane s=" + s + " theta=1e-" + k);
                        LocalGeometry g = checkedIntersection(plane, ray);
                        assertTrue(g != null, "grazing ray at 1e-" + k + " must hit");
                    }
                }
                // Exactly parallel, in the plane's own axis-aligned case: never a hit.
                Plane flat = new Plane(p0, new Vector3D(0, 0, 1));
                assertNull(checkedIntersection(flat, new Ray(p0.add(s, new Vector3D(0, 0, 1)), new Vector3D(1, 0.5, 0))));
                assertNull(checkedIntersection(flat, new Ray(p0, new Vector3D(1, 0.5, 0))));
            }
        }
    }

    // ---------------------------------------------------------------- cone

    /** Distance from p to the surface of the double cone (apex o, unit axis a, half-angle alpha). */
    private static double coneDistance(Point3D p, Point3D o, Vector3D a, double alpha) {
        Vector3D w = p.subtract(o);
        double along = Math.abs(w.dot(a));
        double across = w.cross(a).norm();
        double phi = Math.atan2(across, along);
        return w.norm() * Math.abs(Math.sin(phi - alpha));
    }

    /** A unit vector at angle beta from the unit vector a. */
    private static Vector3D atAngle(Random rnd, Vector3D a, double beta) {
        Vector3D e = across(rnd, a);
        return a.scale(Math.cos(beta)).add(Math.sin(beta), e);
    }

    @Test
    void coneRaysThroughTheApex() {
        Random rnd = new Random(9);
        for (double s : SCALES) {
            for (int trial = 0; trial < 60; trial++) {
                double alpha = new double[] {0.35, 1e-3, 1.5}[trial % 3];
                Point3D apex = trial % 2 == 0 ? point(rnd, s) : point(rnd, 1e3 * s);
                Cone cone = new Cone(apex, unit(rnd), alpha);
                Vector3D a = cone.getDirection();
                for (double beta : new double[] {0, alpha / 2, Math.min(2 * alpha, (alpha + Math.PI / 2) / 2),
                        Math.PI / 2, Math.PI - alpha / 3}) {
                    Vector3D g = atAngle(rnd, a, beta);
                    double lead = 10 * s;
                    Ray ray = new Ray(apex.add(-lead, g), g);
                    double gap = Math.abs(Math.sin(Math.min(Math.abs(beta - alpha), Math.abs(Math.PI - beta - alpha))));
                    double tol = 1024 * EPS * (lead + Exact.norm(apex)) / gap;
                    for (double t : roots(cone, ray)) {
                        // A line through the apex meets the cone only there.
                        assertEquals(lead, t, tol, "cone s=" + s + " alpha=" + alpha + " beta=" + beta);
                    }
                    checkedIntersection(cone, ray, false); // see coneNormalIsUnitAtHitsNearTheApex
                }
            }
        }
    }

    @Test
    void coneRaysAlongAGenerator() {
        Random rnd = new Random(10);
        for (double s : SCALES) {
            for (int trial = 0; trial < 60; trial++) {
                double alpha = new double[] {0.35, 1e-3, 1.5}[trial % 3];
                Point3D apex = trial % 2 == 0 ? point(rnd, s) : point(rnd, 1e3 * s);
                Cone cone = new Cone(apex, unit(rnd), alpha);
                Vector3D a = cone.getDirection();
                Vector3D g = atAngle(rnd, a, alpha);
                double lead = 10 * s;
                // On the generator through the apex, and on lines parallel to it just inside and outside.
                Vector3D out = g.cross(a).cross(g).normalize(); // across the generator, in its plane with a
                for (double off : new double[] {0, 1e-12, -1e-12, 1e-6, -1e-6}) {
                    Point3D start = apex.add(-lead, g).add(off * s, out);
                    Ray ray = new Ray(start, g);
                    for (double t : roots(cone, ray)) {
                        assertTrue(Double.isFinite(t), "cone generator root " + t);
                    }
                    LocalGeometry hit = checkedIntersection(cone, ray, false); // see coneNormalIsUnitAtHitsNearTheApex
                    if (hit != null) {
                        double dd = coneDistance(hit, apex, a, alpha);
                        double scaleHere = dist(hit, apex) + lead + Exact.norm(apex);
                        assertTrue(dd <= 1e-9 * scaleHere, "cone s=" + s + " alpha=" + alpha + " off=" + off
                                + ": hit at " + dd + " from the surface (" + scaleHere + ")");
                    }
                }
            }
        }
    }

    /**
     * A camera on the axis of an oblique tube, looking along it: the centre pixel of an odd-sized
     * image is a ray along the axis (up to the ulp of the normalisations). Rendering must not
     * throw. Axes from a fixed seed; 7 of these 200 threw IllegalArgumentException (cannot
     * normalise the zero vector) from Cylinder.normal when measured.
     */
    @Test
    void cameraLookingDownAnObliqueTubeRenders() {
        Random rnd = new Random(3);
        int failed = 0;
        String first = null;
        for (int k = 0; k < 200; k++) {
            Vector3D a = new Vector3D(rnd.nextDouble() - .5, rnd.nextDouble() - .5, rnd.nextDouble() - .5);
            Point3D o = new Point3D(rnd.nextDouble() * 10, rnd.nextDouble() * 10, rnd.nextDouble() * 10);
            Cylinder tube = new Cylinder(o, a, 1);
            BasicSolid s = new BasicSolid(new BasicTexturedForm(tube, Numerics.matt(RGB.grey(0.5))),
                    IsotropicVolume.VACUUM);
            World w = new World(s, List.of(), RGB.grey(0.1), RGB.WHITE, IsotropicVolume.VACUUM);
            try {
                Numerics.render(new Scene(w, new HorizontalCamera(o, a, 1, 1, 1)), 3, 3);
            } catch (RuntimeException e) {
                failed++;
                if (first == null) {
                    first = "axis " + a + ", eye " + o + ": " + e;
                }
            }
        }
        assertEquals(0, failed, failed + " of 200 renders threw; first: " + first);
    }

    /**
     * The normal of a hit is a unit vector. The cone's {@code cot α û ∓ csc α a} is unit only
     * when {@code û} lies exactly on the cone; at a hit within rounding of the apex û is noise.
     */
    @Test
    void coneNormalIsUnitAtHitsNearTheApex() {
        Random rnd = new Random(11);
        for (double s : SCALES) {
            for (int trial = 0; trial < 60; trial++) {
                double alpha = new double[] {0.35, 1e-3, 1.5}[trial % 3];
                Point3D apex = trial % 2 == 0 ? point(rnd, s) : point(rnd, 1e3 * s);
                Cone cone = new Cone(apex, unit(rnd), alpha);
                Vector3D a = cone.getDirection();
                for (double beta : new double[] {0, alpha, Math.PI / 2}) {
                    Vector3D g = atAngle(rnd, a, beta);
                    checkedIntersection(cone, new Ray(apex.add(-10 * s, g), g), true);
                }
            }
        }
    }
}
