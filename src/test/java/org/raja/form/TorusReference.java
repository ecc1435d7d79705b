package org.raja.form;

import java.math.BigDecimal;
import java.math.MathContext;
import java.util.ArrayList;
import java.util.List;
import org.apache.commons.math3.analysis.solvers.LaguerreSolver;
import org.apache.commons.math3.complex.Complex;
import org.apache.commons.math3.exception.TooManyEvaluationsException;
import org.raja.Point3D;
import org.raja.Vector3D;

/**
 * Reference roots for the torus tests, independent of the library's solvers: the quartic of
 * the line and the torus is built in exact decimal arithmetic from the very doubles the
 * library works with (origin, direction, centre, unit axis, radii); Commons Math's
 * {@link LaguerreSolver} finds all its complex roots in double precision, and each root near
 * the real axis is then polished by Newton's method in 100-digit arithmetic and kept when
 * the polynomial changes sign across it. A root without a sign change (a double root: a
 * tangent contact) is reported separately.
 */
public final class TorusReference {
    static final MathContext MC = new MathContext(100);
    private static final BigDecimal TWO = BigDecimal.valueOf(2);
    private static final BigDecimal FOUR = BigDecimal.valueOf(4);
    private static final BigDecimal EIGHT = BigDecimal.valueOf(8);

    /** The real roots of a polynomial: simple ones (sign changes) and double ones (touching). */
    public static final class Roots {
        public final double[] simple;
        public final double[] touching;

        Roots(double[] simple, double[] touching) {
            this.simple = simple;
            this.touching = touching;
        }

        /** @return the smallest distance between two roots of any kind, infinite for fewer than two */
        public double separation() {
            List<Double> all = new ArrayList<>();
            for (double v : simple) {
                all.add(v);
            }
            for (double v : touching) {
                all.add(v);
                all.add(v);
            }
            all.sort(null);
            double m = Double.POSITIVE_INFINITY;
            for (int i = 1; i < all.size(); i++) {
                m = Math.min(m, all.get(i) - all.get(i - 1));
            }
            return m;
        }
    }

    private TorusReference() {
    }

    static BigDecimal bd(double x) {
        return new BigDecimal(x);
    }

    private static BigDecimal[] of(double x, double y, double z) {
        return new BigDecimal[] {bd(x), bd(y), bd(z)};
    }

    private static BigDecimal dot(BigDecimal[] a, BigDecimal[] b) {
        return a[0].multiply(b[0]).add(a[1].multiply(b[1])).add(a[2].multiply(b[2]));
    }

    /**
     * The crossings of the line {@code o + t d} (d as given, not assumed unit) with the torus,
     * whose axis is taken as the torus's own (normalised) double vector, of whatever length
     * rounding left it.
     */
    static Roots crossings(Torus torus, Point3D o, Vector3D d) {
        Point3D c = torus.getCenter();
        Vector3D a = torus.getAxis();
        BigDecimal[] f = of(o.getX(), o.getY(), o.getZ());
        BigDecimal[] cc = of(c.getX(), c.getY(), c.getZ());
        for (int i = 0; i < 3; i++) {
            f[i] = f[i].subtract(cc[i]);
        }
        BigDecimal[] dd = of(d.getX(), d.getY(), d.getZ());
        BigDecimal[] aa = of(a.getX(), a.getY(), a.getZ());
        BigDecimal bigR = bd(torus.getMajorRadius());
        BigDecimal smallR = bd(torus.getMinorRadius());
        // Move the origin exactly to (near) the point of the line closest to the centre: t = t0 + s.
        BigDecimal d2 = dot(dd, dd);
        BigDecimal t0 = dot(f, dd).negate().divide(d2, MC);
        for (int i = 0; i < 3; i++) {
            f[i] = f[i].add(t0.multiply(dd[i]));
        }
        // F(s) = (|q|² + R² - r²)² - 4R² (|q|² - (q·a)²/|a|²), q = f + s d; s = R u for scale.
        BigDecimal a2 = d2;
        BigDecimal a1 = TWO.multiply(dot(f, dd));
        BigDecimal a0 = dot(f, f);
        BigDecimal hd = dot(dd, aa);
        BigDecimal ha = dot(f, aa);
        BigDecimal inv = BigDecimal.ONE.divide(dot(aa, aa), MC);
        BigDecimal kk = bigR.multiply(bigR).subtract(smallR.multiply(smallR));
        BigDecimal r2x4 = FOUR.multiply(bigR).multiply(bigR);
        BigDecimal a0k = a0.add(kk);
        BigDecimal[] coef = new BigDecimal[5];
        coef[4] = a2.multiply(a2);
        coef[3] = TWO.multiply(a2).multiply(a1);
        coef[2] = a1.multiply(a1).add(TWO.multiply(a2).multiply(a0k)).subtract(r2x4.multiply(a2))
                .add(r2x4.multiply(hd).multiply(hd).multiply(inv, MC));
        coef[1] = TWO.multiply(a1).multiply(a0k).subtract(r2x4.multiply(a1))
                .add(EIGHT.multiply(bigR).multiply(bigR).multiply(ha).multiply(hd).multiply(inv, MC));
        coef[0] = a0k.multiply(a0k).subtract(r2x4.multiply(a0)).add(r2x4.multiply(ha).multiply(ha).multiply(inv, MC));
        // Scale: u = s / R, so that the coefficients and roots are of order 1.
        BigDecimal p = BigDecimal.ONE;
        for (int i = 0; i <= 4; i++) {
            coef[i] = coef[i].multiply(p, MC);
            p = p.multiply(bigR);
        }
        Roots u = polynomialRoots(coef);
        return new Roots(shift(u.simple, t0, bigR), shift(u.touching, t0, bigR));
    }

    private static double[] shift(double[] u, BigDecimal t0, BigDecimal scale) {
        // u was converted to double; redo the map in full precision from the polished values.
        double[] out = new double[u.length];
        for (int i = 0; i < u.length; i++) {
            out[i] = t0.add(bd(u[i]).multiply(scale), MC).doubleValue();
        }
        return out;
    }

    /**
     * The real roots of {@code Σ coef[i] xⁱ} (ascending coefficients, the leading one non-zero).
     * Each root is returned as a double after polishing; the map to t above starts from that
     * double, which costs at most half an ulp of u times R, far below what the tests allow.
     */
    public static Roots polynomialRoots(BigDecimal[] coef) {
        int n = coef.length - 1;
        double[] c = new double[n + 1];
        BigDecimal lead = coef[n];
        BigDecimal[] monic = new BigDecimal[n + 1];
        for (int i = 0; i <= n; i++) {
            monic[i] = coef[i].divide(lead, MC);
            c[i] = monic[i].doubleValue();
        }
        Complex[] z;
        try {
            z = new LaguerreSolver(1e-13, 1e-13, 1e-15).solveAllComplex(c, 0.0, 20_000);
        } catch (TooManyEvaluationsException slow) {
            // Multiple roots converge slowly in double precision; looser guesses are polished below.
            z = new LaguerreSolver(1e-7, 1e-7, 1e-10).solveAllComplex(c, 0.0, 200_000);
        }
        List<Double> simple = new ArrayList<>();
        List<Double> touching = new ArrayList<>();
        for (Complex w : z) {
            double scale = 1 + w.abs();
            if (Math.abs(w.getImaginary()) > 1e-5 * scale) {
                continue; // clearly complex
            }
            BigDecimal x = polish(monic, bd(w.getReal()));
            if (x == null) {
                continue; // a complex pair close to the axis
            }
            double xd = x.doubleValue();
            BigDecimal delta = bd(1e-40 * scale);
            int left = eval(monic, x.subtract(delta)).signum();
            int right = eval(monic, x.add(delta)).signum();
            boolean dup = false;
            for (double s : simple) {
                dup |= Math.abs(s - xd) <= 1e-12 * scale;
            }
            for (double s : touching) {
                dup |= Math.abs(s - xd) <= 1e-12 * scale;
            }
            if (dup) {
                continue;
            }
            if (left * right < 0) {
                simple.add(xd);
            } else {
                touching.add(xd);
            }
        }
        simple.sort(null);
        touching.sort(null);
        return new Roots(simple.stream().mapToDouble(Double::doubleValue).toArray(),
                touching.stream().mapToDouble(Double::doubleValue).toArray());
    }

    static BigDecimal eval(BigDecimal[] coef, BigDecimal x) {
        BigDecimal v = BigDecimal.ZERO;
        for (int i = coef.length - 1; i >= 0; i--) {
            v = v.multiply(x, MC).add(coef[i], MC);
        }
        return v;
    }

    private static BigDecimal derivative(BigDecimal[] coef, BigDecimal x) {
        BigDecimal v = BigDecimal.ZERO;
        for (int i = coef.length - 1; i >= 1; i--) {
            v = v.multiply(x, MC).add(coef[i].multiply(BigDecimal.valueOf(i)), MC);
        }
        return v;
    }

    /** Newton in 100 digits; null when it does not converge to a real zero. */
    private static BigDecimal polish(BigDecimal[] coef, BigDecimal x) {
        BigDecimal tiny = new BigDecimal("1e-80");
        for (int i = 0; i < 400; i++) {
            BigDecimal f = eval(coef, x);
            if (f.signum() == 0) {
                return x;
            }
            BigDecimal df = derivative(coef, x);
            if (df.signum() == 0) {
                break;
            }
            BigDecimal step = f.divide(df, MC);
            x = x.subtract(step, MC);
            if (step.abs().compareTo(tiny.multiply(BigDecimal.ONE.add(x.abs()))) <= 0) {
                return x;
            }
        }
        // A double root converges only linearly: accept when the value is negligible.
        BigDecimal f = eval(coef, x).abs();
        return f.compareTo(new BigDecimal("1e-60")) <= 0 ? x : null;
    }
}
