package org.raja.cli.preview;

import java.math.BigDecimal;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import org.raja.renderer.AdaptiveSampler;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.renderer.Samplers;

/**
 * The settings of a preview, the controls of its page: the sampler and its level (and the
 * adaptive threshold), the depth, the accuracy, the image size and the render threads. Their
 * {@linkplain #toOptions() render options} are those {@code raja render} builds from the
 * {@linkplain #renderArguments equivalent command line}, so the final pass of a preview is the
 * image that command writes. Immutable; checked when made.
 */
public final class PreviewSettings {
    private final String sampler;
    private final int level;
    private final double threshold;
    private final int depth;
    private final double accuracy;
    private final int width;
    private final int height;
    private final int threads;
    private final RenderOptions options;

    /**
     * @param sampler {@code basic}, {@code grid}, {@code diadic}, {@code adaptive} or {@code sobol}
     * @param level the supersampling level (0: the sampler's default, as for {@code -a}; ignored by
     *     {@code basic} and {@code diadic}, which trace one ray per pixel)
     * @param threshold the adaptive sampler's threshold, in [0, 1] (ignored by the others)
     * @param depth the maximum depth
     * @param accuracy the cut-level factor (0: exact)
     * @param width the image width
     * @param height the image height
     * @param threads the render threads
     * @throws IllegalArgumentException on an invalid setting, saying which
     */
    public PreviewSettings(String sampler, int level, double threshold, int depth, double accuracy, int width,
            int height, int threads) {
        this.sampler = Objects.requireNonNull(sampler, "sampler").trim().toLowerCase(Locale.ROOT);
        // basic and diadic trace one ray per pixel, whatever the level field of the page still
        // holds; level 0 means the sampler's default, as for -a, and is shown as that level
        int l = this.sampler.equals("basic") || this.sampler.equals("diadic") ? 0 : level;
        this.level = l != 0 ? l : this.sampler.equals("adaptive") ? Samplers.DEFAULT_ADAPTIVE_LEVEL
                : this.sampler.equals("sobol") ? Samplers.DEFAULT_SOBOL_LEVEL : 0;
        this.threshold = threshold;
        this.depth = depth;
        this.accuracy = accuracy;
        this.width = width;
        this.height = height;
        this.threads = threads;
        RenderOptions o;
        try {
            o = RenderOptions.builder().size(width, height).depth(depth).accuracy(accuracy)
                    .sampler(Samplers.parse(this.sampler, l, threshold)).threads(threads).build();
        } catch (org.raja.renderer.SamplerSettingException e) {
            throw new IllegalArgumentException(e.getSetting().name().toLowerCase(Locale.ROOT) + ": " + e.getMessage(), e);
        }
        Renderer.checkMemory(o, 24);
        this.options = o;
    }

    /** @return the settings of {@code raja render} without options, at 256x192, on every processor */
    public static PreviewSettings recommended() {
        return new PreviewSettings("adaptive", Samplers.DEFAULT_ADAPTIVE_LEVEL, AdaptiveSampler.DEFAULT_THRESHOLD,
                RenderOptions.RECOMMENDED_DEPTH, 1, 256, 192, Runtime.getRuntime().availableProcessors());
    }

    /**
     * The settings a form of the page sends; a field left out keeps its value here.
     *
     * @param fields the fields by name: sampler, level, threshold, depth, accuracy, width, height, threads
     * @return the new settings
     * @throws IllegalArgumentException on a value that is no number, or an invalid setting
     */
    public PreviewSettings with(Map<String, String> fields) {
        return new PreviewSettings(fields.getOrDefault("sampler", sampler),
                integer(fields, "level", level), number(fields, "threshold", threshold),
                integer(fields, "depth", depth), number(fields, "accuracy", accuracy),
                integer(fields, "width", width), integer(fields, "height", height),
                integer(fields, "threads", threads));
    }

    private static int integer(Map<String, String> f, String name, int old) {
        String v = f.get(name);
        if (v == null) {
            return old;
        }
        try {
            return Integer.parseInt(v.trim());
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(name + ": expected an integer, found '" + v + "'");
        }
    }

    private static double number(Map<String, String> f, String name, double old) {
        String v = f.get(name);
        if (v == null) {
            return old;
        }
        try {
            double d = Double.parseDouble(v.trim());
            if (Double.isNaN(d) || Double.isInfinite(d)) {
                throw new NumberFormatException();
            }
            return d;
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(name + ": expected a number, found '" + v + "'");
        }
    }

    /** @return the render options of the final pass */
    public RenderOptions toOptions() {
        return options;
    }

    /** @return the sampler's name */
    public String getSampler() {
        return sampler;
    }

    /** @return the level (for adaptive and sobol, the default level in place of 0) */
    public int getLevel() {
        return level;
    }

    /** @return the adaptive threshold */
    public double getThreshold() {
        return threshold;
    }

    /** @return the maximum depth */
    public int getDepth() {
        return depth;
    }

    /** @return the accuracy */
    public double getAccuracy() {
        return accuracy;
    }

    /** @return the image width */
    public int getWidth() {
        return width;
    }

    /** @return the image height */
    public int getHeight() {
        return height;
    }

    /** @return the render threads */
    public int getThreads() {
        return threads;
    }

    /**
     * The arguments of the {@code raja render} command that writes the final pass's image.
     *
     * @param scene the scene file, as named on the command line
     * @param output the output file
     * @return the arguments after {@code render}
     */
    public List<String> renderArguments(String scene, String output) {
        List<String> a = new ArrayList<>(List.of(scene, "-o", output, "-r", width + "x" + height, "-d",
                Integer.toString(depth), "--sampler", sampler));
        if (!sampler.equals("basic") && !sampler.equals("diadic")) {
            a.add("-a");
            a.add(Integer.toString(level));
        }
        if (sampler.equals("adaptive")) {
            a.add("--threshold");
            a.add(plain(threshold));
        }
        a.add("--accuracy");
        a.add(plain(accuracy));
        a.add("--threads");
        a.add(Integer.toString(threads));
        return a;
    }

    /** @return a number as typed: {@code 1}, {@code 0.1}, never {@code 1.0E-4} */
    static String plain(double v) {
        return BigDecimal.valueOf(v).stripTrailingZeros().toPlainString();
    }

    /** @return the settings as a JSON object, as the page reads them */
    String toJson() {
        return "{\"sampler\":" + Json.quote(sampler) + ",\"level\":" + level + ",\"threshold\":" + plain(threshold)
                + ",\"depth\":" + depth + ",\"accuracy\":" + plain(accuracy) + ",\"width\":" + width
                + ",\"height\":" + height + ",\"threads\":" + threads + "}";
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof PreviewSettings && toJson().equals(((PreviewSettings) o).toJson());
    }

    @Override
    public int hashCode() {
        return toJson().hashCode();
    }

    @Override
    public String toString() {
        List<String> a = renderArguments("SCENE", "OUT");
        return String.join(" ", a.subList(3, a.size()));
    }
}
