package org.raja.fuzz;

/**
 * Shrinks a failing scene text by delta debugging: removes chunks of ever smaller size (lines
 * first, then characters) as long as the text still fails with the same {@linkplain
 * Oracle.Result#signature() signature}. Bounded in time; returns the smallest text found. Not
 * used for hangs (each try could hang again).
 */
final class Minimizer {

    private Minimizer() {
    }

    /**
     * @param text        a failing text
     * @param render      whether the oracle renders
     * @param signature   the signature to keep
     * @param budgetMillis the time allowed
     * @return the smallest failing text found
     */
    static String minimize(String text, boolean render, String signature, long budgetMillis) {
        return minimize(text, candidate -> fails(candidate, render, signature), budgetMillis);
    }

    /**
     * @param text         a text for which {@code fails} holds
     * @param fails        the property to keep
     * @param budgetMillis the time allowed
     * @return the smallest text found for which {@code fails} holds
     */
    static String minimize(String text, java.util.function.Predicate<String> fails, long budgetMillis) {
        long deadline = System.nanoTime() + budgetMillis * 1_000_000L;
        String s = text;
        // Lines first: cheap and effective on scene files.
        s = pass(s, fails, deadline, true);
        s = pass(s, fails, deadline, false);
        return s;
    }

    private static String pass(String s, java.util.function.Predicate<String> fails, long deadline, boolean lines) {
        String[] units = lines ? s.split("(?<=\n)") : null;
        int length = lines ? units.length : s.length();
        int n = 2;
        while (length >= 2 && System.nanoTime() < deadline) {
            int chunk = (length + n - 1) / n;
            boolean reduced = false;
            for (int start = 0; start < length && System.nanoTime() < deadline; start += chunk) {
                int end = Math.min(length, start + chunk);
                String candidate = lines ? join(units, start, end) : s.substring(0, start) + s.substring(end);
                if (candidate.length() < s.length() && fails.test(candidate)) {
                    s = candidate;
                    if (lines) {
                        units = s.split("(?<=\n)");
                        length = units.length;
                    } else {
                        length = s.length();
                    }
                    n = Math.max(n - 1, 2);
                    reduced = true;
                    break;
                }
            }
            if (!reduced) {
                if (chunk == 1) {
                    break;
                }
                n = Math.min(n * 2, length);
            }
        }
        return s;
    }

    private static String join(String[] units, int skipFrom, int skipTo) {
        StringBuilder b = new StringBuilder();
        for (int i = 0; i < units.length; i++) {
            if (i < skipFrom || i >= skipTo) {
                b.append(units[i]);
            }
        }
        return b.toString();
    }

    private static boolean fails(String candidate, boolean render, String signature) {
        Oracle.Result r = Oracle.check(candidate, render, 5_000, 0);
        return r.failed() && !(r.error() instanceof Oracle.Timeout) && r.signature().equals(signature);
    }
}
