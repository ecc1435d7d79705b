package org.raja.texturedform;

import java.util.List;
import org.raja.Point3D;
import org.raja.Ray;
import org.raja.form.FormSet;
import org.raja.form.ShapeDepth;
import org.raja.intersection.Bvh;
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
    // The members' boxes, 6 numbers each, and whether each is not all of space: a ray that
    // misses such a box meets none of that member's boundary, so its leaves are not
    // intersected (POV-Ray's bounded CSG children).
    private final double[] boxes;
    private final boolean[] bounded;
    // When a member object occurs more than once: the index of its first occurrence, and
    // for a first occurrence whether others follow (both null when every member is distinct).
    private final int[] first;
    private final boolean[] repeated;
    // For an intersection, its own box (that of its members' boxes), when not all of space.
    private double[] ownBox;
    // The compiled tree (CsgProgram), NOT_COMPILED when the tree is not one it compiles, or
    // null until first asked. Racy but safe: a program has only final fields, and two
    // threads compiling at once make equal programs.
    private Object program;
    private static final Object NOT_COMPILED = new Object();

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
        this.boxes = new double[6 * this.members.length];
        this.bounded = new boolean[this.members.length];
        for (int i = 0; i < this.members.length; i++) {
            Bounds mb = this.members[i].bounds();
            putBox(boxes, 6 * i, mb);
            bounded[i] = !isAllSpace(mb);
        }
        java.util.IdentityHashMap<TexturedForm, Integer> seen = new java.util.IdentityHashMap<>(this.members.length);
        int[] firstOf = new int[this.members.length];
        boolean repeats = false;
        for (int i = 0; i < this.members.length; i++) {
            Integer f = seen.putIfAbsent(this.members[i], i);
            firstOf[i] = f == null ? i : f;
            repeats |= f != null;
        }
        if (repeats) {
            this.first = firstOf;
            this.repeated = new boolean[firstOf.length];
            for (int i = 0; i < firstOf.length; i++) {
                repeated[firstOf[i]] |= firstOf[i] != i;
            }
        } else {
            this.first = null;
            this.repeated = null;
        }
    }

    /**
     * @return whether a member object occurs more than once in the list (a shared
     *         sub-shape: {@code Union [@a, @a]}); its later occurrences then answer as its
     *         first, and the set operations ask it once
     */
    protected final boolean hasRepeats() {
        return first != null;
    }

    /**
     * @param i a member index
     * @return whether it is the first occurrence of its member object
     */
    protected final boolean isFirstOccurrence(int i) {
        return first == null || first[i] == i;
    }

    /**
     * @param i a member index (a first occurrence)
     * @return whether its member object occurs again later in the list
     */
    protected final boolean isRepeated(int i) {
        return repeated != null && repeated[i];
    }

    /** Writes a box's six numbers (min x, y, z, then max) into {@code to} from {@code o}. */
    static void putBox(double[] to, int o, Bounds b) {
        to[o] = b.getMinX();
        to[o + 1] = b.getMinY();
        to[o + 2] = b.getMinZ();
        to[o + 3] = b.getMaxX();
        to[o + 4] = b.getMaxY();
        to[o + 5] = b.getMaxZ();
    }

    /** @return whether the box is all of space (a ray never misses it) */
    static boolean isAllSpace(Bounds b) {
        return b.getMinX() == Double.NEGATIVE_INFINITY && b.getMinY() == Double.NEGATIVE_INFINITY
                && b.getMinZ() == Double.NEGATIVE_INFINITY && b.getMaxX() == Double.POSITIVE_INFINITY
                && b.getMaxY() == Double.POSITIVE_INFINITY && b.getMaxZ() == Double.POSITIVE_INFINITY;
    }

    /**
     * Whether a ray that misses one member's box misses the boundary of the whole shape (an
     * intersection: its boundary lies inside every member), rather than that member's
     * boundary only (a union).
     *
     * @return true when every member's box bounds the whole boundary
     */
    protected abstract boolean eachBoxBoundsAll();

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

    /**
     * Whether the boundary point of member {@code on} at the point is on this shape's
     * boundary, as {@link #boundary(double, double, double, FormSet, Hit)}, for the
     * candidates of {@link #nearestHit}: a subclass may use the thread's scratch state to
     * order its work, the answer being the same.
     *
     * @param x point x
     * @param y point y
     * @param z point z
     * @param on the basic form the point lies on
     * @param out receives leaf and flip
     * @param state the calling thread's scratch space
     * @return whether the point is on this boundary
     */
    protected boolean boundary(double x, double y, double z, FormSet on, Hit out, IntersectionState state) {
        return boundary(x, y, z, on, out);
    }

    @Override
    public final boolean contains(double x, double y, double z, FormSet on) {
        CsgProgram p = program();
        return p != null ? p.contains(0, x, y, z, on, false) : membersContain(x, y, z, on, false);
    }

    @Override
    public final boolean strictlyContains(double x, double y, double z, FormSet on) {
        CsgProgram p = program();
        return p != null ? p.contains(0, x, y, z, on, true) : membersContain(x, y, z, on, true);
    }

    /**
     * Containment by the members (the set operation over them), when the tree is not compiled.
     *
     * @param x point x
     * @param y point y
     * @param z point z
     * @param on the forms the point is known to lie on
     * @param strict whether the point must be strictly inside (else in the closure)
     * @return whether the composite contains the point
     */
    protected abstract boolean membersContain(double x, double y, double z, FormSet on, boolean strict);

    /** @return the compiled tree, or null when this tree keeps the object path */
    final CsgProgram program() {
        Object p = program;
        if (p == null) {
            CsgProgram c = CsgProgram.compile(this);
            p = c != null ? c : NOT_COMPILED;
            program = p;
        }
        return p == NOT_COMPILED ? null : (CsgProgram) p;
    }

    @Override
    public final boolean nearestHit(Ray ray, double tMax, IntersectionState state, Hit out) {
        if (ownBox != null) {
            Point3D o = ray.getOrigin();
            double rdx = ray.getDirectionX();
            double rdy = ray.getDirectionY();
            double rdz = ray.getDirectionZ();
            if (!meetsOwnBox(o.getX(), o.getY(), o.getZ(), 1 / rdx, 1 / rdy, 1 / rdz, tMax)) {
                return false;
            }
        }
        CsgProgram p = program();
        if (p != null) {
            int r = p.nearestHit(ray, tMax, state, out);
            if (r != CsgProgram.UNDECIDED) {
                return r == 1;
            }
        }
        return objectNearestHit(ray, tMax, state, out);
    }

    /** {@link #nearestHit} by the object tree, past the box test. */
    final boolean objectNearestHit(Ray ray, double tMax, IntersectionState state, Hit out) {
        int mark = state.candidateMark();
        collectCandidates(ray, tMax, state);
        state.sortCandidates(mark);
        int top = state.candidateTop();
        Point3D o = ray.getOrigin();
        double rdx = ray.getDirectionX();
        double rdy = ray.getDirectionY();
        double rdz = ray.getDirectionZ();
        try {
            for (int i = mark; i < top;) {
                double t = state.candidateT(i);
                double x = o.getX() + t * rdx;
                double y = o.getY() + t * rdy;
                double z = o.getZ() + t * rdz;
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
                if (boundary(x, y, z, on, out, state)) {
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

    /**
     * For an intersection (see {@link #eachBoxBoundsAll}), to be called by its constructor
     * once {@link #bounds()} is known: keeps that box for the rays' box test.
     */
    protected final void keepOwnBox() {
        Bounds b = bounds();
        if (!isAllSpace(b)) {
            double[] box = new double[6];
            putBox(box, 0, b);
            ownBox = box;
        }
    }

    /**
     * Whether the ray may meet an intersection's boundary as far as its box tells (always
     * true for a union, whose members' boxes are tested one by one).
     */
    private boolean meetsOwnBox(double ox, double oy, double oz, double ix, double iy, double iz, double tMax) {
        double[] b = ownBox;
        return b == null || Bvh.meetsBox(b, 0, ox, oy, oz, ix, iy, iz, tMax);
    }

    @Override
    public final void collectCandidates(Ray ray, double tMax, IntersectionState state) {
        Point3D o = ray.getOrigin();
        double rdx = ray.getDirectionX();
        double rdy = ray.getDirectionY();
        double rdz = ray.getDirectionZ();
        double ix = 1 / rdx;
        double iy = 1 / rdy;
        double iz = 1 / rdz;
        if (index == null) {
            if (eachBoxBoundsAll()) {
                // The boundary of an intersection lies inside its box: a ray that misses it
                // meets none of it, and none of its leaves' crossings is needed.
                if (meetsOwnBox(o.getX(), o.getY(), o.getZ(), ix, iy, iz, tMax)) {
                    for (int i = 0; i < members.length; i++) {
                        // a shared member's crossings once: the same again would only be
                        // sorted and tested again (2^k for k levels of Union [@a, @a])
                        if (first == null || first[i] == i) {
                            members[i].collectCandidates(ray, tMax, state);
                        }
                    }
                }
            } else {
                // A union: a member whose box the ray misses has no boundary along it.
                for (int i = 0; i < members.length; i++) {
                    if ((first != null && first[i] != i)
                            || (bounded[i] && !Bvh.meetsBox(boxes, 6 * i, o.getX(), o.getY(), o.getZ(), ix, iy, iz,
                                    tMax))) {
                        continue;
                    }
                    members[i].collectCandidates(ray, tMax, state);
                }
            }
            return;
        }
        try (MemberIndex.Traversal t = index.open(state, o.getX(), o.getY(), o.getZ(), ix, iy, iz)) {
            for (int m; (m = t.next(tMax)) >= 0;) {
                if (first == null || first[m] == m) {
                    members[m].collectCandidates(ray, tMax, state);
                }
            }
        }
    }
}
