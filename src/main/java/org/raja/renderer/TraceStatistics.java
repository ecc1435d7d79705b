package org.raja.renderer;

/**
 * Counts of the rays a tracer followed, by kind. Mutable and owned by one thread through
 * its {@link TraceContext}; {@link #add} merges the counts of several threads.
 */
public final class TraceStatistics {
    private long primary;
    private long shadow;
    private long reflected;
    private long refracted;

    /** Creates zero counts. */
    public TraceStatistics() {
        // all zero
    }

    void countPrimary() {
        primary++;
    }

    void countShadow() {
        shadow++;
    }

    void countReflected() {
        reflected++;
    }

    void countRefracted() {
        refracted++;
    }

    /** @return primary rays traced (camera rays that passed the cut level) */
    public long getPrimary() {
        return primary;
    }

    /** @return shadow rays cast towards lights */
    public long getShadow() {
        return shadow;
    }

    /** @return mirror rays traced */
    public long getReflected() {
        return reflected;
    }

    /** @return refracted rays traced */
    public long getRefracted() {
        return refracted;
    }

    /** @return every ray of every kind */
    public long getTotal() {
        return primary + shadow + reflected + refracted;
    }

    /**
     * Adds other counts to these.
     *
     * @param s the counts to add
     */
    public void add(TraceStatistics s) {
        primary += s.primary;
        shadow += s.shadow;
        reflected += s.reflected;
        refracted += s.refracted;
    }

    @Override
    public String toString() {
        return "rays: primary " + primary + ", shadow " + shadow + ", reflected " + reflected
                + ", refracted " + refracted;
    }
}
