package org.raja.intersection;

import java.util.ArrayList;
import java.util.List;
import org.raja.shape.Bounds;

/**
 * The acceleration structure of a list of members (the solids of an aggregate, the
 * textured forms of a union): members with finite bounds go in a {@link Bvh}; unbounded
 * ones (planes, infinite cylinders and cones, complements) are kept on the side and always
 * visited. Members with empty bounds hold nothing and are never visited. Immutable and
 * thread-safe. Iteration along a ray keeps its state on the caller's
 * {@link IntersectionState}; a point query needs none: the position returned by
 * {@link #firstAt} and {@link #nextAt} is the whole iteration, so queries nest freely.
 */
public final class MemberIndex {
    private final int[] unbounded;
    private final Bvh bvh;
    private final int[] bvhMember;
    // isolated[m]: no other bounded member's box meets m's box, so a point on m's boundary
    // can only be inside unbounded members (or m itself).
    private final boolean[] isolated;
    private final Bounds bounds;

    /**
     * @param bounds the bounds of each member
     */
    public MemberIndex(Bounds[] bounds) {
        int n = bounds.length;
        Bounds all = Bounds.EMPTY;
        List<Integer> free = new ArrayList<>();
        List<Integer> boxed = new ArrayList<>();
        List<Bounds> boxes = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            Bounds b = bounds[i];
            all = all.union(b);
            if (b.isEmpty()) {
                continue;
            }
            if (b.isFinite()) {
                boxed.add(i);
                boxes.add(b);
            } else {
                free.add(i);
            }
        }
        this.bounds = all;
        this.unbounded = free.stream().mapToInt(Integer::intValue).toArray();
        this.bvhMember = boxed.stream().mapToInt(Integer::intValue).toArray();
        this.bvh = boxed.isEmpty() ? null : new Bvh(boxes.toArray(new Bounds[0]));
        this.isolated = new boolean[n];
        if (bvh != null) {
            int[] overlaps = bvh.overlapCounts();
            for (int k = 0; k < bvhMember.length; k++) {
                isolated[bvhMember[k]] = overlaps[k] == 0;
            }
        }
    }

    /** @return the union of the members' bounds */
    public Bounds bounds() {
        return bounds;
    }

    /**
     * @param m a member
     * @return whether no other bounded member's box meets its own
     */
    public boolean isIsolated(int m) {
        return isolated[m];
    }

    /**
     * Opens an iteration over the members a ray may meet: the unbounded ones first, then
     * those of the hierarchy, nearest boxes first.
     *
     * @param state the calling thread's scratch space
     * @return the cursor, to release with {@code state.releaseInts(cursor)}
     */
    public int open(IntersectionState state) {
        int c = state.pushInts(1);
        state.ints()[c] = 0;
        if (bvh != null) {
            bvh.open(state); // at c + 1
        }
        return c;
    }

    /**
     * @param state the calling thread's scratch space
     * @param c a cursor of {@link #open}
     * @param ox ray origin x
     * @param oy ray origin y
     * @param oz ray origin z
     * @param ix inverse direction x
     * @param iy inverse direction y
     * @param iz inverse direction z
     * @param limit the current bound on the distance
     * @return the next member, or -1 at the end
     */
    public int next(IntersectionState state, int c, double ox, double oy, double oz, double ix, double iy,
            double iz, double limit) {
        int u = state.ints()[c];
        if (u < unbounded.length) {
            state.ints()[c] = u + 1;
            return unbounded[u];
        }
        if (bvh == null) {
            return -1;
        }
        int item = bvh.next(state, c + 1, ox, oy, oz, ix, iy, iz, limit);
        return item < 0 ? -1 : bvhMember[item];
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
}
