package org.raja.solid;

/**
 * Thrown while tracing when a ray meets two overlapping members of an aggregate between
 * which no priority was stated. The message names both solids (by label where they have
 * one) and the point.
 */
public class UnknownPriorityException extends IllegalStateException {
    private static final long serialVersionUID = 1L;

    /** @param message names the solids and the point */
    public UnknownPriorityException(String message) {
        super(message);
    }
}
