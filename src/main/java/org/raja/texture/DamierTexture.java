package org.raja.texture;

import org.raja.Point3D;
import org.raja.RGB;

/**
 * The original checkerboard ("damier") of the x–y plane: with
 * {@code i = floor((p.x - x)/step)} and {@code j = floor((p.y - y)/step)}, a point gets
 * {@code kdUn} where {@code i - j} is even and {@code kdDeux} where it is odd; {@code kr}
 * is both the local and the global reflection, {@code kt} both transmissions.
 */
public final class DamierTexture extends GridTexture {

    /**
     * @param kdUn diffuse colour of the even squares
     * @param kdDeux diffuse colour of the odd squares
     * @param kr reflection (local and global)
     * @param kt transmission (local and global)
     * @param ns highlight exponent
     * @param nt transmission exponent
     * @param step the side of a square, positive
     * @param x abscissa of a corner
     * @param y ordinate of a corner
     * @throws IllegalArgumentException on a step that is not positive and finite, a step, x or y
     *     beyond {@link org.raja.Limits#MAX_MAGNITUDE}, or invalid colours
     */
    public DamierTexture(RGB kdUn, RGB kdDeux, RGB kr, RGB kt, int ns, int nt, double step, double x, double y) {
        super(kdUn, kdDeux, kr, kt, ns, nt, positiveStep(step), x, y);
    }

    private static double positiveStep(double step) {
        return org.raja.Limits.requirePositive(step, "step");
    }

    @Override
    public LocalTexture getLocalTexture(Point3D p) {
        double i = Math.floor((p.getX() - getX()) / getStep());
        double j = Math.floor((p.getY() - getY()) / getStep());
        double k = i - j;
        // Parity of a (possibly huge) integral double; exact while |k| < 2^53, and
        // beyond that every double is even.
        return Math.IEEEremainder(k, 2) == 0 ? un() : deux();
    }
}
