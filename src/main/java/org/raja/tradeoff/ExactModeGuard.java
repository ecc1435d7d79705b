package org.raja.tradeoff;

import java.util.Locale;
import org.raja.image.Region;
import org.raja.renderer.RenderOptions;
import org.raja.scene.Scene;
import org.raja.tradeoff.ReferenceGuard.Probe;

/**
 * The cost guard of exact renders ({@code raja render -e}): estimates, from small probes, how
 * long a render with no cut level will take, before it starts. In exact mode nothing prunes
 * the ray tree, so nested dielectrics (each hit reflects and refracts) cost exponentially in
 * the depth: on 4 pixels of nested-glass.raj, depth 20 traces 0.2 million rays and depth 30
 * 25 million, and {@code -d 1000 -e} would never end. The estimate is made as
 * {@link ReferenceGuard}'s (raja tradeoff's reference):
 * <ol>
 * <li>rays per probe, for depth 1, 2, … up to the render's, from a 16x12 probe (the render's
 * camera, sampler and accuracy, one thread); ray counts are exact. The climb stops at the
 * render's depth; when the count stops growing (no ray reached the depth limit, so every
 * deeper limit traces the same rays); or once a probe traces over {@value #PROBE_CAP_RAYS}
 * rays (or takes over {@value #PROBE_CAP_SECONDS} s). Then the rays of deeper depths are
 * extrapolated: each depth multiplies them by the growth of the last probed depth over the
 * one before ({@value #UNKNOWN_GROWTH} when only depth 1 was probed);</li>
 * <li>seconds per ray from the deepest probe; when the estimate is over the budget, from the
 * quicker of it and the same probe again (warm), then from probes twice as wide and high while
 * they take under {@value ReferenceGuard#MIN_TIMED_SECONDS} s, so that neither the JIT's warm-up
 * nor the per-render overhead decides a refusal;</li>
 * <li>seconds = rays per probe × (the render's pixels / the probe's) × seconds per ray / the
 * render's threads.</li>
 * </ol>
 * The probes cost about a second on a scene whose exact render explodes, a few milliseconds on
 * a cheap one. The estimate is an order of magnitude, not a measurement.
 */
public final class ExactModeGuard {
    /** The default budget of {@code raja render --exact-budget}: ten minutes. */
    public static final int DEFAULT_BUDGET = 600;
    /**
     * A ray-count probe that traces more rays than this ends the climb; deeper depths are
     * extrapolated. A count, not a time, so that the climb is the same on a slow or loaded
     * machine and while the JIT compiler warms up (the first probes of a process run slower).
     */
    static final long PROBE_CAP_RAYS = 50_000;
    /** A ray-count probe longer than this also ends the climb: rays so costly make the count cap too long. */
    static final double PROBE_CAP_SECONDS = 2;
    /** The growth per depth assumed when the climb ended after one depth: each ray spawns a reflected and a refracted one. */
    static final double UNKNOWN_GROWTH = 2;
    /** Extrapolated ray counts stop here (a double would overflow). */
    private static final double MAX_RAYS = 1e300;

    private ExactModeGuard() {
    }

    /** What the probes found for one render. */
    public static final class Estimate {
        private final int depth;
        private final double rays;
        private final double seconds;
        private final int probedDepth;
        private final boolean extrapolated;
        private final double growth;
        private final int fittingDepth;
        private final int threads;
        private final double budget;

        Estimate(int depth, double rays, double seconds, int probedDepth, boolean extrapolated, double growth,
                int fittingDepth, int threads, double budget) {
            this.depth = depth;
            this.rays = rays;
            this.seconds = seconds;
            this.probedDepth = probedDepth;
            this.extrapolated = extrapolated;
            this.growth = growth;
            this.fittingDepth = fittingDepth;
            this.threads = threads;
            this.budget = budget;
        }

        /** @return the render's depth */
        public int getDepth() {
            return depth;
        }

        /** @return the estimated rays of the render */
        public double getRays() {
            return rays;
        }

        /** @return the estimated seconds of the render */
        public double getSeconds() {
            return seconds;
        }

        /** @return the deepest depth probed */
        public int getProbedDepth() {
            return probedDepth;
        }

        /** @return whether the rays of the render's depth were extrapolated from shallower probes */
        public boolean isExtrapolated() {
            return extrapolated;
        }

        /** @return the deepest depth whose estimate fits the budget, 0 when none does */
        public int getFittingDepth() {
            return fittingDepth;
        }

        /** @return whether the render's estimate fits the budget */
        public boolean fits() {
            return seconds <= budget;
        }

        /**
         * @return the estimate in words: "exact mode at depth 30 would trace about 2.5e7 rays,
         *     about 48 s on 2 threads (probes at depths 1 to 20, extrapolated by x1.6 per depth beyond)"
         */
        public String describe() {
            String how = extrapolated
                    ? String.format(Locale.ROOT, "probes at depths 1 to %d, extrapolated by x%.2g per depth beyond",
                            probedDepth, growth)
                    : probedDepth < depth ? "probes at depths 1 to " + probedDepth + ", deeper ones tracing the same rays"
                    : "probes at depths 1 to " + probedDepth;
            return "exact mode at depth " + depth + " would trace about " + ReferenceGuard.count(rays) + " rays, about "
                    + ReferenceGuard.duration(seconds) + " on " + threads + (threads == 1 ? " thread" : " threads")
                    + " (" + how + ")";
        }
    }

    /**
     * Probes a render and estimates its cost.
     *
     * @param scene the scene
     * @param options the render's settings (its sampler, depth, accuracy, size, window, threads)
     * @param budget the seconds the render may take, positive
     * @return the estimate
     */
    public static Estimate estimate(Scene scene, RenderOptions options, double budget) {
        Region window = options.getWindow();
        long pixels = (long) window.getWidth() * window.getHeight();
        int pw = Math.min(ReferenceGuard.PROBE_WIDTH, options.getWidth());
        int ph = Math.min(ReferenceGuard.PROBE_HEIGHT, options.getHeight());
        int depth = options.getDepth();
        double[] rays = new double[depth + 1];
        Probe last = null;
        int probed = 0;
        boolean saturated = false;
        for (int d = 1; d <= depth; d++) {
            last = Probe.run(scene, probeOptions(options, pw, ph, d));
            rays[d] = last.rays;
            probed = d;
            if (d > 1 && rays[d] == rays[d - 1]) {
                saturated = true;
                break;
            }
            if (last.rays > PROBE_CAP_RAYS || last.seconds > PROBE_CAP_SECONDS) {
                break;
            }
        }
        double growth = probed >= 2 && rays[probed - 1] > 0 ? Math.max(1, rays[probed] / rays[probed - 1])
                : UNKNOWN_GROWTH;
        for (int d = probed + 1; d <= depth; d++) {
            rays[d] = saturated ? rays[probed] : Math.min(MAX_RAYS, rays[d - 1] * growth);
        }
        int threads = ReferenceGuard.renderThreads(options.getThreads(), pixels);
        double perProbeRay = (double) pixels / ((long) pw * ph) / threads;
        double secondsPerRay = last.secondsPerRay();
        if (rays[depth] * perProbeRay * secondsPerRay > budget) {
            // timed again, warm: the first probes of a process run while the JIT compiler is still at work
            Probe again = Probe.run(scene, probeOptions(options, pw, ph, probed));
            secondsPerRay = Math.min(secondsPerRay, again.secondsPerRay());
        }
        int w = pw;
        int h = ph;
        Probe timed = last;
        while (rays[depth] * perProbeRay * secondsPerRay > budget && timed.seconds < ReferenceGuard.MIN_TIMED_SECONDS
                && (w < options.getWidth() || h < options.getHeight())) {
            w = Math.min(options.getWidth(), 2 * w);
            h = Math.min(options.getHeight(), 2 * h);
            timed = Probe.run(scene, probeOptions(options, w, h, probed));
            secondsPerRay = timed.secondsPerRay();
        }
        int fitting = 0;
        for (int d = 1; d <= depth; d++) {
            if (rays[d] * perProbeRay * secondsPerRay <= budget) {
                fitting = d;
            }
        }
        return new Estimate(depth, Math.min(MAX_RAYS, rays[depth] * pixels / ((long) pw * ph)),
                rays[depth] * perProbeRay * secondsPerRay, probed, !saturated && probed < depth, growth, fitting,
                threads, budget);
    }

    private static RenderOptions probeOptions(RenderOptions options, int w, int h, int depth) {
        return RenderOptions.builder().size(w, h).depth(depth).accuracy(options.getAccuracy())
                .sampler(options.getSampler()).threads(1).build();
    }
}
