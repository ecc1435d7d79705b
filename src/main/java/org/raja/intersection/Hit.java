package org.raja.intersection;

import org.raja.form.BasicForm;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.volume.Volume;

/**
 * The mutable record of phase one of an intersection: the distance, the basic form hit,
 * the textured leaf that supplies that piece of boundary, whether the outer normal is
 * reversed by an odd number of complements, and the volumes on each side. Owned by one
 * thread through its {@link IntersectionState}; never shared.
 */
public final class Hit {
    private double t;
    private BasicForm form;
    private BasicTexturedForm leaf;
    private boolean flipped;
    private Volume inner;
    private Volume outer;
    private int member;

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

    /** @return the basic form the hit point lies on */
    public BasicForm getForm() {
        return form;
    }

    /** @return the textured leaf that supplies the boundary at the hit, or null for a bare form */
    public BasicTexturedForm getLeaf() {
        return leaf;
    }

    /**
     * Records the piece of boundary that was hit.
     *
     * @param form the basic form hit
     * @param leaf its textured leaf, or null
     * @param flipped whether the outer normal is the form's reversed
     */
    public void setSurface(BasicForm form, BasicTexturedForm leaf, boolean flipped) {
        this.form = form;
        this.leaf = leaf;
        this.flipped = flipped;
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
        double s = form.normalDot(x, y, z, dx, dy, dz);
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
        leaf = h.leaf;
        flipped = h.flipped;
        inner = h.inner;
        outer = h.outer;
        member = h.member;
    }
}
