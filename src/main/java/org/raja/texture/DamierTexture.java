package org.raja.texture;

import org.raja.Point3D;
import org.raja.RGB;

/**
 * The original checkerboard ("damier") of the x–y plane: with
 * {@code i = floor((p.x - x)/step)} and {@code j = floor((p.y - y)/step)}, a point gets
 * {@code kdUn} where {@code i - j} is even and {@code kdDeux} where it is odd; {@code kr}
 * is both the local and the global reflection, {@code kt} both transmissions.
 */
public final class DamierTexture implements Texture {
    private final RGB kdUn;
    private final RGB kdDeux;
    private final RGB kr;
    private final RGB kt;
    private final int ns;
    private final int nt;
    private final double step;
    private final double x;
    private final double y;
    private final LocalTexture even;
    private final LocalTexture odd;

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
     * @throws IllegalArgumentException on a step that is not positive and finite, or invalid colours
     */
    public DamierTexture(RGB kdUn, RGB kdDeux, RGB kr, RGB kt, int ns, int nt, double step, double x, double y) {
        if (!(step > 0) || step == Double.POSITIVE_INFINITY) {
            throw new IllegalArgumentException("step must be positive and finite, was " + step);
        }
        if (!Double.isFinite(x) || !Double.isFinite(y)) {
            throw new IllegalArgumentException("x and y must be finite, were " + x + ", " + y);
        }
        this.kdUn = kdUn;
        this.kdDeux = kdDeux;
        this.kr = kr;
        this.kt = kt;
        this.ns = ns;
        this.nt = nt;
        this.step = step;
        this.x = x;
        this.y = y;
        this.even = new LocalTexture(kdUn, kr, kr, kt, kt, ns, nt);
        this.odd = new LocalTexture(kdDeux, kr, kr, kt, kt, ns, nt);
    }

    @Override
    public LocalTexture getLocalTexture(Point3D p) {
        double i = Math.floor((p.getX() - x) / step);
        double j = Math.floor((p.getY() - y) / step);
        double k = i - j;
        // Parity of a (possibly huge) integral double; exact while |k| < 2^53, and
        // beyond that every double is even.
        return Math.IEEEremainder(k, 2) == 0 ? even : odd;
    }

    /** @return the diffuse colour of the even squares */
    public RGB getKdUn() {
        return kdUn;
    }

    /** @return the diffuse colour of the odd squares */
    public RGB getKdDeux() {
        return kdDeux;
    }

    /** @return the reflection coefficient */
    public RGB getKr() {
        return kr;
    }

    /** @return the transmission coefficient */
    public RGB getKt() {
        return kt;
    }

    /** @return the highlight exponent */
    public int getNs() {
        return ns;
    }

    /** @return the transmission exponent */
    public int getNt() {
        return nt;
    }

    /** @return the side of a square */
    public double getStep() {
        return step;
    }

    /** @return the abscissa of a corner */
    public double getX() {
        return x;
    }

    /** @return the ordinate of a corner */
    public double getY() {
        return y;
    }
}
