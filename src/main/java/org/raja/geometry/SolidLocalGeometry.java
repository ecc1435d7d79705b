package org.raja.geometry;

import org.raja.Point3D;
import org.raja.Ray;
import org.raja.form.BasicForm;
import org.raja.intersection.Hit;
import org.raja.texture.Texture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.volume.Volume;

/**
 * A hit point of a solid: adds the refractive indices of the inner and outer volumes.
 * Either may be undefined (reported as NaN by the getters, and false by
 * {@code has...Index}); the world replaces undefined indices by its ambient index.
 */
public final class SolidLocalGeometry extends TexturedLocalGeometry {
    private final double innerIndex;
    private final double outerIndex;

    /**
     * @param x hit point x
     * @param y hit point y
     * @param z hit point z
     * @param form the basic form the point lies on
     * @param flipped whether the outer normal is the reverse of the form's
     * @param innerTexture the texture of the inner side
     * @param outerTexture the texture of the outer side
     * @param innerIndex the inner refractive index, NaN when undefined
     * @param outerIndex the outer refractive index, NaN when undefined
     */
    public SolidLocalGeometry(double x, double y, double z, BasicForm form, boolean flipped,
            Texture innerTexture, Texture outerTexture, double innerIndex, double outerIndex) {
        super(x, y, z, form, flipped, innerTexture, outerTexture);
        this.innerIndex = innerIndex;
        this.outerIndex = outerIndex;
    }

    /**
     * Phase two: builds the local geometry of a phase-one record.
     *
     * @param ray the ray that was intersected
     * @param hit the record of its nearest hit
     * @param defaultIndex the index that replaces undefined ones (NaN to keep them undefined)
     * @return the local geometry
     */
    public static SolidLocalGeometry fromHit(Ray ray, Hit hit, double defaultIndex) {
        Point3D p = ray.pointAt(hit.getT());
        BasicTexturedForm leaf = hit.getLeaf();
        boolean flipped = hit.isFlipped();
        Texture in = flipped ? leaf.getTextureOut() : leaf.getTextureIn();
        Texture out = flipped ? leaf.getTextureIn() : leaf.getTextureOut();
        double ni = index(hit.getInner(), p, defaultIndex);
        double no = index(hit.getOuter(), p, defaultIndex);
        return new SolidLocalGeometry(p.getX(), p.getY(), p.getZ(), hit.getForm(), flipped, in, out, ni, no);
    }

    private static double index(Volume v, Point3D p, double defaultIndex) {
        double n = v == null ? Double.NaN : v.refractiveIndex(p);
        return Double.isNaN(n) ? defaultIndex : n;
    }

    /** @return the refractive index of the inner volume, NaN when undefined */
    public double getInnerIndex() {
        return innerIndex;
    }

    /** @return the refractive index of the outer volume, NaN when undefined */
    public double getOuterIndex() {
        return outerIndex;
    }

    /** @return whether the inner index is defined */
    public boolean hasInnerIndex() {
        return !Double.isNaN(innerIndex);
    }

    /** @return whether the outer index is defined */
    public boolean hasOuterIndex() {
        return !Double.isNaN(outerIndex);
    }
}
