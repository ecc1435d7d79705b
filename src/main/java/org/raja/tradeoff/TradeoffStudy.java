package org.raja.tradeoff;

import java.awt.image.BufferedImage;
import java.io.PrintStream;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.raja.Numbers;
import org.raja.image.ImageComparison;
import org.raja.renderer.CostGuard;
import org.raja.renderer.GridSampler;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.RenderStatistics;
import org.raja.renderer.Renderer;
import org.raja.renderer.Sampler;
import org.raja.scene.Scene;

/**
 * The speed-for-accuracy study of {@code raja tradeoff}: renders a reference of each scene
 * (cached by {@link ReferenceCache}, its cost kept by {@link ReferenceGuard}), then each
 * setting of a sweep (timed in-process, median of repeats after a warm-up, the settings
 * interleaved), compares it with the reference and marks the {@link ParetoFront}. The reports
 * are {@code org.raja.tradeoff.report}'s.
 */
public final class TradeoffStudy {
    /** Channel difference (in 1/255) beyond which a pixel counts as off. */
    static final int OFF_TOLERANCE = 2;

    private final StudyParameters p;
    private final PrintStream log;
    private final ReferenceCache cache;
    private final Map<String, Reference> references = new LinkedHashMap<>();

    /**
     * @param parameters the study's parameters
     * @param log receives the progress lines
     */
    public TradeoffStudy(StudyParameters parameters, PrintStream log) {
        this.p = parameters;
        this.log = log;
        this.cache = new ReferenceCache(parameters, log);
    }

    /**
     * @param accuracy a cut-level factor
     * @return "exact" for accuracy 0, else "accuracy X"
     */
    public static String accuracyLabel(double accuracy) {
        return accuracy == 0 ? "exact" : "accuracy " + Numbers.brief(accuracy);
    }

    /** @return the reference of each scene run so far, by scene name, in run order */
    public Map<String, Reference> references() {
        return Collections.unmodifiableMap(references);
    }

    /**
     * The reference of a scene, in this order: read from the cache at the requested depth (with
     * {@code --reuse-reference}); else the cost guard chooses the depth (unless the budget is 0);
     * then read from the cache at the deepest depth from the requested one down to one below the
     * guard's choice, or rendered at the guard's depth and written there.
     */
    private BufferedImage reference(String name, Scene scene) {
        BufferedImage image = cache.read(name, p.referenceDepth());
        if (image != null) {
            references.put(name,
                    new Reference(p.referenceLevel(), p.referenceDepth(), p.referenceDepth(), p.referenceAccuracy(), null));
            return image;
        }
        int depth = p.referenceDepth();
        ReferenceGuard.Decision decision = null;
        if (p.referenceBudget() > 0) {
            decision = new ReferenceGuard(p.width(), p.height(), p.referenceLevel(), p.referenceAccuracy(), p.referenceBudget(), p.threads())
                    .decide(scene, p.referenceDepth());
            depth = decision.depth;
            log.println(describe(name, decision));
        }
        // a cached reference deeper than the guard's choice, or one step shallower (its estimate
        // is noisy: two runs on nested.raj chose 13 and 14), is read rather than rendered again
        if (decision != null && decision.lowered()) {
            for (int d = p.referenceDepth() - 1; d >= Math.max(1, depth - 1); d--) {
                image = cache.read(name, d);
                if (image != null) {
                    references.put(name, new Reference(p.referenceLevel(), p.referenceDepth(), d, p.referenceAccuracy(), decision));
                    return image;
                }
            }
        }
        references.put(name, new Reference(p.referenceLevel(), p.referenceDepth(), depth, p.referenceAccuracy(), decision));
        long t0 = System.nanoTime();
        image = new Renderer(options(new GridSampler(p.referenceLevel()), depth, p.referenceAccuracy())).render(scene);
        log.printf(Locale.ROOT, "%s: reference (grid %d, depth %d, %s) in %.1f s%n", name, p.referenceLevel(), depth,
                accuracyLabel(p.referenceAccuracy()), (System.nanoTime() - t0) / 1e9);
        cache.write(name, depth, image);
        return image;
    }

    /** The console line of the guard's decision. */
    private String describe(String name, ReferenceGuard.Decision d) {
        String acc = accuracyLabel(p.referenceAccuracy());
        String probe = String.format(Locale.ROOT, "probe: %s rays per primary ray%s, %s of probes",
                CostGuard.count(d.requestedRaysPerPrimary),
                d.atLeast ? " at depth " + d.probedDepth + ", deeper probes stopped" : "",
                CostGuard.duration(d.probeSeconds));
        if (!d.lowered()) {
            return String.format(Locale.ROOT, "%s: reference at depth %d, %s: about %s (%s), %s "
                    + "--reference-budget %s s%s", name, d.depth, acc, CostGuard.duration(d.seconds), probe,
                    d.seconds <= p.referenceBudget() ? "within" : "over", Numbers.plain(p.referenceBudget()),
                    d.seconds <= p.referenceBudget() ? "" : ", and no lower depth is cheaper");
        }
        return String.format(Locale.ROOT, "%s: reference at depth %d, %s would take %s %s (%s); using depth %d "
                + "(about %s%s). Choose with --reference-depth, --reference-accuracy, --reference-budget.", name,
                d.requestedDepth, acc, d.atLeast ? "more than" : "about", CostGuard.duration(d.requestedSeconds),
                probe, d.depth, CostGuard.duration(d.seconds),
                d.seconds <= p.referenceBudget() ? ", within --reference-budget " + Numbers.plain(p.referenceBudget()) + " s"
                        : "; depth 1 is the least");
    }

    private RenderOptions options(Sampler sampler, int depth, double accuracy) {
        RenderOptions.Builder b = RenderOptions.builder().size(p.width(), p.height()).depth(depth).accuracy(accuracy)
                .sampler(sampler);
        if (p.threads() != null) {
            b.threads(p.threads());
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
        double[][] times = new double[n][p.repeats()];
        for (int k = 0; k < n; k++) { // the warm-up render gives the image and the ray counts
            Setting s = sweep.get(k);
            stats[k] = new RenderStatistics();
            BufferedImage img = new Renderer(options(s.toSampler(), s.depth(), s.accuracy())).render(scene, stats[k]);
            cmp[k] = ImageComparison.compare(reference, img, OFF_TOLERANCE);
        }
        for (int r = 0; r < p.repeats(); r++) { // interleaved, so that load changes hit every setting
            for (int k = 0; k < n; k++) {
                Setting s = sweep.get(k);
                Renderer renderer = new Renderer(options(s.toSampler(), s.depth(), s.accuracy()));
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
            Result res = new Result(name, sweep.get(k), median, t[0], cmp[k], stats[k], (long) p.width() * p.height(), false);
            out.add(res);
            log.printf(Locale.ROOT, "%s: %-32s %8.3f s  %s%n", name, res.setting().label(), median, cmp[k]);
        }
        return ParetoFront.mark(out);
    }
}
