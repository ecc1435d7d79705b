package org.raja.texture;

import org.raja.Point3D;
import org.raja.RGB;

/**
 * The original's "hamier" texture: diagonal chains of square cells of the x–y plane, on
 * one side of a diagonal only. With {@code i = floor((p.x - y)/step)} and
 * {@code j = floor((p.y - x)/step)} (z is ignored), a point gets {@code kdUn} where
 * {@code (i - j) % 3 == 1} and {@code kdDeux} everywhere else.
 *
 * <p>Two details are the original's behaviour, kept as they are:
 * <ul>
 * <li>the offsets are swapped: the field {@code x} shifts the pattern along y and the
 *     field {@code y} shifts it along x (DamierTexture and MamierTexture do not swap them);
 * <li>{@code %} is Java's truncating remainder, which has the sign of {@code i - j}: it is
 *     never 1 where {@code i - j < 0}, so the whole region {@code i - j <= 0} is plain
 *     {@code kdDeux}, and {@code kdUn} covers the cells where {@code i - j} is 1, 4, 7, …
 *     (about a sixth of the plane).
 * </ul>
 * Cells are half-open (a point on a grid line belongs to the cell on its + side), a
 * negative step applies the same formula, and a step of 0 (or a NaN coordinate) gives
 * {@code kdDeux} everywhere, as in the original.
 */
public final class HamierTexture extends GridTexture {

    /**
     * @param kdUn diffuse colour of the chains
     * @param kdDeux diffuse colour elsewhere
     * @param kr reflection (local and global)
     * @param kt transmission (local and global)
     * @param ns highlight exponent
     * @param nt transmission exponent
     * @param step the side of a cell: any finite number (0 gives kdDeux everywhere)
     * @param x offset of the grid along y (sic)
     * @param y offset of the grid along x (sic)
     * @throws IllegalArgumentException when step, x or y is not finite, or on invalid colours
     */
    public HamierTexture(RGB kdUn, RGB kdDeux, RGB kr, RGB kt, int ns, int nt, double step, double x, double y) {
        super(kdUn, kdDeux, kr, kt, ns, nt, finiteStep(step), x, y);
    }

    /**
     * A builder under the scene format's names. As in a scene file, every field is required
     * (the original had no defaults for this texture, and the reader gives it none):
     * {@link Builder#build()} names the fields left out.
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
     * Builds a {@link HamierTexture} field by field, under the names of the scene format. Every
     * field is required, as in a scene file. The values are checked by {@link #build()}
     * with the constructor's rules. Not thread-safe.
     */
    public static final class Builder {
        private RGB kdUn;
        private RGB kdDeux;
        private RGB kr;
        private RGB kt;
        private Integer ns;
        private Integer nt;
        private Double step;
        private Double x;
        private Double y;

        private Builder() {
        }

        /**
         * @param kdUn the diffuse colour of the chains (the cells where i − j is 1, 4, 7, …);
         *        required
         * @return this builder
         */
        public Builder kdUn(RGB kdUn) {
            this.kdUn = kdUn;
            return this;
        }

        /**
         * @param kdDeux the diffuse colour of the rest of the plane; required
         * @return this builder
         */
        public Builder kdDeux(RGB kdDeux) {
            this.kdDeux = kdDeux;
            return this;
        }

        /**
         * @param kr the reflection, both the local one (the highlight, {@code krl} of the local
         *        texture, with exponent {@code ns}) and the global one (the weight of the mirror ray,
         *        {@code krg}); required
         * @return this builder
         */
        public Builder kr(RGB kr) {
            this.kr = kr;
            return this;
        }

        /**
         * @param kt the transmission, both the local one ({@code ktl}, unused by the tracer) and
         *        the global one (the weight of the refracted ray, {@code ktg}); required
         * @return this builder
         */
        public Builder kt(RGB kt) {
            this.kt = kt;
            return this;
        }

        /**
         * @param ns the highlight (Phong) exponent of {@code kr}, non-negative; required
         * @return this builder
         */
        public Builder ns(int ns) {
            this.ns = ns;
            return this;
        }

        /**
         * @param nt the transmission exponent, non-negative (unused by the tracer); required
         * @return this builder
         */
        public Builder nt(int nt) {
            this.nt = nt;
            return this;
        }

        /**
         * @param step the side of a cell: any finite number (0 gives kdDeux everywhere); required
         * @return this builder
         */
        public Builder step(double step) {
            this.step = step;
            return this;
        }

        /**
         * @param x the offset of the grid along y (sic: the original swaps the offsets of this
         *        texture); required
         * @return this builder
         */
        public Builder x(double x) {
            this.x = x;
            return this;
        }

        /**
         * @param y the offset of the grid along x (sic); required
         * @return this builder
         */
        public Builder y(double y) {
            this.y = y;
            return this;
        }

        /**
         * @return the texture of the fields set so far
         * @throws IllegalStateException when a field was not set (the message names every
         *         field left out)
         * @throws IllegalArgumentException on values the constructor refuses
         */
        public HamierTexture build() {
            GridTexture.requireFields("HamierTexture", "kdUn", kdUn, "kdDeux", kdDeux, "kr", kr, "kt", kt,
                    "ns", ns, "nt", nt, "step", step, "x", x, "y", y);
            return new HamierTexture(kdUn, kdDeux, kr, kt, ns, nt, step, x, y);
        }
    }

    @Override
    public LocalTexture getLocalTexture(Point3D p) {
        double i = Math.floor((p.getX() - getY()) / getStep());
        double j = Math.floor((p.getY() - getX()) / getStep());
        return (i - j) % 3 == 1 ? un() : deux();
    }
}
