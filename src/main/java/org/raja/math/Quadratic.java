package org.raja.math;

import org.raja.form.BasicForm;

/**
 * Stable real roots of quadratics, shared by the quadric forms and offered to extensions: a
 * {@link BasicForm} subclass whose surface is a quadric gets its {@code roots} from
 * {@link #halfB} (coefficients {@code a t² + 2 b t + c}, as the quadrics write them) or
 * {@link #roots} (coefficients {@code a t² + b t + c}, as the original's
 * {@code solve2ndOrder} took them) without writing the cancellation-free formula again. The
 * two names say which linear coefficient they take, so that one cannot be passed for the
 * other silently. No epsilon: a double
 * root at {@code t = 0} is reported as two roots 0, which the acne rule of
 * {@link BasicForm} then recognises as the ray's own surface.
 */
public final class Quadratic {
    private Quadratic() {
    }

    /**
     * Roots of {@code t² + 2 b t + c = 0} when the reduced discriminant {@code b² - c} is
     * supplied by the caller (computed in a cancellation-free way), in ascending order.
     *
     * @param b half the linear coefficient
     * @param c the constant coefficient
     * @param disc the reduced discriminant {@code b² - c}
     * @param scale a positive factor every root is divided by
     * @param out where to write the roots
     * @return the number of roots written (0 or 2)
     */
    public static int monic(double b, double c, double disc, double scale, double[] out) {
        if (!(disc >= 0)) {
            return 0;
        }
        double q = -(b + Math.copySign(Math.sqrt(disc), b));
        if (q == 0) {
            return 0; // a tangent contact at t = 0
        }
        return ordered(c / q / scale, q / scale, out);
    }

    private static int ordered(double t0, double t1, double[] out) {
        out[0] = Math.min(t0, t1);
        out[1] = Math.max(t0, t1);
        return 2;
    }

    /**
     * Roots of {@code a t² + 2 b t + c = 0}, in ascending order; the single root
     * {@code -c / 2b} when {@code a = 0}.
     *
     * @param a the quadratic coefficient
     * @param b half the linear coefficient
     * @param c the constant coefficient
     * @param out where to write the roots, of length at least 2
     * @return the number of roots written
     */
    public static int halfB(double a, double b, double c, double[] out) {
        if (a == 0) {
            if (b == 0) {
                return 0;
            }
            out[0] = -c / (2 * b);
            return 1;
        }
        double disc = b * b - a * c;
        if (!(disc >= 0)) {
            return 0;
        }
        double q = -(b + Math.copySign(Math.sqrt(disc), b));
        if (q == 0) {
            out[0] = 0;
            out[1] = 0;
            return 2;
        }
        return ordered(q / a, c / q, out);
    }

    /**
     * Roots of {@code a t² + b t + c = 0} (the full linear coefficient, as the original's
     * {@code solve2ndOrder(a, b, c, ray)} took it), in ascending order; the single root
     * {@code -c / b} when {@code a = 0}. The same stable formula as {@link #halfB}, which it
     * calls with {@code b / 2} (exact unless {@code b} is subnormal).
     *
     * @param a the quadratic coefficient
     * @param b the linear coefficient
     * @param c the constant coefficient
     * @param out where to write the roots, of length at least 2
     * @return the number of roots written
     */
    public static int roots(double a, double b, double c, double[] out) {
        return halfB(a, 0.5 * b, c, out);
    }
}
