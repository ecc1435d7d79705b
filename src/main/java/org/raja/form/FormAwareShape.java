package org.raja.form;

import org.raja.Point3D;
import org.raja.shape.Shape3D;

/**
 * A shape whose containment tests are given the basic forms a point is known to lie on, so
 * that they are exact for hit points whatever rounding says (see {@link Shape3D}): the
 * textured forms and the solids built on basic forms. The tests on a {@link Point3D} ask
 * the tests on coordinates with the form the point is a hit point of
 * ({@link BasicForm#formOf}), or null.
 */
public interface FormAwareShape extends Shape3D {
    /**
     * @param x point x
     * @param y point y
     * @param z point z
     * @param on the basic form (or {@link FormSet} of coincident forms) the point lies on, or null
     * @return membership of the closed set
     */
    boolean contains(double x, double y, double z, FormSet on);

    /**
     * @param x point x
     * @param y point y
     * @param z point z
     * @param on the basic form (or {@link FormSet} of coincident forms) the point lies on, or null
     * @return membership of the interior
     */
    boolean strictlyContains(double x, double y, double z, FormSet on);

    /** Asks {@link #contains(double, double, double, FormSet)} with the form {@code p} lies on. */
    @Override
    default boolean contains(Point3D p) {
        return contains(p.getX(), p.getY(), p.getZ(), BasicForm.formOf(p));
    }

    /** Asks {@link #strictlyContains(double, double, double, FormSet)} with the form {@code p} lies on. */
    @Override
    default boolean strictlyContains(Point3D p) {
        return strictlyContains(p.getX(), p.getY(), p.getZ(), BasicForm.formOf(p));
    }
}
