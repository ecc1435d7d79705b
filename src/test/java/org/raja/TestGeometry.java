package org.raja;

import java.util.Random;

/**
 * Independent geometry helpers for the tests: random points and directions, and the
 * plain vector arithmetic the tests use to compute expected values without going through
 * the library's own code paths. Not a test class.
 */
public final class TestGeometry {
    private TestGeometry() {
    }

    /** @return a uniformly distributed unit vector */
    public static Vector3D randomUnit(Random rnd) {
        while (true) {
            double x = 2 * rnd.nextDouble() - 1;
            double y = 2 * rnd.nextDouble() - 1;
            double z = 2 * rnd.nextDouble() - 1;
            double n2 = x * x + y * y + z * z;
            if (n2 > 1e-4 && n2 <= 1) {
                double n = Math.sqrt(n2);
                return new Vector3D(x / n, y / n, z / n);
            }
        }
    }

    /** @return a point uniformly distributed in the cube [-s, s]^3 */
    public static Point3D randomPoint(Random rnd, double s) {
        return new Point3D(s * (2 * rnd.nextDouble() - 1), s * (2 * rnd.nextDouble() - 1),
                s * (2 * rnd.nextDouble() - 1));
    }

    /** @return a point uniformly distributed in the ball of centre c and radius r */
    public static Point3D randomInBall(Random rnd, Point3D c, double r) {
        while (true) {
            double x = 2 * rnd.nextDouble() - 1;
            double y = 2 * rnd.nextDouble() - 1;
            double z = 2 * rnd.nextDouble() - 1;
            if (x * x + y * y + z * z <= 1) {
                return new Point3D(c.getX() + r * x, c.getY() + r * y, c.getZ() + r * z);
            }
        }
    }

    /**
     * A random unit vector on one side of the plane orthogonal to {@code n} (a unit
     * vector): {@code sign(v·n) = side}. The magnitude of {@code v·n} is spread over many
     * orders of magnitude, from 1 down to about 1e-6 (nearly tangent directions).
     */
    public static Vector3D randomOnSide(Random rnd, Vector3D n, int side) {
        Vector3D t = tangent(rnd, n);
        double c;
        if (rnd.nextInt(4) == 0) {
            c = Math.pow(10, -6 * rnd.nextDouble()); // nearly tangent, down to 1e-6
        } else {
            c = Math.max(1e-6, rnd.nextDouble());
        }
        double s = Math.sqrt(1 - c * c);
        double k = side > 0 ? c : -c;
        return new Vector3D(k * n.getX() + s * t.getX(), k * n.getY() + s * t.getY(),
                k * n.getZ() + s * t.getZ());
    }

    /** @return a random unit vector orthogonal to the unit vector {@code n} */
    public static Vector3D tangent(Random rnd, Vector3D n) {
        while (true) {
            Vector3D r = randomUnit(rnd);
            Vector3D t = sub(r, scale(dot(r, n), n));
            double l = norm(t);
            if (l > 0.1) {
                return scale(1 / l, t);
            }
        }
    }

    public static double dot(Vector3D a, Vector3D b) {
        return a.getX() * b.getX() + a.getY() * b.getY() + a.getZ() * b.getZ();
    }

    public static Vector3D sub(Vector3D a, Vector3D b) {
        return new Vector3D(a.getX() - b.getX(), a.getY() - b.getY(), a.getZ() - b.getZ());
    }

    public static Vector3D plus(Vector3D a, Vector3D b) {
        return new Vector3D(a.getX() + b.getX(), a.getY() + b.getY(), a.getZ() + b.getZ());
    }

    public static Vector3D scale(double k, Vector3D a) {
        return new Vector3D(k * a.getX(), k * a.getY(), k * a.getZ());
    }

    public static Vector3D cross(Vector3D a, Vector3D b) {
        return new Vector3D(a.getY() * b.getZ() - a.getZ() * b.getY(), a.getZ() * b.getX() - a.getX() * b.getZ(),
                a.getX() * b.getY() - a.getY() * b.getX());
    }

    public static double norm(Vector3D a) {
        return Math.sqrt(dot(a, a));
    }

    public static Vector3D unit(Vector3D a) {
        return scale(1 / norm(a), a);
    }

    /** @return {@code p - q} */
    public static Vector3D diff(Point3D p, Point3D q) {
        return new Vector3D(p.getX() - q.getX(), p.getY() - q.getY(), p.getZ() - q.getZ());
    }

    /** @return {@code p + t v} */
    public static Point3D at(Point3D p, double t, Vector3D v) {
        return new Point3D(p.getX() + t * v.getX(), p.getY() + t * v.getY(), p.getZ() + t * v.getZ());
    }

    /** @return the distance of two points */
    public static double dist(Point3D p, Point3D q) {
        return norm(diff(p, q));
    }

    /** @return the largest componentwise difference of two vectors */
    public static double maxDiff(Vector3D a, Vector3D b) {
        return Math.max(Math.abs(a.getX() - b.getX()),
                Math.max(Math.abs(a.getY() - b.getY()), Math.abs(a.getZ() - b.getZ())));
    }

    /** @return the parameter of {@code p} along the ray {@code o + t d} ({@code d} unit) */
    public static double param(Point3D o, Vector3D d, Point3D p) {
        return dot(diff(p, o), d);
    }

    /**
     * The roots of the line {@code o + t d} (d unit) with the sphere, by the textbook
     * formula: {@code {t1, t2}} ascending, or null when the line misses.
     */
    public static double[] sphereRoots(Point3D o, Vector3D d, Point3D c, double r) {
        Vector3D f = diff(o, c);
        double b = dot(f, d);
        double cc = dot(f, f) - r * r;
        double disc = b * b - cc;
        if (disc < 0) {
            return null;
        }
        double s = Math.sqrt(disc);
        return new double[] {-b - s, -b + s};
    }

    /**
     * Whether a box holds a point up to {@code tol} on every side: hit points are rounded
     * and may lie an ulp or so outside the exact boundary the box holds.
     */
    public static boolean nearlyInside(org.raja.shape.Bounds b, Point3D p, double tol) {
        return p.getX() >= b.getMinX() - tol && p.getX() <= b.getMaxX() + tol && p.getY() >= b.getMinY() - tol
                && p.getY() <= b.getMaxY() + tol && p.getZ() >= b.getMinZ() - tol && p.getZ() <= b.getMaxZ() + tol;
    }

    /**
     * A double-double number (hi + lo, about 106 bits), from error-free transformations:
     * enough to compute quadratic coefficients and discriminants without cancellation
     * trouble, independently of the library's arithmetic.
     */
    private static final class DD {
        final double hi;
        final double lo;

        DD(double hi, double lo) {
            this.hi = hi;
            this.lo = lo;
        }

        static DD of(double x) {
            return new DD(x, 0);
        }

        static DD twoSum(double a, double b) {
            double s = a + b;
            double bb = s - a;
            double err = (a - (s - bb)) + (b - bb);
            return new DD(s, err);
        }

        static DD twoProd(double a, double b) {
            double p = a * b;
            return new DD(p, Math.fma(a, b, -p));
        }

        DD add(DD o) {
            DD s = twoSum(hi, o.hi);
            double lo2 = s.lo + lo + o.lo;
            return quick(s.hi, lo2);
        }

        DD neg() {
            return new DD(-hi, -lo);
        }

        DD sub(DD o) {
            return add(o.neg());
        }

        DD mul(DD o) {
            DD p = twoProd(hi, o.hi);
            double lo2 = p.lo + (hi * o.lo + lo * o.hi);
            return quick(p.hi, lo2);
        }

        static DD quick(double a, double b) {
            double s = a + b;
            return new DD(s, b - (s - a));
        }

        double value() {
            return hi + lo;
        }

        int signum() {
            double v = hi + lo;
            return v > 0 ? 1 : v < 0 ? -1 : 0;
        }
    }

    /**
     * The real roots, ascending, of {@code A t^2 + 2 B t + C = 0} from coefficients and a
     * discriminant computed in double-double; null when there is none; one root when
     * {@code A = 0}.
     */
    private static double[] quadratic(DD a, DD b, DD c) {
        if (a.signum() == 0) {
            if (b.signum() == 0) {
                return null;
            }
            return new double[] {-c.value() / (2 * b.value())};
        }
        DD disc = b.mul(b).sub(a.mul(c));
        if (disc.signum() < 0) {
            return null;
        }
        // cancellation-free: q = -(B + sign(B) sqrt(disc)), roots q/A and C/q
        double s = Math.sqrt(disc.value());
        double bv = b.value();
        double q = -(bv + Math.copySign(s, bv));
        if (q == 0) {
            return new double[] {0, 0};
        }
        double t1 = q / a.value();
        double t2 = c.value() / q;
        return t1 <= t2 ? new double[] {t1, t2} : new double[] {t2, t1};
    }

    private static DD[] minus(Point3D p, Point3D q) {
        return new DD[] {DD.twoSum(p.getX(), -q.getX()), DD.twoSum(p.getY(), -q.getY()),
            DD.twoSum(p.getZ(), -q.getZ())};
    }

    private static DD[] dd(Vector3D v) {
        return new DD[] {DD.of(v.getX()), DD.of(v.getY()), DD.of(v.getZ())};
    }

    private static DD dotD(DD[] u, DD[] v) {
        return u[0].mul(v[0]).add(u[1].mul(v[1])).add(u[2].mul(v[2]));
    }

    /** The roots (accurate to a few ulps) of the line {@code o + t d} with a sphere (d as given). */
    public static double[] exactSphereRoots(Point3D o, Vector3D d, Point3D c, double r) {
        DD[] f = minus(o, c);
        DD[] dv = dd(d);
        return quadratic(dotD(dv, dv), dotD(f, dv), dotD(f, f).sub(DD.twoProd(r, r)));
    }

    /**
     * The roots of the line {@code o + t d} with the infinite cylinder of axis point
     * {@code p}, axis {@code a} (taken as exact, renormalised here) and radius {@code r}.
     */
    public static double[] exactCylinderRoots(Point3D o, Vector3D d, Point3D p, Vector3D a, double r) {
        DD[] f = minus(o, p);
        DD[] dv = dd(d);
        DD[] av = dd(a);
        double a2 = dotD(av, av).value();
        // the perpendicular parts, with the axis' rounding error (|a|^2 - 1 ~ 1e-16) divided out
        DD fa = dotD(f, av);
        DD da = dotD(dv, av);
        DD[] fp = new DD[3];
        DD[] dp = new DD[3];
        for (int i = 0; i < 3; i++) {
            fp[i] = f[i].sub(fa.mul(av[i]).mul(DD.of(1 / a2)));
            dp[i] = dv[i].sub(da.mul(av[i]).mul(DD.of(1 / a2)));
        }
        return quadratic(dotD(dp, dp), dotD(fp, dp), dotD(fp, fp).sub(DD.twoProd(r, r)));
    }

    /**
     * The roots of the line {@code o + t d} with the double cone of apex {@code p}, unit
     * axis {@code a} and {@code cos} the cosine of the half-angle.
     */
    public static double[] exactConeRoots(Point3D o, Vector3D d, Point3D p, Vector3D a, double cos) {
        DD[] f = minus(o, p);
        DD[] dv = dd(d);
        DD[] av = dd(a);
        DD fa = dotD(f, av);
        DD da = dotD(dv, av);
        DD c2 = DD.twoProd(cos, cos);
        DD qa = da.mul(da).sub(c2.mul(dotD(dv, dv)));
        DD qb = fa.mul(da).sub(c2.mul(dotD(f, dv)));
        DD qc = fa.mul(fa).sub(c2.mul(dotD(f, f)));
        return quadratic(qa, qb, qc);
    }
}
