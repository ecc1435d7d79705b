package org.raja.intersection;

import org.raja.Point3D;
import org.raja.Ray;
import org.raja.Surface;
import org.raja.Vector3D;
import org.raja.form.BasicForm;
import org.raja.geometry.LocalGeometry;
import org.raja.geometry.SolidLocalGeometry;
import org.raja.geometry.TexturedLocalGeometry;
import org.raja.texture.Texture;
import org.raja.volume.Volume;

/**
 * The mutable record of phase one of an intersection: the distance, the basic form hit,
 * the textures of the textured leaf that supplies that piece of boundary, whether the outer normal is
 * reversed by an odd number of complements, and the volumes on each side. Owned by one
 * thread through its {@link IntersectionState}; never shared.
 *
 * <p>A hit on a form that is not a basic form (see {@code org.raja.form}) records, instead of
 * the basic form, the {@link LocalGeometry} that form's {@code intersection(Ray)} returned;
 * {@link #getForm()} is then null and {@link #getSurface()} the surface of that geometry.
 */
public final class Hit {
    private double t;
    private BasicForm form;
    private LocalGeometry general;
    private Texture textureIn;
    private Texture textureOut;
    private boolean flipped;
    private Volume inner;
    private Volume outer;
    private int member;
    private BasicForm far;

    /** Creates an empty record. */
    public Hit() {
        // fields are set by the intersection routines
    }

    /** @return the distance along the ray */
    public double getT() {
        return t;
    }

    /** @param t the distance along the ray */
    public void setT(double t) {
        this.t = t;
    }

    /**
     * @return the basic form the hit point lies on, or null for a hit on a form that is not
     *         a basic form
     */
    public BasicForm getForm() {
        return form;
    }

    /**
     * @return the surface the hit point lies on: the basic form, or the surface of the
     *         local geometry of a form that is not a basic form
     */
    public Surface getSurface() {
        return form != null ? form : general.getSurface();
    }

    /**
     * @return the local geometry recorded for a hit on a form that is not a basic form, or
     *         null for a hit on a basic form
     */
    public LocalGeometry getGeneralGeometry() {
        return general;
    }

    /**
     * @return the texture of the inner side at the hit: the leaf's inner texture, or its
     *         outer one when the normal is reversed (null for a bare form)
     */
    public Texture getInnerTexture() {
        return flipped ? textureOut : textureIn;
    }

    /**
     * @return the texture of the outer side at the hit: the leaf's outer texture, or its
     *         inner one when the normal is reversed (null for a bare form)
     */
    public Texture getOuterTexture() {
        return flipped ? textureIn : textureOut;
    }

    /**
     * Records the piece of boundary that was hit.
     *
     * @param form the basic form hit
     * @param textureIn the inner texture of its textured leaf, or null for a bare form
     * @param textureOut the outer texture of its textured leaf, or null for a bare form
     * @param flipped whether the outer normal is the form's reversed
     */
    public void setSurface(BasicForm form, Texture textureIn, Texture textureOut, boolean flipped) {
        this.far = null;
        this.form = form;
        this.general = null;
        this.textureIn = textureIn;
        this.textureOut = textureOut;
        this.flipped = flipped;
    }

    /**
     * Records a piece of boundary of a form that is not a basic form, by the local geometry
     * its {@code intersection(Ray)} returned.
     *
     * @param geometry the hit point on that form, with the surface it lies on
     * @param textureIn the inner texture of its textured leaf
     * @param textureOut the outer texture of its textured leaf
     * @param flipped whether the outer normal is the reverse of the geometry's own
     */
    public void setSurface(LocalGeometry geometry, Texture textureIn, Texture textureOut, boolean flipped) {
        this.far = null;
        this.form = null;
        this.general = geometry;
        this.textureIn = textureIn;
        this.textureOut = textureOut;
        this.flipped = geometry.isFlipped() != flipped;
    }

    /** @return whether the outer normal is the reverse of the basic form's own */
    public boolean isFlipped() {
        return flipped;
    }

    /** Reverses the outer normal (and swaps the textures), as a complement does. */
    public void flip() {
        flipped = !flipped;
    }

    /** @return the volume on the inner side, or null when undefined */
    public Volume getInner() {
        return inner;
    }

    /** @return the volume on the outer side, or null when undefined */
    public Volume getOuter() {
        return outer;
    }

    /**
     * @param inner the volume on the inner side, or null
     * @param outer the volume on the outer side, or null
     */
    public void setVolumes(Volume inner, Volume outer) {
        this.inner = inner;
        this.outer = outer;
    }

    /** @param outer the volume on the outer side, or null */
    public void setOuter(Volume outer) {
        this.outer = outer;
    }

    /**
     * @return where the hit lies on a face shared by two solids that touch there (see
     *         {@code org.raja.form}, "Coincident surfaces") and the ray crosses from one into
     *         the other through one interface: the form of the solid on the far side, from
     *         which a transmitted ray starts; else null
     */
    public BasicForm getFarForm() {
        return far;
    }

    /** @param far the form of the solid on the far side of a shared face, or null */
    public void setFarForm(BasicForm far) {
        this.far = far;
    }

    /** @return the index of the aggregate member that produced the hit */
    public int getMember() {
        return member;
    }

    /** @param member the index of the aggregate member that produced the hit */
    public void setMember(int member) {
        this.member = member;
    }

    /**
     * The dot product of the outer normal (complements included) at the hit point with
     * a direction; computed from the form, without building a local geometry.
     *
     * @param x hit point x
     * @param y hit point y
     * @param z hit point z
     * @param dx direction x
     * @param dy direction y
     * @param dz direction z
     * @return the dot product
     */
    public double normalDot(double x, double y, double z, double dx, double dy, double dz) {
        double s;
        if (form != null) {
            s = form.normalDot(x, y, z, dx, dy, dz);
        } else {
            Vector3D n = general.getFormNormal();
            s = n.getX() * dx + n.getY() * dy + n.getZ() * dz;
        }
        return flipped ? -s : s;
    }

    /**
     * Copies another record into this one.
     *
     * @param h the record to copy
     */
    public void copyFrom(Hit h) {
        t = h.t;
        form = h.form;
        general = h.general;
        textureIn = h.textureIn;
        textureOut = h.textureOut;
        flipped = h.flipped;
        inner = h.inner;
        outer = h.outer;
        member = h.member;
        far = h.far;
    }

    /**
     * Phase two for a textured form: the local geometry of this record.
     *
     * @param ray the ray that was intersected
     * @return the textured local geometry at distance {@link #getT()} on the ray
     */
    public TexturedLocalGeometry toTexturedLocalGeometry(Ray ray) {
        Point3D p = ray.pointAt(t);
        return TexturedLocalGeometry.of(p.getX(), p.getY(), p.getZ(), getSurface(), flipped, getInnerTexture(),
                getOuterTexture());
    }

    /**
     * Phase two for a solid: the local geometry of this record, with the refractive
     * indices of its volumes evaluated at the hit point, a defined constant replacing
     * undefined ones.
     *
     * @param ray the ray that was intersected
     * @param defaultIndex the index that replaces undefined ones (NaN to keep them undefined)
     * @return the solid local geometry at distance {@link #getT()} on the ray
     */
    public SolidLocalGeometry toSolidLocalGeometry(Ray ray, double defaultIndex) {
        Point3D p = ray.pointAt(t);
        double ni = index(inner, p, defaultIndex);
        double no = index(outer, p, defaultIndex);
        return new SolidLocalGeometry(p.getX(), p.getY(), p.getZ(), getSurface(), flipped, getInnerTexture(),
                getOuterTexture(), ni, no, far);
    }

    private static double index(Volume v, Point3D p, double defaultIndex) {
        double n = v == null ? Double.NaN : v.refractiveIndex(p);
        return Double.isNaN(n) ? defaultIndex : n;
    }

    /**
     * Phase two for a solid in a world: the local geometry of this record, with the
     * refractive indices of its volumes evaluated at the hit point, and an undefined one
     * replaced by the ambient volume's index at the hit point (the original's
     * {@code World.getAmbiantRefractiveIndex(point)}). Every volume is asked with the
     * returned geometry itself.
     *
     * @param ray the ray that was intersected
     * @param ambient the volume that fills what no solid defines
     * @return the solid local geometry at distance {@link #getT()} on the ray
     */
    public SolidLocalGeometry toSolidLocalGeometry(Ray ray, Volume ambient) {
        Point3D p = ray.pointAt(t);
        return new SolidLocalGeometry(p.getX(), p.getY(), p.getZ(), getSurface(), flipped, getInnerTexture(),
                getOuterTexture(), inner, outer, ambient, far);
    }
}
