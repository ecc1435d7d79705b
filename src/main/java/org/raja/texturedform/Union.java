package org.raja.texturedform;

import java.util.List;
import org.raja.form.FormSet;
import org.raja.intersection.Hit;
import org.raja.intersection.MemberIndex;
import org.raja.shape.Bounds;

/**
 * The union of textured forms. A point of a member's boundary is on the union's boundary
 * unless another member strictly contains it (not regularised, as in the original).
 */
public final class Union extends CompositeForm {

    /** @param texturedForms the members; none makes the empty set */
    public Union(List<? extends TexturedForm> texturedForms) {
        super(texturedForms);
        bounds(); // now, from the members' own: asked later, it would recurse down a deep chain
        if (size() >= INDEX_THRESHOLD) {
            buildIndex();
        }
    }

    @Override
    protected boolean eachBoxBoundsAll() {
        return false;
    }

    @Override
    protected Bounds computeBounds() {
        Bounds b = Bounds.EMPTY;
        for (int i = 0; i < size(); i++) {
            b = b.union(member(i).bounds());
        }
        return b;
    }

    @Override
    protected boolean membersContain(double x, double y, double z, FormSet on, boolean strict) {
        if (index() != null) {
            return indexed(x, y, z, on, null, strict);
        }
        for (int i = 0; i < size(); i++) {
            if (isFirstOccurrence(i)
                    && (strict ? member(i).strictlyContains(x, y, z, on) : member(i).contains(x, y, z, on))) {
                return true;
            }
        }
        return false;
    }

    @Override
    public boolean boundary(double x, double y, double z, FormSet on, Hit out) {
        if (index() != null) {
            return indexed(x, y, z, on, out, false);
        }
        for (int i = 0; i < size(); i++) {
            // a later occurrence of a shared member gives the answer its first one gave
            if (isFirstOccurrence(i) && member(i).boundary(x, y, z, on, out)
                    && noOtherStrictlyContains(i, x, y, z, on)) {
                return true;
            }
        }
        return false;
    }

    /**
     * Whether no member but the {@code i}-th (a first occurrence) strictly contains the
     * point: each other member object asked once, and the {@code i}-th's own object too
     * when it occurs again in the list.
     */
    private boolean noOtherStrictlyContains(int i, double x, double y, double z, FormSet on) {
        if (isRepeated(i) && member(i).strictlyContains(x, y, z, on)) {
            return false;
        }
        for (int j = 0; j < size(); j++) {
            if (j != i && isFirstOccurrence(j) && member(j).strictlyContains(x, y, z, on)) {
                return false;
            }
        }
        return true;
    }

    /**
     * The three queries through the hierarchy: only the members whose bounds hold the point
     * can contain it or supply its boundary. With {@code out}, the boundary test; else
     * (strict) containment. The point query of the index needs no scratch state.
     */
    private boolean indexed(double x, double y, double z, FormSet on, Hit out, boolean strict) {
        MemberIndex index = index();
        for (int p = index.firstAt(x, y, z, true); p >= 0; p = index.nextAt(p, x, y, z, true)) {
            int i = index.memberAt(p);
            if (!isFirstOccurrence(i)) {
                continue; // a shared member answers as its first occurrence
            }
            if (out == null) {
                if (strict ? member(i).strictlyContains(x, y, z, on) : member(i).contains(x, y, z, on)) {
                    return true;
                }
            } else if (member(i).boundary(x, y, z, on, out) && !coveredByAnother(index, i, x, y, z, on)) {
                return true;
            }
        }
        return false;
    }

    /** Whether a member other than {@code i} among those at the point strictly contains it. */
    private boolean coveredByAnother(MemberIndex index, int i, double x, double y, double z, FormSet on) {
        if (isRepeated(i) && member(i).strictlyContains(x, y, z, on)) {
            return true;
        }
        for (int q = index.firstAt(x, y, z, true); q >= 0; q = index.nextAt(q, x, y, z, true)) {
            int j = index.memberAt(q);
            if (j != i && isFirstOccurrence(j) && member(j).strictlyContains(x, y, z, on)) {
                return true;
            }
        }
        return false;
    }

    @Override
    public String toString() {
        return "Union" + getTexturedForms();
    }
}
