package org.raja.texture;

import java.util.Objects;
import org.raja.RGB;

/**
 * The optical coefficients of a surface point, as in the original: {@code kd} diffuse,
 * {@code krl} local reflection (highlight), {@code krg} global reflection (mirror),
 * {@code ktl} local transmission (unused by the tracer, as in the original), {@code ktg}
 * global transmission, {@code ns} highlight exponent and {@code nt} transmission exponent
 * (unused). Immutable.
 */
public final class LocalTexture {
    private final RGB kd;
    private final RGB krl;
    private final RGB krg;
    private final RGB ktl;
    private final RGB ktg;
    private final int ns;
    private final int nt;

    /**
     * @param kd diffuse colour
     * @param krl local reflection
     * @param krg global reflection
     * @param ktl local transmission
     * @param ktg global transmission
     * @param ns highlight exponent, non-negative
     * @param nt transmission exponent, non-negative
     * @throws IllegalArgumentException when a colour is not {@linkplain RGB#isValid() valid}
     *         (a component negative, not finite or above {@link RGB#MAX_COMPONENT}) or an
     *         exponent is negative
     */
    public LocalTexture(RGB kd, RGB krl, RGB krg, RGB ktl, RGB ktg, int ns, int nt) {
        this.kd = check(kd, "kd");
        this.krl = check(krl, "krl");
        this.krg = check(krg, "krg");
        this.ktl = check(ktl, "ktl");
        this.ktg = check(ktg, "ktg");
        if (ns < 0) {
            throw new IllegalArgumentException("ns must be non-negative, was " + ns);
        }
        if (nt < 0) {
            throw new IllegalArgumentException("nt must be non-negative, was " + nt);
        }
        this.ns = ns;
        this.nt = nt;
    }

    /**
     * The original's five-argument constructor: one reflection coefficient {@code kr} for
     * both the local ({@code krl}) and the global ({@code krg}) reflection, one transmission
     * coefficient {@code kt} for both {@code ktl} and {@code ktg}, as the original's
     * checkerboard textures build their local textures.
     *
     * @param kd diffuse colour
     * @param kr reflection, local and global
     * @param kt transmission, local and global
     * @param ns highlight exponent, non-negative
     * @param nt transmission exponent, non-negative
     * @throws IllegalArgumentException when a colour is not {@linkplain RGB#isValid() valid}
     *         (a component negative, not finite or above {@link RGB#MAX_COMPONENT}) or an
     *         exponent is negative
     */
    public LocalTexture(RGB kd, RGB kr, RGB kt, int ns, int nt) {
        this(kd, kr, kr, kt, kt, ns, nt);
    }

    /**
     * A matt texture of one colour.
     *
     * @param kd the diffuse colour
     * @return a texture with only a diffuse part
     */
    public static LocalTexture diffuse(RGB kd) {
        return new LocalTexture(kd, RGB.BLACK, RGB.BLACK, RGB.BLACK, RGB.BLACK, 0, 0);
    }

    /** The check of every colour of a texture: not null (NullPointerException), and valid. */
    static RGB check(RGB c, String name) {
        return RGB.requireValid(Objects.requireNonNull(c, name), name);
    }

    /** @return the diffuse colour */
    public RGB getKd() {
        return kd;
    }

    /** @return the local reflection (highlight) coefficient */
    public RGB getKrl() {
        return krl;
    }

    /** @return the global reflection (mirror) coefficient */
    public RGB getKrg() {
        return krg;
    }

    /** @return the local transmission coefficient */
    public RGB getKtl() {
        return ktl;
    }

    /** @return the global transmission coefficient */
    public RGB getKtg() {
        return ktg;
    }

    /** @return the highlight exponent */
    public int getNs() {
        return ns;
    }

    /** @return the transmission exponent */
    public int getNt() {
        return nt;
    }

    @Override
    public boolean equals(Object o) {
        if (this == o) {
            return true;
        }
        if (!(o instanceof LocalTexture)) {
            return false;
        }
        LocalTexture t = (LocalTexture) o;
        return kd.equals(t.kd) && krl.equals(t.krl) && krg.equals(t.krg) && ktl.equals(t.ktl)
                && ktg.equals(t.ktg) && ns == t.ns && nt == t.nt;
    }

    @Override
    public int hashCode() {
        return Objects.hash(kd, krl, krg, ktl, ktg, ns, nt);
    }

    @Override
    public String toString() {
        return "LocalTexture[kd=" + kd + ", krl=" + krl + ", krg=" + krg + ", ktl=" + ktl + ", ktg=" + ktg
                + ", ns=" + ns + ", nt=" + nt + "]";
    }
}
