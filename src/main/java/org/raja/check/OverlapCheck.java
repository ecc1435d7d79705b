package org.raja.check;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import org.raja.Point3D;
import org.raja.Vector3D;
import org.raja.form.Form;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.shape.Bounds;
import org.raja.solid.Aggregate;
import org.raja.solid.BasicSolid;
import org.raja.solid.DirectedGraph;
import org.raja.solid.Solid;
import org.raja.solid.Transparency;
import org.raja.texturedform.BasicTexturedForm;

/**
 * Overlaps without a priority: two members of an aggregate whose interiors meet, one of them
 * letting light through, with no priority between them; a ray meeting the overlap stops the
 * render. Pairs are found by their boxes, then compared exactly (a ball or a half-space) or on a
 * grid; every overlap reported is certain, one thinner than the grid may be missed.
 */
final class OverlapCheck {
    private final List<Overlap> overlaps = new ArrayList<>();
    private boolean moreOverlaps;
    private boolean searchIncomplete;
    private final Map<Solid, Boolean> transmitting = new IdentityHashMap<>();

    /** The overlaps found, at most {@link SceneCheck#MAX_OVERLAPS} per aggregate. */
    List<Overlap> overlaps() {
        return overlaps;
    }

    /** Whether an aggregate has more overlaps than those listed. */
    boolean hasMore() {
        return moreOverlaps;
    }

    /** Whether the search stopped early in an aggregate. */
    boolean isIncomplete() {
        return searchIncomplete;
    }

    /** An overlap found: the places of the two members in their aggregate, and a point of it or null. */
    private record Found(int first, int second, Point3D at) {
    }

    /** The kinds of {@link Region}. */
    private enum Kind { NONE, BALL, HALF_SPACE, BOX, ALL }

    /**
     * A region holding a solid: a ball (centre, radius), a half-space {@code n·x <= d} (n, d),
     * a box (min, max), nothing or all of space.
     */
    private record Region(Kind kind, double[] p) {
        boolean exact() {
            return kind == Kind.BALL || kind == Kind.HALF_SPACE;
        }

        /** The box of the region: its x extent orders the sweep. */
        double minX() {
            return kind == Kind.BALL ? p[0] - p[3] : kind == Kind.BOX ? p[0] : Double.NEGATIVE_INFINITY;
        }

        double maxX() {
            return kind == Kind.BALL ? p[0] + p[3] : kind == Kind.BOX ? p[3] : Double.POSITIVE_INFINITY;
        }

        boolean bounded() {
            return kind == Kind.BALL || kind == Kind.BOX;
        }

        /** The region's box as {min x, y, z, max x, y, z}, infinite where it is unbounded. */
        double[] box() {
            if (kind == Kind.BALL) {
                return new double[] {p[0] - p[3], p[1] - p[3], p[2] - p[3], p[0] + p[3], p[1] + p[3], p[2] + p[3]};
            }
            if (kind == Kind.BOX) {
                return p.clone();
            }
            double inf = Double.POSITIVE_INFINITY;
            return new double[] {-inf, -inf, -inf, inf, inf, inf};
        }
    }

    private static Region region(Solid s) {
        if (s instanceof BasicSolid && ((BasicSolid) s).getTexturedForm() instanceof BasicTexturedForm) {
            Form f = ((BasicTexturedForm) ((BasicSolid) s).getTexturedForm()).getForm();
            if (f instanceof Sphere sp) {
                Point3D c = sp.getCenter();
                return new Region(Kind.BALL, new double[] {c.getX(), c.getY(), c.getZ(), sp.getRadius()});
            }
            if (f instanceof Plane pl) {
                Vector3D n = pl.getNormal();
                Point3D o = pl.getOrigin();
                return new Region(Kind.HALF_SPACE, new double[] {n.getX(), n.getY(), n.getZ(),
                    n.getX() * o.getX() + n.getY() * o.getY() + n.getZ() * o.getZ()});
            }
        }
        Bounds b = s.bounds();
        if (b.isEmpty()) {
            return new Region(Kind.NONE, new double[0]);
        }
        if (!b.isFinite()) {
            return new Region(Kind.ALL, new double[0]);
        }
        return new Region(Kind.BOX, new double[] {b.getMinX(), b.getMinY(), b.getMinZ(), b.getMaxX(), b.getMaxY(),
            b.getMaxZ()});
    }

    /** Whether the interiors of two regions may meet (touching does not count). */
    private static boolean meet(Region a, Region b) {
        if (a.kind().ordinal() > b.kind().ordinal()) {
            return meet(b, a);
        }
        double[] p = a.p();
        double[] q = b.p();
        switch (a.kind()) {
            case NONE:
                return false;
            case BALL:
                switch (b.kind()) {
                    case BALL: {
                        double dx = p[0] - q[0];
                        double dy = p[1] - q[1];
                        double dz = p[2] - q[2];
                        double r = p[3] + q[3];
                        return dx * dx + dy * dy + dz * dz < r * r;
                    }
                    case HALF_SPACE:
                        return q[0] * p[0] + q[1] * p[1] + q[2] * p[2] - p[3] < q[3];
                    case BOX: {
                        double d = 0;
                        for (int k = 0; k < 3; k++) {
                            double v = p[k] < q[k] ? q[k] - p[k] : p[k] > q[3 + k] ? p[k] - q[3 + k] : 0;
                            d += v * v;
                        }
                        return d < p[3] * p[3];
                    }
                    default:
                        return true;
                }
            case HALF_SPACE:
                switch (b.kind()) {
                    case HALF_SPACE:
                        // Only opposite half-spaces that do not reach each other are disjoint.
                        return !(p[0] == -q[0] && p[1] == -q[1] && p[2] == -q[2]) || -q[3] < p[3];
                    case BOX: {
                        // The corner of the box lowest along the normal.
                        double low = 0;
                        for (int k = 0; k < 3; k++) {
                            low += p[k] * (p[k] >= 0 ? q[k] : q[3 + k]);
                        }
                        return low < p[3];
                    }
                    default:
                        return true;
                }
            case BOX:
                if (b.kind() == Kind.BOX) {
                    return p[0] < q[3] && q[0] < p[3] && p[1] < q[4] && q[1] < p[4] && p[2] < q[5] && q[2] < p[5];
                }
                return true;
            default:
                return true;
        }
    }

    /**
     * The pairs of members without a priority whose interiors overlap, one of them letting light
     * through: bounded members are swept in the order of their lower x (a pair is compared only
     * when their x extents overlap), the unbounded ones compared with every other. Stops at
     * {@link SceneCheck#MAX_OVERLAPS} overlaps, {@link SceneCheck#MAX_PAIRS} pairs compared or
     * {@link SceneCheck#MAX_SEARCHED_PAIRS} pairs searched.
     */
    void add(Aggregate g) {
        List<Solid> members = g.getSolids();
        DirectedGraph<Solid> p = g.getPriorities();
        int n = members.size();
        Region[] r = new Region[n];
        boolean[] transmits = new boolean[n];
        List<Integer> bounded = new ArrayList<>();
        List<Integer> unbounded = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            r[i] = region(members.get(i));
            transmits[i] = mayTransmit(members.get(i), transmitting);
            if (r[i].bounded()) {
                bounded.add(i);
            } else if (r[i].kind() != Kind.NONE) {
                unbounded.add(i);
            }
        }
        boolean any = false;
        for (boolean t : transmits) {
            any |= t;
        }
        if (!any) {
            return; // no ray enters any member: no overlap is ever met
        }
        bounded.sort(Comparator.comparingDouble(i -> r[i].minX()));
        long[] budget = {SceneCheck.MAX_PAIRS, SceneCheck.MAX_SEARCHED_PAIRS};
        List<Found> found = new ArrayList<>();
        search:
        {
            // Each unbounded member against every bounded one and every later unbounded one.
            for (int i : unbounded) {
                for (int k = 0; k < n; k++) {
                    if (k != i && r[k].kind() != Kind.NONE && (r[k].bounded() || k > i)
                            && !compare(members, p, r, transmits, i, k, found, budget)) {
                        break search;
                    }
                }
            }
            for (int a = 0; a < bounded.size(); a++) {
                int i = bounded.get(a);
                for (int b = a + 1; b < bounded.size() && r[bounded.get(b)].minX() < r[i].maxX(); b++) {
                    if (!compare(members, p, r, transmits, i, bounded.get(b), found, budget)) {
                        break search;
                    }
                }
            }
        }
        found.sort(Comparator.comparingInt(Found::first).thenComparingInt(Found::second));
        for (Found x : found) {
            overlaps.add(new Overlap(Members.name(g, members, x.first()), Members.name(g, members, x.second()),
                    x.at()));
        }
    }

    /** Compares one pair; false when the listing or a budget is exhausted. */
    private boolean compare(List<Solid> members, DirectedGraph<Solid> p, Region[] r, boolean[] transmits, int i,
            int j, List<Found> found, long[] budget) {
        if (--budget[0] < 0) {
            searchIncomplete = true;
            return false;
        }
        Solid a = members.get(i);
        Solid b = members.get(j);
        if (!(transmits[i] || transmits[j]) || p.hasEdge(a, b) || p.hasEdge(b, a)) {
            return true;
        }
        if (!meet(r[i], r[j])) {
            return true;
        }
        Point3D at = null;
        if (!(r[i].exact() && r[j].exact())) {
            if (--budget[1] < 0) {
                searchIncomplete = true;
                return false;
            }
            at = commonPoint(a, b, r[i].box(), r[j].box());
            if (at == null) {
                return true;
            }
        }
        if (found.size() == SceneCheck.MAX_OVERLAPS) {
            moreOverlaps = true;
            return false;
        }
        found.add(new Found(Math.min(i, j), Math.max(i, j), at));
        return true;
    }

    /**
     * A point strictly inside both solids, on a grid of {@link SceneCheck#GRID}<sup>3</sup> cell centres of
     * the intersection of their boxes; null when none is, or the intersection is unbounded.
     */
    private static Point3D commonPoint(Solid a, Solid b, double[] p, double[] q) {
        double[] lo = new double[3];
        double[] step = new double[3];
        for (int k = 0; k < 3; k++) {
            lo[k] = Math.max(p[k], q[k]);
            double hi = Math.min(p[3 + k], q[3 + k]);
            if (!(lo[k] < hi) || !Double.isFinite(hi - lo[k])) {
                return null;
            }
            step[k] = (hi - lo[k]) / SceneCheck.GRID;
        }
        for (int i = 0; i < SceneCheck.GRID; i++) {
            double x = lo[0] + (i + 0.5) * step[0];
            for (int j = 0; j < SceneCheck.GRID; j++) {
                double y = lo[1] + (j + 0.5) * step[1];
                for (int k = 0; k < SceneCheck.GRID; k++) {
                    double z = lo[2] + (k + 0.5) * step[2];
                    if (a.strictlyContains(x, y, z, null) && b.strictlyContains(x, y, z, null)) {
                        return new Point3D(x, y, z);
                    }
                }
            }
        }
        return null;
    }

    /** Whether light may enter a solid: any of its shapes may transmit light. */
    private static boolean mayTransmit(Solid s, Map<Solid, Boolean> known) {
        Boolean k = known.get(s);
        if (k != null) {
            return k;
        }
        boolean t;
        if (s instanceof BasicSolid) {
            t = Transparency.mayTransmit(((BasicSolid) s).getTexturedForm());
        } else if (s instanceof Aggregate) {
            t = false;
            for (Solid m : ((Aggregate) s).getSolids()) {
                t = t || mayTransmit(m, known);
            }
        } else {
            t = true;
        }
        known.put(s, t);
        return t;
    }
}
