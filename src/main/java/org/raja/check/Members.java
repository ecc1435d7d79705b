package org.raja.check;

import java.util.List;
import org.raja.shape.Bounds;
import org.raja.solid.Aggregate;
import org.raja.solid.BasicSolid;
import org.raja.solid.Solid;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.texturedform.Complement;
import org.raja.texturedform.TexturedForm;

/** What the checks share about the members of an aggregate: their names, and where copies may meet. */
final class Members {
    private Members() {
    }

    /** A member's label, or its place in its aggregate. */
    static String name(Aggregate g, List<Solid> members, int i) {
        String l = members.get(i).getLabel();
        if (l != null) {
            return "@" + l;
        }
        return "solid #" + (i + 1) + " of " + (g.getLabel() != null ? "@" + g.getLabel() : "an aggregate");
    }

    /**
     * Whether two copies of a form, in these solids, may coincide where they are boundary: in
     * one solid, where one is the whole shape of its solid ({@link #isLeaf}), or in solids whose
     * finite closed boxes meet. At most {@link SceneCheck#MAX_PAIRS} pairs are compared; beyond,
     * they are taken to coincide.
     */
    static boolean anyTwoMayCoincide(List<Solid> solids) {
        long budget = SceneCheck.MAX_PAIRS;
        for (int i = 0; i < solids.size(); i++) {
            for (int j = i + 1; j < solids.size(); j++) {
                Solid s = solids.get(i);
                Solid t = solids.get(j);
                if (--budget < 0 || s == t || isLeaf(s) || isLeaf(t)) {
                    return true;
                }
                Bounds a = s == null ? Bounds.INFINITE : s.bounds();
                Bounds b = t == null ? Bounds.INFINITE : t.bounds();
                if (a.isFinite() && b.isFinite() && a.getMinX() <= b.getMaxX() && b.getMinX() <= a.getMaxX()
                        && a.getMinY() <= b.getMaxY() && b.getMinY() <= a.getMaxY() && a.getMinZ() <= b.getMaxZ()
                        && b.getMinZ() <= a.getMaxZ()) {
                    return true;
                }
            }
        }
        return false;
    }

    /** Whether a solid's shape is one form (under complements, if any): its boundary is all of it. */
    static boolean isLeaf(Solid s) {
        if (!(s instanceof BasicSolid)) {
            return false;
        }
        TexturedForm f = ((BasicSolid) s).getTexturedForm();
        while (f instanceof Complement) {
            f = ((Complement) f).getTexturedForm();
        }
        return f instanceof BasicTexturedForm;
    }
}
