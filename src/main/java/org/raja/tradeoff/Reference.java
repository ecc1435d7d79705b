package org.raja.tradeoff;

/** The reference a scene was compared with: its settings, and what the cost guard decided. */
public final class Reference {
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
