package org.raja.math;

import java.util.Locale;
import org.raja.InvalidArgumentException;

/**
 * How a torus (or any caller) finds the real roots of a monic quartic
 * {@code x⁴ + b x³ + c x² + d x + e} or cubic {@code x³ + b x² + c x + d}. Both solvers
 * return the real roots in ascending order; a double root (a tangent contact) may come out
 * as two equal roots, as two close ones, or not at all. Neither allocates memory on the hot
 * path of {@link #FAST}; both are thread-safe.
 *
 * <ul>
 * <li>{@link #FAST}: the closed form. The quartic is depressed (the cubic term removed) and
 *     factored into two quadratics by Descartes' and Ferrari's method, through the largest
 *     root of the resolvent cubic (closed-form, Cardano or trigonometric); every root is then
 *     Newton-polished on the quartic itself. A few dozen floating-point operations.</li>
 * <li>{@link #ROBUST}: Sturm-sequence isolation. The Sturm sequence of the polynomial counts
 *     its distinct real roots in any interval; bisecting the Fujiwara bound interval with
 *     these counts isolates each root in an interval with a sign change, where a safeguarded
 *     Newton–bisection iteration converges to the last bit. Every root it reports is
 *     bracketed by a sign change of the polynomial as evaluated, so it never reports a
 *     crossing that rounding invented; it costs several times more than {@link #FAST}.</li>
 * </ul>
 *
 * <p>In scene files the solver of a torus is a number (see {@link #code()}):
 * {@code solver = 0} for {@link #FAST} (the default), {@code solver = 1} for {@link #ROBUST};
 * the command line's {@code --solver fast|robust} uses {@link #id()}.
 */
public enum QuarticSolver {
    /** Closed form (Descartes–Ferrari) with Newton polishing: the default. */
    FAST(0, "fast"),
    /** Sturm-sequence isolation with safeguarded Newton–bisection. */
    ROBUST(1, "robust");

    /** The unit roundoff of double precision, 2⁻⁵³. */
    private static final double EPS = 0x1p-53;
    /** Newton polishing steps of the closed form, at most. */
    private static final int POLISH_STEPS = 3;
    /** Bisection levels of the isolation, at most (the interval is then below rounding). */
    private static final int MAX_LEVELS = 200;

    private final int code;
    private final String id;

    QuarticSolver(int code, String id) {
        this.code = code;
        this.id = id;
    }

    /** @return the number that denotes this solver in scene files (0 fast, 1 robust) */
    public int code() {
        return code;
    }

    /** @return the lower-case name that denotes this solver on the command line */
    public String id() {
        return id;
    }

    /**
     * @param code a number of a scene file
     * @return the solver it denotes
     * @throws IllegalArgumentException when it denotes none
     */
    public static QuarticSolver ofCode(double code) {
        for (QuarticSolver s : values()) {
            if (s.code == code) {
                return s;
            }
        }
        throw new InvalidArgumentException("solver", code, "solver must be 0 (fast) or 1 (robust), was " + code);
    }

    /**
     * @param name {@code fast} or {@code robust}, in any case
     * @return the solver it names
     * @throws IllegalArgumentException when it names none
     */
    public static QuarticSolver ofId(String name) {
        for (QuarticSolver s : values()) {
            if (s.id.equals(name == null ? null : name.toLowerCase(Locale.ROOT))) {
                return s;
            }
        }
        throw new InvalidArgumentException("solver", name, "solver must be fast or robust, was '" + name + "'");
    }

    /**
     * The real roots of {@code x⁴ + b x³ + c x² + d x + e}.
     *
     * @param b the cubic coefficient
     * @param c the quadratic coefficient
     * @param d the linear coefficient
     * @param e the constant coefficient
     * @param out where to write the roots, in ascending order; length at least 4
     * @return the number of roots written (0 to 4)
     */
    public int solveQuartic(double b, double c, double d, double e, double[] out) {
        if (this == FAST) {
            return ferrari(b, c, d, e, out);
        }
        return sturm(new double[] {1, b, c, d, e}, out);
    }

    /**
     * The real roots of {@code x³ + b x² + c x + d}.
     *
     * @param b the quadratic coefficient
     * @param c the linear coefficient
     * @param d the constant coefficient
     * @param out where to write the roots, in ascending order; length at least 3
     * @return the number of roots written (0 to 3; at least 1 unless a coefficient is not
     *         finite)
     */
    public int solveCubic(double b, double c, double d, double[] out) {
        if (this == FAST) {
            int n = cubic(b, c, d, out, 0);
            polishCubic(b, c, d, out, n);
            return n;
        }
        return sturm(new double[] {1, b, c, d}, out);
    }

    // ------------------------------------------------------------------ the closed form

    private static int ferrari(double b, double c, double d, double e, double[] out) {
        double s = b / 4;
        double p;
        double q;
        double r;
        if (s == 0) {
            p = c;
            q = d;
            r = e;
        } else {
            double s2 = s * s;
            p = c - 6 * s2;
            q = d - s * (2 * c - 8 * s2);
            r = e - s * (d - s * (c - 3 * s2));
        }
        int n = depressedQuartic(p, q, r, out);
        if (s != 0) {
            for (int i = 0; i < n; i++) {
                out[i] -= s;
            }
        }
        sort(out, n);
        polishQuartic(b, c, d, e, out, n);
        return n;
    }

    /** Roots of {@code y⁴ + p y² + q y + r}, unordered. */
    private static int depressedQuartic(double p, double q, double r, double[] out) {
        if (q != 0) {
            // y⁴ + p y² + q y + r = (y² + u y + v)(y² - u y + w) with z = u² the largest root of
            // the resolvent z³ + 2p z² + (p² - 4r) z - q², which is positive since q != 0.
            double a1 = p * p - 4 * r;
            double a0 = -q * q;
            double z = largestCubicRoot(2 * p, a1, a0);
            if (z > 0 && Double.isFinite(z)) {
                double u = Math.sqrt(z);
                double sum = p + z; // v + w
                double diff = q / u; // w - v
                double v = (sum - diff) / 2;
                double w = (sum + diff) / 2;
                // v w = r: take the smaller of the two from the larger, free of cancellation.
                if (Math.abs(v) < Math.abs(w)) {
                    v = r / w;
                } else if (v != 0) {
                    w = r / v;
                }
                int n = quadratic(u, v, out, 0);
                return n + quadratic(-u, w, out, n);
            }
            // z underflowed: q is negligible, the biquadratic below is the quartic to rounding
        }
        // y⁴ + p y² + r: a quadratic in y².
        double disc = p * p - 4 * r;
        if (!(disc >= 0)) {
            return 0;
        }
        double big = -(p + Math.copySign(Math.sqrt(disc), p)) / 2;
        double small = big != 0 ? r / big : 0;
        int n = 0;
        for (double y2 : new double[] {small, big}) {
            if (y2 > 0) {
                double y = Math.sqrt(y2);
                out[n++] = -y;
                out[n++] = y;
            } else if (y2 == 0) {
                out[n++] = 0;
                out[n++] = 0;
            }
        }
        return n;
    }

    /** Roots of {@code y² + b y + c} appended at {@code out[at]}, unordered. */
    private static int quadratic(double b, double c, double[] out, int at) {
        double disc = b * b - 4 * c;
        if (!(disc >= 0)) {
            return 0;
        }
        double q = -(b + Math.copySign(Math.sqrt(disc), b)) / 2;
        if (q == 0) {
            out[at] = 0;
            out[at + 1] = 0;
            return 2;
        }
        out[at] = q;
        out[at + 1] = c / q;
        return 2;
    }

    /** The largest real root of {@code x³ + a x² + b x + c}, Newton-polished. */
    private static double largestCubicRoot(double a, double b, double c) {
        double s = a / 3;
        double pp = b - a * s;
        double qq = c + s * (2 * s * s - b);
        double p3 = pp / 3;
        double q2 = qq / 2;
        double disc = q2 * q2 + p3 * p3 * p3;
        double x;
        if (disc > 0 || p3 >= 0) {
            double big = -Math.copySign(Math.cbrt(Math.abs(q2) + Math.sqrt(Math.max(disc, 0))), q2);
            x = (big != 0 ? big - p3 / big : 0) - s;
        } else {
            double arg = Math.max(-1, Math.min(1, q2 / (p3 * Math.sqrt(-p3))));
            x = 2 * Math.sqrt(-p3) * Math.cos(Math.acos(arg) / 3) - s;
        }
        // Newton on the cubic itself: the shift by a/3 may have cost the root its digits.
        double f = ((x + a) * x + b) * x + c;
        for (int i = 0; i < 4 && f != 0; i++) {
            double xn = x - f / ((3 * x + 2 * a) * x + b);
            double fn = ((xn + a) * xn + b) * xn + c;
            if (!(Math.abs(fn) < Math.abs(f))) {
                break;
            }
            x = xn;
            f = fn;
        }
        return x;
    }

    /** Roots of {@code x³ + a x² + b x + c} written at {@code out[at]}, ascending. */
    private static int cubic(double a, double b, double c, double[] out, int at) {
        double s = a / 3;
        double pp = b - a * s; // b - a²/3
        double qq = c + s * (2 * s * s - b); // 2a³/27 - ab/3 + c
        double p3 = pp / 3;
        double q2 = qq / 2;
        double disc = q2 * q2 + p3 * p3 * p3;
        if (!Double.isFinite(disc)) {
            return 0;
        }
        if (disc > 0 || p3 >= 0) {
            // One real root (or, with p3 = q2 = 0, a triple one): Cardano, without cancellation.
            double sq = Math.sqrt(Math.max(disc, 0));
            double big = -Math.copySign(Math.cbrt(Math.abs(q2) + sq), q2);
            out[at] = (big != 0 ? big - p3 / big : 0) - s;
            return 1;
        }
        // Three real roots: y = m cos(θ - 2πk/3) with cos 3θ = -q2 / (-p3)^(3/2).
        double m = 2 * Math.sqrt(-p3);
        double arg = Math.max(-1, Math.min(1, q2 / (p3 * Math.sqrt(-p3))));
        double theta = Math.acos(arg) / 3;
        out[at] = m * Math.cos(theta + 2 * Math.PI / 3) - s;
        out[at + 1] = m * Math.cos(theta - 2 * Math.PI / 3) - s;
        out[at + 2] = m * Math.cos(theta) - s;
        sort3(out, at);
        return 3;
    }

    /**
     * Newton polishing of sorted roots on a quartic: each root moves only while the residual
     * decreases and it stays between the midpoints to its neighbours (so the order is kept
     * and two roots never merge).
     */
    private static void polishQuartic(double b, double c, double d, double e, double[] x, int n) {
        for (int i = 0; i < n; i++) {
            double lo = i > 0 ? (x[i - 1] + x[i]) / 2 : Double.NEGATIVE_INFINITY;
            double hi = i + 1 < n ? (x[i] + x[i + 1]) / 2 : Double.POSITIVE_INFINITY;
            double xi = x[i];
            double f = (((xi + b) * xi + c) * xi + d) * xi + e;
            for (int k = 0; k < POLISH_STEPS && f != 0; k++) {
                double df = ((4 * xi + 3 * b) * xi + 2 * c) * xi + d;
                double xn = xi - f / df;
                if (!(xn > lo && xn < hi)) {
                    break;
                }
                double fn = (((xn + b) * xn + c) * xn + d) * xn + e;
                if (!(Math.abs(fn) < Math.abs(f))) {
                    break;
                }
                xi = xn;
                f = fn;
            }
            x[i] = xi;
        }
    }

    private static void polishCubic(double a, double b, double c, double[] x, int n) {
        for (int i = 0; i < n; i++) {
            double lo = i > 0 ? (x[i - 1] + x[i]) / 2 : Double.NEGATIVE_INFINITY;
            double hi = i + 1 < n ? (x[i] + x[i + 1]) / 2 : Double.POSITIVE_INFINITY;
            double xi = x[i];
            double f = ((xi + a) * xi + b) * xi + c;
            for (int k = 0; k < POLISH_STEPS && f != 0; k++) {
                double df = (3 * xi + 2 * a) * xi + b;
                double xn = xi - f / df;
                if (!(xn > lo && xn < hi)) {
                    break;
                }
                double fn = ((xn + a) * xn + b) * xn + c;
                if (!(Math.abs(fn) < Math.abs(f))) {
                    break;
                }
                xi = xn;
                f = fn;
            }
            x[i] = xi;
        }
    }

    private static void sort3(double[] x, int at) {
        if (x[at] > x[at + 1]) {
            swap(x, at, at + 1);
        }
        if (x[at + 1] > x[at + 2]) {
            swap(x, at + 1, at + 2);
        }
        if (x[at] > x[at + 1]) {
            swap(x, at, at + 1);
        }
    }

    private static void swap(double[] x, int i, int j) {
        double t = x[i];
        x[i] = x[j];
        x[j] = t;
    }

    private static void sort(double[] x, int n) {
        for (int i = 1; i < n; i++) {
            double v = x[i];
            int j = i - 1;
            while (j >= 0 && x[j] > v) {
                x[j + 1] = x[j];
                j--;
            }
            x[j + 1] = v;
        }
    }

    // ------------------------------------------------------------------ Sturm isolation

    /**
     * The Sturm sequence of a monic polynomial and the isolation of its real roots.
     * Polynomials are arrays of coefficients, the leading one first.
     */
    private static final class Sturm {
        /** The sequence: p[0] the polynomial, p[1] its derivative, then negated remainders. */
        final double[][] p;
        final int length;
        final double[] out;
        int found;

        Sturm(double[] poly, double[] out) {
            this.out = out;
            int n = poly.length - 1;
            double[][] seq = new double[n + 1][];
            seq[0] = poly;
            double[] der = new double[n];
            for (int i = 0; i < n; i++) {
                der[i] = poly[i] * (n - i);
            }
            seq[1] = normalise(der);
            int k = 1;
            while (seq[k].length > 1) {
                double[] rem = negatedRemainder(seq[k - 1], seq[k]);
                if (rem == null) {
                    break; // the remainder vanishes to rounding: a multiple root, the sequence ends
                }
                seq[++k] = normalise(rem);
            }
            this.p = seq;
            this.length = k + 1;
        }

        /** Scales by a positive factor so that the largest coefficient has magnitude 1. */
        private static double[] normalise(double[] a) {
            double m = 0;
            for (double v : a) {
                m = Math.max(m, Math.abs(v));
            }
            if (m > 0 && Double.isFinite(m)) {
                for (int i = 0; i < a.length; i++) {
                    a[i] /= m;
                }
            }
            return a;
        }

        /**
         * {@code -(a mod b)}, with leading coefficients that are zero to rounding dropped
         * (each compared with the sum of the magnitudes of the terms that formed it); null
         * when the whole remainder is zero to rounding.
         */
        private static double[] negatedRemainder(double[] a, double[] b) {
            int m = a.length - 1;
            int k = b.length - 1;
            double[] r = a.clone();
            double[] mag = new double[r.length];
            for (int i = 0; i <= m; i++) {
                mag[i] = Math.abs(r[i]);
            }
            for (int i = 0; i + k <= m; i++) {
                double q = r[i] / b[0];
                for (int j = 0; j <= k; j++) {
                    double t = q * b[j];
                    r[i + j] -= t;
                    mag[i + j] += Math.abs(t);
                }
            }
            int start = m - k + 1; // the remainder: r[start..m], degree below k
            while (start <= m && Math.abs(r[start]) <= 32 * EPS * mag[start]) {
                start++;
            }
            if (start > m) {
                return null;
            }
            double[] rem = new double[m - start + 1];
            for (int i = 0; i < rem.length; i++) {
                rem[i] = -r[start + i];
            }
            return rem;
        }

        static double eval(double[] a, double x) {
            double v = a[0];
            for (int i = 1; i < a.length; i++) {
                v = v * x + a[i];
            }
            return v;
        }

        /** The number of sign changes of the sequence at x (zeros skipped). */
        int changes(double x) {
            int n = 0;
            double last = 0;
            for (int i = 0; i < length; i++) {
                double v = eval(p[i], x);
                if (v != 0) {
                    if (last != 0 && (v < 0) != (last < 0)) {
                        n++;
                    }
                    last = v;
                }
            }
            return n;
        }

        /**
         * Isolates the roots in {@code (a, b]}, given the sign changes and the values of the
         * polynomial at both ends, and refines each. Ascending: the left half first.
         */
        void isolate(double a, double b, int va, int vb, double fa, double fb, int level) {
            int count = va - vb;
            boolean signChange = fb == 0 || (fa != 0 && (fa < 0) != (fb < 0));
            if (count <= 0 && !signChange) {
                return;
            }
            if (count <= 1 && signChange) {
                add(refine(a, b, fa, fb));
                return;
            }
            double m = a + (b - a) / 2;
            if (level >= MAX_LEVELS || !(m > a && m < b)) {
                // The roots counted here lie closer together than rounding can separate.
                if (signChange) {
                    add(refine(a, b, fa, fb));
                } else if (count >= 2) {
                    add(m); // a double root: a tangent contact
                    add(m);
                }
                return;
            }
            double fm = eval(p[0], m);
            while (fm == 0 && m < b) {
                // A zero at the split would hide the sign on one side: split beside it instead.
                m = Math.nextUp(m);
                fm = eval(p[0], m);
            }
            int vm = changes(m);
            isolate(a, m, va, vm, fa, fm, level + 1);
            isolate(m, b, vm, vb, fm, fb, level + 1);
        }

        private void add(double x) {
            if (found < out.length) {
                out[found++] = x;
            }
        }

        /** Safeguarded Newton–bisection in {@code (a, b]}, where the polynomial changes sign. */
        double refine(double a, double b, double fa, double fb) {
            if (fb == 0) {
                return b;
            }
            double[] f = p[0];
            boolean loNegative = fa < 0;
            double lo = a;
            double hi = b;
            double x = lo + (hi - lo) / 2;
            double step = hi - lo;
            double lastStep = step;
            for (int iter = 0; iter < 200; iter++) {
                double v = f[0];
                double dv = 0;
                for (int i = 1; i < f.length; i++) {
                    dv = dv * x + v;
                    v = v * x + f[i];
                }
                if (v == 0) {
                    return x;
                }
                if ((v < 0) == loNegative) {
                    lo = x;
                } else {
                    hi = x;
                }
                double next = x - v / dv;
                if (next > lo && next < hi && 2 * Math.abs(next - x) <= lastStep) {
                    lastStep = step; // Newton, while it at least halves the step of two iterations ago
                    step = Math.abs(next - x);
                } else {
                    next = lo + (hi - lo) / 2;
                    lastStep = step;
                    step = hi - lo;
                }
                if (next == x || !(next > lo && next < hi)) {
                    return x; // the bracket is down to adjacent doubles
                }
                x = next;
            }
            return x;
        }
    }

    /** The real roots of a monic polynomial of degree 3 or 4, ascending, by Sturm isolation. */
    private static int sturm(double[] poly, double[] out) {
        for (double v : poly) {
            if (!Double.isFinite(v)) {
                return 0;
            }
        }
        int n = poly.length - 1;
        // Fujiwara's bound: every root has |x| <= 2 max(|a1|, |a2|^(1/2), ..., |an / 2|^(1/n)).
        double bound = 0;
        for (int i = 1; i <= n; i++) {
            double a = Math.abs(poly[i]) / (i == n ? 2 : 1);
            bound = Math.max(bound, Math.pow(a, 1.0 / i));
        }
        bound = 2 * bound;
        if (bound == 0) {
            // x^n: the root 0, n times; reported as n equal roots
            for (int i = 0; i < n; i++) {
                out[i] = 0;
            }
            return n;
        }
        bound = Math.nextUp(bound * (1 + 8 * EPS));
        if (!Double.isFinite(bound)) {
            return 0;
        }
        Sturm s = new Sturm(poly, out);
        double fa = Sturm.eval(poly, -bound);
        double fb = Sturm.eval(poly, bound);
        s.isolate(-bound, bound, s.changes(-bound), s.changes(bound), fa, fb, 0);
        return s.found;
    }
}
