package org.raja.texturedform;

import java.util.Objects;
import org.raja.Ray;
import org.raja.form.FormSet;
import org.raja.form.ShapeDepth;
import org.raja.intersection.Hit;
import org.raja.intersection.IntersectionState;
import org.raja.shape.Bounds;

/**
 * The closure of the outside of a textured form: same boundary, outer normal reversed,
 * inner and outer textures swapped; {@code contains(p) = !form.strictlyContains(p)} and
 * {@code strictlyContains(p) = !form.contains(p)}.
 */
public final class Complement implements TexturedForm {
    private final TexturedForm texturedForm;
    private final int depth;

    /**
     * @param texturedForm the form whose outside this is
     * @throws IllegalArgumentException when the graph would be deeper than {@link ShapeDepth#MAX}
     */
    public Complement(TexturedForm texturedForm) {
        this.texturedForm = Objects.requireNonNull(texturedForm, "texturedForm");
        this.depth = ShapeDepth.above(texturedForm.depth(), "Complement");
    }

    /** @return the form whose outside this is */
    public TexturedForm getTexturedForm() {
        return texturedForm;
    }

    /** @return all of space: the outside of a shape is unbounded */
    @Override
    public Bounds bounds() {
        return Bounds.INFINITE;
    }

    @Override
    public int depth() {
        return depth;
    }

    @Override
    public long leafCount() {
        return texturedForm.leafCount();
    }

    @Override
    public boolean nearestHit(Ray ray, double tMax, IntersectionState state, Hit out) {
        if (!texturedForm.nearestHit(ray, tMax, state, out)) {
            return false;
        }
        out.flip();
        return true;
    }

    @Override
    public void collectCandidates(Ray ray, double tMax, IntersectionState state) {
        texturedForm.collectCandidates(ray, tMax, state);
    }

    @Override
    public boolean contains(double x, double y, double z, FormSet on) {
        return !texturedForm.strictlyContains(x, y, z, on);
    }

    @Override
    public boolean strictlyContains(double x, double y, double z, FormSet on) {
        return !texturedForm.contains(x, y, z, on);
    }

    @Override
    public boolean boundary(double x, double y, double z, FormSet on, Hit out) {
        if (!texturedForm.boundary(x, y, z, on, out)) {
            return false;
        }
        out.flip();
        return true;
    }

    @Override
    public String toString() {
        return "Complement[" + texturedForm + "]";
    }
}
