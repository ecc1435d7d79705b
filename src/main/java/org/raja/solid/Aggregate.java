package org.raja.solid;

import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import org.raja.Point3D;
import org.raja.Ray;
import org.raja.form.BasicForm;
import org.raja.form.FormSet;
import org.raja.form.ShapeDepth;
import org.raja.intersection.Hit;
import org.raja.intersection.IntersectionState;
import org.raja.intersection.MemberIndex;
import org.raja.shape.Bounds;
import org.raja.texturedform.TexturedForm;

/**
 * A list of solids with a {@link DirectedGraph} of priorities between them, resolved as
 * the package documentation states. Immutable and thread-safe.
 */
public final class Aggregate implements Solid {
    private final Solid[] solids;
    private final DirectedGraph<Solid> priorities;
    // The edges a >> b by member index.
    private final PriorityTable over;
    // Whether step 1 and the shadow loop put what members answered on the memo: it only saves
    // the priority walk from asking them again, and without priorities the walk answers on the
    // main member or fails, so such an aggregate keeps nothing (a store per member asked).
    private final boolean memoizes;
    private final String label;
    private final MemberIndex index;
    // The forms that a member may share with another (touchingForms); null: any may.
    private final java.util.Set<BasicForm> touching;
    private final boolean[] transmits;
    private final long leaves;
    private final int depth;

    /**
     * @param solids the members, each at most once
     * @param priorities edges between members
     * @param label the label of the scene file, or null
     * @throws IllegalArgumentException when a member appears twice, an edge names a solid
     *         that is not a member, or the graph would be deeper than {@link ShapeDepth#MAX}
     */
    public Aggregate(List<? extends Solid> solids, DirectedGraph<? extends Solid> priorities, String label) {
        this.solids = solids.toArray(new Solid[0]);
        this.priorities = DirectedGraph.widen(priorities);
        this.label = label;
        int n = this.solids.length;
        Map<Solid, Integer> position = new IdentityHashMap<>(n); // sized to the members: no rehashing
        for (int i = 0; i < n; i++) {
            if (this.solids[i] == null) {
                throw new IllegalArgumentException("aggregate member " + (i + 1) + " is null");
            }
            if (position.put(this.solids[i], i) != null) {
                throw new IllegalArgumentException(describe(i) + " appears twice in the aggregate");
            }
        }
        List<DirectedGraph.Edge<Solid>> edges = this.priorities.getEdges();
        int[] majors = new int[edges.size()];
        int[] minors = new int[edges.size()];
        int ne = 0;
        for (DirectedGraph.Edge<Solid> e : edges) {
            Integer a = position.get(e.getMajor());
            Integer b = position.get(e.getMinor());
            if (a == null || b == null) {
                Solid stranger = a == null ? e.getMajor() : e.getMinor();
                throw new IllegalArgumentException("priority names " + stranger + ", which is not a member of the aggregate");
            }
            majors[ne] = a;
            minors[ne++] = b;
        }
        this.over = new PriorityTable(n, majors, minors);
        this.memoizes = !over.isEmpty();
        Bounds[] bounds = new Bounds[n];
        long l = 0;
        int deepest = 0;
        for (int i = 0; i < n; i++) {
            bounds[i] = this.solids[i].bounds();
            long k = this.solids[i].leafCount();
            l = l > Long.MAX_VALUE - k ? Long.MAX_VALUE : l + k;
            deepest = Math.max(deepest, this.solids[i].depth());
        }
        this.leaves = l;
        this.depth = ShapeDepth.above(deepest, "Aggregate");
        this.index = new MemberIndex(bounds);
        this.touching = touchingForms(this.solids);
        this.transmits = transmitting(this.solids, touching);
    }

    /** The most forms {@link #touchingForms} compares; beyond, every form may touch. */
    private static final int MAX_TOUCH_FORMS = 1_000_000;

    /**
     * The forms of basic-solid members that may be shared with another member: the
     * {@link BasicForm#surfaceHash} of one is that of a form of another member (a hash may
     * collide: such a form is only asked, at the faces the ray leaves, whether it touches
     * there).
     *
     * @return those forms (by identity), none when no two members may touch, or null when any
     *         form may (too many forms, or a textured form of the user's whose forms are not known)
     */
    private static java.util.Set<BasicForm> touchingForms(Solid[] solids) {
        List<BasicForm> forms = new java.util.ArrayList<>();
        int[] owner = new int[16];
        for (int i = 0; i < solids.length; i++) {
            if (!(solids[i] instanceof BasicSolid)) {
                continue;
            }
            List<BasicForm> of = org.raja.texturedform.BasicForms.of(((BasicSolid) solids[i]).getTexturedForm());
            if (of == null || forms.size() + of.size() > MAX_TOUCH_FORMS) {
                return null; // a textured form of the user's (its forms are not known), or too many
            }
            if (owner.length < forms.size() + of.size()) {
                owner = java.util.Arrays.copyOf(owner, Math.max(2 * owner.length, forms.size() + of.size()));
            }
            for (BasicForm b : of) {
                owner[forms.size()] = i;
                forms.add(b);
            }
        }
        // Each form's hash above its index, sorted: the forms of one hash are a run.
        int n = forms.size();
        long[] keys = new long[n];
        for (int k = 0; k < n; k++) {
            keys[k] = ((long) forms.get(k).surfaceHash() << 32) | k;
        }
        java.util.Arrays.sort(keys);
        java.util.Set<BasicForm> out = java.util.Collections.newSetFromMap(new IdentityHashMap<>());
        for (int a = 0, b; a < n; a = b) {
            int hash = (int) (keys[a] >> 32);
            boolean shared = false;
            int first = owner[(int) keys[a]];
            for (b = a + 1; b < n && (int) (keys[b] >> 32) == hash; b++) {
                shared |= owner[(int) keys[b]] != first;
            }
            if (shared) {
                for (int k = a; k < b; k++) {
                    out.add(forms.get((int) keys[k]));
                }
            }
        }
        return out;
    }

    /**
     * @param solids the members
     * @param priorities edges between members
     */
    public Aggregate(List<? extends Solid> solids, DirectedGraph<? extends Solid> priorities) {
        this(solids, priorities, null);
    }

    /**
     * A builder of aggregates, for Java: members added in order and priorities given as pairs
     * of them, typed as {@code Solid} so that members of any kind mix without a type witness.
     * <pre>{@code
     * Aggregate glassOfWater = Aggregate.builder().solid(glass).solid(water)
     *         .priority(water, glass)   // water >> glass where they overlap
     *         .build();
     * }</pre>
     *
     * @return an empty builder
     */
    public static Builder builder() {
        return new Builder();
    }

    /** Builds an {@link Aggregate}: its members, in order, and its priorities. */
    public static final class Builder {
        private final List<Solid> solids = new java.util.ArrayList<>();
        private final DirectedGraph.Builder<Solid> priorities = DirectedGraph.builder();
        private String label;

        private Builder() {
        }

        /**
         * @param solid the next member
         * @return this builder
         */
        public Builder solid(Solid solid) {
            solids.add(solid);
            return this;
        }

        /**
         * @param members the next members, in order
         * @return this builder
         */
        public Builder solids(List<? extends Solid> members) {
            solids.addAll(members);
            return this;
        }

        /**
         * The priority {@code major >> minor}: where the two members overlap, the points are
         * {@code major}'s (the file format's {@code [ major >> minor ]}).
         *
         * @param major the member with priority
         * @param minor the other
         * @return this builder
         */
        public Builder priority(Solid major, Solid minor) {
            priorities.addEdge(major, minor);
            return this;
        }

        /**
         * @param name the label a message names the aggregate by, or null
         * @return this builder
         */
        public Builder label(String name) {
            this.label = name;
            return this;
        }

        /**
         * @return the aggregate
         * @throws IllegalArgumentException as the constructor does: a member twice, a
         *     priority naming a solid that is not a member, a graph too deep
         */
        public Aggregate build() {
            return new Aggregate(solids, priorities.build(), label);
        }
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
        return over.over(a, b);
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
    public int depth() {
        return depth;
    }

    @Override
    public long leafCount() {
        return leaves;
    }

    @Override
    public Bounds bounds() {
        return index.bounds();
    }

    // The resolution of a hit, one method per step of the package documentation:
    //   1. nearestMemberHit: H, the nearest of the members' nearest hits;
    //   2. firstInS / nextInS: S, the members strictly containing H, plus the member hit at
    //      H if the ray leaves it there;
    //   3. answerOutsideAll: S is empty, H is the answer;
    //   4. mainOf (M), walk (the hits in order) and answerOnMain (a hit on M).
    // S is never stored: it is an iteration over the point query of the member index,
    // so that neither the rays nor the point queries (contains, refractiveIndex) need a
    // buffer for it.

    @Override
    public boolean nearestHit(Ray ray, double tMax, IntersectionState state, Hit out) {
        int hb = state.pushHits(2);
        int memo = state.memoMark();
        try {
            Hit first = state.hit(hb + 1);
            if (!nearestMemberHit(ray, tMax, state, hb, first, memo)) {
                return false;
            }
            return resolve(ray, tMax, state, first, out, memo);
        } finally {
            state.releaseMemo(memo);
            state.releaseHits(hb);
        }
    }

    /**
     * Steps 2 to 4 from H: the answer of {@link #nearestHit} when {@code first} is the
     * nearest of the members' nearest hits before {@code tMax}.
     */
    private boolean resolve(Ray ray, double tMax, IntersectionState state, Hit first, Hit out, int memo) {
        Point3D o = ray.getOrigin();
        double rdx = ray.getDirectionX();
        double rdy = ray.getDirectionY();
        double rdz = ray.getDirectionZ();
        double t = first.getT();
        double x = o.getX() + t * rdx;
        double y = o.getY() + t * rdy;
        double z = o.getZ() + t * rdz;
        int hm = first.getMember();
        boolean leaving = first.normalDot(x, y, z, rdx, rdy, rdz) > 0;
        FormSet on = first.getForm();
        int s = firstInS(x, y, z, on, hm, leaving);
        if (s == END) {
            return answerOutsideAll(first, out);
        }
        int main = mainOf(s, x, y, z, on, hm, leaving, false);
        return walk(ray, tMax, state, first, main, out, memo);
    }

    /**
     * Step 1: each member's nearest hit, the nearest of them into {@code best} (ties: see
     * {@link #tieWins}). The bound shrinks to the best hit so far, so the index skips the
     * members beyond it. What each member asked answered goes on the state's memo above
     * {@code memo}, for the walk.
     */
    private boolean nearestMemberHit(Ray ray, double tMax, IntersectionState state, int tmpIndex, Hit best,
            int memo) {
        Point3D o = ray.getOrigin();
        double rdx = ray.getDirectionX();
        double rdy = ray.getDirectionY();
        double rdz = ray.getDirectionZ();
        best.setMember(-1);
        double limit = tMax;
        try (MemberIndex.Traversal members = index.open(state, o.getX(), o.getY(), o.getZ(), 1 / rdx,
                1 / rdy, 1 / rdz)) {
            for (int m; (m = members.next(limit)) >= 0;) {
                Hit tmp = state.hit(tmpIndex); // the memo may have taken the last one
                boolean found = solids[m].nearestHit(ray, limit, state, tmp);
                double bound = limit;
                if (found) {
                    keepNearer(tmp, m, best, ray);
                    // Keep members that tie with the best in play: the limit is exclusive.
                    limit = Math.nextUp(best.getT());
                }
                if (memoizes) {
                    if (found) {
                        state.memoPushTaking(memo, m, tmpIndex, bound);
                    } else {
                        state.memoPush(memo, m, Double.POSITIVE_INFINITY, bound);
                    }
                }
            }
        }
        return best.getMember() >= 0;
    }

    /**
     * Makes member {@code m}'s hit {@code h} the best so far if it is nearer than
     * {@code best} (or ties and wins, {@link #tieWins}), or if there is none yet.
     */
    private void keepNearer(Hit h, int m, Hit best, Ray ray) {
        if (best.getMember() < 0 || h.getT() < best.getT() || (h.getT() == best.getT() && (touchOrder(h, best, ray) < 0
                || (touchOrder(h, best, ray) == 0 && tieWins(m, best.getMember()))))) {
            h.setMember(m);
            best.copyFrom(h);
        }
    }

    /**
     * The order of two hits at exactly the same distance on one surface shared by two members
     * (two solids that touch along a face, {@code BasicForm.isSameSurface}): as the limit of a
     * gap closing between them, the ray leaves one solid before it enters the other. Negative
     * when {@code a} comes first, positive when {@code b} does, 0 when the rule does not decide
     * (other surfaces, or both hits leave or both enter).
     */
    private static int touchOrder(Hit a, Hit b, Ray ray) {
        BasicForm fa = a.getForm();
        BasicForm fb = b.getForm();
        if (fa == null || fb == null || !BasicForm.isOn(fa, fb)) {
            return 0;
        }
        Point3D o = ray.getOrigin();
        double rdx = ray.getDirectionX();
        double rdy = ray.getDirectionY();
        double rdz = ray.getDirectionZ();
        double t = a.getT();
        double x = o.getX() + t * rdx;
        double y = o.getY() + t * rdy;
        double z = o.getZ() + t * rdz;
        boolean la = a.normalDot(x, y, z, rdx, rdy, rdz) > 0;
        boolean lb = b.normalDot(x, y, z, rdx, rdy, rdz) > 0;
        return la == lb ? 0 : la ? -1 : 1;
    }

    /**
     * Between two members hit at exactly the same distance (a surface they share), the one
     * with priority wins, else the first in the list.
     */
    private boolean tieWins(int m, int best) {
        return over(m, best) || (!over(best, m) && m < best);
    }

    /** The end of an iteration over S. */
    private static final int END = -1;
    /** The position in S of the member {@code except} itself, after all the others. */
    private static final int EXCEPT = Integer.MAX_VALUE;

    /**
     * Step 2: the first position of S at a point. S is the members other than
     * {@code except} that strictly contain the point, in the order of the index's point
     * query, then {@code except} itself when {@code withExcept}. Next to a member whose box
     * meets no other bounded one's, only the unbounded members are asked.
     *
     * @param on the basic form the point lies on, or null
     * @param except a member, or -1 for none
     * @return a position for {@link #nextInS} and {@link #memberInS}, or {@link #END}
     */
    private int firstInS(double x, double y, double z, FormSet on, int except, boolean withExcept) {
        boolean boundedToo = except < 0 || !index.isIsolated(except);
        return strictlyContainingFrom(index.firstAt(x, y, z, boundedToo), x, y, z, on, except, withExcept,
                boundedToo);
    }

    /**
     * Step 2, continued: the position in S after {@code p}, for the arguments of
     * {@link #firstInS}.
     */
    private int nextInS(int p, double x, double y, double z, FormSet on, int except, boolean withExcept) {
        if (p == EXCEPT) {
            return END;
        }
        boolean boundedToo = except < 0 || !index.isIsolated(except);
        return strictlyContainingFrom(index.nextAt(p, x, y, z, boundedToo), x, y, z, on, except, withExcept,
                boundedToo);
    }

    /** From position {@code p} of the index's point query on, the first member of S. */
    private int strictlyContainingFrom(int p, double x, double y, double z, FormSet on, int except,
            boolean withExcept, boolean boundedToo) {
        for (; p >= 0; p = index.nextAt(p, x, y, z, boundedToo)) {
            int m = index.memberAt(p);
            if (m != except && solids[m].strictlyContains(x, y, z, on)) {
                return p;
            }
        }
        return withExcept ? EXCEPT : END;
    }

    /** @return the member at a position of S whose last argument was {@code except} */
    private int memberInS(int p, int except) {
        return p == EXCEPT ? except : index.memberAt(p);
    }

    /** Step 3: no member contains H, which is the answer with an undefined outer volume. */
    private static boolean answerOutsideAll(Hit h, Hit out) {
        out.copyFrom(h);
        return true;
    }

    /**
     * Step 4, M: the member of the non-empty S (from its first position {@code s}, and
     * the arguments of {@link #firstInS}) with priority over all the others. One pass keeps the only member that can be M (a
     * member without priority over a later one is not M; M, once met, stays), a second
     * checks it against the members before it, asking containment only of those it has no
     * priority over.
     *
     * @param inMemberOrder whether the error message names S in the order of the members
     *        rather than that of the point query
     * @throws UnknownPriorityException when no member of S has priority over the others: an
     *         {@link AmbiguousPriorityException} when a priority is stated for every pair
     *         of S (they form a cycle)
     */
    private int mainOf(int s, double x, double y, double z, FormSet on, int except, boolean withExcept,
            boolean inMemberOrder) {
        int cp = s;
        int c = memberInS(cp, except);
        for (int p = nextInS(cp, x, y, z, on, except, withExcept); p != END; p = nextInS(p, x, y, z, on, except,
                withExcept)) {
            int m = memberInS(p, except);
            if (!over(c, m)) {
                cp = p;
                c = m;
            }
        }
        if (beatsAllBefore(c, cp, x, y, z, on, except)) {
            return c;
        }
        throw noMain(x, y, z, on, except, withExcept, inMemberOrder);
    }

    /**
     * Whether {@code c} has priority over every member of S before position {@code cp},
     * which are the members of the index's point query before it that strictly contain
     * the point (all of them when {@code cp} is {@link #EXCEPT}).
     */
    private boolean beatsAllBefore(int c, int cp, double x, double y, double z, FormSet on, int except) {
        boolean boundedToo = except < 0 || !index.isIsolated(except);
        for (int p = index.firstAt(x, y, z, boundedToo); p >= 0 && p != cp; p = index.nextAt(p, x, y, z,
                boundedToo)) {
            int m = index.memberAt(p);
            if (m != except && m != c && !over(c, m) && solids[m].strictlyContains(x, y, z, on)) {
                return false;
            }
        }
        return true;
    }

    /** The error of a point where no member of S has priority over the others. */
    private UnknownPriorityException noMain(double x, double y, double z, FormSet on, int except,
            boolean withExcept, boolean inMemberOrder) {
        List<Integer> in = new java.util.ArrayList<>();
        for (int p = firstInS(x, y, z, on, except, withExcept); p != END; p = nextInS(p, x, y, z, on, except,
                withExcept)) {
            in.add(memberInS(p, except));
        }
        if (inMemberOrder) {
            java.util.Collections.sort(in);
        }
        StringBuilder names = new StringBuilder();
        int s = in.size();
        boolean everyPairRanked = true;
        for (int a = 0; a < s; a++) {
            names.append(a == 0 ? "" : a == s - 1 ? " and " : ", ").append(describe(in.get(a)));
            for (int b = a + 1; b < s; b++) {
                everyPairRanked &= over(in.get(a), in.get(b)) || over(in.get(b), in.get(a));
            }
        }
        if (everyPairRanked) {
            return new AmbiguousPriorityException("ambiguous priorities: " + names + " overlap at "
                    + new Point3D(x, y, z) + " and their priorities form a cycle, so none has priority over all"
                    + " the others");
        }
        return new UnknownPriorityException("no priority between " + names + ", which overlap at "
                + new Point3D(x, y, z));
    }

    /**
     * Step 4, the walk inside the main member {@code main}: the hits before the main
     * member's own, in order, then that one. A hit on M is the answer
     * ({@link #answerOnMain}); one on a member with priority over M is the answer with
     * outer volume M; one on a member M has priority over is skipped; any other is an
     * {@link UnknownPriorityException}.
     */
    private boolean walk(Ray ray, double tMax, IntersectionState state, Hit first, int main, Hit out, int memo) {
        if (first.getMember() == main) {
            // The main member's own hit is the nearest of all: the walk ends there at once.
            return answerOnMain(ray, first, main, out, state);
        }
        int wb = state.pushHits(1);
        try {
            Hit mainHit = state.hit(wb);
            boolean mainFound = memberHit(ray, tMax, state, main, mainHit, memo);
            mainHit.setMember(main);
            double limit = mainFound ? mainHit.getT() : tMax;
            int lb = state.pushHits(0);
            collectHitsBefore(ray, limit, state, main, first, memo);
            int count = state.hitTop() - lb;
            if (mainFound) {
                int slot = state.pushHits(1);
                state.hit(slot).copyFrom(mainHit);
                count++;
            }
            for (int i = lb + 1; i < lb + count; i++) {
                for (int j = i; j > lb && before(state.hit(j), state.hit(j - 1), ray); j--) {
                    state.swapHits(j - 1, j);
                }
            }
            Point3D o = ray.getOrigin();
            double rdx = ray.getDirectionX();
            double rdy = ray.getDirectionY();
            double rdz = ray.getDirectionZ();
            for (int k = 0; k < count; k++) {
                Hit h = state.hit(lb + k);
                int m = h.getMember();
                if (m == main) {
                    return answerOnMain(ray, h, main, out, state);
                } else if (over(m, main)) {
                    out.copyFrom(h);
                    out.setOuter(solids[main]);
                    return true;
                } else if (!over(main, m)) {
                    double hx = o.getX() + h.getT() * rdx;
                    double hy = o.getY() + h.getT() * rdy;
                    double hz = o.getZ() + h.getT() * rdz;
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
     * Pushes on the hit stack the nearest hit of each member other than {@code main} before
     * {@code limit}. A member is not asked again when step 1 already answered: {@code first}
     * is its member's nearest hit, and the memo above {@code memo} shows the members with
     * none before {@code limit}.
     */
    private void collectHitsBefore(Ray ray, double limit, IntersectionState state, int main, Hit first, int memo) {
        Point3D o = ray.getOrigin();
        double rdx = ray.getDirectionX();
        double rdy = ray.getDirectionY();
        double rdz = ray.getDirectionZ();
        try (MemberIndex.Traversal members = index.open(state, o.getX(), o.getY(), o.getZ(), 1 / rdx,
                1 / rdy, 1 / rdz)) {
            for (int m; (m = members.next(limit)) >= 0;) {
                if (m == main || state.memoNoneBefore(memo, m, limit)) {
                    continue;
                }
                int slot = state.pushHits(1);
                Hit h = state.hit(slot);
                if (m == first.getMember()) {
                    if (first.getT() < limit) {
                        h.copyFrom(first);
                    } else {
                        state.releaseHits(slot);
                    }
                } else if (memberHit(ray, limit, state, m, h, memo)) {
                    h.setMember(m);
                } else {
                    state.releaseHits(slot);
                }
            }
        }
    }

    /**
     * Member {@code m}'s nearest hit before {@code limit} into {@code out}: from the memo
     * above {@code memo} when step 1 (or the shadow loop) kept it or showed there is none,
     * else asked of the member. Each level of nested aggregates then asks its members once
     * per ray, not once in step 1 and again in the walk (which made 30 nested levels cost
     * 2^30 inner calls).
     */
    private boolean memberHit(Ray ray, double limit, IntersectionState state, int m, Hit out, int memo) {
        Hit saved = state.memoHit(memo, m);
        if (saved != null) {
            if (saved.getT() >= limit) {
                return false;
            }
            out.copyFrom(saved);
            return true;
        }
        if (state.memoNoneBefore(memo, m, limit)) {
            return false;
        }
        return solids[m].nearestHit(ray, limit, state, out);
    }

    /** The order of the walk: by distance, then leaving before entering a shared surface, then by member. */
    private static boolean before(Hit a, Hit b, Ray ray) {
        if (a.getT() != b.getT()) {
            return a.getT() < b.getT();
        }
        int touch = touchOrder(a, b, ray);
        return touch != 0 ? touch < 0 : a.getMember() < b.getMember();
    }

    /**
     * Step 4, a hit on M: it is the answer; leaving M, the outer volume is the main member
     * still strictly containing the point (undefined if none).
     */
    private boolean answerOnMain(Ray ray, Hit h, int main, Hit out, IntersectionState state) {
        out.copyFrom(h);
        Point3D o = ray.getOrigin();
        double rdx = ray.getDirectionX();
        double rdy = ray.getDirectionY();
        double rdz = ray.getDirectionZ();
        double hx = o.getX() + h.getT() * rdx;
        double hy = o.getY() + h.getT() * rdy;
        double hz = o.getZ() + h.getT() * rdz;
        if (h.normalDot(hx, hy, hz, rdx, rdy, rdz) > 0) {
            FormSet on = h.getForm();
            int s = firstInS(hx, hy, hz, on, main, false);
            if (s != END) {
                out.setOuter(solids[mainOf(s, hx, hy, hz, on, main, false, false)]);
            } else {
                out.setOuter(null);
                if (h.getForm() != null && (touching == null || touching.contains(h.getForm()))) {
                    touchingEntered(hx, hy, hz, ray, h.getForm(), main, out, state);
                }
            }
        }
        return true;
    }


    /**
     * A face two touching solids share, left by the ray from the main member: when a member
     * that may transmit light lies beyond it (its boundary holds the point on a form that is
     * the same surface as the one hit, and the ray goes into it there), the face is one
     * interface between the two: that member becomes the outer volume and its form the far
     * form of the hit, from which the transmitted ray starts. An opaque member beyond is left
     * to the limit of a closing gap (the ambient index, then that member's face at once).
     */
    private void touchingEntered(double x, double y, double z, Ray ray, BasicForm form, int main, Hit out,
            IntersectionState state) {
        int hb = state.pushHits(1);
        try {
            Hit tmp = state.hit(hb);
            for (int p = index.firstAt(x, y, z, true); p >= 0; p = index.nextAt(p, x, y, z, true)) {
                int m = index.memberAt(p);
                if (m == main || !transmits[m]) {
                    continue;
                }
                TexturedForm shape = ((BasicSolid) solids[m]).getTexturedForm();
                if (shape.boundary(x, y, z, form, tmp) && tmp.getForm() != null
                        && tmp.normalDot(x, y, z, ray.getDirectionX(), ray.getDirectionY(), ray.getDirectionZ()) < 0) {
                    out.setOuter(solids[m]);
                    out.setFarForm(tmp.getForm());
                    return;
                }
            }
        } finally {
            state.releaseHits(hb);
        }
    }

    /**
     * Per member, whether it is a basic solid that may let light through
     * ({@link Transparency#mayTransmit}); null when no two members may touch.
     */
    private static boolean[] transmitting(Solid[] solids, java.util.Set<BasicForm> touching) {
        if (touching != null && touching.isEmpty()) {
            return null;
        }
        boolean[] t = new boolean[solids.length];
        for (int i = 0; i < solids.length; i++) {
            t[i] = solids[i] instanceof BasicSolid && Transparency.mayTransmit(((BasicSolid) solids[i]).getTexturedForm());
        }
        return t;
    }

    /**
     * Shadows: true as soon as a member's hit lies before {@code tMax} at a point that no
     * member strictly contains, where the ray enters that member. Such a point is outside
     * every solid, so the resolved hit lies at or before it. Otherwise the full resolution
     * decides.
     */
    @Override
    public boolean anyHit(Ray ray, double tMax, IntersectionState state, Hit scratch) {
        int hb = state.pushHits(2);
        // The nearest of the members' hits, as nearestMemberHit finds it (same ties): the
        // members it skips, beyond its shrinking bound, are hit beyond the nearest, and
        // those it asks give the same hit before that bound as here before tMax.
        Hit best = state.hit(hb + 1);
        best.setMember(-1);
        Point3D o = ray.getOrigin();
        double rdx = ray.getDirectionX();
        double rdy = ray.getDirectionY();
        double rdz = ray.getDirectionZ();
        int memo = state.memoMark();
        try {
            try (MemberIndex.Traversal members = index.open(state, o.getX(), o.getY(), o.getZ(), 1 / rdx,
                    1 / rdy, 1 / rdz)) {
                for (int m; (m = members.next(tMax)) >= 0;) {
                    Hit h = state.hit(hb); // the memo may have taken the last one
                    boolean found = solids[m].nearestHit(ray, tMax, state, h);
                    if (found) {
                        if (decides(h, m, ray)) {
                            return true;
                        }
                        keepNearer(h, m, best, ray);
                    }
                    if (memoizes) {
                        if (found) {
                            state.memoPushTaking(memo, m, hb, tMax);
                        } else {
                            state.memoPush(memo, m, Double.POSITIVE_INFINITY, tMax);
                        }
                    }
                }
            }
            // Undecided: the full resolution, from the nearest member hit found above.
            return best.getMember() >= 0 && resolve(ray, tMax, state, best, scratch, memo);
        } finally {
            state.releaseMemo(memo);
            state.releaseHits(hb);
        }
    }

    /**
     * Whether member {@code m}'s hit {@code h} decides a shadow ray: the ray enters the
     * member there, at a point no other member strictly contains.
     */
    private boolean decides(Hit h, int m, Ray ray) {
        Point3D o = ray.getOrigin();
        double rdx = ray.getDirectionX();
        double rdy = ray.getDirectionY();
        double rdz = ray.getDirectionZ();
        double x = o.getX() + h.getT() * rdx;
        double y = o.getY() + h.getT() * rdy;
        double z = o.getZ() + h.getT() * rdz;
        return h.normalDot(x, y, z, rdx, rdy, rdz) <= 0 && firstInS(x, y, z, h.getForm(), m, false) == END;
    }

    /** Closed containment: whether a member whose bounds hold the point contains it. */
    @Override
    public boolean contains(double x, double y, double z, FormSet on) {
        for (int p = index.firstAt(x, y, z, true); p >= 0; p = index.nextAt(p, x, y, z, true)) {
            if (solids[index.memberAt(p)].contains(x, y, z, on)) {
                return true;
            }
        }
        return false;
    }

    /** Strict containment: whether S at the point (no member left out) is not empty. */
    @Override
    public boolean strictlyContains(double x, double y, double z, FormSet on) {
        return firstInS(x, y, z, on, -1, false) != END;
    }

    /**
     * The index of the main member strictly containing the point: the one with priority
     * over every other member that strictly contains it; NaN (undefined) where none does.
     * Only the members whose bounds hold the point are asked.
     *
     * @throws UnknownPriorityException when no member has priority over the others there
     */
    @Override
    public double refractiveIndex(Point3D p) {
        FormSet on = BasicForm.formOf(p);
        double x = p.getX();
        double y = p.getY();
        double z = p.getZ();
        int s = firstInS(x, y, z, on, -1, false);
        return s == END ? Double.NaN : solids[mainOf(s, x, y, z, on, -1, false, true)].refractiveIndex(p);
    }

    @Override
    public String toString() {
        return label != null ? "@" + label : "Aggregate[" + solids.length + " solids]";
    }
}
