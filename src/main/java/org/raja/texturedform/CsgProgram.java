package org.raja.texturedform;

import java.util.ArrayList;
import java.util.List;
import org.raja.Point3D;
import org.raja.Ray;
import org.raja.Surface;
import org.raja.form.BasicForm;
import org.raja.form.Cone;
import org.raja.form.Cylinder;
import org.raja.form.FormSet;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.intersection.Bvh;
import org.raja.intersection.Hit;
import org.raja.intersection.IntersectionState;
import org.raja.shape.Bounds;
import org.raja.texture.Texture;

/**
 * A constructive tree of built-in forms compiled to flat arrays: its nodes in preorder with
 * their boxes, its leaves' forms by kind with their textures, and per leaf the path of
 * tests that puts a point of it on the boundary. It answers {@link CompositeForm#nearestHit}
 * and the containment queries by the same calls on the same forms as the object tree, with
 * a switch on the kind instead of a virtual call per node and per candidate: the same
 * answers, bit for bit ({@code CsgProgramTest}). Immutable and thread-safe.
 *
 * <p>Compiled: trees of {@link Union}s (without their member index), {@link Intersection}s
 * and {@link Complement}s over {@link BasicTexturedForm}s of {@link Plane}, {@link Sphere},
 * {@link Cylinder} and {@link Cone}, with no member repeated in a list and at most
 * {@link #MAX_LEAVES} leaves. Anything else keeps the object tree. So does a ray that meets,
 * before its answer, a point of several leaves (crossings that tie, or a form that is on
 * another leaf: a form used twice, or two forms of one surface).
 */
final class CsgProgram {
    /** The most leaves a compiled tree has (its forms are compared pairwise when compiled). */
    static final int MAX_LEAVES = 64;
    /** The deepest tree compiled. */
    static final int MAX_DEPTH = 32;
    /** The forms' checking mode (BasicForm's): the object tree then checks every crossing. */
    private static final boolean CHECK_FORMS = Boolean.getBoolean("raja.checkForms");
    /** {@link #nearestHit}: the object tree must answer. */
    static final int UNDECIDED = -1;

    private static final byte LEAF = 0;
    private static final byte UNION = 1;
    private static final byte INTERSECTION = 2;
    private static final byte COMPLEMENT = 3;
    private static final byte PLANE = 0;
    private static final byte SPHERE = 1;
    private static final byte CYLINDER = 2;
    private static final byte CONE = 3;

    // Nodes in preorder (the root is 0): the operation, the children as a run of kids[],
    // the leaf of a leaf node, whether the node's box is tested (an intersection, or a
    // bounded member of a union: CompositeForm's culling) and that box.
    private final byte[] op;
    private final int[] first;
    private final int[] count;
    private final int[] kids;
    private final int[] leafOf;
    private final boolean[] tested;
    private final double[] box;
    // Leaves: the form, its kind and its textures.
    private final BasicForm[] forms;
    private final byte[] kind;
    private final Texture[] in;
    private final Texture[] out;
    // Per node, the node after its subtree in preorder.
    private final int[] end;
    // Per leaf: whether its form is on no other leaf; its ancestors that are unions or
    // intersections, with the position in kids[] of the member leading to it (a run of
    // pathNode/pathChild from pathFirst[leaf]); the parity of the complements above it.
    private final boolean[] alone;
    private final int[] pathFirst;
    private final int[] pathNode;
    private final int[] pathChild;
    private final int[] flips;

    private CsgProgram(Builder b) {
        int n = b.op.size();
        op = new byte[n];
        first = new int[n];
        count = new int[n];
        leafOf = new int[n];
        tested = new boolean[n];
        box = new double[6 * n];
        for (int i = 0; i < n; i++) {
            op[i] = b.op.get(i);
            first[i] = b.first.get(i);
            count[i] = b.count.get(i);
            leafOf[i] = b.leafOf.get(i);
            tested[i] = b.tested.get(i);
            CompositeForm.putBox(box, 6 * i, b.bounds.get(i));
        }
        // The root's box is CompositeForm.nearestHit's own test, made before the program runs.
        tested[0] = false;
        kids = b.kids.stream().mapToInt(Integer::intValue).toArray();
        end = new int[n];
        for (int i = n - 1; i >= 0; i--) {
            end[i] = count[i] == 0 ? i + 1 : end[kids[first[i] + count[i] - 1]];
        }
        int l = b.forms.size();
        alone = new boolean[l];
        flips = new int[l];
        pathFirst = new int[l + 1];
        List<int[]> steps = new ArrayList<>();
        int[] parentKid = new int[n]; // the position in kids[] of each node, -1 for the root
        int[] parent = new int[n];
        parentKid[0] = -1;
        parent[0] = -1;
        for (int i = 0; i < n; i++) {
            for (int c = first[i]; c < first[i] + count[i]; c++) {
                parentKid[kids[c]] = c;
                parent[kids[c]] = i;
            }
        }
        for (int i = 0; i < n; i++) {
            if (op[i] != LEAF) {
                continue;
            }
            int leaf = leafOf[i];
            pathFirst[leaf] = steps.size();
            List<int[]> up = new ArrayList<>();
            int flip = 0;
            for (int e = i; parent[e] >= 0; e = parent[e]) {
                int a = parent[e];
                if (op[a] == COMPLEMENT) {
                    flip ^= 1;
                } else {
                    up.add(new int[] {a, parentKid[e]});
                }
            }
            steps.addAll(up);
            flips[leaf] = flip;
        }
        pathFirst[l] = steps.size();
        pathNode = new int[steps.size()];
        pathChild = new int[steps.size()];
        for (int k = 0; k < steps.size(); k++) {
            pathNode[k] = steps.get(k)[0];
            pathChild[k] = steps.get(k)[1];
        }
        forms = b.forms.toArray(new BasicForm[0]);
        kind = new byte[l];
        in = b.in.toArray(new Texture[0]);
        out = b.out.toArray(new Texture[0]);
        for (int i = 0; i < l; i++) {
            kind[i] = kindOf(forms[i]);
            alone[i] = true;
            for (int j = 0; j < l; j++) {
                alone[i] &= j == i || !BasicForm.isOn(forms[j], forms[i]);
            }
        }
    }

    /**
     * @param root a composite
     * @return its program, or null when the tree is not one this class compiles
     */
    static CsgProgram compile(CompositeForm root) {
        if (root.leafCount() > MAX_LEAVES || root.depth() > MAX_DEPTH || CHECK_FORMS) {
            return null;
        }
        Builder b = new Builder();
        return b.add(root, false) ? new CsgProgram(b) : null;
    }

    /** @return the kind of a built-in form, or -1 for any other class */
    private static byte kindOf(Object f) {
        Class<?> c = f.getClass();
        return c == Plane.class ? PLANE : c == Sphere.class ? SPHERE : c == Cylinder.class ? CYLINDER
                : c == Cone.class ? CONE : -1;
    }

    /** The tree walked once into lists. */
    private static final class Builder {
        final List<Byte> op = new ArrayList<>();
        final List<Integer> first = new ArrayList<>();
        final List<Integer> count = new ArrayList<>();
        final List<Integer> kids = new ArrayList<>();
        final List<Integer> leafOf = new ArrayList<>();
        final List<Boolean> tested = new ArrayList<>();
        final List<Bounds> bounds = new ArrayList<>();
        final List<BasicForm> forms = new ArrayList<>();
        final List<Texture> in = new ArrayList<>();
        final List<Texture> out = new ArrayList<>();

        /** Adds {@code f} as the next node; whether it (and all below) compiles. */
        boolean add(TexturedForm f, boolean unionMember) {
            int node = op.size();
            op.add(LEAF);
            first.add(0);
            count.add(0);
            leafOf.add(-1);
            Bounds b = f.bounds();
            bounds.add(b);
            tested.add(false);
            if (f instanceof BasicTexturedForm) {
                BasicTexturedForm t = (BasicTexturedForm) f;
                if (!t.isBasic()) {
                    return false;
                }
                if (kindOf(t.getForm()) < 0) {
                    return false; // a form of the user's, or a torus
                }
                leafOf.set(node, forms.size());
                forms.add((BasicForm) t.getForm());
                in.add(t.getTextureIn());
                out.add(t.getTextureOut());
                tested.set(node, unionMember && !CompositeForm.isAllSpace(b));
                return true;
            }
            if (f instanceof Complement) {
                op.set(node, COMPLEMENT);
                // a complement is all space: a union never tests its box
                return addChildren(node, List.of(((Complement) f).getTexturedForm()), false);
            }
            if (f instanceof Union) {
                Union u = (Union) f;
                if (u.index() != null || u.hasRepeats()) {
                    return false; // its members in the index's order, or shared: the object tree
                }
                op.set(node, UNION);
                tested.set(node, unionMember && !CompositeForm.isAllSpace(b));
                return addChildren(node, u.getTexturedForms(), true);
            }
            if (f instanceof Intersection) {
                Intersection x = (Intersection) f;
                if (x.hasRepeats()) {
                    return false;
                }
                op.set(node, INTERSECTION);
                tested.set(node, !CompositeForm.isAllSpace(b)); // its own box, and as a union's member the same
                return addChildren(node, x.getTexturedForms(), false);
            }
            return false; // a textured form of the user's
        }

        private boolean addChildren(int node, List<TexturedForm> members, boolean ofUnion) {
            // Children are added after their parent; their node indices go in a run of kids.
            int[] ids = new int[members.size()];
            for (int i = 0; i < ids.length; i++) {
                ids[i] = op.size();
                if (!add(members.get(i), ofUnion)) {
                    return false;
                }
            }
            first.set(node, kids.size());
            count.set(node, ids.length);
            for (int id : ids) {
                kids.add(id);
            }
            return true;
        }
    }

    /**
     * The nearest boundary point before {@code tMax}, as {@link CompositeForm#nearestHit}
     * finds it from the root's own box test on.
     *
     * @return 1 when found (in {@code hit}), 0 when there is none, {@link #UNDECIDED} when
     *         crossings tie before the answer
     */
    int nearestHit(Ray ray, double tMax, IntersectionState state, Hit hit) {
        Point3D o = ray.getOrigin();
        double ox = o.getX();
        double oy = o.getY();
        double oz = o.getZ();
        double rdx = ray.getDirectionX();
        double rdy = ray.getDirectionY();
        double rdz = ray.getDirectionZ();
        double[] ts = state.compiledTimes(2 * forms.length);
        int[] ls = state.compiledLeaves(2 * forms.length);
        int n = collect(ray, tMax, ox, oy, oz, rdx, rdy, rdz, state.roots(2), ts, ls);
        for (int i = 1; i < n; i++) {
            double t = ts[i];
            int l = ls[i];
            int j = i - 1;
            while (j >= 0 && ts[j] > t) {
                ts[j + 1] = ts[j];
                ls[j + 1] = ls[j];
                j--;
            }
            ts[j + 1] = t;
            ls[j + 1] = l;
        }
        for (int i = 0; i < n; i++) {
            double t = ts[i];
            if (i + 1 < n && ts[i + 1] == t) {
                return UNDECIDED; // several leaves through one point: the object tree groups them
            }
            double x = ox + t * rdx;
            double y = oy + t * rdy;
            double z = oz + t * rdz;
            int l = ls[i];
            if (!alone[l]) {
                return UNDECIDED; // its form is on other leaves too: they may supply the point
            }
            int r = pathBoundary(l, x, y, z);
            if (r >= 0) {
                int leaf = r >> 1;
                hit.setSurface(forms[leaf], in[leaf], out[leaf], (r & 1) != 0);
                hit.setT(t);
                return 1;
            }
        }
        return 0;
    }

    /**
     * Appends the crossings of the leaves whose boxes the ray meets; their count. A leaf that
     * the ray starts on, or may start on a twin of (the same {@link BasicForm#surfaceHash}),
     * gives {@link BasicForm#intersections}, the acne rule; any other its
     * {@link BasicForm#roots} in {@code (0, tMax)}, which is what that method gives it.
     */
    private int collect(Ray ray, double tMax, double ox, double oy, double oz, double dx, double dy, double dz,
            double[] roots, double[] ts, int[] ls) {
        double ix = 1 / dx;
        double iy = 1 / dy;
        double iz = 1 / dz;
        Surface start = ray.getOriginSurface();
        boolean fromForm = start instanceof BasicForm;
        int startHash = fromForm ? ((BasicForm) start).surfaceHash() : 0;
        int n = 0;
        int nodes = op.length;
        for (int e = 0; e < nodes;) {
            if (tested[e] && !Bvh.meetsBox(box, 6 * e, ox, oy, oz, ix, iy, iz, tMax)) {
                e = end[e]; // none of its leaves' boundary lies along the ray
                continue;
            }
            int l = leafOf[e++];
            if (l < 0) {
                continue;
            }
            BasicForm f = forms[l];
            int k;
            if (start == f || (fromForm && f.surfaceHash() == startHash)) {
                k = f.intersections(ray, tMax, roots);
            } else {
                switch (kind[l]) {
                    case PLANE:
                        k = ((Plane) f).roots(ox, oy, oz, dx, dy, dz, roots);
                        break;
                    case SPHERE:
                        k = ((Sphere) f).roots(ox, oy, oz, dx, dy, dz, roots);
                        break;
                    case CYLINDER:
                        k = ((Cylinder) f).roots(ox, oy, oz, dx, dy, dz, roots);
                        break;
                    default:
                        k = ((Cone) f).roots(ox, oy, oz, dx, dy, dz, roots);
                        break;
                }
            }
            for (int i = 0; i < k; i++) {
                double t = roots[i];
                if (t > 0 && t < tMax) {
                    ts[n] = t;
                    ls[n++] = l;
                }
            }
        }
        return n;
    }

    /**
     * Whether a point of leaf {@code on}'s form, a form on no other leaf, is on the tree's
     * boundary, as {@link TexturedForm#boundary} answers: only the path from the root to that
     * leaf can supply the point, so the answer is the conjunction of its ancestors' tests of
     * their other members (a union's: none strictly contains it; an intersection's: all
     * contain it), and the flip is the parity of the complements on the path.
     *
     * @return {@code on << 1 | flip}, or -1 when the point is not on the boundary
     */
    private int pathBoundary(int on, double x, double y, double z) {
        BasicForm f = forms[on];
        for (int p = pathFirst[on], end = pathFirst[on + 1]; p < end; p++) {
            int a = pathNode[p];
            int c = pathChild[p];
            if (op[a] == UNION ? othersStrictlyContain(a, c, x, y, z, f) : !othersContain(a, c, x, y, z, f)) {
                return -1;
            }
        }
        return on << 1 | flips[on];
    }

    private boolean othersStrictlyContain(int e, int except, double x, double y, double z, FormSet on) {
        for (int c = first[e], end = c + count[e]; c < end; c++) {
            if (c != except && contains(kids[c], x, y, z, on, true)) {
                return true;
            }
        }
        return false;
    }

    private boolean othersContain(int e, int except, double x, double y, double z, FormSet on) {
        for (int c = first[e], end = c + count[e]; c < end; c++) {
            if (c != except && !contains(kids[c], x, y, z, on, false)) {
                return false;
            }
        }
        return true;
    }

    /**
     * Containment by node {@code e}, as {@link TexturedForm#contains(double, double, double,
     * FormSet)} answers it, or {@link TexturedForm#strictlyContains(double, double, double,
     * FormSet)} when {@code strict}: a union holds a point one of its members holds, an
     * intersection one all hold, a complement's closed set is the outside of its member's
     * open one and the other way round.
     */
    boolean contains(int e, double x, double y, double z, FormSet on, boolean strict) {
        byte o = op[e];
        if (o == LEAF) {
            return leafContains(leafOf[e], x, y, z, on, strict);
        }
        if (o == COMPLEMENT) {
            return !contains(kids[first[e]], x, y, z, on, !strict);
        }
        boolean union = o == UNION;
        for (int c = first[e], end = c + count[e]; c < end; c++) {
            if (contains(kids[c], x, y, z, on, strict) == union) {
                return union; // a union's first member holding it, an intersection's first not
            }
        }
        return !union;
    }

    private boolean leafContains(int l, double x, double y, double z, FormSet on, boolean strict) {
        switch (kind[l]) {
            case PLANE:
                Plane p = (Plane) forms[l];
                return strict ? p.strictlyContains(x, y, z, on) : p.contains(x, y, z, on);
            case SPHERE:
                Sphere s = (Sphere) forms[l];
                return strict ? s.strictlyContains(x, y, z, on) : s.contains(x, y, z, on);
            case CYLINDER:
                Cylinder c = (Cylinder) forms[l];
                return strict ? c.strictlyContains(x, y, z, on) : c.contains(x, y, z, on);
            default:
                Cone k = (Cone) forms[l];
                return strict ? k.strictlyContains(x, y, z, on) : k.contains(x, y, z, on);
        }
    }
}
