package org.raja.io;

/** The Levenshtein distance of two strings, for "did you mean" suggestions. */
public final class EditDistance {
    private EditDistance() {
    }

    /**
     * @param a a string
     * @param b another
     * @return the least number of characters inserted, deleted or replaced that turns one into
     *         the other (O(length a × length b): for names, not texts)
     */
    public static int between(String a, String b) {
        int[] prev = new int[b.length() + 1];
        int[] cur = new int[b.length() + 1];
        for (int j = 0; j <= b.length(); j++) {
            prev[j] = j;
        }
        for (int i = 1; i <= a.length(); i++) {
            cur[0] = i;
            for (int j = 1; j <= b.length(); j++) {
                int c = a.charAt(i - 1) == b.charAt(j - 1) ? 0 : 1;
                cur[j] = Math.min(Math.min(cur[j - 1] + 1, prev[j] + 1), prev[j - 1] + c);
            }
            int[] t = prev;
            prev = cur;
            cur = t;
        }
        return prev[b.length()];
    }
}
