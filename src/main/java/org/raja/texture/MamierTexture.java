package org.raja.texture;

import org.raja.Point3D;
import org.raja.RGB;

/**
 * The original's "mamier" texture: diagonal bands of square cells of the x–y plane, one
 * cell wide and running along +x+y, one band in three. With
 * {@code i = floor((p.x - x)/step)} and {@code j = floor((p.y - y)/step)} (z is ignored), a
 * point gets {@code kdUn} where {@code (j - i) % 3 == 0}, that is where {@code i - j} is a
 * multiple of 3 whatever its sign, and {@code kdDeux} elsewhere (a third of the plane is
 * {@code kdUn}).
 *
 * <p>Cells are half-open (a point on a grid line belongs to the cell on its + side), a
 * negative step applies the same formula, and a step of 0 (or a NaN coordinate) gives
 * {@code kdDeux} everywhere, as in the original.
 */
public final class MamierTexture extends GridTexture {

    /**
     * @param kdUn diffuse colour of the bands
     * @param kdDeux diffuse colour between them
     * @param kr reflection (local and global)
     * @param kt transmission (local and global)
     * @param ns highlight exponent
     * @param nt transmission exponent
     * @param step the side of a cell: any finite number (0 gives kdDeux everywhere)
     * @param x offset of the grid along x
     * @param y offset of the grid along y
     * @throws IllegalArgumentException when step, x or y is not finite, or on invalid colours
     */
    public MamierTexture(RGB kdUn, RGB kdDeux, RGB kr, RGB kt, int ns, int nt, double step, double x, double y) {
        super(kdUn, kdDeux, kr, kt, ns, nt, finiteStep(step), x, y);
    }

    /**
     * A builder under the scene format's names. As in a scene file, every field is required
     * (the original had no defaults for this texture, and the reader gives it none):
     * {@link CellTextureBuilder#build()} names the fields left out.
     *
     * @return a new builder
     */
    public static CellTextureBuilder<MamierTexture> builder() {
        return new CellTextureBuilder<>("MamierTexture", MamierTexture::new);
    }

    /** @return a builder holding this texture's fields, to build a variant of it */
    public CellTextureBuilder<MamierTexture> toBuilder() {
        return builder().from(this);
    }

    @Override
    public LocalTexture getLocalTexture(Point3D p) {
        double i = Math.floor((p.getX() - getX()) / getStep());
        double j = Math.floor((p.getY() - getY()) / getStep());
        return (j - i) % 3 == 0 ? un() : deux();
    }
}
