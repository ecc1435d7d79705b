package org.raja.texturedform;

import java.util.List;
import org.raja.form.FormSet;
import org.raja.intersection.Hit;
import org.raja.shape.Bounds;

/**
 * The intersection of textured forms. A point of a member's boundary is on the
 * intersection's boundary when every other member contains it (not regularised, as in
 * the original).
 */
public final class Intersection extends CompositeForm {

    /** @param texturedForms the members; none makes all of space */
    public Intersection(List<? extends TexturedForm> texturedForms) {
        super(texturedForms);
        bounds(); // now, from the members' own: asked later, it would recurse down a deep chain
    }

    @Override
    protected Bounds computeBounds() {
        Bounds b = Bounds.INFINITE;
        for (int i = 0; i < size(); i++) {
            b = b.intersection(member(i).bounds());
        }
        return b;
    }

    @Override
    public boolean contains(double x, double y, double z, FormSet on) {
        for (int i = 0; i < size(); i++) {
            if (!member(i).contains(x, y, z, on)) {
                return false;
            }
        }
        return true;
    }

    @Override
    public boolean strictlyContains(double x, double y, double z, FormSet on) {
        for (int i = 0; i < size(); i++) {
            if (!member(i).strictlyContains(x, y, z, on)) {
                return false;
            }
        }
        return true;
    }

    @Override
    public boolean boundary(double x, double y, double z, FormSet on, Hit out) {
        for (int i = 0; i < size(); i++) {
            if (member(i).boundary(x, y, z, on, out) && othersContain(i, x, y, z, on)) {
                return true;
            }
        }
        return false;
    }

    private boolean othersContain(int i, double x, double y, double z, FormSet on) {
        for (int j = 0; j < size(); j++) {
            if (j != i && !member(j).contains(x, y, z, on)) {
                return false;
            }
        }
        return true;
    }

    @Override
    public String toString() {
        return "Intersection" + getTexturedForms();
    }
}
