package org.raja.check;

import org.raja.Point3D;

/**
 * Two members of an aggregate, without a priority between them, whose interiors overlap.
 *
 * @param first how the first is named (its label, or its place in its aggregate)
 * @param second how the second is named
 * @param at a point strictly inside both, or null when the overlap is known from their shapes
 *        (balls and half-spaces)
 */
public record Overlap(String first, String second, Point3D at) {
}
