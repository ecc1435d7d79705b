package org.raja.texturedform;

import static org.raja.TestGeometry.at;
import static org.raja.TestGeometry.diff;
import static org.raja.TestGeometry.exactSphereRoots;
import static org.raja.TestGeometry.norm;
import static org.raja.TestGeometry.randomInBall;
import static org.raja.TestGeometry.randomPoint;
import static org.raja.TestGeometry.randomUnit;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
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
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;

/** Shared fixtures of the constructive-geometry tests (not a test class). */
final class CsgFixtures {
    private CsgFixtures() {
    }

    /** @return a plain texture recognisable by its diffuse grey {@code id} */
    static PlainTexture tex(double id) {
        return new PlainTexture(LocalTexture.diffuse(RGB.grey(id)));
    }

    /** @return the id of a local texture made by {@link #tex} */
    static double id(LocalTexture t) {
        return t.getKd().getRed();
    }

    static BasicTexturedForm leaf(BasicForm f, double in, double out) {
        return new BasicTexturedForm(f, tex(in), tex(out));
    }

    /** @return a random form of each kind in turn, around the origin */
    static BasicForm randomForm(Random rnd, int kind) {
        switch (kind % 4) {
            case 0:
                return new Sphere(randomPoint(rnd, 3), 0.5 + 3 * rnd.nextDouble());
            case 1:
                return new Cylinder(randomPoint(rnd, 3), randomUnit(rnd), 0.5 + 2 * rnd.nextDouble());
            case 2:
                return new Cone(randomPoint(rnd, 3), randomUnit(rnd), 0.2 + 1.1 * rnd.nextDouble());
            default:
                return new Plane(randomPoint(rnd, 3), randomUnit(rnd));
        }
    }

    /**
     * Points to test point-set laws on: random points of a box, and hit points (local
     * geometries, whose containment is decided by identity) of each of the given forms.
     */
    static List<Point3D> samplePoints(Random rnd, int n, BasicForm... forms) {
        List<Point3D> points = new ArrayList<>();
        while (points.size() < n) {
            points.add(randomPoint(rnd, 6));
            for (BasicForm f : forms) {
                LocalGeometry g = f.intersection(new Ray(randomPoint(rnd, 6), randomUnit(rnd)));
                if (g != null) {
                    points.add(g);
                }
            }
        }
        return points;
    }

    /** Two overlapping spheres (neither inside the other). */
    static Sphere[] overlappingSpheres(Random rnd) {
        Point3D c1 = randomPoint(rnd, 5);
        double r1 = 0.5 + 2.5 * rnd.nextDouble();
        double r2 = 0.5 + 2.5 * rnd.nextDouble();
        double lo = Math.abs(r1 - r2);
        double d = lo + (r1 + r2 - lo) * (0.1 + 0.8 * rnd.nextDouble());
        Vector3D u = randomUnit(rnd);
        return new Sphere[] {new Sphere(c1, r1), new Sphere(at(c1, d, u), r2)};
    }

    /** A ray aimed at a random point of one of the spheres, from anywhere around them. */
    static Ray rayAt(Random rnd, Sphere[] s) {
        Sphere target = s[rnd.nextInt(s.length)];
        Point3D from = randomPoint(rnd, 12);
        Point3D to = randomInBall(rnd, target.getCenter(), target.getRadius());
        Vector3D d = diff(to, from);
        return norm(d) > 1e-3 ? new Ray(from, d) : new Ray(from, new Vector3D(1, 0, 0));
    }

    /** The outcome of the analytic search below. */
    static final class Expected {
        static final Expected NONE = new Expected(Double.NaN, -1);
        static final Expected AMBIGUOUS = new Expected(Double.NaN, -2);
        final double t;
        final int sphere;

        Expected(double t, int sphere) {
            this.t = t;
            this.sphere = sphere;
        }
    }

    /**
     * The nearest boundary point of the union (or intersection) of two spheres along a ray,
     * computed analytically: every root of each sphere with t > 0 is a candidate; for a
     * union it must not lie strictly inside the other sphere, for an intersection it must
     * lie inside it. When the ray starts on sphere {@code from} (index, or -1), the root of
     * that sphere nearest to 0 is the start and is dropped. Candidates within
     * {@code 1e-7} of a decision (a root near 0, a point near the other sphere's surface)
     * make the answer {@link Expected#AMBIGUOUS}.
     */
    static Expected nearest(Ray ray, Sphere[] s, boolean union, int from) {
        Point3D o = ray.getOrigin();
        Vector3D d = ray.getDirection();
        double best = Double.POSITIVE_INFINITY;
        int bestSphere = -1;
        double firstAmbiguous = Double.POSITIVE_INFINITY;
        for (int i = 0; i < s.length; i++) {
            double[] roots = exactSphereRoots(o, d, s[i].getCenter(), s[i].getRadius());
            if (roots == null) {
                continue;
            }
            if (roots[1] - roots[0] < 1e-7) {
                firstAmbiguous = Math.min(firstAmbiguous, Math.max(0, roots[0])); // tangent
                continue;
            }
            for (int k = 0; k < 2; k++) {
                double t = roots[k];
                if (i == from && Math.abs(t) < Math.abs(roots[1 - k])) {
                    if (Math.abs(t) > 1e-9) {
                        firstAmbiguous = 0; // the start is not where it should be
                    }
                    continue;
                }
                if (Math.abs(t) < 1e-7) {
                    firstAmbiguous = Math.min(firstAmbiguous, 0);
                    continue;
                }
                if (t < 0) {
                    continue;
                }
                Point3D q = at(o, t, d);
                boolean ok = true;
                boolean ambiguous = false;
                for (int j = 0; j < s.length; j++) {
                    if (j == i) {
                        continue;
                    }
                    double m = norm(diff(q, s[j].getCenter())) - s[j].getRadius();
                    if (Math.abs(m) < 1e-7) {
                        ambiguous = true;
                    }
                    ok &= union ? m >= 0 : m <= 0;
                }
                if (ambiguous) {
                    firstAmbiguous = Math.min(firstAmbiguous, t);
                } else if (ok && t < best) {
                    best = t;
                    bestSphere = i;
                }
            }
        }
        if (firstAmbiguous < Double.POSITIVE_INFINITY && firstAmbiguous <= best + 1e-7) {
            return Expected.AMBIGUOUS;
        }
        return bestSphere < 0 ? Expected.NONE : new Expected(best, bestSphere);
    }
}
