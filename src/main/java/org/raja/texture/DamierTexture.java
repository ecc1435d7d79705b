package org.raja.texture;

import org.raja.RequiredFields;
import org.raja.Point3D;
import org.raja.RGB;

/**
 * The original checkerboard ("damier") of the x–y plane: with
 * {@code i = floor((p.x - x)/step)} and {@code j = floor((p.y - y)/step)}, a point gets
 * {@code kdUn} where {@code i - j} is even and {@code kdDeux} where it is odd; {@code kr}
 * is both the local and the global reflection, {@code kt} both transmissions.
 */
public final class DamierTexture extends GridTexture {

    /** The default of {@code kdUn} in a scene file and a {@link #builder()}: white. */
    public static final RGB DEFAULT_KD_UN = RGB.WHITE;
    /** The default of {@code kdDeux} in a scene file and a {@link #builder()}: black. */
    public static final RGB DEFAULT_KD_DEUX = RGB.BLACK;
    /** The default of {@code kr} in a scene file and a {@link #builder()}: black. */
    public static final RGB DEFAULT_KR = RGB.BLACK;
    /** The default of {@code kt} in a scene file and a {@link #builder()}: black. */
    public static final RGB DEFAULT_KT = RGB.BLACK;
    /** The default of {@code ns} in a scene file and a {@link #builder()}: that of {@link LocalTexture#DEFAULT_NS}. */
    public static final int DEFAULT_NS = LocalTexture.DEFAULT_NS;
    /** The default of {@code nt} in a scene file and a {@link #builder()}: that of {@link LocalTexture#DEFAULT_NT}. */
    public static final int DEFAULT_NT = LocalTexture.DEFAULT_NT;
    /** The default of {@code x} and {@code y} in a scene file and a {@link #builder()}: 0. */
    public static final double DEFAULT_OFFSET = 0;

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

    /**
     * A builder with the scene format's names and defaults: {@code kdUn} white, {@code kdDeux},
     * {@code kr} and {@code kt} black, {@code ns} {@value #DEFAULT_NS}, {@code nt}
     * {@value #DEFAULT_NT}, {@code x} and {@code y} 0, as in a scene file; {@code step} is
     * required, as in a file.
     *
     * <pre>{@code
     * DamierTexture floor = DamierTexture.builder().kdDeux(RGB.grey(0.2)).step(1).build();
     * }</pre>
     *
     * @return a new builder
     */
    public static Builder builder() {
        return new Builder();
    }

    /** @return a builder holding this texture's fields, to build a variant of it */
    public Builder toBuilder() {
        return new Builder().kdUn(getKdUn()).kdDeux(getKdDeux()).kr(getKr()).kt(getKt()).ns(getNs()).nt(getNt())
                .step(getStep()).x(getX()).y(getY());
    }

    /**
     * Builds a {@link DamierTexture} field by field, under the names of the scene format. A field
     * left out keeps the format's default; {@code step} has none. Each colour field also
     * takes a number {@code n}, the grey {@code RGB(n, n, n)}, as a scene file does. The
     * values are checked by {@link #build()} with the constructor's rules. Not thread-safe.
     */
    public static final class Builder {
        private RGB kdUn = DEFAULT_KD_UN;
        private RGB kdDeux = DEFAULT_KD_DEUX;
        private RGB kr = DEFAULT_KR;
        private RGB kt = DEFAULT_KT;
        private int ns = DEFAULT_NS;
        private int nt = DEFAULT_NT;
        private Double step;
        private double x = DEFAULT_OFFSET;
        private double y = DEFAULT_OFFSET;

        private Builder() {
        }

        /**
         * @param kdUn the diffuse colour of the even squares (i − j even); default white
         * @return this builder
         */
        public Builder kdUn(RGB kdUn) {
            this.kdUn = kdUn;
            return this;
        }

        /**
         * @param grey {@code kdUn} as the grey {@code RGB(grey, grey, grey)}
         * @return this builder
         * @see #kdUn(RGB)
         */
        public Builder kdUn(double grey) {
            return kdUn(RGB.grey(grey));
        }

        /**
         * @param kdDeux the diffuse colour of the odd squares (i − j odd); default black
         * @return this builder
         */
        public Builder kdDeux(RGB kdDeux) {
            this.kdDeux = kdDeux;
            return this;
        }

        /**
         * @param grey {@code kdDeux} as the grey {@code RGB(grey, grey, grey)}
         * @return this builder
         * @see #kdDeux(RGB)
         */
        public Builder kdDeux(double grey) {
            return kdDeux(RGB.grey(grey));
        }

        /**
         * @param kr the reflection, both the local one (the highlight, {@code krl} of the local
         *        texture, with exponent {@code ns}) and the global one (the weight of the mirror ray,
         *        {@code krg}); default black
         * @return this builder
         */
        public Builder kr(RGB kr) {
            this.kr = kr;
            return this;
        }

        /**
         * @param grey {@code kr} as the grey {@code RGB(grey, grey, grey)}
         * @return this builder
         * @see #kr(RGB)
         */
        public Builder kr(double grey) {
            return kr(RGB.grey(grey));
        }

        /**
         * @param kt the transmission, both the local one ({@code ktl}, unused by the tracer) and
         *        the global one (the weight of the refracted ray, {@code ktg}); default black
         * @return this builder
         */
        public Builder kt(RGB kt) {
            this.kt = kt;
            return this;
        }

        /**
         * @param grey {@code kt} as the grey {@code RGB(grey, grey, grey)}
         * @return this builder
         * @see #kt(RGB)
         */
        public Builder kt(double grey) {
            return kt(RGB.grey(grey));
        }

        /**
         * @param ns the highlight (Phong) exponent of {@code kr}, non-negative; default {@value
         *        DamierTexture#DEFAULT_NS}
         * @return this builder
         */
        public Builder ns(int ns) {
            this.ns = ns;
            return this;
        }

        /**
         * @param nt the transmission exponent, non-negative (unused by the tracer); default {@value
         *        DamierTexture#DEFAULT_NT}
         * @return this builder
         */
        public Builder nt(int nt) {
            this.nt = nt;
            return this;
        }

        /**
         * @param step the side of a square, positive; required
         * @return this builder
         */
        public Builder step(double step) {
            this.step = step;
            return this;
        }

        /**
         * @param x the abscissa of a corner of the grid; default 0
         * @return this builder
         */
        public Builder x(double x) {
            this.x = x;
            return this;
        }

        /**
         * @param y the ordinate of a corner of the grid; default 0
         * @return this builder
         */
        public Builder y(double y) {
            this.y = y;
            return this;
        }

        /**
         * @return the texture of the fields set so far
         * @throws IllegalStateException when {@code step} was not set
         * @throws IllegalArgumentException on values the constructor refuses
         * @throws NullPointerException when a colour was set to null
         */
        public DamierTexture build() {
            RequiredFields.check("DamierTexture", "step", step);
            return new DamierTexture(kdUn, kdDeux, kr, kt, ns, nt, step, x, y);
        }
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
