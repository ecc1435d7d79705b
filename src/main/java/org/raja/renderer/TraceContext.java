package org.raja.renderer;

import org.raja.Ray;
import org.raja.intersection.Hit;
import org.raja.intersection.IntersectionState;

/**
 * The per-thread state of a tracer: the intersection scratch space, one hit record per
 * recursion level, and the ray counts. Create one per thread; never share it.
 */
public final class TraceContext {
    private final IntersectionState state = new IntersectionState();
    private final RenderStatistics statistics = new RenderStatistics();
    private Hit[] hits = new Hit[0];
    private final Hit shadowHit = new Hit();
    private long covered;
    private long raysLeft = Long.MAX_VALUE;

    /** Creates fresh per-thread state. */
    public TraceContext() {
        // empty
    }

    /** @return the intersection scratch space */
    public IntersectionState getState() {
        return state;
    }

    /** @return the ray counts of this thread (only the counts are filled) */
    public RenderStatistics getStatistics() {
        return statistics;
    }

    /**
     * @return how many primary rays traced with this context hit a solid (the coverage
     *     count; the difference of two readings counts the hits of the rays in between)
     */
    public long getPrimaryHits() {
        return covered;
    }

    void countPrimaryHit() {
        covered++;
    }

    /**
     * Stops the tracing of this context after {@code rays} more rays, with a
     * {@link RayLimitException} (the cost guard's probes).
     */
    void limitRays(long rays) {
        raysLeft = rays;
    }

    /** Counts a ray against the limit. */
    void spendRay() {
        if (--raysLeft < 0) {
            throw RayLimitException.INSTANCE;
        }
    }

    /** A probe's ray limit reached: thrown through the tracer, without a stack trace. */
    static final class RayLimitException extends RuntimeException {
        private static final long serialVersionUID = 1L;
        static final RayLimitException INSTANCE = new RayLimitException();

        private RayLimitException() {
            super("ray limit reached", null, false, false);
        }
    }

    private RayStack stack;

    /** The stack of rays still to trace, for a tracer of that maximum depth. */
    RayStack stack(int maxDepth) {
        RayStack s = stack;
        if (s == null || s.capacity() < maxDepth + 2) {
            s = new RayStack(maxDepth + 2);
            stack = s;
        }
        return s;
    }

    /**
     * The rays of a ray tree still to trace, with their depths and weights: each ray traced
     * pushes at most two, so a tree of depth D never holds more than D + 1.
     */
    static final class RayStack {
        private final Ray[] rays;
        private final int[] depths;
        private final double[] weights;
        private int size;

        RayStack(int capacity) {
            rays = new Ray[capacity];
            depths = new int[capacity];
            weights = new double[3 * capacity];
        }

        int capacity() {
            return rays.length;
        }

        int size() {
            return size;
        }

        void push(Ray ray, int depth, double wr, double wg, double wb) {
            int k = size++;
            rays[k] = ray;
            depths[k] = depth;
            weights[3 * k] = wr;
            weights[3 * k + 1] = wg;
            weights[3 * k + 2] = wb;
        }

        /** Pops the top entry; its fields stay readable until the next push. */
        int pop() {
            return --size;
        }

        Ray ray(int k) {
            Ray r = rays[k];
            rays[k] = null;
            return r;
        }

        int depth(int k) {
            return depths[k];
        }

        double weight(int k, int channel) {
            return weights[3 * k + channel];
        }
    }

    Hit hit(int depth) {
        if (depth >= hits.length) {
            Hit[] h = java.util.Arrays.copyOf(hits, depth + 1);
            for (int i = hits.length; i < h.length; i++) {
                h[i] = new Hit();
            }
            hits = h;
        }
        return hits[depth];
    }

    Hit shadowHit() {
        return shadowHit;
    }
}
