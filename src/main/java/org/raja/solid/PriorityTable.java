package org.raja.solid;

import java.util.Arrays;

/**
 * The priority edges {@code a >> b} between an aggregate's members, by member index, asked
 * in the priority walk's innermost loops: a bit matrix for up to {@link #DENSE_MAX} members,
 * else each major member's sorted minors.
 */
final class PriorityTable {
    /** The most members kept as a bit matrix (128 kB at most). */
    static final int DENSE_MAX = 1024;

    private final int n;
    private final boolean empty;
    private final long[] bits;    // dense: bit a * n + b
    private final int[] start;    // sparse: minors of a in minor[start[a] .. start[a + 1])
    private final int[] minor;

    /**
     * @param n the number of members
     * @param majors the major member of each edge
     * @param minors the minor member of each edge, same length
     */
    PriorityTable(int n, int[] majors, int[] minors) {
        this.n = n;
        this.empty = majors.length == 0;
        if (empty) {
            bits = null;
            start = null;
            minor = null;
        } else if (n <= DENSE_MAX) {
            bits = new long[(int) (((long) n * n + 63) >>> 6)];
            for (int e = 0; e < majors.length; e++) {
                long k = (long) majors[e] * n + minors[e];
                bits[(int) (k >>> 6)] |= 1L << k;
            }
            start = null;
            minor = null;
        } else {
            bits = null;
            start = new int[n + 1];
            for (int a : majors) {
                start[a + 1]++;
            }
            for (int i = 0; i < n; i++) {
                start[i + 1] += start[i];
            }
            minor = new int[majors.length];
            int[] fill = Arrays.copyOf(start, n);
            for (int e = 0; e < majors.length; e++) {
                minor[fill[majors[e]]++] = minors[e];
            }
            for (int i = 0; i < n; i++) {
                Arrays.sort(minor, start[i], start[i + 1]);
            }
        }
    }

    /** @return whether there is no edge */
    boolean isEmpty() {
        return empty;
    }

    /**
     * @param a a member index
     * @param b a member index
     * @return whether {@code a >> b}
     */
    boolean over(int a, int b) {
        if (empty) {
            return false;
        }
        if (bits != null) {
            long k = (long) a * n + b;
            return (bits[(int) (k >>> 6)] & (1L << k)) != 0;
        }
        int from = start[a];
        int to = start[a + 1];
        return from < to && Arrays.binarySearch(minor, from, to, b) >= 0;
    }
}
