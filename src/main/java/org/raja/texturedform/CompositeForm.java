package org.raja.texturedform;

import java.util.List;
import org.raja.Point3D;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.form.FormSet;
import org.raja.form.ShapeDepth;
import org.raja.intersection.CoincidentForms;
import org.raja.intersection.Hit;
import org.raja.intersection.IntersectionState;
import org.raja.intersection.MemberIndex;
import org.raja.shape.Bounds;

/**
 * A textured form made of a list of members: the base of {@link Union} and
 * {@link Intersection}. It finds the nearest boundary point by sorting the crossings of
 * all leaves and testing each against the set operation (see the package documentation).
 */
public abstract class CompositeForm implements TexturedForm {
    private final TexturedForm[] members;
    /** Members at which a union starts using a hierarchy instead of a scan. */
    static final int INDEX_THRESHOLD = 8;
    private MemberIndex index;
    private final long leaves;
    private final int depth;
    private Bounds bounds;

    /**
     * @param members the members, possibly none
     * @throws IllegalArgumentException when the list is null or holds null, when a member
     *         is built on a form that is not a basic form (see {@link BasicTexturedForm}), or
     *         when the graph would be deeper than {@link ShapeDepth#MAX}
     */
    protected CompositeForm(List<? extends TexturedForm> members) {
        if (members == null) {
            throw new IllegalArgumentException(getClass().getSimpleName() + " needs a list of members");
        }
        this.members = members.toArray(new TexturedForm[0]);
        long l = 0;
        int deepest = 0;
        for (TexturedForm m : this.members) {
            if (m == null) {
                throw new IllegalArgumentException(getClass().getSimpleName() + " members must not be null");
            }
            TexturedForm leaf = generalLeaf(m);
            if (leaf != null) {
                throw new IllegalArgumentException(getClass().getSimpleName() + " cannot hold " + leaf
                        + ": its form is not a basic form, and constructive geometry needs every crossing"
                        + " of a leaf along the ray");
            }
            long k = m.leafCount();
            l = l > Long.MAX_VALUE - k ? Long.MAX_VALUE : l + k;
            deepest = Math.max(deepest, m.depth());
        }
        this.leaves = l;
        this.depth = ShapeDepth.above(deepest, getClass().getSimpleName());
    }

    /**
     * @param f a textured form
     * @return a leaf of {@code f} built on a form that is not a basic form, or null (members
     *         of a composite have none, since the composite refused them)
     */
    private static TexturedForm generalLeaf(TexturedForm f) {
        while (f instanceof Complement) {
            f = ((Complement) f).getTexturedForm();
        }
        return f instanceof BasicTexturedForm && !((BasicTexturedForm) f).isBasic() ? f : null;
    }

    /**
     * Builds the hierarchy of the members (for subclasses with many members, after
     * construction).
     */
    protected final void buildIndex() {
        Bounds[] b = new Bounds[members.length];
        for (int i = 0; i < b.length; i++) {
            b[i] = members[i].bounds();
        }
        index = new MemberIndex(b);
    }

    /** @return the hierarchy of the members, or null when they are scanned */
    protected final MemberIndex index() {
        return index;
    }

    @Override
    public final long leafCount() {
        return leaves;
    }

    @Override
    public final int depth() {
        return depth;
    }

    /** @return the members' bounds combined by the set operation, computed once */
    @Override
    public final Bounds bounds() {
        Bounds b = bounds;
        if (b == null) {
            b = computeBounds();
            bounds = b;
        }
        return b;
    }

    /** @return the bounds of the set operation of the members' bounds */
    protected abstract Bounds computeBounds();

    /** @return the members, in order */
    public final List<TexturedForm> getTexturedForms() {
        return List.of(members);
    }

    /** @return the number of members */
    protected final int size() {
        return members.length;
    }

    /**
     * @param i an index
     * @return the member there
     */
    protected final TexturedForm member(int i) {
        return members[i];
    }

    @Override
    public final boolean nearestHit(Ray ray, double tMax, IntersectionState state, Hit out) {
        int mark = state.candidateMark();
        collectCandidates(ray, tMax, state);
        state.sortCandidates(mark);
        int top = state.candidateTop();
        Point3D o = ray.getOrigin();
        Vector3D d = ray.getDirection();
        try {
            for (int i = mark; i < top;) {
                double t = state.candidateT(i);
                double x = o.getX() + t * d.getX();
                double y = o.getY() + t * d.getY();
                double z = o.getZ() + t * d.getZ();
                int j = i + 1;
                while (j < top && state.candidateT(j) == t) {
                    j++;
                }
                FormSet on = state.candidateForm(i);
                if (j > i + 1) {
                    // Several leaves cross the ray at this very point: it lies on all of them.
                    CoincidentForms group = state.coincidentForms();
                    group.clear();
                    for (int k = i; k < j; k++) {
                        group.add(state.candidateForm(k));
                    }
                    on = group;
                }
                if (boundary(x, y, z, on, out)) {
                    out.setT(t);
                    return true;
                }
                i = j;
            }
            return false;
        } finally {
            state.releaseCandidates(mark);
        }
    }

    @Override
    public final void collectCandidates(Ray ray, double tMax, IntersectionState state) {
        if (index == null) {
            for (TexturedForm m : members) {
                m.collectCandidates(ray, tMax, state);
            }
            return;
        }
        Point3D o = ray.getOrigin();
        Vector3D d = ray.getDirection();
        double ix = 1 / d.getX();
        double iy = 1 / d.getY();
        double iz = 1 / d.getZ();
        try (MemberIndex.Traversal t = index.open(state, o.getX(), o.getY(), o.getZ(), ix, iy, iz)) {
            for (int m; (m = t.next(tMax)) >= 0;) {
                members[m].collectCandidates(ray, tMax, state);
            }
        }
    }
}
