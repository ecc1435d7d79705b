package org.raja.texture;

import org.raja.Limits;
import org.raja.RGB;

/**
 * What the original's three textures of square cells of the x–y plane (Damier, Hamier
 * and Mamier) have in common: the same fields and constructor, and a local texture that
 * varies only in its diffuse colour. A point gets either {@code kdUn} or {@code kdDeux} as
 * kd, {@code kr} as both the local and the global reflection, {@code kt} as both
 * transmissions, and the exponents {@code ns} and {@code nt}. Only the choice between the
 * two colours differs from one subclass to the next.
 */
abstract class GridTexture implements Texture {
    private final RGB kdUn;
    private final RGB kdDeux;
    private final RGB kr;
    private final RGB kt;
    private final int ns;
    private final int nt;
    private final double step;
    private final double x;
    private final double y;
    private final LocalTexture un;
    private final LocalTexture deux;

    /**
     * @throws IllegalArgumentException when x or y is not finite or beyond
     *         {@link Limits#MAX_MAGNITUDE}, or on invalid colours or exponents (as for
     *         {@link LocalTexture})
     */
    GridTexture(RGB kdUn, RGB kdDeux, RGB kr, RGB kt, int ns, int nt, double step, double x, double y) {
        if (!Double.isFinite(x) || !Double.isFinite(y)) {
            throw new IllegalArgumentException("x and y must be finite, were " + x + ", " + y);
        }
        Limits.requireWithin(x, "x");
        Limits.requireWithin(y, "y");
        this.kdUn = LocalTexture.check(kdUn, "kdUn");
        this.kdDeux = LocalTexture.check(kdDeux, "kdDeux");
        this.kr = LocalTexture.check(kr, "kr");
        this.kt = LocalTexture.check(kt, "kt");
        this.ns = ns;
        this.nt = nt;
        this.step = step;
        this.x = x;
        this.y = y;
        this.un = new LocalTexture(kdUn, kr, kr, kt, kt, ns, nt);
        this.deux = new LocalTexture(kdDeux, kr, kr, kt, kt, ns, nt);
    }

    /** @return the local texture whose diffuse colour is {@code kdUn} */
    final LocalTexture un() {
        return un;
    }

    /** @return the local texture whose diffuse colour is {@code kdDeux} */
    final LocalTexture deux() {
        return deux;
    }

    /** @return the diffuse colour {@code kdUn} */
    public final RGB getKdUn() {
        return kdUn;
    }

    /** @return the diffuse colour {@code kdDeux} */
    public final RGB getKdDeux() {
        return kdDeux;
    }

    /** @return the reflection coefficient, local and global */
    public final RGB getKr() {
        return kr;
    }

    /** @return the transmission coefficient, local and global */
    public final RGB getKt() {
        return kt;
    }

    /** @return the highlight exponent */
    public final int getNs() {
        return ns;
    }

    /** @return the transmission exponent */
    public final int getNt() {
        return nt;
    }

    /** @return the side of a cell */
    public final double getStep() {
        return step;
    }

    /** @return the field {@code x}: an offset of the grid (along x, except in HamierTexture) */
    public final double getX() {
        return x;
    }

    /** @return the field {@code y}: an offset of the grid (along y, except in HamierTexture) */
    public final double getY() {
        return y;
    }

    /**
     * @param step a side of a cell
     * @return the step when it is finite
     * @throws IllegalArgumentException when it is not
     */
    static double finiteStep(double step) {
        return Limits.requireWithin(step, "step");
    }
}
