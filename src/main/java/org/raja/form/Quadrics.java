package org.raja.form;

import org.raja.math.Quadratic;

/** Line crossings shared by the quadric forms. */
final class Quadrics {
    private Quadrics() {
    }

    /**
     * The crossings of the line {@code f + s u} ({@code u} a unit vector) with the sphere of
     * radius {@code radius} about the origin: the roots of {@code s² + 2 b s + c} with
     * {@code b = f·u} and {@code c = |f|² - radius²}, the discriminant taken from the
     * distance of the line to the centre (Haines et al., 2019), each root divided by
     * {@code scale}.
     *
     * @param fx the line's origin x, relative to the centre
     * @param fy the line's origin y, relative to the centre
     * @param fz the line's origin z, relative to the centre
     * @param ux unit direction x
     * @param uy unit direction y
     * @param uz unit direction z
     * @param radius the radius
     * @param scale a positive factor every root is divided by
     * @param out where to write the roots
     * @return the number of roots written (0 or 2)
     */
    static int ballRoots(double fx, double fy, double fz, double ux, double uy, double uz, double radius,
            double scale, double[] out) {
        double b = fx * ux + fy * uy + fz * uz;
        double qx = fx - b * ux;
        double qy = fy - b * uy;
        double qz = fz - b * uz;
        double disc = radius * radius - (qx * qx + qy * qy + qz * qz);
        double c = fx * fx + fy * fy + fz * fz - radius * radius;
        return Quadratic.monic(b, c, disc, scale, out);
    }
}
