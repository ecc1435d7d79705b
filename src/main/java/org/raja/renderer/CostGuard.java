package org.raja.renderer;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.raja.image.Region;
import org.raja.scene.Camera;
import org.raja.scene.Scene;

/**
 * An estimate of a render's work before it starts, from probes: whatever makes it large
 * (depth, accuracy, textures that return more light than they receive, sampler level,
 * size), and the settings that would fit a budget.
 *
 * <p>A probe renders the pixels of a fixed grid of {@value #PROBE_SIDE}x{@value #PROBE_SIDE}
 * over the render's window with the render's sampler, depth and accuracy, on the calling
 * thread, and stops when it has traced {@value #PROBE_CAP} rays. A probe that finishes gives
 * the rays per pixel at that depth. When the probe at the render's depth stops early, the
 * depths 1, 2, ... are probed until one stops, and the rays per sample beyond the last
 * finished depth are extrapolated by the growth of its last step, at least the lower bound
 * the stopped probe gives. The rays of the render are the rays per pixel times the pixels
 * of the window, and its time those rays times the probe's time per ray divided by the
 * render's threads.
 *
 * <p>When the estimate is over the budget, the time per ray is measured again
 * on larger probes, until one takes {@value #MIN_TIMED_SECONDS} s (the first probes of a
 * process run interpreted, tens of times slower), and the least kept; the depths below the render's are probed for the deepest that fits,
 * and a render with an accuracy below 1 is estimated again at accuracy 1.
 *
 * <p>The guard is opt-in for the library ({@link RenderOptions.Builder#budget}); the command
 * line sets a budget by default. Deterministic in its ray counts; its times are measured.
 */
public final class CostGuard {
    /** The command line's default budget, in seconds. */
    public static final double DEFAULT_BUDGET = 600;
    /** Sample points per side of a probe's grid. */
    static final int PROBE_SIDE = 6;
    /** The rays after which a probe stops. */
    static final long PROBE_CAP = 50_000;
    /** The rays after which a timing probe stops. */
    static final long TIMING_CAP = 2_000_000;
    /** The time a timing probe takes at least, unless it reaches the window's size or its cap. */
    static final double MIN_TIMED_SECONDS = 0.3;
    /** The growth per depth assumed when fewer than two depths could be probed. */
    static final double UNKNOWN_GROWTH = 2;
    private static final double MAX_RAYS = 1e300;

    private CostGuard() {
    }

    /**
     * The rays of the render that each setting change would give, and the verdict.
     */
    public static final class Estimate {
        private final RenderOptions options;
        private final double[] raysPerSample;
        private final double samples;
        private final double samplesPerPixel;
        private final double secondsPerRay;
        private final int threads;
        private final double budget;
        private final int probedDepth;
        private final boolean extrapolated;
        private double fittingAccuracy;

        Estimate(RenderOptions options, double[] raysPerSample, double samples, double samplesPerPixel,
                double secondsPerRay, int threads, double budget, int probedDepth, boolean extrapolated) {
            this.options = options;
            this.raysPerSample = raysPerSample;
            this.samples = samples;
            this.samplesPerPixel = samplesPerPixel;
            this.secondsPerRay = secondsPerRay;
            this.threads = threads;
            this.budget = budget;
            this.probedDepth = probedDepth;
            this.extrapolated = extrapolated;
        }

        /** @return the estimated rays of the render (at most 1e300) */
        public double getRays() {
            return rays(options.getDepth());
        }

        /** @return the estimated wall time of the render, in seconds */
        public double getSeconds() {
            return seconds(options.getDepth());
        }

        /** @return the budget the estimate was made against, in seconds */
        public double getBudget() {
            return budget;
        }

        /** @return whether the estimated time is within the budget */
        public boolean fits() {
            return getSeconds() <= budget;
        }

        /** @return the deepest depth whose estimate fits the budget, 0 when none does */
        public int getFittingDepth() {
            int fitting = 0;
            for (int d = 1; d <= options.getDepth(); d++) {
                if (seconds(d) <= budget) {
                    fitting = d;
                }
            }
            return fitting;
        }

        /**
         * @return the default accuracy, 1, when the render's accuracy is smaller and the
         *     render at accuracy 1 fits the budget (estimated only for a render over it); else 0
         */
        public double getFittingAccuracy() {
            return fittingAccuracy;
        }

        /** @return the samples (primary rays) per pixel of the render's sampler, as the probe measured them */
        public double getSamplesPerPixel() {
            return samplesPerPixel;
        }

        /** @return the estimated time over the budget, as a factor */
        public double getOverBudget() {
            return getSeconds() / budget;
        }

        /** @return the settings estimated */
        public RenderOptions getOptions() {
            return options;
        }

        /** @return whether the estimate extrapolates beyond the depths probed to the end */
        public boolean isExtrapolated() {
            return extrapolated;
        }

        private double rays(int depth) {
            return Math.min(MAX_RAYS, raysPerSample[depth] * samples);
        }

        private double seconds(int depth) {
            return rays(depth) * secondsPerRay / threads;
        }

        /** @return the estimate in a sentence: rays, time, threads and how it was made */
        public String describe() {
            String how = extrapolated
                    ? String.format(Locale.ROOT, "probes at depths 1 to %d, extrapolated beyond", probedDepth)
                    : "a probe at depth " + options.getDepth();
            return "this render would trace about " + count(getRays()) + " rays, about " + duration(getSeconds())
                    + " on " + threads + (threads == 1 ? " thread" : " threads") + " (" + how + ")";
        }

        /**
         * The settings that make the render fit, each named by the library's option: a
         * depth that fits, a larger accuracy when the cut level is small, fewer samples
         * per pixel, fewer pixels.
         *
         * @return the advice, one item per setting, in that order
         */
        public List<String> advice() {
            List<String> a = new ArrayList<>();
            int fitting = getFittingDepth();
            if (fitting > 0) {
                a.add("depth " + fitting + " fits the budget");
            }
            if (fittingAccuracy > 0) {
                a.add("accuracy " + plain(fittingAccuracy) + " fits the budget");
            }
            if (getSamplesPerPixel() > 1) {
                a.add("a sampler of fewer samples (now " + count(getSamplesPerPixel()) + " per pixel)");
            }
            if (getOverBudget() < 1e6) {
                a.add("about " + count(Math.ceil(getOverBudget())) + " times fewer pixels");
            }
            return a;
        }
    }

    /**
     * Thrown by a render whose estimate is over its options' budget.
     */
    public static final class OverBudgetException extends IllegalStateException {
        private static final long serialVersionUID = 1L;
        private final transient Estimate estimate;

        OverBudgetException(Estimate estimate) {
            super(estimate.describe() + ", over the budget of " + plain(estimate.getBudget()) + " s"
                    + (estimate.advice().isEmpty() ? "" : "; " + String.join("; ", estimate.advice())));
            this.estimate = estimate;
        }

        /** @return the estimate that was over the budget */
        public Estimate getEstimate() {
            return estimate;
        }
    }

    /**
     * Estimates a render.
     *
     * @param scene the scene
     * @param options the render's settings
     * @param budget the budget in seconds the estimate is judged against
     * @return the estimate
     */
    public static Estimate estimate(Scene scene, RenderOptions options, double budget) {
        int depth = options.getDepth();
        double[] perSample = new double[depth + 1];
        Probe full = Probe.run(scene, options, depth);
        int probed;
        boolean extrapolated;
        Probe timed;
        if (full.finished) {
            // rays grow with depth: the render's depth bounds the others until they are probed
            java.util.Arrays.fill(perSample, 1, depth + 1, full.perSample());
            probed = depth;
            extrapolated = false;
            timed = full;
        } else {
            Probe last = null;
            Probe stopped = full;
            probed = 0;
            for (int d = 1; d < depth; d++) {
                Probe p = Probe.run(scene, options, d);
                if (!p.finished) {
                    stopped = p;
                    break;
                }
                perSample[d] = p.perSample();
                probed = d;
                last = p;
            }
            double growth = probed >= 2 && perSample[probed - 1] > 0
                    ? Math.max(1, perSample[probed] / perSample[probed - 1]) : UNKNOWN_GROWTH;
            double base = probed > 0 ? perSample[probed] : 1;
            for (int d = probed + 1; d <= depth; d++) {
                base = Math.min(MAX_RAYS, base * growth);
                perSample[d] = base;
            }
            // the stopped probe traced its cap within the pixels it began: a lower bound
            int at = probed + 1;
            double bound = stopped.perSample();
            for (int d = at; d <= depth; d++) {
                perSample[d] = Math.max(perSample[d], bound);
            }
            extrapolated = true;
            timed = last != null ? last : stopped;
        }
        Region window = options.getWindow();
        double samples = (double) window.getWidth() * window.getHeight();
        // the sampler's own samples per pixel, measured on the probe's pixels (the deepest one finished)
        Probe counted = full.finished ? full : timed;
        double perPixel = counted.samples > 0 ? (double) counted.primaries / counted.samples : 1;
        int threads = Math.max(1, Math.min(options.getThreads(), Runtime.getRuntime().availableProcessors()));
        double secondsPerRay = timed.secondsPerRay();
        Estimate e = new Estimate(options, perSample, samples, perPixel, secondsPerRay, threads, budget, probed,
                extrapolated);
        if (!e.fits()) {
            // timed again, on larger probes: the first probes of a process run interpreted
            secondsPerRay = Probe.secondsPerRay(scene, options, timed.depth, secondsPerRay);
            if (!extrapolated) {
                // the depths below the render's, for the fitting depth
                for (int d = 1; d < depth; d++) {
                    Probe p = Probe.run(scene, options, d);
                    perSample[d] = p.finished ? p.perSample() : perSample[depth];
                }
            }
            e = new Estimate(options, perSample, samples, perPixel, secondsPerRay, threads, budget, probed,
                    extrapolated);
            if (!e.fits() && options.getAccuracy() < 1) {
                Estimate at1 = estimate(scene, options.toBuilder().accuracy(1).build(), budget);
                e.fittingAccuracy = at1.fits() ? 1 : 0;
            }
        }
        return e;
    }

    /**
     * Refuses a render whose estimate is over the budget.
     *
     * @param scene the scene
     * @param options the render's settings; nothing is done when their budget is 0
     * @throws OverBudgetException when the estimate is over the budget
     */
    static void check(Scene scene, RenderOptions options) {
        if (options.getBudget() == 0) {
            return;
        }
        Estimate e = estimate(scene, options, options.getBudget());
        if (!e.fits()) {
            throw new OverBudgetException(e);
        }
    }

    /** One probe: the rays it traced, in how many of its samples, and its time. */
    private static final class Probe {
        final int depth;
        final long rays;
        final long primaries;
        final int samples;
        final boolean finished;
        final double seconds;

        Probe(int depth, long rays, long primaries, int samples, boolean finished, double seconds) {
            this.depth = depth;
            this.rays = rays;
            this.primaries = primaries;
            this.samples = samples;
            this.finished = finished;
            this.seconds = seconds;
        }

        double perSample() {
            return (double) rays / samples;
        }

        double secondsPerRay() {
            return seconds / Math.max(1, rays);
        }

        static Probe run(Scene scene, RenderOptions options, int depth) {
            return run(scene, options, depth, PROBE_SIDE, PROBE_CAP);
        }

        /**
         * The render's sampler on {@code side}x{@code side} pixels spread over the window, with
         * the render's accuracy at {@code depth}, stopped after {@code cap} rays.
         */
        static Probe run(Scene scene, RenderOptions options, int depth, int side, long cap) {
            AdvancedRayTracer tracer = new AdvancedRayTracer(scene.getWorld(), depth, options.getAccuracy());
            Camera camera = scene.getCamera();
            Sampler sampler = options.getSampler();
            Region win = options.getWindow();
            int fw = options.getWidth();
            int fh = options.getHeight();
            TraceContext ctx = new TraceContext();
            ctx.limitRays(cap);
            Sampler.SampleTracer sample = (x, y, acc) -> tracer.trace(camera.ray(x, y), ctx, acc);
            double[] out = new double[3];
            int done = 0;
            boolean finished = true;
            long t0 = System.nanoTime();
            try {
                for (int j = 0; j < side; j++) {
                    for (int i = 0; i < side; i++) {
                        int px = win.getX() + (int) ((i + 0.5) * win.getWidth() / side);
                        int py = win.getY() + (int) ((j + 0.5) * win.getHeight() / side);
                        done++;
                        sampler.pixel(px, py, fw, fh, sample, out);
                    }
                }
            } catch (TraceContext.RayLimitException e) {
                finished = false;
            }
            double s = (System.nanoTime() - t0) / 1e9;
            return new Probe(depth, ctx.getStatistics().getTotal(), ctx.getStatistics().getPrimary(), done, finished,
                    s);
        }

        /**
         * The time per ray of the JIT-compiled tracer, nearly: probes of 4 times as many
         * pixels each time, until one takes {@value #MIN_TIMED_SECONDS} s (the first probes of a
         * process run interpreted), the least time per ray kept.
         */
        static double secondsPerRay(Scene scene, RenderOptions options, int depth, double first) {
            double best = first;
            Region win = options.getWindow();
            for (int side = 2 * PROBE_SIDE; side <= 8 * PROBE_SIDE; side *= 2) {
                Probe p = run(scene, options, depth, Math.min(side, Math.max(win.getWidth(), win.getHeight())),
                        TIMING_CAP);
                best = Math.min(best, p.secondsPerRay());
                if (p.seconds >= MIN_TIMED_SECONDS || !p.finished) {
                    break;
                }
            }
            return best;
        }
    }

    /**
     * @param seconds a duration
     * @return it in words: "0.5 s", "41 s", "7 min", "3.2 h", "12 days", "3.1e8 years"
     */
    public static String duration(double seconds) {
        if (seconds < 10) {
            return String.format(Locale.ROOT, "%.2g s", seconds);
        } else if (seconds < 90) {
            return String.format(Locale.ROOT, "%.0f s", seconds);
        } else if (seconds < 90 * 60) {
            return String.format(Locale.ROOT, "%.0f min", seconds / 60);
        } else if (seconds < 48 * 3600) {
            return String.format(Locale.ROOT, "%.1f h", seconds / 3600);
        } else if (seconds < 730 * 86400) {
            return String.format(Locale.ROOT, "%.0f days", seconds / 86400);
        }
        return count(seconds / (365.25 * 86400)) + " years";
    }

    /**
     * @param v a positive count
     * @return it with two significant digits, as "3.0", "51" or "1.3e3"
     */
    public static String count(double v) {
        if (!(v < 1e300)) {
            return "1e300 or more";
        }
        if (v < 1000) {
            return String.format(Locale.ROOT, v < 10 ? "%.1f" : "%.0f", v);
        }
        int e = (int) Math.floor(Math.log10(v));
        double m = v / Math.pow(10, e);
        if (m >= 9.95) {
            m /= 10;
            e++;
        }
        return String.format(Locale.ROOT, "%.1fe%d", m, e);
    }

    /** A number without a trailing ".0". */
    static String plain(double v) {
        return v == Math.rint(v) && Math.abs(v) < 1e15 ? Long.toString((long) v) : Double.toString(v);
    }
}
