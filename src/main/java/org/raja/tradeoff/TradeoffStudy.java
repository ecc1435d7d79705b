package org.raja.tradeoff;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.raja.file.FileErrors;
import org.raja.file.TargetFile;
import org.raja.image.ImageComparison;
import org.raja.image.ImageEncoder;
import org.raja.renderer.AdaptiveSampler;
import org.raja.renderer.GridSampler;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.RenderStatistics;
import org.raja.renderer.Renderer;
import org.raja.renderer.Sampler;
import org.raja.renderer.Samplers;
import org.raja.scene.Scene;

/**
 * The speed-for-accuracy study of {@code raja tradeoff}: renders a reference, then each
 * setting of a sweep (timed in-process, median of repeats after a warm-up, the settings
 * interleaved), compares it with the reference and writes a CSV, a markdown table and a
 * chart of filtered PSNR against time with the Pareto front. Invalid input is an
 * {@link IllegalArgumentException} whose message is meant for the user.
 */
public final class TradeoffStudy {
    /** PSNR plotted for images equal to the reference. */
    static final double PSNR_CAP = 99;
    /** Channel difference (in 1/255) beyond which a pixel counts as off. */
    static final int OFF_TOLERANCE = 2;

    /**
     * One point of a sweep: a sampler (by its {@link Samplers#parse} name, level and
     * threshold), a depth and an accuracy, in a family of the chart. Immutable.
     */
    public static final class Setting {
        final String family;
        final String sampler;
        final int level;
        final double threshold;
        final int depth;
        final double accuracy;

        /**
         * @param family the series of the chart it belongs to
         * @param sampler the sampler's name
         * @param level the sampler's level
         * @param threshold the adaptive sampler's threshold
         * @param depth the maximum depth
         * @param accuracy the cut-level factor (0: exact)
         * @throws IllegalArgumentException when {@link Samplers#parse} rejects the sampler, or
         *     {@link RenderOptions} the depth or the accuracy (so that a sweep fails before its
         *     first render, not after the reference)
         */
        public Setting(String family, String sampler, int level, double threshold, int depth, double accuracy) {
            this.family = family;
            this.sampler = sampler;
            this.level = level;
            this.threshold = threshold;
            this.depth = depth;
            this.accuracy = accuracy;
            // validates, with the messages of a render
            RenderOptions.builder().depth(depth).accuracy(accuracy).sampler(toSampler()).build();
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
        Sampler toSampler() {
            return Samplers.parse(sampler, level, threshold);
        }

        String label() {
            StringBuilder b = new StringBuilder(sampler);
            if (!sampler.equals("basic")) {
                b.append(' ').append(level);
            }
            if (sampler.equals("adaptive")) {
                b.append(" t").append(fmt(threshold));
            }
            b.append(" d").append(depth).append(" acc ").append(fmt(accuracy));
            return b.toString();
        }
    }

    /** The measures of one setting on one scene. */
    public static final class Result {
        final String scene;
        final Setting setting;
        final double medianSeconds;
        final double minSeconds;
        final ImageComparison comparison;
        final RenderStatistics rays;
        final long pixels;
        boolean pareto;

        Result(String scene, Setting setting, double medianSeconds, double minSeconds, ImageComparison comparison,
                RenderStatistics rays, long pixels) {
            this.scene = scene;
            this.setting = setting;
            this.medianSeconds = medianSeconds;
            this.minSeconds = minSeconds;
            this.comparison = comparison;
            this.rays = rays;
            this.pixels = pixels;
        }

        /** @return the scene's name in the outputs */
        public String getScene() {
            return scene;
        }

        double plottedPsnr() {
            return Math.min(PSNR_CAP, comparison.getFilteredPsnr());
        }
    }

    /** @return the full sweep: depth, accuracy, then samplers and levels, then around the recommended settings */
    public static List<Setting> fullSweep() {
        List<Setting> l = new ArrayList<>();
        for (int d : new int[] {1, 2, 3, 5, 8}) {
            l.add(new Setting("depth", "basic", 1, 0, d, 1));
        }
        for (double a : new double[] {0, 4, 16}) {
            l.add(new Setting("accuracy", "basic", 1, 0, 5, a));
        }
        for (int lv : new int[] {2, 3, 4}) {
            l.add(new Setting("grid", "grid", lv, 0, 5, 1));
        }
        for (int lv : new int[] {2, 3, 4}) {
            for (double t : new double[] {0.05, 0.1, 0.2}) {
                l.add(new Setting("adaptive", "adaptive", lv, t, 5, 1));
            }
        }
        l.add(new Setting("adaptive", "adaptive", 8, 0.1, 5, 1));
        for (int lv : new int[] {2, 4}) {
            l.add(new Setting("sobol", "sobol", lv, 0, 5, 1));
        }
        // depth and cut level around the recommended sampler (adaptive 2, t 0.1)
        for (int d : new int[] {3, 8}) {
            l.add(new Setting("default", "adaptive", Samplers.DEFAULT_ADAPTIVE_LEVEL,
                    AdaptiveSampler.DEFAULT_THRESHOLD, d, 1));
        }
        for (double a : new double[] {0, 4}) {
            l.add(new Setting("default", "adaptive", Samplers.DEFAULT_ADAPTIVE_LEVEL,
                    AdaptiveSampler.DEFAULT_THRESHOLD, 5, a));
        }
        return l;
    }

    /** @return a sweep of a few cheap settings, for tests and quick looks */
    public static List<Setting> quickSweep() {
        return Arrays.asList(new Setting("depth", "basic", 1, 0, 1, 1), new Setting("depth", "basic", 1, 0, 5, 1),
                new Setting("grid", "grid", 2, 0, 5, 1), new Setting("adaptive", "adaptive", 2, 0.1, 5, 1),
                new Setting("sobol", "sobol", 2, 0, 5, 1));
    }

    private final int width;
    private final int height;
    private final int referenceLevel;
    private final int referenceDepth;
    private final double referenceAccuracy;
    private final double referenceBudget;
    private final int repeats;
    private final Integer threads;
    private final PrintStream log;
    private Path referenceDir;
    private boolean reuseReference;

    private final Map<String, Reference> references = new LinkedHashMap<>();

    /** The reference a scene was compared with: its settings, and what the cost guard decided. */
    public static final class Reference {
        /** The grid level. */
        final int level;
        /** The depth asked for. */
        final int requestedDepth;
        /** The depth rendered (or read from the cache) and compared with. */
        final int depth;
        /** The accuracy (0: exact). */
        final double accuracy;
        /** The guard's decision, or null when it did not run (disabled, or the reference was read back). */
        final ReferenceGuard.Decision decision;

        Reference(int level, int requestedDepth, int depth, double accuracy, ReferenceGuard.Decision decision) {
            this.level = level;
            this.requestedDepth = requestedDepth;
            this.depth = depth;
            this.accuracy = accuracy;
            this.decision = decision;
        }

        /** @return the depth asked for */
        public int getRequestedDepth() {
            return requestedDepth;
        }

        /** @return the depth rendered (or read from the cache) and compared with */
        public int getDepth() {
            return depth;
        }
    }

    /**
     * @param accuracy a cut-level factor
     * @return "exact" for accuracy 0, else "accuracy X"
     */
    public static String accuracyLabel(double accuracy) {
        return accuracy == 0 ? "exact" : "accuracy " + fmt(accuracy);
    }

    /**
     * Writes each reference into a directory, and reads it back from there instead of
     * rendering it again when {@code reuse} is set and the file exists.
     *
     * @param dir the directory of the references
     * @param reuse whether to read a reference from there rather than render it
     * @return this study
     */
    public TradeoffStudy referenceCache(Path dir, boolean reuse) {
        this.referenceDir = dir;
        this.reuseReference = reuse;
        return this;
    }

    /**
     * @param width the image width
     * @param height the image height
     * @param referenceLevel the reference's grid level
     * @param referenceDepth the reference's depth, before the cost guard
     * @param referenceAccuracy the reference's accuracy (0: exact)
     * @param referenceBudget the seconds the reference may take by the guard's estimate; 0 disables the guard
     * @param repeats timed renders per setting
     * @param threads render threads, or null for the default
     * @param log receives the progress lines
     */
    public TradeoffStudy(int width, int height, int referenceLevel, int referenceDepth, double referenceAccuracy,
            double referenceBudget, int repeats, Integer threads, PrintStream log) {
        this.width = width;
        this.height = height;
        this.referenceLevel = referenceLevel;
        this.referenceDepth = referenceDepth;
        this.referenceAccuracy = referenceAccuracy;
        this.referenceBudget = referenceBudget;
        this.repeats = repeats;
        this.threads = threads;
        this.log = log;
    }

    /** @return the reference of each scene run so far, by scene name, in run order */
    public Map<String, Reference> references() {
        return Collections.unmodifiableMap(references);
    }

    /** @return the file a reference is cached in: the accuracy is in the name only when it is not 0 */
    Path referenceFile(String name, int depth) {
        return referenceDir == null ? null : referenceDir.resolve(String.format(Locale.ROOT,
                "reference-%s-%dx%d-a%d-d%d%s.png", name, width, height, referenceLevel, depth,
                referenceAccuracy == 0 ? "" : "-acc" + fmt(referenceAccuracy)));
    }

    private BufferedImage readCached(String name, int depth) {
        Path cached = referenceFile(name, depth);
        if (cached == null || !reuseReference || !Files.isRegularFile(cached)) {
            return null;
        }
        BufferedImage image;
        try {
            image = javax.imageio.ImageIO.read(cached.toFile());
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        if (image == null || image.getWidth() != width || image.getHeight() != height) {
            return null;
        }
        log.printf(Locale.ROOT, "%s: reference read from %s (grid %d, depth %d, %s)%n", name, cached, referenceLevel,
                depth, accuracyLabel(referenceAccuracy));
        return image;
    }

    /**
     * The reference of a scene, in this order: read from the cache at the requested depth (with
     * {@code --reuse-reference}); else the cost guard chooses the depth (unless the budget is 0);
     * then read from the cache at the deepest depth from the requested one down to one below the
     * guard's choice, or rendered at the guard's depth and written there.
     */
    private BufferedImage reference(String name, Scene scene) {
        BufferedImage image = readCached(name, referenceDepth);
        if (image != null) {
            references.put(name,
                    new Reference(referenceLevel, referenceDepth, referenceDepth, referenceAccuracy, null));
            return image;
        }
        int depth = referenceDepth;
        ReferenceGuard.Decision decision = null;
        if (referenceBudget > 0) {
            decision = new ReferenceGuard(width, height, referenceLevel, referenceAccuracy, referenceBudget, threads)
                    .decide(scene, referenceDepth);
            depth = decision.depth;
            log.println(describe(name, decision));
        }
        // a cached reference deeper than the guard's choice, or one step shallower (its estimate
        // is noisy: two runs on nested.raj chose 13 and 14), is read rather than rendered again
        if (decision != null && decision.lowered()) {
            for (int d = referenceDepth - 1; d >= Math.max(1, depth - 1); d--) {
                image = readCached(name, d);
                if (image != null) {
                    references.put(name, new Reference(referenceLevel, referenceDepth, d, referenceAccuracy, decision));
                    return image;
                }
            }
        }
        references.put(name, new Reference(referenceLevel, referenceDepth, depth, referenceAccuracy, decision));
        long t0 = System.nanoTime();
        image = new Renderer(options(new GridSampler(referenceLevel), depth, referenceAccuracy)).render(scene);
        log.printf(Locale.ROOT, "%s: reference (grid %d, depth %d, %s) in %.1f s%n", name, referenceLevel, depth,
                accuracyLabel(referenceAccuracy), (System.nanoTime() - t0) / 1e9);
        Path cached = referenceFile(name, depth);
        if (cached != null) {
            ImageEncoder.writePng(image, cached);
        }
        return image;
    }

    /** The console line of the guard's decision. */
    private String describe(String name, ReferenceGuard.Decision d) {
        String acc = accuracyLabel(referenceAccuracy);
        String probe = String.format(Locale.ROOT, "probe: %s rays per primary ray%s, %s of probes",
                ReferenceGuard.count(d.requestedRaysPerPrimary),
                d.atLeast ? " at depth " + d.probedDepth + ", deeper probes stopped" : "",
                ReferenceGuard.duration(d.probeSeconds));
        if (!d.lowered()) {
            return String.format(Locale.ROOT, "%s: reference at depth %d, %s: about %s (%s), %s "
                    + "--reference-budget %s s%s", name, d.depth, acc, ReferenceGuard.duration(d.seconds), probe,
                    d.seconds <= referenceBudget ? "within" : "over", plain(referenceBudget),
                    d.seconds <= referenceBudget ? "" : ", and no lower depth is cheaper");
        }
        return String.format(Locale.ROOT, "%s: reference at depth %d, %s would take %s %s (%s); using depth %d "
                + "(about %s%s). Choose with --reference-depth, --reference-accuracy, --reference-budget.", name,
                d.requestedDepth, acc, d.atLeast ? "more than" : "about", ReferenceGuard.duration(d.requestedSeconds),
                probe, d.depth, ReferenceGuard.duration(d.seconds),
                d.seconds <= referenceBudget ? ", within --reference-budget " + plain(referenceBudget) + " s"
                        : "; depth 1 is the least");
    }

    private RenderOptions options(Sampler sampler, int depth, double accuracy) {
        RenderOptions.Builder b = RenderOptions.builder().size(width, height).depth(depth).accuracy(accuracy)
                .sampler(sampler);
        if (threads != null) {
            b.threads(threads);
        }
        return b.build();
    }

    /**
     * Measures every setting on one scene.
     *
     * @param name the scene's name in the outputs
     * @param scene the scene
     * @param sweep the settings
     * @return one result per setting, in sweep order, with the Pareto front marked
     */
    public List<Result> run(String name, Scene scene, List<Setting> sweep) {
        BufferedImage reference = reference(name, scene);
        int n = sweep.size();
        ImageComparison[] cmp = new ImageComparison[n];
        RenderStatistics[] stats = new RenderStatistics[n];
        double[][] times = new double[n][repeats];
        for (int k = 0; k < n; k++) { // the warm-up render gives the image and the ray counts
            Setting s = sweep.get(k);
            stats[k] = new RenderStatistics();
            BufferedImage img = new Renderer(options(s.toSampler(), s.depth, s.accuracy)).render(scene, stats[k]);
            cmp[k] = ImageComparison.compare(reference, img, OFF_TOLERANCE);
        }
        for (int r = 0; r < repeats; r++) { // interleaved, so that load changes hit every setting
            for (int k = 0; k < n; k++) {
                Setting s = sweep.get(k);
                Renderer renderer = new Renderer(options(s.toSampler(), s.depth, s.accuracy));
                long a = System.nanoTime();
                renderer.render(scene);
                times[k][r] = (System.nanoTime() - a) / 1e9;
            }
        }
        List<Result> out = new ArrayList<>();
        for (int k = 0; k < n; k++) {
            double[] t = times[k].clone();
            Arrays.sort(t);
            double median = t.length % 2 == 1 ? t[t.length / 2] : (t[t.length / 2 - 1] + t[t.length / 2]) / 2;
            Result res = new Result(name, sweep.get(k), median, t[0], cmp[k], stats[k], (long) width * height);
            out.add(res);
            log.printf(Locale.ROOT, "%s: %-32s %8.3f s  %s%n", name, res.setting.label(), median, cmp[k]);
        }
        markPareto(out);
        return out;
    }

    /** Marks the results no other result beats in both time and PSNR. */
    static void markPareto(List<Result> results) {
        for (Result a : results) {
            a.pareto = true;
            for (Result b : results) {
                if (b != a && b.medianSeconds <= a.medianSeconds && b.plottedPsnr() >= a.plottedPsnr()
                        && (b.medianSeconds < a.medianSeconds || b.plottedPsnr() > a.plottedPsnr())) {
                    a.pareto = false;
                    break;
                }
            }
        }
    }

    /** The first line of {@code tradeoff.csv}: the names of its columns. */
    public static final String CSV_HEADER = "scene,setting,family,sampler,level,threshold,depth,accuracy,median_s,min_s,"
            + "filtered_psnr_db,max_error,share_off_2,rays_total,rays_primary,rays_per_pixel,pareto";

    /**
     * Writes the results as CSV, with {@link #CSV_HEADER} first.
     *
     * @param file the target
     * @param results the results
     * @throws UncheckedIOException when the file cannot be written
     */
    public static void writeCsv(Path file, List<Result> results) {
        StringBuilder b = new StringBuilder(CSV_HEADER).append('\n');
        for (Result r : results) {
            Setting s = r.setting;
            b.append(String.join(",", r.scene, s.label(), s.family, s.sampler, Integer.toString(s.level),
                    s.sampler.equals("adaptive") ? fmt(s.threshold) : "", Integer.toString(s.depth), fmt(s.accuracy),
                    String.format(Locale.ROOT, "%.4f", r.medianSeconds), String.format(Locale.ROOT, "%.4f", r.minSeconds),
                    psnr(r.comparison.getFilteredPsnr()), Integer.toString(r.comparison.getMaxDifference()),
                    String.format(Locale.ROOT, "%.5f", r.comparison.getShareOff()),
                    Long.toString(r.rays.getTotal()), Long.toString(r.rays.getPrimary()),
                    String.format(Locale.ROOT, "%.2f", (double) r.rays.getTotal() / r.pixels),
                    Boolean.toString(r.pareto))).append('\n');
        }
        write(file, b.toString());
    }

    /**
     * Reads back the results of {@link #writeCsv} (for redrawing the charts).
     *
     * @param file the CSV
     * @return the results, without ray counts
     * @throws IllegalArgumentException when the file is not a CSV of this version, or a row is
     *     malformed: {@code FILE:LINE: what is wrong}
     * @throws UncheckedIOException {@code cannot read FILE: REASON} when the file cannot be read
     */
    public static List<Result> readCsv(Path file) {
        List<String> lines;
        try {
            lines = Files.readAllLines(file, StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + file + ": " + FileErrors.reason(e), e);
        }
        if (lines.isEmpty() || !lines.get(0).equals(CSV_HEADER)) {
            throw new IllegalArgumentException(file + " is not a tradeoff.csv of this version");
        }
        String[] columns = CSV_HEADER.split(",");
        List<Result> out = new ArrayList<>();
        for (int n = 1; n < lines.size(); n++) {
            String where = file + ":" + (n + 1) + ": ";
            String[] f = lines.get(n).split(",", -1);
            if (f.length != columns.length) {
                throw new IllegalArgumentException(where + "expected " + columns.length + " comma-separated fields ("
                        + CSV_HEADER + "), found " + f.length);
            }
            try {
                Setting s = new Setting(f[2], f[3], (int) field(f, 4, where, true),
                        f[5].isEmpty() ? 0 : field(f, 5, where, false), (int) field(f, 6, where, true),
                        field(f, 7, where, false));
                RenderStatistics rays = new RenderStatistics();
                Result r = new Result(f[0], s, field(f, 8, where, false), field(f, 9, where, false),
                        ImageComparison.of(f[10].equals("inf") ? Double.POSITIVE_INFINITY : field(f, 10, where, false),
                                (int) field(f, 11, where, true), field(f, 12, where, false)), rays, 1);
                r.pareto = Boolean.parseBoolean(f[16]);
                out.add(r);
            } catch (IllegalArgumentException e) {
                throw e.getMessage() != null && e.getMessage().startsWith(where) ? e
                        : new IllegalArgumentException(where + e.getMessage());
            }
        }
        return out;
    }

    /** Field k of a CSV row as a number, or an error naming its line and column. */
    private static double field(String[] f, int k, String where, boolean integer) {
        try {
            return integer ? Integer.parseInt(f[k]) : Double.parseDouble(f[k]);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(where + "bad " + (integer ? "integer" : "number") + " in column " + (k + 1)
                    + " (" + CSV_HEADER.split(",")[k] + "): '" + f[k] + "'");
        }
    }

    /**
     * Writes the results as markdown tables, one per scene.
     *
     * @param file the target
     * @param results the results
     * @param header the text before the tables
     * @throws UncheckedIOException when the file cannot be written
     */
    public static void writeMarkdown(Path file, List<Result> results, String header) {
        StringBuilder b = new StringBuilder(header);
        String scene = null;
        for (Result r : results) {
            if (!r.scene.equals(scene)) {
                scene = r.scene;
                b.append("\n## ").append(scene).append("\n\n")
                        .append("| setting | median time (s) | filtered PSNR (dB) | max error | pixels off > 2/255 "
                                + "| rays per pixel | Pareto |\n")
                        .append("|---|---:|---:|---:|---:|---:|:---:|\n");
            }
            b.append(String.format(Locale.ROOT, "| %s | %.3f | %s | %d | %.2f%% | %.1f | %s |%n", r.setting.label(),
                    r.medianSeconds, psnr(r.comparison.getFilteredPsnr()), r.comparison.getMaxDifference(),
                    100 * r.comparison.getShareOff(), (double) r.rays.getTotal() / r.pixels, r.pareto ? "**yes**" : ""));
        }
        write(file, b.toString());
    }

    /**
     * Draws filtered PSNR against time (logarithmic, ticks at 1-2-5) for one scene, the Pareto
     * front as a line with its settings labelled, as a PNG ({@link TradeoffChart}).
     *
     * @param file the target
     * @param results the results of the scene
     * @param title the chart's title
     * @throws UncheckedIOException when the file cannot be written
     */
    public static void writeChart(Path file, List<Result> results, String title) {
        BufferedImage image = TradeoffChart.draw(results, title).image();
        // by the rules of every output of Raja (TargetFile), not BitmapEncoder.saveBitmap's own write
        TargetFile.writeStream(file, out -> out.write(ImageEncoder.encodePng(image, Map.of())));
    }

    private static void write(Path file, String text) {
        TargetFile.writeStream(file, out -> out.write(text.getBytes(StandardCharsets.UTF_8)));
    }

    static String psnr(double v) {
        return Double.isInfinite(v) ? "inf" : String.format(Locale.ROOT, "%.2f", v);
    }

    /**
     * @param v a number
     * @return it as it was probably typed: "600", "0.5", "0.000001"
     */
    public static String plain(double v) {
        return Double.isFinite(v) ? java.math.BigDecimal.valueOf(v).stripTrailingZeros().toPlainString()
                : Double.toString(v);
    }

    static String fmt(double v) {
        return v == Math.rint(v) && Math.abs(v) < 1e9 ? Long.toString((long) v) : Double.toString(v);
    }
}
