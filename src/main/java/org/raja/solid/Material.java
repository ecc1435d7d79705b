package org.raja.solid;

import java.util.Objects;
import org.raja.RGB;
import org.raja.form.Form;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;
import org.raja.texture.Texture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.volume.IsotropicVolume;
import org.raja.volume.Volume;

/**
 * What a solid is made of: the texture of its surface and the volume that fills it. The
 * original kept the two apart, and so do scene files: the coefficients of the surface
 * (a {@link LocalTexture}) say how much light is diffused, reflected and transmitted, while
 * the refractive index that bends the transmitted light belongs to the solid's
 * {@link Volume}. A glass ball needs both, so the presets here give both:
 *
 * <pre>{@code
 * BasicSolid ball = Material.glass(1.5).solid(new Sphere(new Point3D(0, 0, 1), 1));
 * // the same as
 * BasicSolid same = new BasicSolid(new BasicTexturedForm(new Sphere(new Point3D(0, 0, 1), 1),
 *         new PlainTexture(LocalTexture.glass())), new IsotropicVolume(1.5));
 * }</pre>
 *
 * <p>The presets' surfaces are those of {@link LocalTexture#matte(RGB)},
 * {@link LocalTexture#mirror()}, {@link LocalTexture#glass()} and
 * {@link LocalTexture#metal(RGB)}; the opaque ones are filled with the vacuum, as a
 * {@code BasicSolid} of a scene file without {@code volume}. {@code docs/gallery.md} shows
 * the four ({@code scenes/materials.raj}). Immutable.
 */
public final class Material {
    private final Texture texture;
    private final Volume volume;

    private Material(Texture texture, Volume volume) {
        this.texture = Objects.requireNonNull(texture, "texture");
        this.volume = Objects.requireNonNull(volume, "volume");
    }

    /**
     * @param texture the texture of the surface, on both of its sides
     * @param volume the volume inside
     * @return the material
     * @throws NullPointerException when an argument is null
     */
    public static Material of(Texture texture, Volume volume) {
        return new Material(texture, volume);
    }

    /**
     * @param surface the local texture of every point of the surface
     * @param volume the volume inside
     * @return the material of a {@link PlainTexture} of {@code surface}
     * @throws NullPointerException when an argument is null
     */
    public static Material of(LocalTexture surface, Volume volume) {
        return new Material(new PlainTexture(surface), volume);
    }

    /**
     * @param colour the diffuse colour
     * @return an opaque matt material: {@link LocalTexture#matte(RGB)}, the vacuum inside
     * @throws IllegalArgumentException when the colour is not valid
     */
    public static Material matte(RGB colour) {
        return of(LocalTexture.matte(colour), IsotropicVolume.VACUUM);
    }

    /** @return an opaque mirror: {@link LocalTexture#mirror()}, the vacuum inside */
    public static Material mirror() {
        return of(LocalTexture.mirror(), IsotropicVolume.VACUUM);
    }

    /**
     * Clear glass (or water, or any clear dielectric) of a refractive index: the surface
     * {@link LocalTexture#glass()} (all transmitted, the Fresnel reflectance of the indices
     * reflected) and an {@link IsotropicVolume} of that index inside. Common indices: water
     * 1.33, ice 1.31, window glass 1.5, flint glass 1.6 to 1.7, diamond 2.42. Where two
     * transparent solids overlap, their aggregate needs a priority between them (see
     * {@link Aggregate}).
     *
     * @param index the refractive index, positive (an index of 0 or less carries no light)
     * @return the glass
     * @throws IllegalArgumentException when the index is not positive and finite
     */
    public static Material glass(double index) {
        if (!(index > 0) || !Double.isFinite(index)) {
            throw new IllegalArgumentException("the index of a glass must be positive and finite, was " + index);
        }
        return of(LocalTexture.glass(), new IsotropicVolume(index));
    }

    /**
     * @param colour the colour of the metal (a light grey for chrome or silver)
     * @return an opaque polished metal: {@link LocalTexture#metal(RGB)}, the vacuum inside
     * @throws IllegalArgumentException when the colour is not valid
     */
    public static Material metal(RGB colour) {
        return of(LocalTexture.metal(colour), IsotropicVolume.VACUUM);
    }

    /** @return the texture of the surface */
    public Texture getTexture() {
        return texture;
    }

    /** @return the volume inside */
    public Volume getVolume() {
        return volume;
    }

    /**
     * @param form the shape
     * @return a solid of that shape made of this material: the form with this texture on
     *         both sides, filled with this volume
     * @throws IllegalArgumentException as {@link BasicSolid#BasicSolid(org.raja.texturedform.TexturedForm, Volume)}
     */
    public BasicSolid solid(Form form) {
        return new BasicSolid(new BasicTexturedForm(form, texture), volume);
    }

    /**
     * @param form the shape
     * @param label the solid's name in error messages (as a scene file's label), or null
     * @return a solid of that shape made of this material
     * @throws IllegalArgumentException as {@link BasicSolid#BasicSolid(org.raja.texturedform.TexturedForm, Volume)}
     */
    public BasicSolid solid(Form form, String label) {
        return new BasicSolid(new BasicTexturedForm(form, texture), volume, label);
    }

    @Override
    public String toString() {
        return "Material[texture=" + texture + ", volume=" + volume + "]";
    }
}
