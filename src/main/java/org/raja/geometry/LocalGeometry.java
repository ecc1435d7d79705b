package org.raja.geometry;

import org.raja.Point3D;
import org.raja.Vector3D;
import org.raja.form.BasicForm;

/**
 * A hit point: a {@link Point3D} that remembers the basic form it lies on and knows the
 * outer unit normal of the shape there (the form's own normal, reversed when an odd
 * number of complements lie between the form and the shape that was hit). The normal is
 * computed when first asked for.
 */
public abstract class LocalGeometry extends Point3D {
    private final BasicForm form;
    private final boolean flipped;
    private Vector3D formNormal;

    /**
     * @param x hit point x
     * @param y hit point y
     * @param z hit point z
     * @param form the basic form the point lies on
     * @param flipped whether the shape's outer normal is the reverse of the form's
     */
    protected LocalGeometry(double x, double y, double z, BasicForm form, boolean flipped) {
        super(x, y, z);
        if (form == null) {
            throw new IllegalArgumentException("a local geometry needs the form it lies on");
        }
        this.form = form;
        this.flipped = flipped;
    }

    /**
     * A local geometry of a bare form.
     *
     * @param x hit point x
     * @param y hit point y
     * @param z hit point z
     * @param form the basic form the point lies on
     * @param flipped whether the outer normal is the reverse of the form's
     * @return the local geometry
     */
    public static LocalGeometry of(double x, double y, double z, BasicForm form, boolean flipped) {
        return new LocalGeometry(x, y, z, form, flipped) {
        };
    }

    /** @return the basic form this point lies on */
    public final BasicForm getForm() {
        return form;
    }

    /** @return whether the outer normal is the reverse of the basic form's own */
    public final boolean isFlipped() {
        return flipped;
    }

    /** @return the basic form's own outer unit normal at this point */
    public final Vector3D getFormNormal() {
        Vector3D n = formNormal;
        if (n == null) {
            n = form.normal(getX(), getY(), getZ());
            formNormal = n;
        }
        return n;
    }

    /** @return the outer unit normal of the shape that was hit, at this point */
    public final Vector3D getNormal() {
        return flipped ? getFormNormal().negate() : getFormNormal();
    }

    @Override
    public String toString() {
        return getClass().getSimpleName() + super.toString() + " on " + form;
    }
}
