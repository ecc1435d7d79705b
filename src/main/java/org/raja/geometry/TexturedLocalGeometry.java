package org.raja.geometry;

import org.raja.Surface;
import org.raja.texture.LocalTexture;
import org.raja.texture.Texture;

/**
 * A hit point of a textured form: adds the local textures on the inner and the outer side,
 * evaluated when first asked for.
 */
public abstract class TexturedLocalGeometry extends LocalGeometry {
    private final Texture innerTexture;
    private final Texture outerTexture;
    private LocalTexture inner;
    private LocalTexture outer;

    /**
     * @param x hit point x
     * @param y hit point y
     * @param z hit point z
     * @param surface the surface (basic form) the point lies on
     * @param flipped whether the outer normal is the reverse of the form's
     * @param innerTexture the texture of the inner side (already swapped by complements)
     * @param outerTexture the texture of the outer side (already swapped by complements)
     */
    protected TexturedLocalGeometry(double x, double y, double z, Surface surface, boolean flipped,
            Texture innerTexture, Texture outerTexture) {
        super(x, y, z, surface, flipped);
        this.innerTexture = innerTexture;
        this.outerTexture = outerTexture;
    }

    /**
     * A textured local geometry.
     *
     * @param x hit point x
     * @param y hit point y
     * @param z hit point z
     * @param surface the surface (basic form) the point lies on
     * @param flipped whether the outer normal is the reverse of the form's
     * @param innerTexture the texture of the inner side
     * @param outerTexture the texture of the outer side
     * @return the local geometry
     */
    public static TexturedLocalGeometry of(double x, double y, double z, Surface surface, boolean flipped,
            Texture innerTexture, Texture outerTexture) {
        return new TexturedLocalGeometry(x, y, z, surface, flipped, innerTexture, outerTexture) {
        };
    }

    /** @return the local texture of the inner side (the original's name) */
    public final LocalTexture getInLocalTexture() {
        LocalTexture t = inner;
        if (t == null) {
            t = innerTexture.getLocalTexture(this);
            inner = t;
        }
        return t;
    }

    /** @return the local texture of the outer side (the original's name) */
    public final LocalTexture getOutLocalTexture() {
        LocalTexture t = outer;
        if (t == null) {
            t = outerTexture.getLocalTexture(this);
            outer = t;
        }
        return t;
    }


}
