package org.raja.check;

/**
 * Two solids of one aggregate that touch along a surface: a form of each is the same surface
 * ({@link org.raja.form.BasicForm#isSameSurface}), one boundary between them, so they need no
 * priority there.
 *
 * @param first how the first solid is named (its label, or its place in the aggregate)
 * @param second how the second is named
 * @param form a description of the shared form (the first solid's)
 */
public record Contact(String first, String second, String form) {
}
