package org.raja.tradeoff;

import java.util.Locale;
import org.raja.Numbers;
import org.raja.renderer.AdaptiveSampler;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Sampler;
import org.raja.renderer.Samplers;

/**
 * One point of a sweep: a sampler (by its {@link Samplers#parse} name, level and threshold), a
 * depth and an accuracy, in a family of the chart.
 *
 * @param family the series of the chart it belongs to
 * @param sampler the sampler's name
 * @param level the sampler's level
 * @param threshold the adaptive sampler's threshold
 * @param depth the maximum depth
 * @param accuracy the cut-level factor (0: exact)
 */
public record Setting(String family, String sampler, int level, double threshold, int depth, double accuracy) {
    /**
     * Checks the setting with the messages of a render, so that a sweep fails before its first
     * render, not after the reference.
     *
     * @throws IllegalArgumentException when {@link Samplers#parse} rejects the sampler, or
     *     {@link RenderOptions} the depth or the accuracy
     */
    public Setting {
        RenderOptions.builder().depth(depth).accuracy(accuracy).sampler(Samplers.parse(sampler, level, threshold))
                .build();
    }

    /**
     * Parses {@code SAMPLER[:LEVEL][:tTHRESHOLD][:dDEPTH][:aACCURACY]}, e.g.
     * {@code adaptive:4:t0.1:d5:a1}; depth 5 and accuracy 1 by default.
     *
     * @param spec the setting
     * @return the setting
     * @throws IllegalArgumentException when it is invalid, with a message for the user
     */
    public static Setting parse(String spec) {
        // -1: "basic:" has an empty last field, and ":::" four empty ones, not none at all
        String[] t = spec.trim().split(":", -1);
        String s = t[0].trim().toLowerCase(Locale.ROOT);
        try {
            if (s.isEmpty()) {
                throw new IllegalArgumentException("no sampler name");
            }
            int level = s.equals("basic") ? 1 : s.equals("adaptive") ? Samplers.DEFAULT_ADAPTIVE_LEVEL : 2;
            double threshold = AdaptiveSampler.DEFAULT_THRESHOLD;
            int depth = 5;
            double accuracy = 1;
            for (int k = 1; k < t.length; k++) {
                String x = t[k].trim();
                if (x.isEmpty()) {
                    throw new IllegalArgumentException("field " + (k + 1) + " is empty");
                } else if (x.startsWith("t")) {
                    threshold = number(x, "threshold");
                } else if (x.startsWith("d")) {
                    depth = integer(x.substring(1), x, "depth");
                } else if (x.startsWith("a")) {
                    accuracy = number(x, "accuracy");
                } else {
                    level = integer(x, x, "level");
                }
            }
            return new Setting(s, s, level, threshold, depth, accuracy);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("invalid setting '" + spec + "': " + e.getMessage()
                    + " (expected SAMPLER[:LEVEL][:tTHRESHOLD][:dDEPTH][:aACCURACY])");
        }
    }

    /** The number after the letter of a field ({@code t0.1}, {@code a4}). */
    private static double number(String field, String what) {
        try {
            return Double.parseDouble(field.substring(1));
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("bad " + what + " '" + field + "' (a number after '"
                    + field.charAt(0) + "')");
        }
    }

    private static int integer(String digits, String field, String what) {
        try {
            return Integer.parseInt(digits);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("bad " + what + " '" + field + "' (an integer)");
        }
    }

    /** @return the sampler, as {@link Samplers#parse} makes it */
    public Sampler toSampler() {
        return Samplers.parse(sampler, level, threshold);
    }

    /** @return the setting's label in the outputs: "adaptive 2 t0.1 d5 acc 1" */
    public String label() {
        StringBuilder b = new StringBuilder(sampler);
        if (!sampler.equals("basic")) {
            b.append(' ').append(level);
        }
        if (sampler.equals("adaptive")) {
            b.append(" t").append(Numbers.brief(threshold));
        }
        b.append(" d").append(depth).append(" acc ").append(Numbers.brief(accuracy));
        return b.toString();
    }
}
