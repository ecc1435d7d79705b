package org.raja.texture;

import org.raja.RequiredFields;
import org.raja.RGB;

/**
 * Builds a {@link HamierTexture} or a {@link MamierTexture} field by field, under the names of
 * the scene format: the two share their fields. Every field is required, as in a scene file
 * (the original had no defaults for these textures, and the reader gives them none):
 * {@link #build()} names the fields left out and checks the values with the constructor's
 * rules. Not thread-safe.
 *
 * @param <T> the texture built
 */
public final class CellTextureBuilder<T extends Texture> {
    /** The constructor the two textures share. */
    interface Constructor<T> {
        T make(RGB kdUn, RGB kdDeux, RGB kr, RGB kt, int ns, int nt, double step, double x, double y);
    }

    private final String type;
    private final Constructor<T> make;
    private RGB kdUn;
    private RGB kdDeux;
    private RGB kr;
    private RGB kt;
    private Integer ns;
    private Integer nt;
    private Double step;
    private Double x;
    private Double y;

    CellTextureBuilder(String type, Constructor<T> make) {
        this.type = type;
        this.make = make;
    }

    /** A builder holding a texture's fields. */
    CellTextureBuilder<T> from(GridTexture t) {
        return kdUn(t.getKdUn()).kdDeux(t.getKdDeux()).kr(t.getKr()).kt(t.getKt()).ns(t.getNs()).nt(t.getNt())
                .step(t.getStep()).x(t.getX()).y(t.getY());
    }

    /**
     * @param kdUn the diffuse colour of the pattern's cells (see the texture's class);
     *        required
     * @return this builder
     */
    public CellTextureBuilder<T> kdUn(RGB kdUn) {
        this.kdUn = kdUn;
        return this;
    }

    /**
     * @param kdDeux the diffuse colour of the other cells; required
     * @return this builder
     */
    public CellTextureBuilder<T> kdDeux(RGB kdDeux) {
        this.kdDeux = kdDeux;
        return this;
    }

    /**
     * @param kr the reflection, both the local one (the highlight, {@code krl} of the local
     *        texture, with exponent {@code ns}) and the global one (the weight of the mirror ray,
     *        {@code krg}); required
     * @return this builder
     */
    public CellTextureBuilder<T> kr(RGB kr) {
        this.kr = kr;
        return this;
    }

    /**
     * @param kt the transmission, both the local one ({@code ktl}, unused by the tracer) and
     *        the global one (the weight of the refracted ray, {@code ktg}); required
     * @return this builder
     */
    public CellTextureBuilder<T> kt(RGB kt) {
        this.kt = kt;
        return this;
    }

    /**
     * @param ns the highlight (Phong) exponent of {@code kr}, non-negative; required
     * @return this builder
     */
    public CellTextureBuilder<T> ns(int ns) {
        this.ns = ns;
        return this;
    }

    /**
     * @param nt the transmission exponent, non-negative (unused by the tracer); required
     * @return this builder
     */
    public CellTextureBuilder<T> nt(int nt) {
        this.nt = nt;
        return this;
    }

    /**
     * @param step the side of a cell: any finite number (0 gives kdDeux everywhere); required
     * @return this builder
     */
    public CellTextureBuilder<T> step(double step) {
        this.step = step;
        return this;
    }

    /**
     * @param x the grid's offset {@code x} (along y for HamierTexture, whose offsets the
     *        original swaps); required
     * @return this builder
     */
    public CellTextureBuilder<T> x(double x) {
        this.x = x;
        return this;
    }

    /**
     * @param y the grid's offset {@code y} (along x for HamierTexture); required
     * @return this builder
     */
    public CellTextureBuilder<T> y(double y) {
        this.y = y;
        return this;
    }

    /**
     * @return the texture of the fields set so far
     * @throws IllegalStateException when a field was not set (the message names every
     *         field left out)
     * @throws IllegalArgumentException on values the constructor refuses
     */
    public T build() {
        RequiredFields.check(type, "kdUn", kdUn, "kdDeux", kdDeux, "kr", kr, "kt", kt,
                "ns", ns, "nt", nt, "step", step, "x", x, "y", y);
        return make.make(kdUn, kdDeux, kr, kt, ns, nt, step, x, y);
    }
}
