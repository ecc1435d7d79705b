package org.raja.form;

import org.raja.Ray;
import org.raja.geometry.LocalGeometry;
import org.raja.shape.Shape3D;

/** A shape whose boundary has an outer normal: the intersection gives a {@link LocalGeometry}. */
public interface Form extends Shape3D {
    /**
     * @param ray a ray
     * @return the nearest point of the boundary on the ray with t &gt; 0 (acne-corrected),
     *         or null when there is none
     */
    LocalGeometry intersection(Ray ray);
}
