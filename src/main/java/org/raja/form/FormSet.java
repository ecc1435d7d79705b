package org.raja.form;

/**
 * The basic forms a point is known to lie on, for containment queries: a point found on
 * the boundary of a form is in that form's closed set and not in its interior, whatever
 * rounding says. A {@link BasicForm} is the set of itself; where several forms cross a ray
 * at the very same point, the intersection routines pass a set of all of them.
 */
public interface FormSet {
    /**
     * @param form a basic form
     * @return true when the point lies on {@code form}
     */
    boolean includes(BasicForm form);
}
