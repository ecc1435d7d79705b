package org.raja.texturedform;

import java.util.Objects;
import org.raja.Point3D;
import org.raja.Ray;
import org.raja.form.BasicForm;
import org.raja.form.Form;
import org.raja.form.FormSet;
import org.raja.geometry.LocalGeometry;
import org.raja.intersection.Hit;
import org.raja.intersection.IntersectionState;
import org.raja.shape.Bounds;
import org.raja.texture.Texture;

/**
 * A form with a texture on its inner side (seen by rays reaching the surface from
 * inside) and one on its outer side.
 *
 * <p>The form is usually a {@link BasicForm}, whose crossings the allocation-free phase one
 * computes on primitive coordinates. Any other {@link Form} is accepted too, on the terms
 * of the general-form contract of {@code org.raja.form}: its hits come from
 * {@link Form#intersection(Ray)}, its containment from {@link Form#contains(Point3D)} and
 * {@link Form#strictlyContains(Point3D)}. Such a textured form may fill a solid, alone or
 * under {@link Complement}s, but may not be a member of a {@link Union} or an
 * {@link Intersection} (they need every crossing along the ray, which a general form does
 * not give): those refuse it when built.
 */
public final class BasicTexturedForm implements TexturedForm {
    private final Form form;
    /** {@link #form} when it is a basic form, else null: the fast path. */
    private final BasicForm basic;
    private final Texture textureIn;
    private final Texture textureOut;

    /**
     * @param form the form
     * @param textureIn the texture seen from inside
     * @param textureOut the texture seen from outside
     * @throws NullPointerException when an argument is null, named by its parameter
     */
    public BasicTexturedForm(Form form, Texture textureIn, Texture textureOut) {
        this.form = Objects.requireNonNull(form, "form is null");
        this.basic = form instanceof BasicForm ? (BasicForm) form : null;
        this.textureIn = Objects.requireNonNull(textureIn, "textureIn is null");
        this.textureOut = Objects.requireNonNull(textureOut, "textureOut is null");
    }

    /**
     * @param form the form
     * @param texture the texture of both sides
     * @throws NullPointerException when an argument is null, named by its parameter
     */
    public BasicTexturedForm(Form form, Texture texture) {
        this(Objects.requireNonNull(form, "form is null"), Objects.requireNonNull(texture, "texture is null"),
                texture);
    }

    /** @return the form */
    public Form getForm() {
        return form;
    }

    /**
     * @return whether the form is a {@link BasicForm}, which constructive geometry
     *         ({@link Union}, {@link Intersection}) requires
     */
    public boolean isBasic() {
        return basic != null;
    }

    /** @return the texture seen from inside */
    public Texture getTextureIn() {
        return textureIn;
    }

    /** @return the texture seen from outside */
    public Texture getTextureOut() {
        return textureOut;
    }

    /** @return the basic form's bounds; {@link Bounds#INFINITE} for a general form */
    @Override
    public Bounds bounds() {
        return basic != null ? basic.bounds() : Bounds.INFINITE;
    }

    @Override
    public boolean nearestHit(Ray ray, double tMax, IntersectionState state, Hit out) {
        BasicForm form = basic;
        if (form == null) {
            return generalHit(ray, tMax, out);
        }
        double[] roots = state.roots(form.maxRoots());
        if (form.intersections(ray, tMax, roots) == 0) {
            return false;
        }
        out.setT(roots[0]);
        out.setSurface(form, textureIn, textureOut, false);
        return true;
    }

    /**
     * The leaf of a general form: its own nearest intersection, kept when it lies before
     * {@code tMax}, recorded with the local geometry it returned.
     */
    private boolean generalHit(Ray ray, double tMax, Hit out) {
        LocalGeometry g = form.intersection(ray);
        if (g == null) {
            return false;
        }
        Point3D o = ray.getOrigin();
        double rdx = ray.getDirectionX();
        double rdy = ray.getDirectionY();
        double rdz = ray.getDirectionZ();
        double t = (g.getX() - o.getX()) * rdx + (g.getY() - o.getY()) * rdy
                + (g.getZ() - o.getZ()) * rdz;
        if (!(t > 0) || !(t < tMax)) {
            return false;
        }
        out.setT(t);
        out.setSurface(g, textureIn, textureOut, false);
        return true;
    }

    /**
     * {@inheritDoc}
     *
     * @throws IllegalStateException for a general form, which gives only its nearest
     *         crossing (constructive geometry refuses such a leaf when built)
     */
    @Override
    public void collectCandidates(Ray ray, double tMax, IntersectionState state) {
        BasicForm form = requireBasic();
        double[] roots = state.roots(form.maxRoots());
        int n = form.intersections(ray, tMax, roots);
        for (int i = 0; i < n; i++) {
            state.addCandidate(roots[i], form);
        }
    }

    private BasicForm requireBasic() {
        if (basic == null) {
            throw new IllegalStateException(form + " is not a basic form: it gives no list of crossings");
        }
        return basic;
    }

    /** For a general form, its own {@link Form#contains(Point3D)} at the point. */
    @Override
    public boolean contains(double x, double y, double z, FormSet on) {
        return basic != null ? basic.contains(x, y, z, on) : form.contains(new Point3D(x, y, z));
    }

    /** For a general form, its own {@link Form#strictlyContains(Point3D)} at the point. */
    @Override
    public boolean strictlyContains(double x, double y, double z, FormSet on) {
        return basic != null ? basic.strictlyContains(x, y, z, on) : form.strictlyContains(new Point3D(x, y, z));
    }

    /** For a general form, its own test on the point itself (a hit point of it included). */
    @Override
    public boolean contains(Point3D p) {
        return basic != null ? TexturedForm.super.contains(p) : form.contains(p);
    }

    /** For a general form, its own test on the point itself (a hit point of it included). */
    @Override
    public boolean strictlyContains(Point3D p) {
        return basic != null ? TexturedForm.super.strictlyContains(p) : form.strictlyContains(p);
    }

    /** Never true for a general form, which no set of basic forms names. */
    @Override
    public boolean boundary(double x, double y, double z, FormSet on, Hit out) {
        if (basic == null || !BasicForm.isOn(basic, on)) {
            return false;
        }
        out.setSurface(basic, textureIn, textureOut, false);
        return true;
    }

    @Override
    public String toString() {
        return "BasicTexturedForm[" + form + "]";
    }
}
