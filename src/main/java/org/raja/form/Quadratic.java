package org.raja.form;

/** Stable real roots of quadratics, shared by the quadric forms. */
final class Quadratic {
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
    static int monic(double b, double c, double disc, double scale, double[] out) {
        if (!(disc >= 0)) {
            return 0;
        }
        double q = -(b + Math.copySign(Math.sqrt(disc), b));
        if (q == 0) {
            return 0; // a tangent contact at t = 0
        }
        double t0 = c / q / scale;
        double t1 = q / scale;
        if (t0 <= t1) {
            out[0] = t0;
            out[1] = t1;
        } else {
            out[0] = t1;
            out[1] = t0;
        }
        return 2;
    }

    /**
     * Roots of {@code a t² + 2 b t + c = 0}, in ascending order; the single root
     * {@code -c / 2b} when {@code a = 0}.
     *
     * @param a the quadratic coefficient
     * @param b half the linear coefficient
     * @param c the constant coefficient
     * @param out where to write the roots
     * @return the number of roots written
     */
    static int general(double a, double b, double c, double[] out) {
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
        double t0 = q / a;
        double t1 = c / q;
        if (t0 <= t1) {
            out[0] = t0;
            out[1] = t1;
        } else {
            out[0] = t1;
            out[1] = t0;
        }
        return 2;
    }
}
