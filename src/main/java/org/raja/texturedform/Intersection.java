package org.raja.texturedform;

import java.util.Arrays;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import org.raja.form.BasicForm;
import org.raja.form.FormSet;
import org.raja.intersection.Hit;
import org.raja.intersection.IntersectionState;
import org.raja.shape.Bounds;

/**
 * The intersection of textured forms. A point of a member's boundary is on the
 * intersection's boundary when every other member contains it (not regularised, as in
 * the original).
 */
public final class Intersection extends CompositeForm {

    /** Members from which a leaf's boundary is found through a map, not a scan. */
    private static final int MAP_THRESHOLD = 8;
    // For a large intersection: the members that are leaves (a basic textured form, under
    // complements or not) by their basic form, in member order, and the members that are
    // not leaves. Only these can have a point of that form on their boundary.
    private final Map<BasicForm, int[]> leavesByForm;
    private final int[] composites;

    /** @param texturedForms the members; none makes all of space */
    public Intersection(List<? extends TexturedForm> texturedForms) {
        super(texturedForms);
        bounds(); // now, from the members' own: asked later, it would recurse down a deep chain
        keepOwnBox();
        if (size() < MAP_THRESHOLD) {
            leavesByForm = null;
            composites = null;
            return;
        }
        Map<BasicForm, int[]> byForm = new IdentityHashMap<>();
        int[] others = new int[size()];
        int no = 0;
        for (int i = 0; i < size(); i++) {
            TexturedForm f = member(i);
            while (f instanceof Complement) {
                f = ((Complement) f).getTexturedForm();
            }
            if (f instanceof BasicTexturedForm && ((BasicTexturedForm) f).isBasic()) {
                BasicForm b = (BasicForm) ((BasicTexturedForm) f).getForm();
                int[] old = byForm.get(b);
                int[] now = old == null ? new int[1] : Arrays.copyOf(old, old.length + 1);
                now[now.length - 1] = i;
                byForm.put(b, now);
            } else {
                others[no++] = i;
            }
        }
        leavesByForm = byForm;
        composites = Arrays.copyOf(others, no);
    }

    @Override
    protected boolean eachBoxBoundsAll() {
        return true;
    }

    /** The common part of the members' boxes, and of a capped cylinder's or cone's ({@link CappedBounds}). */
    @Override
    protected Bounds computeBounds() {
        Bounds b = Bounds.INFINITE;
        for (int i = 0; i < size(); i++) {
            b = b.intersection(member(i).bounds());
        }
        return b.intersection(CappedBounds.of(getTexturedForms()));
    }

    @Override
    protected boolean membersContain(double x, double y, double z, FormSet on, boolean strict) {
        for (int i = 0; i < size(); i++) {
            if (isFirstOccurrence(i)
                    && !(strict ? member(i).strictlyContains(x, y, z, on) : member(i).contains(x, y, z, on))) {
                return false;
            }
        }
        return true;
    }

    @Override
    public boolean boundary(double x, double y, double z, FormSet on, Hit out) {
        for (int i = 0; i < size(); i++) {
            // a later occurrence of a shared member gives the answer its first one gave
            if (isFirstOccurrence(i) && member(i).boundary(x, y, z, on, out) && othersContain(i, x, y, z, on)) {
                return true;
            }
        }
        return false;
    }

    /**
     * The same answer as {@link #boundary(double, double, double, FormSet, Hit)}, found
     * faster for a large intersection: the members that may supply a point of a single
     * basic form come from the map (the leaves of that form and the members that are not
     * leaves, in member order), and the containment scan of the others starts where the
     * thread's last one found a member not containing its point (for the sorted crossings
     * of a convex set, the same member rejects run after run). The conjunction does not
     * depend on the order in which it is evaluated.
     */
    @Override
    protected boolean boundary(double x, double y, double z, FormSet on, Hit out, IntersectionState state) {
        if (leavesByForm == null || !(on instanceof BasicForm)) {
            return boundary(x, y, z, on, out);
        }
        int[] leaves = leavesByForm.get(on);
        int[] others = composites;
        int nl = leaves == null ? 0 : leaves.length;
        int a = 0;
        int b = 0;
        while (a < nl || b < others.length) {
            int i = b >= others.length || (a < nl && leaves[a] < others[b]) ? leaves[a++] : others[b++];
            if (isFirstOccurrence(i) && member(i).boundary(x, y, z, on, out) && othersContain(i, x, y, z, on, state)) {
                return true;
            }
        }
        return false;
    }

    private boolean othersContain(int i, double x, double y, double z, FormSet on, IntersectionState state) {
        if (isRepeated(i) && !member(i).contains(x, y, z, on)) {
            return false;
        }
        int n = size();
        int start = state.scanHint();
        if (start < 0 || start >= n) {
            start = 0;
        }
        for (int k = 0, j = start; k < n; k++, j = j + 1 == n ? 0 : j + 1) {
            if (j != i && isFirstOccurrence(j) && !member(j).contains(x, y, z, on)) {
                state.scanHint(j);
                return false;
            }
        }
        return true;
    }

    /**
     * Whether every member but the {@code i}-th (a first occurrence) contains the point:
     * each other member object asked once, and the {@code i}-th's own object too when it
     * occurs again in the list.
     */
    private boolean othersContain(int i, double x, double y, double z, FormSet on) {
        if (isRepeated(i) && !member(i).contains(x, y, z, on)) {
            return false;
        }
        for (int j = 0; j < size(); j++) {
            if (j != i && isFirstOccurrence(j) && !member(j).contains(x, y, z, on)) {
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
