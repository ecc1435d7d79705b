package org.raja.numerics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.Random;
import java.util.function.BiFunction;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.form.BasicForm;
import org.raja.form.Cone;
import org.raja.form.Cylinder;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.geometry.LocalGeometry;

/**
 * Leaving a surface: a ray leaving a hit point never finds that point again, at
 * every scale from 1e-6 to 1e9 and far from the origin. The hit point comes from
 * {@code form.intersection(ray)} (a {@link LocalGeometry}); the new ray is built from it, so
 * that the exact acne correction applies. For each leaving direction the exact crossings of
 * the line (60-digit arithmetic on the same doubles) are computed; the one at the start (the
 * root nearest 0) is dropped, and the form must report exactly the others that lie ahead.
 */
@Tag("slow")
class SurfaceStartTest {
    static final double[] SCALES = {1e-6, 1e-3, 1, 1e3, 1e6, 1e9};
    /** Cosines of the leaving direction with the normal: straight out to nearly tangent, both sides. */
    static final double[] COSINES = {1, 0.5, 1e-3, 1e-6, -1e-6, -1e-3, -0.5, -1};
    private static final double EPS = Exact.EPS;

    private static Vector3D unit(Random rnd) {
        while (true) {
            double x = 2 * rnd.nextDouble() - 1;
            double y = 2 * rnd.nextDouble() - 1;
            double z = 2 * rnd.nextDouble() - 1;
            double n = Math.sqrt(x * x + y * y + z * z);
            if (n > 0.1 && n <= 1) {
                return new Vector3D(x / n, y / n, z / n);
            }
        }
    }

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

    /**
     * Shoots rays at the form from random points around it; from every hit, leaves in
     * directions of every cosine in {@link #COSINES} and checks the crossings found.
     *
     * @param exact the exact roots of a line (origin, unit direction)
     * @return the number of leaving rays checked
     */
    private static int check(String what, BasicForm form, Point3D centre, double s, Random rnd, int shots,
            BiFunction<Point3D, Vector3D, double[]> exact) {
        int checked = 0;
        for (int shot = 0; shot < shots; shot++) {
            Point3D from = centre.add(4 * s, unit(rnd));
            Point3D aim = centre.add(0.5 * s * rnd.nextDouble(), unit(rnd));
            LocalGeometry g = form.intersection(new Ray(from, aim.subtract(from)));
            if (g == null) {
                continue;
            }
            Vector3D n = g.getNormal();
            Vector3D t = across(rnd, n);
            for (double c : COSINES) {
                Vector3D d = n.scale(c).add(Math.sqrt(1 - c * c), t);
                Ray leaving = g.spawnRay(d);
                double[] buffer = new double[form.maxRoots()];
                int k = form.intersections(leaving, Double.POSITIVE_INFINITY, buffer);
                double[] got = Arrays.copyOf(buffer, k);
                double[] all = exact.apply(g, leaving.getDirection());
                // Drop the crossing at the start: the root nearest zero.
                int start = -1;
                for (int i = 0; i < all.length; i++) {
                    if (start < 0 || Math.abs(all[i]) < Math.abs(all[start])) {
                        start = i;
                    }
                }
                double size = s + Math.sqrt(g.getX() * g.getX() + g.getY() * g.getY() + g.getZ() * g.getZ());
                // The start is off the surface by rounding (~ε size): its own root is within this of 0.
                double zero = 16 * EPS * size / Math.abs(c);
                double[] ahead = new double[all.length];
                int m = 0;
                boolean ambiguous = false;
                for (int i = 0; i < all.length; i++) {
                    if (i == start) {
                        continue;
                    }
                    if (Math.abs(all[i]) <= zero) {
                        ambiguous = true; // a second crossing within rounding of the start
                    } else if (all[i] > 0) {
                        ahead[m++] = all[i];
                    }
                }
                String msg = what + " s=" + s + " cos=" + c + " from " + g + ": exact ahead "
                        + Arrays.toString(Arrays.copyOf(ahead, m)) + ", got " + Arrays.toString(got);
                if (!ambiguous) {
                    for (double tg : got) {
                        assertTrue(tg > zero, () -> "re-hit its starting point: " + msg);
                    }
                    assertEquals(m, got.length, () -> "crossings ahead: " + msg);
                    for (int i = 0; i < m; i++) {
                        assertEquals(ahead[i], got[i], 1e-9 * ahead[i] + zero, msg);
                    }
                }
                checked++;
            }
        }
        return checked;
    }

    @Test
    void sphere() {
        Random rnd = new Random(21);
        for (double s : SCALES) {
            for (double far : new double[] {0, 100}) {
                Point3D c = point(rnd, s).add(far * s, new Vector3D(1, 1, 1));
                double r = s;
                Sphere sphere = new Sphere(c, r);
                int n = check("sphere", sphere, c, s, rnd, 60, (o, d) -> Exact.sphereRoots(o, d, c, r, new double[2]));
                assertTrue(n > 60, "too few leaving rays checked: " + n);
            }
        }
    }

    @Test
    void cylinder() {
        Random rnd = new Random(22);
        for (double s : SCALES) {
            for (double far : new double[] {0, 100}) {
                Point3D p0 = point(rnd, s).add(far * s, new Vector3D(1, 1, 1));
                Cylinder cyl = new Cylinder(p0, unit(rnd), s);
                int n = check("cylinder", cyl, p0, s, rnd, 60,
                        (o, d) -> Exact.cylinderRoots(o, d, p0, cyl.getDirection(), s, new double[2]));
                assertTrue(n > 60, "too few leaving rays checked: " + n);
            }
        }
    }

    @Test
    void cone() {
        Random rnd = new Random(23);
        for (double s : SCALES) {
            for (double far : new double[] {0, 100}) {
                for (double alpha : new double[] {0.35, 1.2}) {
                    Point3D apex = point(rnd, s).add(far * s, new Vector3D(1, 1, 1));
                    Cone cone = new Cone(apex, unit(rnd), alpha);
                    double cos2 = Math.cos(alpha) * Math.cos(alpha);
                    int n = check("cone", cone, apex, s, rnd, 60,
                            (o, d) -> Exact.coneRoots(o, d, apex, cone.getDirection(), cos2));
                    assertTrue(n > 60, "too few leaving rays checked: " + n);
                }
            }
        }
    }

    @Test
    void plane() {
        Random rnd = new Random(24);
        for (double s : SCALES) {
            for (double far : new double[] {0, 100}) {
                Point3D p0 = point(rnd, s).add(far * s, new Vector3D(1, 1, 1));
                Plane plane = new Plane(p0, unit(rnd));
                int n = check("plane", plane, p0, s, rnd, 60, (o, d) -> {
                    double t = Exact.planeRoot(o, d, p0, plane.getNormal());
                    return Double.isNaN(t) ? new double[0] : new double[] {t};
                });
                assertTrue(n > 60, "too few leaving rays checked: " + n);
            }
        }
    }
}
