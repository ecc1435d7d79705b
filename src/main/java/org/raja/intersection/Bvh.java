package org.raja.intersection;

import java.util.Arrays;
import org.raja.shape.Bounds;

/**
 * A bounding volume hierarchy over items with finite {@link Bounds}, built with the
 * surface area heuristic over binned centroids and stored in flat arrays (after Sunflow
 * and pbrt). Immutable and thread-safe. A ray traversal keeps its stack in an {@code int[]}
 * the caller owns (of {@link #cursorSize} ints), so that it allocates nothing:
 *
 * <pre>{@code
 * int[] cursor = new int[bvh.cursorSize()]; // once, then reused
 * bvh.open(cursor);
 * for (int item; (item = bvh.next(cursor, ox, oy, oz, 1 / dx, 1 / dy, 1 / dz, tMax)) >= 0; ) {
 *     ... intersect item, maybe lower tMax ...
 * }
 * }</pre>
 *
 * A point query needs no state at all: {@link #firstAt} and {@link #nextAt} walk the
 * hierarchy through precomputed escape links and return positions ({@link #itemAt} gives
 * the item there).
 *
 * Box tests are conservative (the far distance is widened by a few ulps, pbrt's rule), so
 * the hierarchy never hides a hit that the item itself would report.
 */
public final class Bvh {
    private static final int BINS = 16;
    private static final int MAX_LEAF = 4;
    private static final double WIDEN = 1 + 2 * (3 * 0x1p-53 / (1 - 3 * 0x1p-53));
    // Cursor layout: [sp, then the stack]. Entries >= 0 are nodes,
    // entries < 0 are item slots (-slot - 1) of a leaf whose box the ray met.
    private static final int HEADER = 1;

    private final double[] box;     // 6 per node
    private final int[] first;      // interior: index of the second child (the first is n + 1); leaf: first item slot
    private final int[] count;      // 0 for an interior node
    private final byte[] axis;      // split axis of an interior node
    private final int[] items;
    private final int depth;
    private final double[] slotBoxes; // 6 per item slot: the box of items[slot], in leaf order
    private final int[] slotOf;       // the slot of each item
    // escape[e]: the node a depth-first walk visiting right children first goes to once
    // the subtree of e is done (-1 after the root's).
    private final int[] escape;
    private final int[] leafOf;       // the leaf holding each item slot

    /**
     * Builds the hierarchy.
     *
     * @param bounds the bounds of each item, all finite
     * @throws IllegalArgumentException when a bound is not finite
     */
    public Bvh(Bounds[] bounds) {
        this(boxesOf(bounds), bounds.length);
    }

    private static double[] boxesOf(Bounds[] bounds) {
        int n = bounds.length;
        double[] b = new double[6 * n];
        for (int i = 0; i < n; i++) {
            Bounds x = bounds[i];
            if (!x.isFinite()) {
                throw new IllegalArgumentException("item " + i + " has unbounded bounds " + x);
            }
            b[6 * i] = x.getMinX();
            b[6 * i + 1] = x.getMinY();
            b[6 * i + 2] = x.getMinZ();
            b[6 * i + 3] = x.getMaxX();
            b[6 * i + 4] = x.getMaxY();
            b[6 * i + 5] = x.getMaxZ();
        }
        return b;
    }

    /**
     * Builds the hierarchy over boxes given as arrays, which it keeps (permuted into leaf order).
     *
     * @param b the boxes of the items, 6 per item (min x, y, z, max x, y, z), all finite; only
     *        the first {@code 6 n} values are read (and permuted)
     * @param n the number of items
     */
    Bvh(double[] b, int n) {
        double[] c = new double[3 * n];
        for (int i = 0; i < n; i++) {
            for (int k = 0; k < 3; k++) {
                c[3 * i + k] = 0.5 * (b[6 * i + k] + b[6 * i + 3 + k]);
            }
        }
        Builder builder = new Builder(b, c, n);
        this.items = builder.order;
        this.slotBoxes = b; // permuted by the build into leaf order
        this.slotOf = new int[n];
        for (int slot = 0; slot < n; slot++) {
            slotOf[items[slot]] = slot;
        }
        this.box = Arrays.copyOf(builder.box, 6 * builder.nodes);
        this.first = Arrays.copyOf(builder.first, builder.nodes);
        this.count = Arrays.copyOf(builder.count, builder.nodes);
        this.axis = Arrays.copyOf(builder.axis, builder.nodes);
        this.depth = builder.maxDepth;
        int nodes = count.length;
        this.escape = new int[nodes];
        this.leafOf = new int[items.length];
        if (nodes > 0) {
            escape[0] = -1;
        }
        for (int e = 0; e < nodes; e++) {
            // Nodes are in preorder: a parent's escape is known before its children's.
            if (count[e] > 0) {
                for (int k = 0; k < count[e]; k++) {
                    leafOf[first[e] + k] = e;
                }
            } else if (items.length > 0) {
                escape[first[e]] = e + 1;
                escape[e + 1] = escape[e];
            }
        }
    }

    /** @return the number of items */
    public int size() {
        return items.length;
    }

    /** @return the number of nodes */
    public int nodes() {
        return count.length;
    }

    /** @return the length of the {@code int[]} a ray traversal needs */
    public int cursorSize() {
        return HEADER + depth + 2 + MAX_LEAF + 1;
    }

    /**
     * Starts a traversal along a ray.
     *
     * @param cursor the caller's traversal stack, at least {@link #cursorSize} long
     */
    public void open(int[] cursor) {
        cursor[0] = 0;
        if (items.length > 0) {
            cursor[HEADER] = 0;
            cursor[0] = 1;
        }
    }

    /**
     * The next item of the traversal: one whose own box (not only its leaf's) the ray meets
     * before {@code tMax}, tested when it is returned, so that a bound lowered since its leaf
     * was met is used. Each item is returned at most once per traversal.
     *
     * @param s the traversal stack passed to {@link #open}
     * @param ox ray origin x
     * @param oy ray origin y
     * @param oz ray origin z
     * @param ix inverse of the direction's x
     * @param iy inverse of the direction's y
     * @param iz inverse of the direction's z
     * @param tMax the current bound on the distance
     * @return the next item whose box the ray meets before {@code tMax}, or -1 at the end
     */
    public int next(int[] s, double ox, double oy, double oz, double ix, double iy, double iz, double tMax) {
        final int cursor = 0;
        int sp = s[cursor];
        while (sp > 0) {
            int e = s[cursor + HEADER + --sp];
            if (e < 0) {
                // An item of a leaf whose box the ray met: its own box, at the bound of now
                // (which the caller may have lowered since the leaf), before the item itself.
                int slot = -e - 1;
                if (meets(slotBoxes, 6 * slot, ox, oy, oz, ix, iy, iz, tMax)) {
                    s[cursor] = sp;
                    return items[slot];
                }
                continue;
            }
            if (!meets(box, 6 * e, ox, oy, oz, ix, iy, iz, tMax)) {
                continue;
            }
            int cnt = count[e];
            if (cnt > 0) {
                int f = first[e];
                for (int k = cnt - 1; k >= 0; k--) {
                    s[cursor + HEADER + sp++] = -(f + k) - 1;
                }
            } else {
                // Visit the near child first: push it last.
                boolean negative = (axis[e] == 0 ? ix : axis[e] == 1 ? iy : iz) < 0;
                int left = e + 1;
                int right = first[e];
                s[cursor + HEADER + sp++] = negative ? left : right;
                s[cursor + HEADER + sp++] = negative ? right : left;
            }
        }
        s[cursor] = 0;
        return -1;
    }

    /**
     * The slab test of a box (a node's or an item's: six numbers of {@code box} from
     * {@code o}): the parameter interval of the ray within each axis's slab, intersected over
     * the three axes. The three axes are unrolled on purpose (the
     * blocks repeat but for the axis): this is the innermost loop of every traversal, and
     * the unrolled form keeps it free of array indexing by axis and of calls.
     */
    /**
     * Whether a ray meets a box before {@code tMax}, by the same conservative slab test as
     * the hierarchy's own nodes (the far distance widened by a few ulps), so that a shape
     * inside the box is never skipped for a hit it would report. For the boxes of
     * constructive geometry's members: a ray that misses a member's box meets none of its
     * boundary.
     *
     * @param box six numbers from {@code o}: min x, y, z, then max x, y, z
     * @param o the offset of the box in {@code box}
     * @param ox ray origin x
     * @param oy ray origin y
     * @param oz ray origin z
     * @param ix 1 / direction x
     * @param iy 1 / direction y
     * @param iz 1 / direction z
     * @param tMax the exclusive bound on the distance
     * @return whether the ray may meet the box at a distance in [0, tMax]
     */
    public static boolean meetsBox(double[] box, int o, double ox, double oy, double oz, double ix, double iy,
            double iz, double tMax) {
        return meets(box, o, ox, oy, oz, ix, iy, iz, tMax);
    }

    private static boolean meets(double[] box, int o, double ox, double oy, double oz, double ix, double iy, double iz,
            double tMax) {
        return entry(box, o, ox, oy, oz, ix, iy, iz, tMax) >= 0;
    }

    /**
     * Where a ray enters a box before {@code tMax}, the far distance widened (the box test of
     * every traversal).
     *
     * @return the entry distance (at least 0), or -1 when the ray misses the box before {@code tMax}
     */
    static double entry(double[] box, int o, double ox, double oy, double oz, double ix, double iy, double iz,
            double tMax) {
        double tn = 0;
        double tf = tMax;
        double t0 = (box[o] - ox) * ix;
        double t1 = (box[o + 3] - ox) * ix;
        if (ix < 0) {
            double t = t0;
            t0 = t1;
            t1 = t;
        }
        t1 *= WIDEN;
        tn = t0 > tn ? t0 : tn;
        tf = t1 < tf ? t1 : tf;
        t0 = (box[o + 1] - oy) * iy;
        t1 = (box[o + 4] - oy) * iy;
        if (iy < 0) {
            double t = t0;
            t0 = t1;
            t1 = t;
        }
        t1 *= WIDEN;
        tn = t0 > tn ? t0 : tn;
        tf = t1 < tf ? t1 : tf;
        t0 = (box[o + 2] - oz) * iz;
        t1 = (box[o + 5] - oz) * iz;
        if (iz < 0) {
            double t = t0;
            t0 = t1;
            t1 = t;
        }
        t1 *= WIDEN;
        tn = t0 > tn ? t0 : tn;
        tf = t1 < tf ? t1 : tf;
        return tn <= tf ? tn : -1;
    }

    /**
     * Starts a point query: the items of the leaves whose box holds the point, leaf by
     * leaf in a depth-first order visiting right children first, items of a leaf in their
     * stored order. Needs no scratch state: the position returned is the whole iteration.
     *
     * @param x point x
     * @param y point y
     * @param z point z
     * @return the first position, for {@link #itemAt} and {@link #nextAt}, or -1 if none
     */
    public int firstAt(double x, double y, double z) {
        return items.length == 0 ? -1 : leafAt(0, x, y, z);
    }

    /**
     * @param position a position of {@link #firstAt} or {@link #nextAt} for the same point
     * @param x point x
     * @param y point y
     * @param z point z
     * @return the next position of the point query, or -1 at the end
     */
    public int nextAt(int position, double x, double y, double z) {
        int leaf = leafOf[position];
        if (position + 1 < first[leaf] + count[leaf]) {
            return position + 1;
        }
        return leafAt(escape[leaf], x, y, z);
    }

    /**
     * @param position a position of {@link #firstAt} or {@link #nextAt}
     * @return the item there
     */
    public int itemAt(int position) {
        return items[position];
    }

    /** From node e on, the first item slot of the next leaf whose box holds the point. */
    private int leafAt(int e, double x, double y, double z) {
        while (e >= 0) {
            int o = 6 * e;
            if (!(x >= box[o] && x <= box[o + 3] && y >= box[o + 1] && y <= box[o + 4] && z >= box[o + 2]
                    && z <= box[o + 5])) {
                e = escape[e];
            } else if (count[e] > 0) {
                return first[e];
            } else {
                e = first[e];
            }
        }
        return -1;
    }

    /**
     * For each item, whether another item's box meets its own (closed boxes: touching
     * counts). Each item queries the hierarchy with its box and stops at the first other
     * item it meets, so that the work is that of one descent per item plus the nodes whose
     * boxes meet an isolated item's box: near-linear, where counting every overlap was
     * quadratic for items that all overlap (50,000 solids sharing one form).
     *
     * @return the answers, indexed by item
     */
    public boolean[] overlapping() {
        return overlapping(new long[1]);
    }

    /**
     * {@link #overlapping()}, adding to {@code visits[0]} the number of nodes it visits (for
     * tests of its cost).
     *
     * @param visits a counter
     * @return the answers, indexed by item
     */
    boolean[] overlapping(long[] visits) {
        int n = items.length;
        boolean[] result = new boolean[n];
        int[] stack = new int[depth + 2];
        for (int i = 0; i < n; i++) {
            result[items[i]] = overlapsAt(i, stack, visits);
        }
        return result;
    }

    /**
     * Whether another item's box meets this item's own (closed boxes: touching counts): one
     * item's answer of {@link #overlapping()}, for callers that need few of them.
     *
     * @param item an item, in {@code 0..size()-1}
     * @return whether another item's box meets its box
     */
    public boolean overlapsAnother(int item) {
        return overlapsAt(slotOf[item], new int[depth + 2], new long[1]);
    }

    private boolean overlapsAt(int i, int[] stack, long[] visits) {
        double[] own = slotBoxes;
        int sp = 0;
        stack[sp++] = 0;
        int o = 6 * i;
        long visited = 0;
        boolean found = false;
        search:
        while (sp > 0) {
            int e = stack[--sp];
            visited++;
            if (disjoint(box, 6 * e, own, o)) {
                continue;
            }
            if (count[e] > 0) {
                for (int k = 0; k < count[e]; k++) {
                    int j = first[e] + k;
                    if (j != i && !disjoint(own, 6 * j, own, o)) {
                        found = true;
                        break search;
                    }
                }
            } else {
                stack[sp++] = e + 1;
                stack[sp++] = first[e];
            }
        }
        visits[0] += visited;
        return found;
    }

    private static boolean disjoint(double[] a, int i, double[] b, int j) {
        return a[i] > b[j + 3] || a[i + 3] < b[j] || a[i + 1] > b[j + 4] || a[i + 4] < b[j + 1]
                || a[i + 2] > b[j + 5] || a[i + 5] < b[j + 2];
    }

    /** The SAH builder. */
    /**
     * The binned SAH build. The item boxes and centroids are permuted in place with
     * {@code order}, so that every pass over a node's items reads memory in sequence, and a
     * node's box and centroid bounds come from its parent's bins and partition: one binning
     * pass and one partition pass per level.
     */
    private static final class Builder {
        final double[] b;   // 6 per position: the box of order[position]
        final double[] c;   // 3 per position: its centroid
        final int[] order;
        double[] box;
        int[] first;
        int[] count;
        byte[] axis;
        int nodes;
        int maxDepth;
        // A node's box (6 doubles) then the bounds of its items' centroids (6): the node being
        // built, its first and its second child.
        private final double[] cur = new double[12];
        private final double[] low = new double[12];
        private final double[] high = new double[12];
        // The second children waiting while the first ones are built: lo, hi, level, parent,
        // and their boxes and centroid bounds.
        private int[] todo = new int[4 * 32];
        private double[] todoBounds = new double[12 * 32];
        private int pending;
        // The split chosen by chooseSplit: the axis (-1 for none) and the first bin of the upper side.
        private int splitAxis;
        private int splitBin;

        Builder(double[] b, double[] c, int n) {
            this.b = b;
            this.c = c;
            this.order = new int[n];
            for (int i = 0; i < n; i++) {
                order[i] = i;
            }
            // a node per item to start with: leaves hold several items, and newNode grows the arrays
            int cap = Math.max(16, n);
            box = new double[6 * cap];
            first = new int[cap];
            count = new int[cap];
            axis = new byte[cap];
            if (n > 0) {
                build(n);
            }
        }

        private int newNode() {
            if (nodes == count.length) {
                int cap = 2 * nodes;
                box = Arrays.copyOf(box, 6 * cap);
                first = Arrays.copyOf(first, cap);
                count = Arrays.copyOf(count, cap);
                axis = Arrays.copyOf(axis, cap);
            }
            return nodes++;
        }

        /**
         * Builds the nodes in preorder, depth first, without recursion: a node's first child
         * is built next, its second waits on {@link #todo}.
         */
        private void build(int n) {
            bounds(0, n, cur);
            int lo = 0;
            int hi = n;
            int level = 1;
            while (true) {
                int node = newNode();
                maxDepth = Math.max(maxDepth, level);
                System.arraycopy(cur, 0, box, 6 * node, 6);
                if (hi - lo > MAX_LEAF) {
                    int mid = split(lo, hi, node);
                    waitFor(mid, hi, level + 1, node);
                    System.arraycopy(low, 0, cur, 0, 12);
                    hi = mid;
                    level++;
                    continue;
                }
                first[node] = lo;
                count[node] = hi - lo;
                if (pending == 0) {
                    return;
                }
                pending--;
                lo = todo[4 * pending];
                hi = todo[4 * pending + 1];
                level = todo[4 * pending + 2];
                first[todo[4 * pending + 3]] = nodes;
                System.arraycopy(todoBounds, 12 * pending, cur, 0, 12);
            }
        }

        /** Puts the second child of {@code parent} (items lo..hi, bounds in {@link #high}) on the waiting list. */
        private void waitFor(int lo, int hi, int level, int parent) {
            if (4 * pending == todo.length) {
                todo = Arrays.copyOf(todo, 2 * todo.length);
                todoBounds = Arrays.copyOf(todoBounds, 2 * todoBounds.length);
            }
            todo[4 * pending] = lo;
            todo[4 * pending + 1] = hi;
            todo[4 * pending + 2] = level;
            todo[4 * pending + 3] = parent;
            System.arraycopy(high, 0, todoBounds, 12 * pending, 12);
            pending++;
        }

        /**
         * Splits interior node {@code node} of items lo..hi (bounds in {@link #cur}): sets its
         * axis, orders its items and writes its children's bounds into {@link #low} and
         * {@link #high}.
         *
         * @return the first item position of the second child
         */
        private int split(int lo, int hi, int node) {
            binAll(lo, hi, cur);
            chooseSplit();
            int bestAxis = splitAxis;
            int mid;
            if (bestAxis < 0) {
                // All centroids coincide: split in the middle of the list.
                mid = (lo + hi) >>> 1;
                bestAxis = 0;
                bounds(lo, mid, low);
                bounds(mid, hi, high);
            } else {
                int bestSplit = splitBin;
                mid = partition(lo, hi, bestAxis, bestSplit);
                if (mid == lo || mid == hi) {
                    mid = (lo + hi) >>> 1;
                    bounds(lo, mid, low);
                    bounds(mid, hi, high);
                } else {
                    // the children's boxes: the unions of the bins on either side of the split
                    double[] binBox = this.binBox[bestAxis];
                    int[] binCount = this.binCount[bestAxis];
                    reset(low, 0);
                    reset(high, 0);
                    for (int k = 0; k < BINS; k++) {
                        if (binCount[k] > 0) {
                            growBox(k < bestSplit ? low : high, 0, binBox, k);
                        }
                    }
                }
            }
            axis[node] = (byte) bestAxis;
            count[node] = 0;
            return mid;
        }

        /**
         * The split of least surface area cost over the bins of {@link #binAll}, into
         * {@link #splitAxis} and {@link #splitBin}; axis -1 when no axis has extent.
         */
        private void chooseSplit() {
            int bestAxis = -1;
            int bestSplit = -1;
            double bestCost = Double.POSITIVE_INFINITY;
            double[] cb = cur;
            for (int a = 0; a < 3; a++) {
                double min = cb[6 + a];
                double extent = cb[9 + a] - min;
                if (!(extent > 0)) {
                    continue;
                }
                int[] binCount = this.binCount[a];
                double[] binBox = this.binBox[a];
                // The splits at the non-empty bins only: a split at an empty bin has the
                // same sides, so the same cost, as the next one up, which the sweep down
                // meets first and keeps (ties keep the first).
                int[] used = this.used;
                int m = 0;
                for (int k = 0; k < BINS; k++) {
                    if (binCount[k] > 0) {
                        used[m++] = k;
                    }
                }
                double[] leftArea = this.leftArea;
                int[] leftCount = this.leftCount;
                double[] acc = this.acc;
                reset(acc, 0);
                int cnt = 0;
                for (int u = 0; u < m; u++) {
                    leftArea[u] = area(acc); // the bins below used[u]
                    leftCount[u] = cnt;
                    growBox(acc, 0, binBox, used[u]);
                    cnt += binCount[used[u]];
                }
                reset(acc, 0);
                cnt = 0;
                for (int u = m - 1; u > 0; u--) {
                    int k = used[u];
                    growBox(acc, 0, binBox, k);
                    cnt += binCount[k];
                    double cost = leftArea[u] * leftCount[u] + area(acc) * cnt;
                    if (cost < bestCost) {
                        bestCost = cost;
                        bestAxis = a;
                        bestSplit = k;
                    }
                }
            }
            splitAxis = bestAxis;
            splitBin = bestSplit;
        }

        /**
         * Moves the items of lo..hi whose centroid falls in a bin below {@code split} along
         * {@code a} (of the bins of {@link #cur}) before the others, and writes the centroid
         * bounds of either side into {@link #low} and {@link #high}.
         *
         * @return the first position of the upper side
         */
        private int partition(int lo, int hi, int a, int split) {
            double min = cur[6 + a];
            double extent = cur[9 + a] - min;
            double[] low = this.low;
            double[] high = this.high;
            reset(low, 1);
            reset(high, 1);
            double[] c = this.c;
            int i = lo;
            int j = hi - 1;
            while (i <= j) {
                if (bin(c[3 * i + a], min, extent) < split) {
                    growPoint(low, 6, c, i);
                    i++;
                } else {
                    growPoint(high, 6, c, i);
                    swap(i, j);
                    j--;
                }
            }
            return i;
        }

        private void swap(int i, int j) {
            int t = order[i];
            order[i] = order[j];
            order[j] = t;
            double[] c = this.c;
            for (int d = 0; d < 3; d++) {
                double x = c[3 * i + d];
                c[3 * i + d] = c[3 * j + d];
                c[3 * j + d] = x;
            }
            double[] b = this.b;
            for (int d = 0; d < 6; d++) {
                double x = b[6 * i + d];
                b[6 * i + d] = b[6 * j + d];
                b[6 * j + d] = x;
            }
        }

        private static void growPoint(double[] a, int at, double[] c, int i) {
            for (int d = 0; d < 3; d++) {
                a[at + d] = Math.min(a[at + d], c[3 * i + d]);
                a[at + 3 + d] = Math.max(a[at + 3 + d], c[3 * i + d]);
            }
        }

        private static int bin(double v, double min, double extent) {
            int k = (int) (BINS * ((v - min) / extent));
            return k < 0 ? 0 : k >= BINS ? BINS - 1 : k;
        }

        private static void reset(double[] a, int k) {
            a[6 * k] = a[6 * k + 1] = a[6 * k + 2] = Double.POSITIVE_INFINITY;
            a[6 * k + 3] = a[6 * k + 4] = a[6 * k + 5] = Double.NEGATIVE_INFINITY;
        }

        private static void grow(double[] a, int k, double[] b, int i) {
            for (int d = 0; d < 3; d++) {
                a[6 * k + d] = Math.min(a[6 * k + d], b[6 * i + d]);
                a[6 * k + 3 + d] = Math.max(a[6 * k + 3 + d], b[6 * i + 3 + d]);
            }
        }

        private static void growBox(double[] acc, int at, double[] bins, int k) {
            for (int d = 0; d < 3; d++) {
                acc[at + d] = Math.min(acc[at + d], bins[6 * k + d]);
                acc[at + 3 + d] = Math.max(acc[at + 3 + d], bins[6 * k + 3 + d]);
            }
        }

        private static double area(double[] a) {
            double x = a[3] - a[0];
            double y = a[4] - a[1];
            double z = a[5] - a[2];
            return x < 0 ? 0 : x * y + y * z + z * x;
        }

        /** Scratch of {@link #build}: the bins per axis, the sweeps. */
        private final int[][] binCount = new int[3][BINS];
        private final double[][] binBox = new double[3][6 * BINS];
        private final int[] used = new int[BINS];
        private final double[] leftArea = new double[BINS];
        private final int[] leftCount = new int[BINS];
        private final double[] acc = new double[6];

        /** The box of the items at lo..hi into {@code out}, and the bounds of their centroids after it. */
        private void bounds(int lo, int hi, double[] out) {
            reset(out, 0);
            reset(out, 1);
            for (int i = lo; i < hi; i++) {
                for (int d = 0; d < 3; d++) {
                    out[d] = Math.min(out[d], b[6 * i + d]);
                    out[3 + d] = Math.max(out[3 + d], b[6 * i + 3 + d]);
                    out[6 + d] = Math.min(out[6 + d], c[3 * i + d]);
                    out[9 + d] = Math.max(out[9 + d], c[3 * i + d]);
                }
            }
        }

        /** Bins the items at lo..hi along every axis of positive centroid extent (the centroid bounds in {@code f}), in one pass. */
        private void binAll(int lo, int hi, double[] f) {
            int cbAt = 6;
            // a bin's box is set by its first item: an empty bin's box is never read
            for (int a = 0; a < 3; a++) {
                java.util.Arrays.fill(binCount[a], 0);
            }
            double x0 = f[cbAt];
            double y0 = f[cbAt + 1];
            double z0 = f[cbAt + 2];
            double ex = f[cbAt + 3] - x0;
            double ey = f[cbAt + 4] - y0;
            double ez = f[cbAt + 5] - z0;
            double[] c = this.c;
            double[] b = this.b;
            for (int i = lo; i < hi; i++) {
                if (ex > 0) {
                    put(0, bin(c[3 * i], x0, ex), b, i);
                }
                if (ey > 0) {
                    put(1, bin(c[3 * i + 1], y0, ey), b, i);
                }
                if (ez > 0) {
                    put(2, bin(c[3 * i + 2], z0, ez), b, i);
                }
            }
        }

        private void put(int a, int k, double[] b, int i) {
            if (binCount[a][k]++ == 0) {
                System.arraycopy(b, 6 * i, binBox[a], 6 * k, 6);
            } else {
                grow(binBox[a], k, b, i);
            }
        }
    }
}
