package org.raja.intersection;

import java.util.Arrays;
import org.raja.form.BasicForm;

/**
 * Per-thread scratch space of phase one: a buffer of roots, a stack of candidate hits
 * (distance and form) for constructive geometry, a stack of hit records for
 * aggregates, and a stack of {@link MemberIndex.Traversal}s lent by
 * {@link MemberIndex#open} and given back when closed. One instance per thread; not
 * thread-safe; reused for every ray so that the hot path allocates nothing once the
 * buffers have grown.
 */
public final class IntersectionState {
    private double[] roots = new double[8];
    private double[] candidateT = new double[32];
    private BasicForm[] candidateForm = new BasicForm[32];
    private int candidates;
    private Hit[] hits = new Hit[16];
    private int hitTop;
    private MemberIndex.Traversal[] traversals = new MemberIndex.Traversal[0];
    private int openTraversals;
    private final CoincidentForms coincident = new CoincidentForms();

    /** Creates empty scratch space. */
    public IntersectionState() {
        for (int i = 0; i < hits.length; i++) {
            hits[i] = new Hit();
        }
    }

    /**
     * @param size the number of roots a form may write
     * @return a buffer of at least that size, overwritten by the next call
     */
    public double[] roots(int size) {
        if (roots.length < size) {
            roots = new double[Math.max(size, 2 * roots.length)];
        }
        return roots;
    }

    private double[] compiledT = new double[16];
    private int[] compiledLeaf = new int[16];

    /**
     * For a compiled constructive tree: the distances of its crossings.
     *
     * @param size the most crossings the tree has
     * @return a buffer of at least that size, overwritten by the next tree
     */
    public double[] compiledTimes(int size) {
        if (compiledT.length < size) {
            compiledT = new double[Math.max(size, 2 * compiledT.length)];
        }
        return compiledT;
    }

    /**
     * For a compiled constructive tree: the leaf of each crossing.
     *
     * @param size the most crossings the tree has
     * @return a buffer of at least that size, overwritten by the next tree
     */
    public int[] compiledLeaves(int size) {
        if (compiledLeaf.length < size) {
            compiledLeaf = new int[Math.max(size, 2 * compiledLeaf.length)];
        }
        return compiledLeaf;
    }

    /** @return the reusable set of coincident forms of this thread */
    public CoincidentForms coincidentForms() {
        return coincident;
    }

    /** @return the current top of the candidate stack, to pass to {@link #releaseCandidates} */
    public int candidateMark() {
        return candidates;
    }

    /**
     * Pushes a candidate hit.
     *
     * @param t its distance
     * @param form the basic form it lies on
     */
    public void addCandidate(double t, BasicForm form) {
        if (candidates == candidateT.length) {
            candidateT = Arrays.copyOf(candidateT, 2 * candidates);
            candidateForm = Arrays.copyOf(candidateForm, 2 * candidates);
        }
        candidateT[candidates] = t;
        candidateForm[candidates] = form;
        candidates++;
    }

    /** @return the number of candidates on the stack */
    public int candidateTop() {
        return candidates;
    }

    /**
     * Sorts the candidates above a mark by increasing distance (stable).
     *
     * @param mark a value of {@link #candidateMark}
     */
    public void sortCandidates(int mark) {
        if (candidates - mark > 32) {
            mergeSort(mark, candidates);
            return;
        }
        for (int i = mark + 1; i < candidates; i++) {
            double t = candidateT[i];
            BasicForm f = candidateForm[i];
            int j = i - 1;
            while (j >= mark && candidateT[j] > t) {
                candidateT[j + 1] = candidateT[j];
                candidateForm[j + 1] = candidateForm[j];
                j--;
            }
            candidateT[j + 1] = t;
            candidateForm[j + 1] = f;
        }
    }

    private double[] sortT = new double[0];
    private BasicForm[] sortForm = new BasicForm[0];

    /** A stable bottom-up merge sort of the candidates in [lo, hi): O(k log k). */
    private void mergeSort(int lo, int hi) {
        int n = hi - lo;
        if (sortT.length < n) {
            sortT = new double[n];
            sortForm = new BasicForm[n];
        }
        double[] at = candidateT;
        BasicForm[] af = candidateForm;
        double[] bt = sortT;
        BasicForm[] bf = sortForm;
        int aOff = lo;
        int bOff = 0;
        for (int width = 1; width < n; width *= 2) {
            for (int left = 0; left < n; left += 2 * width) {
                int mid = Math.min(left + width, n);
                int right = Math.min(left + 2 * width, n);
                int i = left;
                int j = mid;
                for (int k = left; k < right; k++) {
                    if (i < mid && (j >= right || at[aOff + i] <= at[aOff + j])) {
                        bt[bOff + k] = at[aOff + i];
                        bf[bOff + k] = af[aOff + i++];
                    } else {
                        bt[bOff + k] = at[aOff + j];
                        bf[bOff + k] = af[aOff + j++];
                    }
                }
            }
            double[] tt = at;
            at = bt;
            bt = tt;
            BasicForm[] tf = af;
            af = bf;
            bf = tf;
            int to = aOff;
            aOff = bOff;
            bOff = to;
        }
        if (at != candidateT) {
            System.arraycopy(at, aOff, candidateT, lo, n);
            System.arraycopy(af, aOff, candidateForm, lo, n);
        }
        java.util.Arrays.fill(sortForm, null);
    }

    /**
     * @param i a candidate index
     * @return its distance
     */
    public double candidateT(int i) {
        return candidateT[i];
    }

    /**
     * @param i a candidate index
     * @return its form
     */
    public BasicForm candidateForm(int i) {
        return candidateForm[i];
    }

    /**
     * Pops the candidates above a mark.
     *
     * @param mark a value of {@link #candidateMark}
     */
    public void releaseCandidates(int mark) {
        for (int i = mark; i < candidates; i++) {
            candidateForm[i] = null;
        }
        candidates = mark;
    }

    /**
     * Reserves hit records on the stack.
     *
     * @param n how many
     * @return the index of the first, to pass to {@link #hit} and {@link #releaseHits}
     */
    public int pushHits(int n) {
        int base = hitTop;
        if (base + n > hits.length) {
            int old = hits.length;
            hits = Arrays.copyOf(hits, Math.max(base + n, 2 * old));
            for (int i = old; i < hits.length; i++) {
                hits[i] = new Hit();
            }
        }
        hitTop = base + n;
        return base;
    }

    /** @return the current top of the hit stack */
    public int hitTop() {
        return hitTop;
    }

    /**
     * @param i an index returned by {@link #pushHits} plus an offset
     * @return the record there
     */
    public Hit hit(int i) {
        return hits[i];
    }

    /**
     * Swaps two records of the stack (for sorting).
     *
     * @param i an index
     * @param j another index
     */
    public void swapHits(int i, int j) {
        Hit h = hits[i];
        hits[i] = hits[j];
        hits[j] = h;
    }

    /**
     * Releases the records from {@code base} upwards.
     *
     * @param base a value returned by {@link #pushHits}
     */
    public void releaseHits(int base) {
        hitTop = base;
    }

    // What an aggregate learnt of its members' nearest hits along the current ray: member,
    // its nearest hit's distance (infinite: none before the bound), the bound it was asked
    // with and, when it had one, a copy of the hit record itself (so that the priority walk
    // reuses it instead of asking the member again: asked twice per level, nested aggregates
    // cost 2^depth). A stack, like the others, so that nested aggregates keep their own.
    private int[] memoMember = new int[16];
    private double[] memoT = new double[16];
    private double[] memoBound = new double[16];
    private Hit[] memoHit = new Hit[16];
    private int memoTop;
    /** The most entries one aggregate's call keeps in the memo. */
    public static final int MEMO_LIMIT = 32;

    /** @return the top of the member memo, to pass to {@link #releaseMemo} and the lookups */
    public int memoMark() {
        return memoTop;
    }

    /**
     * Records what a member's nearest hit along the current ray was found to be, unless the
     * memo above {@code mark} already holds {@link #MEMO_LIMIT} entries (a lookup scans them,
     * so that a ray meeting thousands of members keeps the walk linear; a member left out is
     * only asked again).
     *
     * @param mark the value of {@link #memoMark} the caller's lookups will use
     * @param member the member
     * @param t the distance of its nearest hit, or infinity when it has none before {@code bound}
     * @param bound the exclusive bound it was asked with
     */
    public void memoPush(int mark, int member, double t, double bound) {
        if (!memoRoom(mark)) {
            return;
        }
        memoMember[memoTop] = member;
        memoT[memoTop] = t;
        memoBound[memoTop] = bound;
        if (memoHit[memoTop] != null) {
            memoHit[memoTop].setT(Double.NaN); // no record: see memoHit
        }
        memoTop++;
    }

    /**
     * Records a member's nearest hit as {@link #memoPush(int, int, double, double)} does, with
     * the record itself for {@link #memoHit}: the memo takes the record at {@code stackIndex}
     * of the hit stack, and a spare record takes its place there (its contents undefined, to
     * be overwritten), so that nothing is copied.
     *
     * @param mark the value of {@link #memoMark} the caller's lookups will use
     * @param member the member
     * @param stackIndex the index on the hit stack of its nearest hit before {@code bound}
     * @param bound the exclusive bound it was asked with
     */
    public void memoPushTaking(int mark, int member, int stackIndex, double bound) {
        if (!memoRoom(mark)) {
            return;
        }
        Hit h = hits[stackIndex];
        Hit spare = memoHit[memoTop];
        hits[stackIndex] = spare != null ? spare : new Hit();
        memoHit[memoTop] = h;
        memoMember[memoTop] = member;
        memoT[memoTop] = h.getT();
        memoBound[memoTop] = bound;
        memoTop++;
    }

    /** Whether the memo above {@code mark} has room for one more entry, grown if need be. */
    private boolean memoRoom(int mark) {
        if (memoTop - mark >= MEMO_LIMIT) {
            return false;
        }
        if (memoTop == memoMember.length) {
            memoMember = Arrays.copyOf(memoMember, 2 * memoTop);
            memoT = Arrays.copyOf(memoT, 2 * memoTop);
            memoBound = Arrays.copyOf(memoBound, 2 * memoTop);
            memoHit = Arrays.copyOf(memoHit, 2 * memoTop);
        }
        return true;
    }

    private int memoIndex(int mark, int member) {
        for (int i = mark; i < memoTop; i++) {
            if (memoMember[i] == member) {
                return i;
            }
        }
        return -1;
    }

    /**
     * Whether the memo above {@code mark} shows that {@code member} has no hit before
     * {@code limit}: its nearest hit lies at or beyond it, or it had none before a bound at
     * or beyond it.
     *
     * @param mark a value of {@link #memoMark}
     * @param member a member
     * @param limit an exclusive bound
     * @return true when the member is known to have no hit before {@code limit}
     */
    public boolean memoNoneBefore(int mark, int member, double limit) {
        int i = memoIndex(mark, member);
        if (i < 0) {
            return false;
        }
        double t = memoT[i];
        return t == Double.POSITIVE_INFINITY ? memoBound[i] >= limit : t >= limit;
    }

    /**
     * The copy of a member's nearest hit that the memo above {@code mark} holds: its
     * nearest hit along the ray whatever the bound (a nearest hit before one bound is the
     * nearest before any larger one).
     *
     * @param mark a value of {@link #memoMark}
     * @param member a member
     * @return the record (not to be changed), or null when the memo holds none for the member
     */
    public Hit memoHit(int mark, int member) {
        int i = memoIndex(mark, member);
        if (i < 0 || memoT[i] == Double.POSITIVE_INFINITY) {
            return null;
        }
        Hit h = memoHit[i];
        return h != null && h.getT() == memoT[i] ? h : null;
    }

    /**
     * Pops the memo above a mark.
     *
     * @param mark a value of {@link #memoMark}
     */
    public void releaseMemo(int mark) {
        memoTop = mark;
    }

    // Where the last containment scan of a large intersection stopped (see scanHint).
    private int scanHint;

    /**
     * @return where the calling thread's last scan of a large intersection's members found
     *         one that does not contain the point: a place to start the next scan, which
     *         changes its cost and never its answer
     */
    public int scanHint() {
        return scanHint;
    }

    /** @param hint the member at which the scan ended, for {@link #scanHint()} */
    public void scanHint(int hint) {
        scanHint = hint;
    }

    /** @return how many member traversals are open (0 between rays) */
    public int openTraversals() {
        return openTraversals;
    }

    /** Lends the traversal above the open ones, made on first use. */
    MemberIndex.Traversal openTraversal() {
        if (openTraversals == traversals.length) {
            traversals = Arrays.copyOf(traversals, Math.max(4, 2 * traversals.length));
        }
        MemberIndex.Traversal t = traversals[openTraversals];
        if (t == null) {
            t = new MemberIndex.Traversal(this);
            traversals[openTraversals] = t;
        }
        openTraversals++;
        return t;
    }

    /** Takes back the innermost open traversal. */
    void closeTraversal(MemberIndex.Traversal t) {
        if (openTraversals == 0 || traversals[openTraversals - 1] != t) {
            throw new IllegalStateException("member traversal closed while one opened after it is still open");
        }
        openTraversals--;
    }
}
