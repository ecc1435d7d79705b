package org.raja.texturedform;

import java.util.List;
import org.raja.form.FormSet;
import org.raja.intersection.Hit;
import org.raja.intersection.IntersectionState;
import org.raja.shape.Bounds;

/**
 * The union of textured forms. A point of a member's boundary is on the union's boundary
 * unless another member strictly contains it (not regularised, as in the original).
 */
public final class Union extends CompositeForm {

    /** @param texturedForms the members, at least one */
    public Union(List<? extends TexturedForm> texturedForms) {
        super(texturedForms);
        if (size() >= INDEX_THRESHOLD) {
            buildIndex();
        }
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
    public boolean contains(double x, double y, double z, FormSet on) {
        if (index() != null) {
            return indexed(x, y, z, on, null, false);
        }
        for (int i = 0; i < size(); i++) {
            if (member(i).contains(x, y, z, on)) {
                return true;
            }
        }
        return false;
    }

    @Override
    public boolean strictlyContains(double x, double y, double z, FormSet on) {
        if (index() != null) {
            return indexed(x, y, z, on, null, true);
        }
        for (int i = 0; i < size(); i++) {
            if (member(i).strictlyContains(x, y, z, on)) {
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
            if (member(i).boundary(x, y, z, on, out) && noOtherStrictlyContains(i, x, y, z, on)) {
                return true;
            }
        }
        return false;
    }

    private boolean noOtherStrictlyContains(int i, double x, double y, double z, FormSet on) {
        for (int j = 0; j < size(); j++) {
            if (j != i && member(j).strictlyContains(x, y, z, on)) {
                return false;
            }
        }
        return true;
    }

    /**
     * The three queries through the hierarchy: only the members whose bounds hold the point
     * can contain it or supply its boundary. With {@code out}, the boundary test; else
     * (strict) containment.
     */
    private boolean indexed(double x, double y, double z, FormSet on, Hit out, boolean strict) {
        IntersectionState state = SCRATCH.get();
        int base = state.pushInts(0);
        try {
            int n = index().at(state, x, y, z, false);
            int[] s = state.ints();
            for (int k = 0; k < n; k++) {
                int i = s[base + k];
                if (out == null) {
                    if (strict ? member(i).strictlyContains(x, y, z, on) : member(i).contains(x, y, z, on)) {
                        return true;
                    }
                } else if (member(i).boundary(x, y, z, on, out)) {
                    boolean covered = false;
                    for (int q = 0; q < n && !covered; q++) {
                        int j = s[base + q];
                        covered = j != i && member(j).strictlyContains(x, y, z, on);
                    }
                    if (!covered) {
                        return true;
                    }
                }
            }
            return false;
        } finally {
            state.releaseInts(base);
        }
    }

    /** Scratch space of containment queries, which do not receive the caller's. */
    private static final ThreadLocal<IntersectionState> SCRATCH = ThreadLocal.withInitial(IntersectionState::new);

    @Override
    public String toString() {
        return "Union" + getTexturedForms();
    }
}
