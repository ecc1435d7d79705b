package org.raja.numerics;

import java.math.BigDecimal;
import java.math.MathContext;
import org.raja.Point3D;
import org.raja.Vector3D;

/**
 * Reference values computed in exact (or 60-digit) decimal arithmetic from the very doubles the
 * library works with, so that a test compares the library with the true answer for its own
 * rounded inputs and the only error left is the library's.
 */
final class Exact {
    static final MathContext MC = new MathContext(60);
    /** The unit roundoff of double precision, 2^-53. */
    static final double EPS = Math.ulp(1.0) / 2;

    private Exact() {
    }

    static BigDecimal bd(double x) {
        return new BigDecimal(x);
    }

    static BigDecimal[] of(Point3D p) {
        return new BigDecimal[] {bd(p.getX()), bd(p.getY()), bd(p.getZ())};
    }

    static BigDecimal[] of(Vector3D v) {
        return new BigDecimal[] {bd(v.getX()), bd(v.getY()), bd(v.getZ())};
    }

    static BigDecimal dot(BigDecimal[] a, BigDecimal[] b) {
        return a[0].multiply(b[0]).add(a[1].multiply(b[1])).add(a[2].multiply(b[2]));
    }

    static BigDecimal[] sub(BigDecimal[] a, BigDecimal[] b) {
        return new BigDecimal[] {a[0].subtract(b[0]), a[1].subtract(b[1]), a[2].subtract(b[2])};
    }

    static BigDecimal[] scale(BigDecimal k, BigDecimal[] a) {
        return new BigDecimal[] {k.multiply(a[0]), k.multiply(a[1]), k.multiply(a[2])};
    }

    /** @return the part of {@code v} orthogonal to {@code a} (a of any length) */
    static BigDecimal[] perpendicular(BigDecimal[] v, BigDecimal[] a) {
        BigDecimal k = dot(v, a).divide(dot(a, a), MC);
        return sub(v, scale(k, a));
    }

    /**
     * The real roots of {@code A t² + 2 B t + C = 0}, ascending; empty when there are none.
     */
    static double[] roots(BigDecimal a, BigDecimal b, BigDecimal c) {
        if (a.signum() == 0) {
            return b.signum() == 0 ? new double[0]
                    : new double[] {c.negate().divide(b.multiply(BigDecimal.valueOf(2)), MC).doubleValue()};
        }
        BigDecimal disc = b.multiply(b).subtract(a.multiply(c));
        if (disc.signum() < 0) {
            return new double[0];
        }
        BigDecimal s = disc.sqrt(MC);
        double t0 = b.negate().subtract(s).divide(a, MC).doubleValue();
        double t1 = b.negate().add(s).divide(a, MC).doubleValue();
        return t0 <= t1 ? new double[] {t0, t1} : new double[] {t1, t0};
    }

    /**
     * The parameters at which the line {@code o + t d} meets the sphere, exactly for these
     * doubles; {@code h2[0]} receives the squared half-chord (negative when the line misses)
     * and {@code h2[1]} the parameter of the point of the line closest to the centre.
     */
    static double[] sphereRoots(Point3D o, Vector3D d, Point3D c, double r, double[] h2) {
        BigDecimal[] f = sub(of(o), of(c));
        BigDecimal[] dd = of(d);
        BigDecimal a = dot(dd, dd);
        BigDecimal b = dot(f, dd);
        BigDecimal cc = dot(f, f).subtract(bd(r).multiply(bd(r)));
        h2[0] = b.multiply(b).subtract(a.multiply(cc)).divide(a, MC).doubleValue();
        h2[1] = b.negate().divide(a, MC).doubleValue();
        return roots(a, b, cc);
    }

    /**
     * The same for an infinite cylinder of axis point {@code p0} and axis {@code axis}; the
     * half-chord is measured in the plane across the axis.
     */
    static double[] cylinderRoots(Point3D o, Vector3D d, Point3D p0, Vector3D axis, double r, double[] h2) {
        BigDecimal[] ax = of(axis);
        BigDecimal[] f = perpendicular(sub(of(o), of(p0)), ax);
        BigDecimal[] dd = perpendicular(of(d), ax);
        BigDecimal a = dot(dd, dd);
        BigDecimal b = dot(f, dd);
        BigDecimal cc = dot(f, f).subtract(bd(r).multiply(bd(r)));
        if (a.signum() == 0) {
            h2[0] = -1;
            return new double[0];
        }
        // In the plane across the axis, per unit of perpendicular length.
        h2[0] = b.multiply(b).subtract(a.multiply(cc)).divide(a, MC).doubleValue();
        h2[1] = b.negate().divide(a, MC).doubleValue();
        return roots(a, b, cc);
    }

    /** The roots of the double cone {@code ((p-o)·a)² = cos²α |p-o|²} (a unit up to rounding). */
    static double[] coneRoots(Point3D o, Vector3D d, Point3D apex, Vector3D axis, double cos2) {
        BigDecimal[] ax = of(axis);
        BigDecimal aa = dot(ax, ax);
        BigDecimal[] f = sub(of(o), of(apex));
        BigDecimal[] dd = of(d);
        BigDecimal k = bd(cos2).multiply(aa); // (f·a)² = cos² |f|² |a|² for a of any length
        BigDecimal fa = dot(f, ax);
        BigDecimal da = dot(dd, ax);
        BigDecimal a = da.multiply(da).subtract(k.multiply(dot(dd, dd)));
        BigDecimal b = fa.multiply(da).subtract(k.multiply(dot(f, dd)));
        BigDecimal c = fa.multiply(fa).subtract(k.multiply(dot(f, f)));
        return roots(a, b, c);
    }

    /** The parameter at which the line meets the plane, exactly for these doubles (NaN when parallel). */
    static double planeRoot(Point3D o, Vector3D d, Point3D p0, Vector3D n) {
        BigDecimal[] nn = of(n);
        BigDecimal den = dot(nn, of(d));
        if (den.signum() == 0) {
            return Double.NaN;
        }
        return dot(nn, sub(of(p0), of(o))).divide(den, MC).doubleValue();
    }

    static double norm(Point3D p) {
        return Math.sqrt(p.getX() * p.getX() + p.getY() * p.getY() + p.getZ() * p.getZ());
    }
}
