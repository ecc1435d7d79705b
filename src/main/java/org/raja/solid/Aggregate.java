package org.raja.solid;

import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import org.raja.Point3D;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.form.BasicForm;
import org.raja.shape.Hit;
import org.raja.shape.IntersectionState;

/**
 * A list of solids with a {@link DirectedGraph} of priorities between them, resolved as
 * the package documentation states. Immutable and thread-safe.
 */
public final class Aggregate implements Solid {
    private final Solid[] solids;
    private final DirectedGraph<Solid> priorities;
    private final boolean[] over; // over[a * n + b]: a >> b
    private final String label;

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
        Map<Solid, Integer> index = new IdentityHashMap<>();
        for (int i = 0; i < n; i++) {
            if (this.solids[i] == null) {
                throw new IllegalArgumentException("aggregate member " + (i + 1) + " is null");
            }
            if (index.put(this.solids[i], i) != null) {
                throw new IllegalArgumentException(describe(i) + " appears twice in the aggregate");
            }
        }
        this.over = new boolean[n * n];
        for (DirectedGraph.Edge<Solid> e : priorities.getEdges()) {
            Integer a = index.get(e.getMajor());
            Integer b = index.get(e.getMinor());
            if (a == null || b == null) {
                Solid stranger = a == null ? e.getMajor() : e.getMinor();
                throw new IllegalArgumentException("priority names " + stranger + ", which is not a member of the aggregate");
            }
            over[a * n + b] = true;
        }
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
        return over[a * solids.length + b];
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
    public boolean nearestHit(Ray ray, double tMax, IntersectionState state, Hit out) {
        int n = solids.length;
        int base = state.pushHits(n);
        try {
            int count = 0;
            for (int i = 0; i < n; i++) {
                Hit h = state.hit(base + count);
                if (solids[i].nearestHit(ray, tMax, state, h)) {
                    h.setMember(i);
                    count++;
                }
            }
            if (count == 0) {
                return false;
            }
            // Insertion sort by distance (stable: member order breaks ties).
            for (int i = 1; i < count; i++) {
                for (int j = base + i; j > base && state.hit(j - 1).getT() > state.hit(j).getT(); j--) {
                    state.swapHits(j - 1, j);
                }
            }
            return resolve(ray, state, base, count, out);
        } finally {
            state.releaseHits(base);
        }
    }

    private boolean resolve(Ray ray, IntersectionState state, int base, int count, Hit out) {
        Point3D o = ray.getOrigin();
        Vector3D d = ray.getDirection();
        Hit first = state.hit(base);
        double t = first.getT();
        double x = o.getX() + t * d.getX();
        double y = o.getY() + t * d.getY();
        double z = o.getZ() + t * d.getZ();
        BasicForm on = first.getForm();
        int hm = first.getMember();
        boolean leaving = first.normalDot(x, y, z, d.getX(), d.getY(), d.getZ()) > 0;
        int ib = state.pushInts(solids.length);
        try {
            int[] in = state.ints();
            int s = 0;
            for (int j = 0; j < solids.length; j++) {
                if ((j == hm && leaving) || (j != hm && solids[j].strictlyContains(x, y, z, on))) {
                    in[ib + s++] = j;
                }
            }
            if (s == 0) {
                out.copyFrom(first);
                return true;
            }
            int main = main(in, ib, s, x, y, z);
            for (int k = 0; k < count; k++) {
                Hit h = state.hit(base + k);
                int m = h.getMember();
                if (m == main) {
                    out.copyFrom(h);
                    double hx = o.getX() + h.getT() * d.getX();
                    double hy = o.getY() + h.getT() * d.getY();
                    double hz = o.getZ() + h.getT() * d.getZ();
                    if (h.normalDot(hx, hy, hz, d.getX(), d.getY(), d.getZ()) > 0) {
                        int c = 0;
                        BasicForm hon = h.getForm();
                        for (int j = 0; j < solids.length; j++) {
                            if (j != m && solids[j].strictlyContains(hx, hy, hz, hon)) {
                                in[ib + c++] = j;
                            }
                        }
                        out.setOuter(c == 0 ? null : solids[main(in, ib, c, hx, hy, hz)]);
                    }
                    return true;
                } else if (over(m, main)) {
                    out.copyFrom(h);
                    out.setOuter(solids[main]);
                    return true;
                } else if (!over(main, m)) {
                    double hx = o.getX() + h.getT() * d.getX();
                    double hy = o.getY() + h.getT() * d.getY();
                    double hz = o.getZ() + h.getT() * d.getZ();
                    throw new UnknownPriorityException("no priority between " + describe(main) + " and "
                            + describe(m) + ", which overlap at " + new Point3D(hx, hy, hz));
                }
            }
            return false;
        } finally {
            state.releaseInts(ib);
        }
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
    public boolean contains(double x, double y, double z, BasicForm on) {
        for (Solid s : solids) {
            if (s.contains(x, y, z, on)) {
                return true;
            }
        }
        return false;
    }

    @Override
    public boolean strictlyContains(double x, double y, double z, BasicForm on) {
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
        BasicForm on = BasicForm.formOf(p);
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
