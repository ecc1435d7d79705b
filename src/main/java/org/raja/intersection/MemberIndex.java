package org.raja.intersection;

import org.raja.shape.Bounds;

/**
 * The acceleration structure of a list of members (the solids of an aggregate, the
 * textured forms of a union): members with finite bounds go in a {@link Bvh}; unbounded
 * ones (planes, infinite cylinders and cones, complements) are kept on the side and always
 * visited. Members with empty bounds hold nothing and are never visited. Immutable and
 * thread-safe.
 *
 * <p>Two queries, both allocation-free once warm:
 * <ul>
 * <li>along a ray, through a {@link Traversal} borrowed from the calling thread's
 *     {@link IntersectionState} and closed once, by try-with-resources:
 * <pre>{@code
 * try (MemberIndex.Traversal t = index.open(state, ox, oy, oz, 1 / dx, 1 / dy, 1 / dz)) {
 *     for (int m; (m = t.next(tMax)) >= 0; ) {
 *         ... intersect member m, maybe lower tMax ...
 *     }
 * }
 * }</pre>
 * </li>
 * <li>at a point, with no scratch state at all: the position returned by {@link #firstAt}
 *     and {@link #nextAt} is the whole iteration, so queries nest freely:
 * <pre>{@code
 * for (int p = index.firstAt(x, y, z, true); p >= 0; p = index.nextAt(p, x, y, z, true)) {
 *     int m = index.memberAt(p);
 *     ...
 * }
 * }</pre>
 * </li>
 * </ul>
 */
public final class MemberIndex {
    private final int[] unbounded;
    private final Bvh bvh;
    private final int[] bvhMember;
    private final int[] bvhItem;     // each member's item in the BVH, or -1
    // isolation[m]: 0 not asked yet, ISOLATED when no other bounded member's box meets m's box
    // (so that a point on m's boundary can only be inside unbounded members, or m itself),
    // OVERLAPPED otherwise. Asked of the members a ray hits only (few of a big scene's), and
    // written racily: every thread computes the same value, and a byte is never torn.
    private final byte[] isolation;
    private final Bounds bounds;
    /** The most bounded members a ray visits without the hierarchy, by entry distance. */
    static final int FLAT = 16;
    /** The boxes of the bounded members (6 per member, in {@link #bvhMember}'s order) when at most {@link #FLAT}, else null. */
    private final double[] flat;
    private static final byte ISOLATED = 1;
    private static final byte OVERLAPPED = 2;

    /**
     * @param bounds the bounds of each member
     */
    public MemberIndex(Bounds[] bounds) {
        int n = bounds.length;
        // the union of the bounds, as Bounds.union gives it, without a box per member
        Bounds only = Bounds.EMPTY;
        int nonEmpty = 0;
        double x0 = Double.POSITIVE_INFINITY;
        double y0 = Double.POSITIVE_INFINITY;
        double z0 = Double.POSITIVE_INFINITY;
        double x1 = Double.NEGATIVE_INFINITY;
        double y1 = Double.NEGATIVE_INFINITY;
        double z1 = Double.NEGATIVE_INFINITY;
        int[] free = new int[n];
        int nf = 0;
        int[] boxed = new int[n];
        double[] boxes = new double[6 * n]; // of the members with finite bounds, for the hierarchy
        int nb = 0;
        this.bvhItem = new int[n];
        for (int i = 0; i < n; i++) {
            Bounds b = bounds[i];
            bvhItem[i] = -1;
            double ax = b.getMinX();
            double ay = b.getMinY();
            double az = b.getMinZ();
            double bx = b.getMaxX();
            double by = b.getMaxY();
            double bz = b.getMaxZ();
            if (ax > bx || ay > by || az > bz) {
                continue; // empty
            }
            only = b;
            nonEmpty++;
            x0 = Math.min(x0, ax);
            y0 = Math.min(y0, ay);
            z0 = Math.min(z0, az);
            x1 = Math.max(x1, bx);
            y1 = Math.max(y1, by);
            z1 = Math.max(z1, bz);
            // finite: v - v is 0 for a finite v and NaN for an infinite one
            if (ax - ax == 0 && ay - ay == 0 && az - az == 0 && bx - bx == 0 && by - by == 0 && bz - bz == 0) {
                bvhItem[i] = nb;
                boxed[nb] = i;
                int at = 6 * nb++;
                boxes[at] = ax;
                boxes[at + 1] = ay;
                boxes[at + 2] = az;
                boxes[at + 3] = bx;
                boxes[at + 4] = by;
                boxes[at + 5] = bz;
            } else {
                free[nf++] = i;
            }
        }
        this.bounds = nonEmpty <= 1 ? only : new Bounds(x0, y0, z0, x1, y1, z1);
        this.unbounded = java.util.Arrays.copyOf(free, nf);
        this.bvhMember = java.util.Arrays.copyOf(boxed, nb);
        // a few boxes: a ray tests them all and visits them by entry distance (the hierarchy,
        // which permutes its copy, still answers the point queries)
        this.flat = nb > 0 && nb <= FLAT ? java.util.Arrays.copyOf(boxes, 6 * nb) : null;
        this.bvh = nb == 0 ? null : new Bvh(boxes, nb);
        this.isolation = new byte[n];
    }

    /** @return the union of the members' bounds */
    public Bounds bounds() {
        return bounds;
    }

    /**
     * Whether no other bounded member's box meets this member's own. Found by a query of the
     * hierarchy the first time a member is asked (a render asks it of the members its rays hit
     * only), then kept; safe from any thread.
     *
     * @param m a member
     * @return whether no other bounded member's box meets its own
     */
    public boolean isIsolated(int m) {
        byte known = isolation[m];
        if (known == 0) {
            int item = bvhItem[m];
            known = item >= 0 && !bvh.overlapsAnother(item) ? ISOLATED : OVERLAPPED;
            isolation[m] = known;
        }
        return known == ISOLATED;
    }

    /**
     * Opens a traversal of the members a ray may meet: the unbounded ones first, then
     * those of the hierarchy, nearest boxes first.
     *
     * @param state the calling thread's scratch space, which lends the traversal
     * @param ox ray origin x
     * @param oy ray origin y
     * @param oz ray origin z
     * @param ix inverse direction x
     * @param iy inverse direction y
     * @param iz inverse direction z
     * @return the traversal, to close once (try-with-resources) before the traversals
     *         opened before it
     */
    public Traversal open(IntersectionState state, double ox, double oy, double oz, double ix, double iy,
            double iz) {
        Traversal t = state.openTraversal();
        t.start(this, ox, oy, oz, ix, iy, iz);
        return t;
    }

    /**
     * Starts a point query: the members whose bounds may hold the point. Those are every
     * unbounded member, in order, then (when {@code boundedToo}) the bounded members of
     * each hierarchy leaf whose box holds the point, which include all those whose own
     * box holds it. Members with empty bounds are never returned.
     *
     * @param x point x
     * @param y point y
     * @param z point z
     * @param boundedToo whether to include the bounded members
     * @return the first position, for {@link #memberAt} and {@link #nextAt}, or -1 if none
     */
    public int firstAt(double x, double y, double z, boolean boundedToo) {
        if (unbounded.length > 0) {
            return 0;
        }
        return boundedToo ? bvhFirstAt(x, y, z) : -1;
    }

    /**
     * @param position a position of {@link #firstAt} or {@link #nextAt} for the same point
     *        and the same {@code boundedToo}
     * @param x point x
     * @param y point y
     * @param z point z
     * @param boundedToo whether to include the bounded members
     * @return the next position of the point query, or -1 at the end
     */
    public int nextAt(int position, double x, double y, double z, boolean boundedToo) {
        int u = unbounded.length;
        if (position < u - 1) {
            return position + 1;
        }
        if (!boundedToo) {
            return -1;
        }
        if (position == u - 1) {
            return bvhFirstAt(x, y, z);
        }
        int next = bvh.nextAt(position - u, x, y, z);
        return next < 0 ? -1 : u + next;
    }

    /**
     * @param position a position of {@link #firstAt} or {@link #nextAt}
     * @return the member there
     */
    public int memberAt(int position) {
        int u = unbounded.length;
        return position < u ? unbounded[position] : bvhMember[bvh.itemAt(position - u)];
    }

    private int bvhFirstAt(double x, double y, double z) {
        int first = bvh == null ? -1 : bvh.firstAt(x, y, z);
        return first < 0 ? -1 : unbounded.length + first;
    }

    /**
     * A traversal of the members a ray may meet, opened by {@link MemberIndex#open}. Each
     * {@link IntersectionState} keeps a stack of them, reused from ray to ray: a traversal
     * opened while another is open (a member that is itself an aggregate or a union) is
     * the next one on that stack. Closing is checked: closing a traversal twice, or before
     * one opened after it, throws {@link IllegalStateException}, and so does asking a
     * closed traversal for a member.
     */
    public static final class Traversal implements AutoCloseable {
        private final IntersectionState owner;
        private MemberIndex index;
        private int[] cursor = new int[0];
        private int nextUnbounded;
        private double ox;
        private double oy;
        private double oz;
        private double ix;
        private double iy;
        private double iz;
        // a flat index's boxes the ray meets: entry distances and positions in bvhMember,
        // by distance (ties: position), and the next to give
        private final double[] entry = new double[FLAT];
        private final int[] byEntry = new int[FLAT];
        private int met;
        private int nextMet;

        Traversal(IntersectionState owner) {
            this.owner = owner;
        }

        private void start(MemberIndex index, double ox, double oy, double oz, double ix, double iy, double iz) {
            this.index = index;
            this.ox = ox;
            this.oy = oy;
            this.oz = oz;
            this.ix = ix;
            this.iy = iy;
            this.iz = iz;
            nextUnbounded = 0;
            double[] flat = index.flat;
            if (flat != null) {
                met = 0;
                nextMet = 0;
                for (int k = 0, n = flat.length / 6; k < n; k++) {
                    double t = Bvh.entry(flat, 6 * k, ox, oy, oz, ix, iy, iz, Double.POSITIVE_INFINITY);
                    if (t >= 0) {
                        int at = met++;
                        while (at > 0 && entry[at - 1] > t) {
                            entry[at] = entry[at - 1];
                            byEntry[at] = byEntry[at - 1];
                            at--;
                        }
                        entry[at] = t;
                        byEntry[at] = k;
                    }
                }
                return;
            }
            Bvh bvh = index.bvh;
            if (bvh != null) {
                if (cursor.length < bvh.cursorSize()) {
                    cursor = new int[bvh.cursorSize()];
                }
                bvh.open(cursor);
            }
        }

        /** @return whether the traversal is open */
        boolean isOpen() {
            return index != null;
        }

        /**
         * @param limit the current bound on the distance
         * @return the next member, or -1 at the end
         * @throws IllegalStateException when the traversal is closed
         */
        public int next(double limit) {
            MemberIndex x = index;
            if (x == null) {
                throw new IllegalStateException("member traversal used after it was closed");
            }
            int u = nextUnbounded;
            if (u < x.unbounded.length) {
                nextUnbounded = u + 1;
                return x.unbounded[u];
            }
            if (x.flat != null) {
                // the box meets the ray before the bound of now (as Bvh.next asks), and the
                // boxes after it enter later still
                if (nextMet < met && entry[nextMet] <= limit) {
                    return x.bvhMember[byEntry[nextMet++]];
                }
                nextMet = met;
                return -1;
            }
            if (x.bvh == null) {
                return -1;
            }
            int item = x.bvh.next(cursor, ox, oy, oz, ix, iy, iz, limit);
            return item < 0 ? -1 : x.bvhMember[item];
        }

        /**
         * Gives the traversal back to its state.
         *
         * @throws IllegalStateException when it is already closed, or a traversal opened
         *         after it is still open
         */
        @Override
        public void close() {
            if (index == null) {
                throw new IllegalStateException("member traversal closed twice");
            }
            owner.closeTraversal(this);
            index = null;
        }
    }
}
