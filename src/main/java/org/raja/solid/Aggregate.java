package org.raja.solid;

import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import org.raja.Point3D;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.form.BasicForm;
import org.raja.form.FormSet;
import org.raja.intersection.Hit;
import org.raja.intersection.IntersectionState;
import org.raja.intersection.MemberIndex;
import org.raja.shape.Bounds;

/**
 * A list of solids with a {@link DirectedGraph} of priorities between them, resolved as
 * the package documentation states. Immutable and thread-safe.
 */
public final class Aggregate implements Solid {
    private final Solid[] solids;
    private final DirectedGraph<Solid> priorities;
    // The edges a >> b as keys a * n + b: priorities are few, members may be millions.
    private final java.util.Set<Long> over;
    private final String label;
    private final MemberIndex index;
    private final long leaves;

    /**
     * @param solids the members, each at most once
     * @param priorities edges between members
     * @param label the label of the scene file, or null
     * @throws IllegalArgumentException when a member appears twice or an edge names a solid
     *         that is not a member
     */
    public Aggregate(List<? extends Solid> solids, DirectedGraph<Solid> priorities, String label) {
        this.solids = solids.toArray(new Solid[0]);
        this.priorities = priorities;
        this.label = label;
        int n = this.solids.length;
        Map<Solid, Integer> position = new IdentityHashMap<>();
        for (int i = 0; i < n; i++) {
            if (this.solids[i] == null) {
                throw new IllegalArgumentException("aggregate member " + (i + 1) + " is null");
            }
            if (position.put(this.solids[i], i) != null) {
                throw new IllegalArgumentException(describe(i) + " appears twice in the aggregate");
            }
        }
        this.over = new java.util.HashSet<>();
        for (DirectedGraph.Edge<Solid> e : priorities.getEdges()) {
            Integer a = position.get(e.getMajor());
            Integer b = position.get(e.getMinor());
            if (a == null || b == null) {
                Solid stranger = a == null ? e.getMajor() : e.getMinor();
                throw new IllegalArgumentException("priority names " + stranger + ", which is not a member of the aggregate");
            }
            over.add((long) a * n + b);
        }
        Bounds[] bounds = new Bounds[n];
        long l = 0;
        for (int i = 0; i < n; i++) {
            bounds[i] = this.solids[i].bounds();
            long k = this.solids[i].leafCount();
            l = l > Long.MAX_VALUE - k ? Long.MAX_VALUE : l + k;
        }
        this.leaves = l;
        this.index = new MemberIndex(bounds);
    }

    /**
     * @param solids the members
     * @param priorities edges between members
     */
    public Aggregate(List<? extends Solid> solids, DirectedGraph<Solid> priorities) {
        this(solids, priorities, null);
    }

    /** @return the members, in order */
    public List<Solid> getSolids() {
        return List.of(solids);
    }

    /** @return the priority graph */
    public DirectedGraph<Solid> getPriorities() {
        return priorities;
    }

    @Override
    public String getLabel() {
        return label;
    }

    private boolean over(int a, int b) {
        return !over.isEmpty() && over.contains((long) a * solids.length + b);
    }

    /**
     * @param i a member index
     * @return how error messages name that member
     */
    private String describe(int i) {
        String l = solids[i].getLabel();
        return l != null ? "@" + l : "solid #" + (i + 1) + " (" + solids[i].getClass().getSimpleName() + ")";
    }

    @Override
    public long leafCount() {
        return leaves;
    }

    @Override
    public Bounds bounds() {
        return index.bounds();
    }

    private int openMembers(IntersectionState state) {
        return index.open(state);
    }

    private int nextMember(IntersectionState state, int c, double ox, double oy, double oz, double ix, double iy,
            double iz, double limit) {
        return index.next(state, c, ox, oy, oz, ix, iy, iz, limit);
    }

    /**
     * Between two members hit at exactly the same distance (a surface they share), the one
     * with priority wins, else the first in the list.
     */
    private boolean tieWins(int m, int best) {
        return over(m, best) || (!over(best, m) && m < best);
    }

    /** The nearest member hit (ties: see {@link #tieWins}), into {@code best}. */
    private boolean closest(Ray ray, double tMax, IntersectionState state, Hit tmp, Hit best) {
        Point3D o = ray.getOrigin();
        Vector3D d = ray.getDirection();
        double ox = o.getX();
        double oy = o.getY();
        double oz = o.getZ();
        double ix = 1 / d.getX();
        double iy = 1 / d.getY();
        double iz = 1 / d.getZ();
        best.setMember(-1);
        double limit = tMax;
        int c = openMembers(state);
        try {
            for (int m; (m = nextMember(state, c, ox, oy, oz, ix, iy, iz, limit)) >= 0;) {
                if (solids[m].nearestHit(ray, limit, state, tmp)) {
                    if (best.getMember() < 0 || tmp.getT() < best.getT()
                            || (tmp.getT() == best.getT() && tieWins(m, best.getMember()))) {
                        tmp.setMember(m);
                        best.copyFrom(tmp);
                    }
                    // Keep members that tie with the best in play: the limit is exclusive.
                    limit = Math.nextUp(best.getT());
                }
            }
        } finally {
            state.releaseInts(c);
        }
        return best.getMember() >= 0;
    }

    @Override
    public boolean nearestHit(Ray ray, double tMax, IntersectionState state, Hit out) {
        int hb = state.pushHits(2);
        try {
            Hit tmp = state.hit(hb);
            Hit first = state.hit(hb + 1);
            if (!closest(ray, tMax, state, tmp, first)) {
                return false;
            }
            Point3D o = ray.getOrigin();
            Vector3D d = ray.getDirection();
            double t = first.getT();
            double x = o.getX() + t * d.getX();
            double y = o.getY() + t * d.getY();
            double z = o.getZ() + t * d.getZ();
            int hm = first.getMember();
            boolean leaving = first.normalDot(x, y, z, d.getX(), d.getY(), d.getZ()) > 0;
            int ib = state.pushInts(0);
            try {
                int s = strictlyContaining(state, x, y, z, first.getForm(), hm);
                if (leaving) {
                    int slot = state.pushInts(1);
                    state.ints()[slot] = hm;
                    s++;
                }
                if (s == 0) {
                    out.copyFrom(first);
                    return true;
                }
                int main = main(state.ints(), ib, s, x, y, z);
                state.releaseInts(ib);
                return walk(ray, tMax, state, first, main, out);
            } finally {
                state.releaseInts(ib);
            }
        } finally {
            state.releaseHits(hb);
        }
    }

    /**
     * The walk of the original's rule inside the main solid {@code main}: the hits before
     * the main solid's own, in order, then that one.
     */
    private boolean walk(Ray ray, double tMax, IntersectionState state, Hit first, int main, Hit out) {
        if (first.getMember() == main) {
            // The main solid's own hit is the nearest of all: the walk ends there at once.
            return answerOnMain(ray, state, first, main, out);
        }
        int wb = state.pushHits(1);
        Hit mainHit = state.hit(wb);
        boolean mainFound;
        {
            mainFound = solids[main].nearestHit(ray, tMax, state, mainHit);
            mainHit.setMember(main);
        }
        double limit = mainFound ? mainHit.getT() : tMax;
        int lb = state.pushHits(0);
        Point3D ro = ray.getOrigin();
        Vector3D rd = ray.getDirection();
        int c = openMembers(state);
        try {
            for (int m; (m = nextMember(state, c, ro.getX(), ro.getY(), ro.getZ(), 1 / rd.getX(), 1 / rd.getY(),
                    1 / rd.getZ(), limit)) >= 0;) {
                if (m == main) {
                    continue;
                }
                int slot = state.pushHits(1);
                Hit h = state.hit(slot);
                if (solids[m].nearestHit(ray, limit, state, h)) {
                    h.setMember(m);
                } else {
                    state.releaseHits(slot);
                }
            }
        } finally {
            state.releaseInts(c);
        }
        int count = state.hitTop() - lb;
        if (mainFound) {
            int slot = state.pushHits(1);
            state.hit(slot).copyFrom(mainHit);
            count++;
        }
        for (int i = lb + 1; i < lb + count; i++) {
            for (int j = i; j > lb && before(state.hit(j), state.hit(j - 1)); j--) {
                state.swapHits(j - 1, j);
            }
        }
        try {
            Point3D o = ray.getOrigin();
            Vector3D d = ray.getDirection();
            for (int k = 0; k < count; k++) {
                Hit h = state.hit(lb + k);
                int m = h.getMember();
                double hx = o.getX() + h.getT() * d.getX();
                double hy = o.getY() + h.getT() * d.getY();
                double hz = o.getZ() + h.getT() * d.getZ();
                if (m == main) {
                    return answerOnMain(ray, state, h, main, out);
                } else if (over(m, main)) {
                    out.copyFrom(h);
                    out.setOuter(solids[main]);
                    return true;
                } else if (!over(main, m)) {
                    throw new UnknownPriorityException("no priority between " + describe(main) + " and "
                            + describe(m) + ", which overlap at " + new Point3D(hx, hy, hz));
                }
            }
            return false;
        } finally {
            state.releaseHits(wb);
        }
    }

    /**
     * A hit on the main solid is the answer; leaving it, the outer volume is the main member
     * still strictly containing the point (undefined if none).
     */
    private boolean answerOnMain(Ray ray, IntersectionState state, Hit h, int main, Hit out) {
        out.copyFrom(h);
        Point3D o = ray.getOrigin();
        Vector3D d = ray.getDirection();
        double hx = o.getX() + h.getT() * d.getX();
        double hy = o.getY() + h.getT() * d.getY();
        double hz = o.getZ() + h.getT() * d.getZ();
        if (h.normalDot(hx, hy, hz, d.getX(), d.getY(), d.getZ()) > 0) {
            int ib = state.pushInts(0);
            try {
                int k = strictlyContaining(state, hx, hy, hz, h.getForm(), main);
                out.setOuter(k == 0 ? null : solids[main(state.ints(), ib, k, hx, hy, hz)]);
            } finally {
                state.releaseInts(ib);
            }
        }
        return true;
    }

    private static boolean before(Hit a, Hit b) {
        return a.getT() < b.getT() || (a.getT() == b.getT() && a.getMember() < b.getMember());
    }

    /**
     * Pushes on the integer stack the members other than {@code except} that strictly
     * contain the point.
     *
     * @return how many were pushed
     */
    private int strictlyContaining(IntersectionState state, double x, double y, double z, FormSet on, int except) {
        int base = state.pushInts(0);
        int n = index.at(state, x, y, z, except >= 0 && index.isIsolated(except));
        // Filter in place: keep the members that really contain the point.
        int[] s = state.ints();
        int kept = 0;
        for (int i = 0; i < n; i++) {
            int m = s[base + i];
            if (m != except && solids[m].strictlyContains(x, y, z, on)) {
                s[base + kept++] = m;
            }
        }
        state.releaseInts(base + kept);
        return kept;
    }

    /**
     * Shadows: true as soon as a member's hit lies before {@code tMax} at a point that no
     * member strictly contains, where the ray enters that member. Such a point is outside
     * every solid, so the resolved hit lies at or before it. Otherwise the full resolution
     * decides.
     */
    @Override
    public boolean anyHit(Ray ray, double tMax, IntersectionState state, Hit scratch) {
        int hb = state.pushHits(1);
        boolean undecided = false;
        Hit h = state.hit(hb);
        Point3D o = ray.getOrigin();
        Vector3D d = ray.getDirection();
        double ix = 1 / d.getX();
        double iy = 1 / d.getY();
        double iz = 1 / d.getZ();
        int c = openMembers(state);
        try {
            for (int m; (m = nextMember(state, c, o.getX(), o.getY(), o.getZ(), ix, iy, iz, tMax)) >= 0;) {
                if (!solids[m].nearestHit(ray, tMax, state, h)) {
                    continue;
                }
                double x = o.getX() + h.getT() * d.getX();
                double y = o.getY() + h.getT() * d.getY();
                double z = o.getZ() + h.getT() * d.getZ();
                if (h.normalDot(x, y, z, d.getX(), d.getY(), d.getZ()) <= 0) {
                    int ib = state.pushInts(0);
                    int k = strictlyContaining(state, x, y, z, h.getForm(), m);
                    state.releaseInts(ib);
                    if (k == 0) {
                        return true;
                    }
                }
                undecided = true;
            }
        } finally {
            state.releaseInts(c);
            state.releaseHits(hb);
        }
        return undecided && nearestHit(ray, tMax, state, scratch);
    }

    /** The member of {@code in[ib .. ib+s)} with priority over all the others. */
    private int main(int[] in, int ib, int s, double x, double y, double z) {
        if (s == 1) {
            return in[ib];
        }
        for (int a = 0; a < s; a++) {
            int ca = in[ib + a];
            boolean all = true;
            for (int b = 0; b < s && all; b++) {
                all = b == a || over(ca, in[ib + b]);
            }
            if (all) {
                return ca;
            }
        }
        StringBuilder names = new StringBuilder();
        for (int a = 0; a < s; a++) {
            names.append(a == 0 ? "" : a == s - 1 ? " and " : ", ").append(describe(in[ib + a]));
        }
        throw new UnknownPriorityException("no priority between " + names + ", which overlap at "
                + new Point3D(x, y, z));
    }

    @Override
    public boolean contains(double x, double y, double z, FormSet on) {
        for (Solid s : solids) {
            if (s.contains(x, y, z, on)) {
                return true;
            }
        }
        return false;
    }

    @Override
    public boolean strictlyContains(double x, double y, double z, FormSet on) {
        for (Solid s : solids) {
            if (s.strictlyContains(x, y, z, on)) {
                return true;
            }
        }
        return false;
    }

    /**
     * The index of the main member strictly containing the point: the one with priority
     * over every other member that strictly contains it; NaN (undefined) where none does.
     *
     * @throws UnknownPriorityException when no member has priority over the others there
     */
    @Override
    public double refractiveIndex(Point3D p) {
        FormSet on = BasicForm.formOf(p);
        int[] in = new int[solids.length];
        int c = 0;
        for (int j = 0; j < solids.length; j++) {
            if (solids[j].strictlyContains(p.getX(), p.getY(), p.getZ(), on)) {
                in[c++] = j;
            }
        }
        return c == 0 ? Double.NaN : solids[main(in, 0, c, p.getX(), p.getY(), p.getZ())].refractiveIndex(p);
    }

    @Override
    public String toString() {
        return label != null ? "@" + label : "Aggregate[" + solids.length + " solids]";
    }
}
