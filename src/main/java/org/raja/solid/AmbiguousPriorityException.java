package org.raja.solid;

/**
 * Thrown while tracing at a point where a priority is stated between every two overlapping
 * members of an aggregate but none of them has priority over all the others: the
 * priorities among them form a cycle ({@code a >> b}, {@code b >> c}, {@code c >> a}) and
 * all the solids of that cycle contain the point. A cycle whose solids never all overlap is
 * not ambiguous and raises nothing. The message names the solids (by label where they have
 * one) and the point.
 */
public class AmbiguousPriorityException extends UnknownPriorityException {
    private static final long serialVersionUID = 1L;

    /** @param message names the solids and the point */
    public AmbiguousPriorityException(String message) {
        super(message);
    }
}
