package org.raja.texturedform;

import java.util.Objects;
import org.raja.Ray;
import org.raja.form.BasicForm;
import org.raja.form.FormSet;
import org.raja.intersection.Hit;
import org.raja.intersection.IntersectionState;
import org.raja.shape.Bounds;
import org.raja.texture.Texture;

/**
 * A basic form with a texture on its inner side (seen by rays reaching the surface from
 * inside) and one on its outer side.
 */
public final class BasicTexturedForm implements TexturedForm {
    private final BasicForm form;
    private final Texture textureIn;
    private final Texture textureOut;

    /**
     * @param form the form
     * @param textureIn the texture seen from inside
     * @param textureOut the texture seen from outside
     */
    public BasicTexturedForm(BasicForm form, Texture textureIn, Texture textureOut) {
        this.form = Objects.requireNonNull(form, "form");
        this.textureIn = Objects.requireNonNull(textureIn, "textureIn");
        this.textureOut = Objects.requireNonNull(textureOut, "textureOut");
    }

    /**
     * @param form the form
     * @param texture the texture of both sides
     */
    public BasicTexturedForm(BasicForm form, Texture texture) {
        this(form, texture, texture);
    }

    /** @return the form */
    public BasicForm getForm() {
        return form;
    }

    /** @return the texture seen from inside */
    public Texture getTextureIn() {
        return textureIn;
    }

    /** @return the texture seen from outside */
    public Texture getTextureOut() {
        return textureOut;
    }

    @Override
    public Bounds bounds() {
        return form.bounds();
    }

    @Override
    public boolean nearestHit(Ray ray, double tMax, IntersectionState state, Hit out) {
        double[] roots = state.roots(form.maxRoots());
        if (form.intersections(ray, tMax, roots) == 0) {
            return false;
        }
        out.setT(roots[0]);
        out.setSurface(form, textureIn, textureOut, false);
        return true;
    }

    @Override
    public void collectCandidates(Ray ray, double tMax, IntersectionState state) {
        double[] roots = state.roots(form.maxRoots());
        int n = form.intersections(ray, tMax, roots);
        for (int i = 0; i < n; i++) {
            state.addCandidate(roots[i], form);
        }
    }

    @Override
    public boolean contains(double x, double y, double z, FormSet on) {
        return form.contains(x, y, z, on);
    }

    @Override
    public boolean strictlyContains(double x, double y, double z, FormSet on) {
        return form.strictlyContains(x, y, z, on);
    }

    @Override
    public boolean boundary(double x, double y, double z, FormSet on, Hit out) {
        if (!BasicForm.isOn(form, on)) {
            return false;
        }
        out.setSurface(form, textureIn, textureOut, false);
        return true;
    }

    @Override
    public String toString() {
        return "BasicTexturedForm[" + form + "]";
    }
}
