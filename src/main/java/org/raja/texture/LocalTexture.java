package org.raja.texture;

import java.util.Objects;
import org.raja.InvalidArgumentException;
import org.raja.RGB;

/**
 * The optical coefficients of a surface point, as in the original: {@code kd} diffuse,
 * {@code krl} local reflection (highlight), {@code krg} global reflection (mirror),
 * {@code ktl} local transmission (unused by the tracer, as in the original), {@code ktg}
 * global transmission, {@code ns} highlight exponent and {@code nt} transmission exponent
 * (unused). Immutable.
 */
public final class LocalTexture {
    /**
     * The default of each of the five coefficients ({@code kd}, {@code krl}, {@code krg},
     * {@code ktl}, {@code ktg}) where a scene file or a {@link #builder()} leaves it out:
     * black, no contribution.
     */
    public static final RGB DEFAULT_COEFFICIENT = RGB.BLACK;
    /** The default highlight (Phong) exponent {@code ns} of a scene file and of a {@link #builder()}: 10. */
    public static final int DEFAULT_NS = 10;
    /** The default transmission exponent {@code nt} of a scene file and of a {@link #builder()}: 0. */
    public static final int DEFAULT_NT = 0;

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
            throw new InvalidArgumentException("ns", ns, "ns must be non-negative, was " + ns);
        }
        if (nt < 0) {
            throw new InvalidArgumentException("nt", nt, "nt must be non-negative, was " + nt);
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

    /**
     * A matt surface of one colour, {@link #diffuse(RGB)} under the name of the presets: the
     * colour {@code kd}, no highlight, no mirror, no transmission. Lit by the lights (by
     * their cosine) and the ambient light, opaque.
     *
     * @param colour the diffuse colour
     * @return {@code kd = colour}, every other coefficient black, {@code ns = nt = 0}
     * @throws IllegalArgumentException when the colour is not {@linkplain RGB#isValid() valid}
     */
    public static LocalTexture matte(RGB colour) {
        return diffuse(colour);
    }

    /**
     * A plain mirror: no diffuse colour, a global reflection {@code krg} of
     * 0.9 (a silvered glass mirror reflects about 90%), and a sharp
     * highlight ({@code krl} 0.5, {@code ns} 200) standing for
     * the reflection of the point lights, which reflected rays never meet.
     *
     * @return {@code kd} black, {@code krl} 0.5, {@code krg} 0.9, transmissions black,
     *         {@code ns} 200, {@code nt} 0
     */
    public static LocalTexture mirror() {
        return builder().krl(MIRROR_KRL).krg(MIRROR_KRG).ns(MIRROR_NS).nt(0).build();
    }

    /**
     * The surface of clear glass: no diffuse colour, everything transmitted ({@code ktg} 1)
     * and no mirror weight of its own ({@code krg} 0). The tracer then splits the light by
     * the Fresnel reflectance R of the two indices (it adds R·ktg to {@code krg} and keeps
     * (1 − R)·ktg for the refracted ray; docs/original.md, "The tracer and the reflectance"),
     * so the glass reflects little at normal incidence and much at grazing angles, and
     * totally inside beyond the critical angle. A highlight ({@code krl}
     * 0.5, {@code ns} 100) stands for the reflection of the
     * point lights.
     *
     * <p>The refractive index is not a property of the surface but of the solid's volume:
     * give the solid an {@link org.raja.volume.IsotropicVolume} of the glass's index (1.5
     * for window glass), as {@code org.raja.solid.Material.glass(index)} does for you. With
     * the default volume (the vacuum, index 1) the surface bends nothing and reflects
     * nothing but its highlight.
     *
     * @return {@code kd} black, {@code krl} 0.5, {@code krg} 0, {@code ktl} 0, {@code ktg} 1,
     *         {@code ns} 100, {@code nt} 0
     */
    public static LocalTexture glass() {
        return builder().krl(GLASS_KRL).ktg(1).ns(GLASS_NS).nt(0).build();
    }

    /**
     * A polished metal of a colour (gold, copper, brass...): the colour tints both the
     * highlight and the mirror reflection, as a metal's reflection is coloured, over a
     * faint diffuse part. {@code kd = 0.15·colour},
     * {@code krl = colour}, {@code krg = 0.75·colour}, no
     * transmission, {@code ns} 60. For chrome or silver pass a light grey
     * ({@code RGB.grey(0.9)}); for gold, {@code new RGB(1, 0.78, 0.34)}.
     *
     * @param colour the colour of the metal, each component in [0, 1] for a metal that
     *        returns no more light than it receives
     * @return the metal's local texture
     * @throws IllegalArgumentException when the colour is not {@linkplain RGB#isValid() valid}
     */
    public static LocalTexture metal(RGB colour) {
        RGB c = check(colour, "colour");
        return builder().kd(c.scale(METAL_KD)).krl(c).krg(c.scale(METAL_KRG)).ns(METAL_NS).nt(0).build();
    }

    private static final double MIRROR_KRL = 0.5;
    private static final double MIRROR_KRG = 0.9;
    private static final int MIRROR_NS = 200;
    private static final double GLASS_KRL = 0.5;
    private static final int GLASS_NS = 100;
    private static final double METAL_KD = 0.15;
    private static final double METAL_KRG = 0.75;
    private static final int METAL_NS = 60;

    /**
     * A builder with the scene format's names and defaults: every coefficient black
     * ({@link #DEFAULT_COEFFICIENT}), {@code ns} {@value #DEFAULT_NS}, {@code nt}
     * {@value #DEFAULT_NT}, as for {@code LocalTexture { }} in a scene file.
     *
     * <pre>{@code
     * LocalTexture red = LocalTexture.builder().kd(new RGB(0.8, 0.1, 0.1)).krl(0.5).ns(40).build();
     * }</pre>
     *
     * @return a new builder
     */
    public static Builder builder() {
        return new Builder();
    }

    /** @return a builder holding this texture's fields, to build a variant of it */
    public Builder toBuilder() {
        return new Builder().kd(kd).krl(krl).krg(krg).ktl(ktl).ktg(ktg).ns(ns).nt(nt);
    }

    /**
     * Builds a {@link LocalTexture} field by field, under the names of the scene format
     * ({@code LocalTexture { kd = ... krl = ... }}). A field left out keeps the format's
     * default. Each colour field also takes a number {@code n}, the grey {@code RGB(n, n, n)},
     * as a scene file does. The values are checked by {@link #build()}, with the
     * constructor's rules. Not thread-safe; a builder may build any number of textures.
     */
    public static final class Builder {
        private RGB kd = DEFAULT_COEFFICIENT;
        private RGB krl = DEFAULT_COEFFICIENT;
        private RGB krg = DEFAULT_COEFFICIENT;
        private RGB ktl = DEFAULT_COEFFICIENT;
        private RGB ktg = DEFAULT_COEFFICIENT;
        private int ns = DEFAULT_NS;
        private int nt = DEFAULT_NT;

        private Builder() {
        }

        /**
         * @param kd the diffuse colour: the fraction of the ambient light and of each
         *        light (times the cosine of its incidence) that the surface sends back in
         *        every direction; default black
         * @return this builder
         */
        public Builder kd(RGB kd) {
            this.kd = kd;
            return this;
        }

        /**
         * @param grey the diffuse colour as a grey, {@code RGB(grey, grey, grey)}
         * @return this builder
         * @see #kd(RGB)
         */
        public Builder kd(double grey) {
            return kd(RGB.grey(grey));
        }

        /**
         * @param krl the local reflection: the weight of the highlight (Phong) of each light,
         *        {@code light × max(0, L·m)^ns × krl} with m the mirror direction; default black
         * @return this builder
         */
        public Builder krl(RGB krl) {
            this.krl = krl;
            return this;
        }

        /**
         * @param grey the local reflection (highlight) as a grey
         * @return this builder
         * @see #krl(RGB)
         */
        public Builder krl(double grey) {
            return krl(RGB.grey(grey));
        }

        /**
         * @param krg the global reflection: the weight of the mirror ray, traced recursively
         *        (a mirror has a large krg); for a transparent surface the tracer adds the
         *        Fresnel share of {@code ktg} to it; default black
         * @return this builder
         */
        public Builder krg(RGB krg) {
            this.krg = krg;
            return this;
        }

        /**
         * @param grey the global reflection (mirror) as a grey
         * @return this builder
         * @see #krg(RGB)
         */
        public Builder krg(double grey) {
            return krg(RGB.grey(grey));
        }

        /**
         * @param ktl the local transmission: the highlight of lights seen through the
         *        surface, with exponent {@code nt}; kept, but unused by the tracer, as in
         *        the original; default black
         * @return this builder
         */
        public Builder ktl(RGB ktl) {
            this.ktl = ktl;
            return this;
        }

        /**
         * @param grey the local transmission as a grey
         * @return this builder
         * @see #ktl(RGB)
         */
        public Builder ktl(double grey) {
            return ktl(RGB.grey(grey));
        }

        /**
         * @param ktg the global transmission: the weight of the refracted ray, traced
         *        recursively through the solid's volume (whose index bends it), of which the
         *        tracer moves the Fresnel reflectance to the mirror ray; default black (opaque)
         * @return this builder
         */
        public Builder ktg(RGB ktg) {
            this.ktg = ktg;
            return this;
        }

        /**
         * @param grey the global transmission (refraction) as a grey
         * @return this builder
         * @see #ktg(RGB)
         */
        public Builder ktg(double grey) {
            return ktg(RGB.grey(grey));
        }

        /**
         * @param ns the highlight (Phong) exponent, non-negative: the larger, the smaller and
         *        sharper the highlight of {@code krl}; default {@value LocalTexture#DEFAULT_NS}
         * @return this builder
         */
        public Builder ns(int ns) {
            this.ns = ns;
            return this;
        }

        /**
         * @param nt the transmission exponent of {@code ktl}, non-negative; unused by the
         *        tracer, as in the original; default {@value LocalTexture#DEFAULT_NT}
         * @return this builder
         */
        public Builder nt(int nt) {
            this.nt = nt;
            return this;
        }

        /**
         * @return the texture of the fields set so far
         * @throws IllegalArgumentException on values {@link LocalTexture#LocalTexture(RGB, RGB,
         *         RGB, RGB, RGB, int, int) the constructor} refuses (a colour not valid, an
         *         exponent negative)
         * @throws NullPointerException when a colour was set to null (the message names it)
         */
        public LocalTexture build() {
            return new LocalTexture(kd, krl, krg, ktl, ktg, ns, nt);
        }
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
