package org.raja.tradeoff;

import java.util.Locale;
import org.raja.renderer.BasicSampler;
import org.raja.renderer.RenderListener;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.RenderStatistics;
import org.raja.renderer.Renderer;
import org.raja.scene.Scene;

/**
 * The cost guard of the reference of {@code raja tradeoff}: estimates how long the reference
 * would take from small probes and lowers its depth until the estimate fits a budget.
 *
 * <p>In exact mode nothing prunes the ray tree, so a scene of nested dielectrics (each hit
 * reflects and refracts) can cost exponentially in the depth. The estimate is
 * <em>seconds per ray</em> × <em>rays per primary ray</em> at the depth × width × height ×
 * level² / threads:
 * <ol>
 * <li>rays per primary ray, for depth 1, 2, … up to the requested one, from a 16x12 probe
 * (the reference's camera, basic sampler, the reference's accuracy); ray counts are exact.
 * The climb goes upwards, so that no probe costs much more than the one before it (the
 * ray tree at most doubles, or so, per level): it stops at the requested depth, when the
 * count stops growing (then no ray reached the depth limit, and every deeper limit traces
 * the same rays), or once one probe takes more than about a second;</li>
 * <li>seconds per ray, on one thread (divided by the reference's threads), from a probe at
 * the depth rendered again larger (twice the width and height each time, up to the
 * reference's size) until it takes {@value #MIN_TIMED_SECONDS} s, so that the per-render
 * overhead and the warm-up do not dominate. The deepest probed depth is timed first; while
 * the estimate is over the budget, the depth goes down one step and that depth is timed in
 * turn (deep rays cost more each: on nested.raj 0.8 µs at depth 16 against 0.4 µs at depth
 * 13, so one time per ray would not do). Wall times are honest but noisy: the estimate is an
 * order of magnitude, not a measurement.</li>
 * </ol>
 * The depth used is the deepest one whose estimate fits the budget, or 1.
 */
final class ReferenceGuard {
    /** The width of the ray-count probe, in pixels (less when the image is smaller). */
    static final int PROBE_WIDTH = 16;
    /** The height of the ray-count probe, in pixels (less when the image is smaller). */
    static final int PROBE_HEIGHT = 12;
    /** The shortest probe render that is trusted for the seconds per ray. */
    static final double MIN_TIMED_SECONDS = 0.3;
    /** A ray-count probe longer than this (plus a share of the budget) ends the climb. */
    static final double PROBE_CAP_SECONDS = 1;

    /** What the guard found for one scene. */
    static final class Decision {
        /** The depth asked for. */
        final int requestedDepth;
        /** The depth to render the reference at. */
        final int depth;
        /** The estimated seconds of the reference at the requested depth (a lower bound when {@link #atLeast}). */
        final double requestedSeconds;
        /** Whether the requested depth was not probed (the probes grew too long): its estimate is a lower bound. */
        final boolean atLeast;
        /** The deepest depth probed. */
        final int probedDepth;
        /** The estimated seconds of the reference at {@link #depth}. */
        final double seconds;
        /** Rays per primary ray of the probe at the requested depth (at {@link #probedDepth} when {@link #atLeast}). */
        final double requestedRaysPerPrimary;
        /** Rays per primary ray of the probe at {@link #depth}. */
        final double raysPerPrimary;
        /** Seconds per ray on one thread, measured by the timed probe at {@link #depth}. */
        final double secondsPerRay;
        /** The wall time of all the probes, in seconds. */
        final double probeSeconds;

        Decision(int requestedDepth, int depth, double requestedSeconds, boolean atLeast, int probedDepth,
                double seconds, double requestedRaysPerPrimary, double raysPerPrimary, double secondsPerRay,
                double probeSeconds) {
            this.requestedDepth = requestedDepth;
            this.depth = depth;
            this.requestedSeconds = requestedSeconds;
            this.atLeast = atLeast;
            this.probedDepth = probedDepth;
            this.seconds = seconds;
            this.requestedRaysPerPrimary = requestedRaysPerPrimary;
            this.raysPerPrimary = raysPerPrimary;
            this.secondsPerRay = secondsPerRay;
            this.probeSeconds = probeSeconds;
        }

        /** @return whether the depth was lowered */
        boolean lowered() {
            return depth != requestedDepth;
        }
    }

    private final int width;
    private final int height;
    private final int level;
    private final double accuracy;
    private final double budget;
    private final Integer threads;

    /**
     * @param width the reference's width
     * @param height the reference's height
     * @param level the reference's grid level (level² rays per pixel)
     * @param accuracy the reference's accuracy (0: exact)
     * @param budget the seconds the reference may take, positive
     * @param threads the render threads, or null for the default
     */
    ReferenceGuard(int width, int height, int level, double accuracy, double budget, Integer threads) {
        this.width = width;
        this.height = height;
        this.level = level;
        this.accuracy = accuracy;
        this.budget = budget;
        this.threads = threads;
    }

    /** One probe render: its rays, its primary rays and its wall time . */
    static final class Probe {
        final long rays;
        final long primary;
        final double seconds;

        Probe(long rays, long primary, double seconds) {
            this.rays = rays;
            this.primary = primary;
            this.seconds = seconds;
        }

        /** @return the probe's time per ray traced */
        double secondsPerRay() {
            return seconds / Math.max(1, rays);
        }

        /**
         * @param scene the scene
         * @param options the probe's settings (on one thread: small renders split unevenly among
         *     threads, which made the times noisier)
         * @return the probe
         */
        static Probe run(Scene scene, RenderOptions options) {
            RenderStatistics stats = new RenderStatistics();
            Renderer renderer = new Renderer(options);
            long t0 = System.nanoTime();
            renderer.render(scene, stats, RenderListener.NONE);
            double s = (System.nanoTime() - t0) / 1e9;
            return new Probe(stats.getTotal(), stats.getPrimary(), s);
        }
    }

    private Probe probe(Scene scene, int w, int h, int depth) {
        return Probe.run(scene, RenderOptions.builder().size(w, h).depth(depth).accuracy(accuracy)
                .sampler(BasicSampler.INSTANCE).threads(1).build());
    }

    /** The threads the reference render will use. */
    private int referenceThreads() {
        return renderThreads(threads != null ? threads : RenderOptions.builder().build().getThreads(),
                (long) width * height);
    }

    /**
     * @param threads the threads asked for
     * @param pixels the pixels of the render
     * @return the threads the render uses: the renderer uses no more than one per 32x32 pixels
     */
    static int renderThreads(int threads, long pixels) {
        return (int) Math.max(1, Math.min(threads, (pixels + 1023) / 1024));
    }

    /**
     * Probes the scene and chooses the reference's depth.
     *
     * @param scene the scene
     * @param requestedDepth the depth asked for, at least 1
     * @return the decision
     */
    Decision decide(Scene scene, int requestedDepth) {
        long t0 = System.nanoTime();
        int pw = Math.min(PROBE_WIDTH, width);
        int ph = Math.min(PROBE_HEIGHT, height);
        double referencePrimary = (double) width * height * level * level;
        // the cost of a probe is about that of the reference times this; a probe at a depth that fits the budget
        // takes about budget * share: beyond ten times that (and a second), deeper probes cannot fit
        double share = (double) pw * ph / referencePrimary;
        double cap = PROBE_CAP_SECONDS + 10 * budget * share;
        double[] raysPerPrimary = new double[requestedDepth + 1];
        long previous = -1;
        Probe last = null;
        int lastDepth = 0;
        int probed = 0;
        int saturatedAt = 0;
        for (int d = 1; d <= requestedDepth; d++) {
            Probe p = probe(scene, pw, ph, d);
            // no camera ray at all when even a primary ray weighs less than the cut level
            raysPerPrimary[d] = p.primary == 0 ? 0 : (double) p.rays / p.primary;
            probed = d;
            last = p;
            lastDepth = d;
            if (p.rays == previous) { // saturated: no ray reached the depth limit, so deeper limits trace the same
                saturatedAt = d;
                for (int e = d + 1; e <= requestedDepth; e++) {
                    raysPerPrimary[e] = raysPerPrimary[d];
                }
                probed = requestedDepth;
                break;
            }
            previous = p.rays;
            if (p.seconds > cap) {
                break;
            }
        }
        // time the deepest probed depth; while its estimate is over the budget, go one depth down and time that one
        // (timing each depth, not reusing the last seconds per ray: deep rays cost more each)
        double perRayPrimary = referencePrimary / referenceThreads();
        Probe timed = timed(scene, last, pw, ph, lastDepth, true);
        double secondsPerRay = timed.secondsPerRay();
        double requestedSeconds = secondsPerRay * perRayPrimary * raysPerPrimary[probed];
        int depth = probed;
        double seconds = requestedSeconds;
        while (seconds > budget && depth > 1) {
            depth--;
            if (saturatedAt > 0 && depth >= saturatedAt - 1) {
                // from depth saturatedAt - 1 up every depth traces the same rays: same image, same cost
                depth = saturatedAt - 2;
                if (depth < 1) { // no depth is cheaper
                    depth = probed;
                    break;
                }
            }
            timed = timed(scene, null, pw, ph, depth, false);
            secondsPerRay = timed.secondsPerRay();
            seconds = secondsPerRay * perRayPrimary * raysPerPrimary[depth];
        }
        return new Decision(requestedDepth, depth, requestedSeconds, probed < requestedDepth, probed, seconds,
                raysPerPrimary[probed], raysPerPrimary[depth], secondsPerRay, (System.nanoTime() - t0) / 1e9);
    }

    /**
     * A probe long enough to time: the given one if it took {@value #MIN_TIMED_SECONDS} s, else
     * probes of twice the width and height, up to the reference's size, until one does.
     *
     * @param again whether to render the last size once more and keep the quicker: the first
     *     timing of a run comes while the JIT is still compiling (on csg.raj it alone made the
     *     estimate three times the render)
     */
    private Probe timed(Scene scene, Probe first, int pw, int ph, int depth, boolean again) {
        Probe p = first != null ? first : probe(scene, pw, ph, depth);
        int w = pw;
        int h = ph;
        while (p.seconds < MIN_TIMED_SECONDS && (w < width || h < height)) {
            w = Math.min(width, 2 * w);
            h = Math.min(height, 2 * h);
            p = probe(scene, w, h, depth);
        }
        if (again) {
            Probe q = probe(scene, w, h, depth);
            if (q.seconds < p.seconds) {
                p = q;
            }
        }
        return p;
    }
}
