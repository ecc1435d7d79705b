package org.raja.tradeoff;

import java.nio.file.Path;

/**
 * The parameters of a {@link TradeoffStudy}.
 *
 * @param width the image width
 * @param height the image height
 * @param referenceLevel the reference's grid level
 * @param referenceDepth the reference's depth, before the cost guard
 * @param referenceAccuracy the reference's accuracy (0: exact)
 * @param referenceBudget the seconds the reference may take by the guard's estimate; 0 disables the guard
 * @param repeats timed renders per setting
 * @param threads render threads, or null for the default
 * @param referenceDir the directory each reference is written to, or null for none
 * @param reuseReference whether to read a reference from that directory rather than render it
 */
public record StudyParameters(int width, int height, int referenceLevel, int referenceDepth, double referenceAccuracy,
        double referenceBudget, int repeats, Integer threads, Path referenceDir, boolean reuseReference) {
}
