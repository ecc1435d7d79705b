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
     * {@link CellTextureBuilder#build()} names the fields left out.
     *
     * @return a new builder
     */
    public static CellTextureBuilder<HamierTexture> builder() {
        return new CellTextureBuilder<>("HamierTexture", HamierTexture::new);
    }

    /** @return a builder holding this texture's fields, to build a variant of it */
    public CellTextureBuilder<HamierTexture> toBuilder() {
        return builder().from(this);
    }

    @Override
    public LocalTexture getLocalTexture(Point3D p) {
        double i = Math.floor((p.getX() - getY()) / getStep());
        double j = Math.floor((p.getY() - getX()) / getStep());
        return (i - j) % 3 == 1 ? un() : deux();
    }
}
