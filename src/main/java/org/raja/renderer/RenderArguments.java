package org.raja.renderer;

import java.util.Locale;
import org.raja.InvalidArgumentException;

/**
 * The text of the render options that {@code raja render} and the Spark job take alike: an
 * image size, a range of frames, a frame's file name and the choice of sampler. Each refusal
 * is an {@link InvalidArgumentException} whose argument is the option (e.g. {@code "-r"}) and
 * whose message is the one both front ends print.
 */
public final class RenderArguments {
    private RenderArguments() {
    }

    /**
     * @param text {@code WxH} with positive integers ({@code x} or {@code X}, blanks around)
     * @return {W, H}
     * @throws InvalidArgumentException for {@code -r} otherwise
     */
    public static int[] resolution(String text) {
        String[] parts = text.split("[xX]", -1);
        try {
            if (parts.length == 2) {
                int w = Integer.parseInt(parts[0].trim());
                int h = Integer.parseInt(parts[1].trim());
                if (w >= 1 && h >= 1) {
                    return new int[] {w, h};
                }
            }
        } catch (NumberFormatException e) {
            // reported below
        }
        throw new InvalidArgumentException("-r", text,
                "invalid value for -r: expected WxH with positive integers, e.g. 640x480, found '" + text + "'");
    }

    /**
     * @param text {@code A..B} with 0 &lt;= A &lt;= B, or {@code A} alone
     * @return {A, B}
     * @throws InvalidArgumentException for {@code --frames} otherwise
     */
    public static int[] frames(String text) {
        String[] p = text.split("\\.\\.", -1);
        try {
            if (p.length == 1 || p.length == 2) {
                int a = Integer.parseInt(p[0].trim());
                int b = p.length == 2 ? Integer.parseInt(p[1].trim()) : a;
                if (a >= 0 && a <= b) {
                    return new int[] {a, b};
                }
            }
        } catch (NumberFormatException e) {
            // reported below
        }
        throw new InvalidArgumentException("--frames", text, "invalid value for --frames: expected A..B with integers"
                + " 0 <= A <= B, e.g. 0..47, or one frame, found '" + text + "'");
    }

    /**
     * @param pattern an output pattern, e.g. {@code frame-%04d.png}
     * @param frame a frame
     * @return the frame's file name
     * @throws InvalidArgumentException for {@code -o} when the pattern is not one integer conversion
     */
    public static String frameName(String pattern, int frame) {
        try {
            return String.format(Locale.ROOT, pattern, frame);
        } catch (java.util.IllegalFormatException e) {
            throw new InvalidArgumentException("-o", pattern, "invalid value for -o: '" + pattern
                    + "' is not a pattern with one %d conversion (" + e.getMessage() + ")");
        }
    }

    /**
     * The sampler {@code -a}, {@code -D}, {@code --sampler} and {@code --threshold} choose:
     * {@code --sampler} when given, else diadic for {@code -D}, adaptive without {@code -a},
     * basic for {@code -a} 0 or 1, the original's grid above.
     *
     * @param named the {@code --sampler} name, or null
     * @param diadic whether {@code -D} is given
     * @param level the {@code -a} level, or null
     * @param threshold whether {@code --threshold} is given
     * @return the sampler's name, lower case, for {@link Samplers#parse}
     * @throws InvalidArgumentException for the option that cannot go with the others
     */
    public static String samplerName(String named, boolean diadic, Integer level, boolean threshold) {
        int a = level == null ? 0 : level;
        String name = named != null ? named.trim().toLowerCase(Locale.ROOT)
                : diadic ? "diadic" : level == null ? "adaptive" : a <= 1 ? "basic" : "grid";
        if (threshold && !name.equals("adaptive")) {
            throw new InvalidArgumentException("--threshold", null, "--threshold applies to --sampler adaptive only"
                    + (named == null ? " (-a N alone is the original's grid: add --sampler adaptive)" : ""));
        }
        if (diadic && !name.equals("diadic")) {
            throw new InvalidArgumentException("-D", null, "-D (diadic) cannot be combined with --sampler " + name);
        }
        if (name.equals("basic") && a > 1) {
            throw new InvalidArgumentException("-a", level, "--sampler basic traces one ray per pixel: drop -a " + a);
        }
        return name;
    }

    /**
     * @param e a sampler setting refused by {@link Samplers#parse}
     * @return the message naming its option: {@code invalid value for --sampler: ...}
     */
    public static String message(SamplerSettingException e) {
        String option;
        switch (e.getSetting()) {
            case NAME:
                option = "--sampler";
                break;
            case THRESHOLD:
                option = "--threshold";
                break;
            default:
                option = "-a";
                break;
        }
        return "invalid value for " + option + ": " + e.getMessage();
    }
}
