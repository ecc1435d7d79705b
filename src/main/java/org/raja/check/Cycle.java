package org.raja.check;

import java.util.List;

/**
 * Solids of one aggregate whose priorities form a cycle: a point all of them contain has no
 * main solid.
 *
 * @param solids how they are named, in the order of the aggregate
 */
public record Cycle(List<String> solids) {
}
