package org.raja.texturedform;

import org.raja.LightRay;
import org.raja.Ray;
import org.raja.form.FormAwareShape;
import org.raja.form.FormSet;
import org.raja.form.ShapeDepth;
import org.raja.geometry.TexturedLocalGeometry;
import org.raja.intersection.Hit;
import org.raja.intersection.IntersectionState;
import org.raja.shape.Bounds;

/**
 * A shape whose boundary carries textures: the intersection gives a
 * {@link TexturedLocalGeometry}. The methods taking an {@link IntersectionState} are the
 * tracer's allocation-free first phase.
 */
public interface TexturedForm extends FormAwareShape {

    /**
     * Phase one: the nearest boundary point with {@code 0 < t < tMax}.
     *
     * @param ray the ray
     * @param tMax the exclusive bound on the distance
     * @param state the calling thread's scratch space
     * @param out receives the distance and the surface (form, leaf, flip)
     * @return whether there is such a point
     */
    boolean nearestHit(Ray ray, double tMax, IntersectionState state, Hit out);

    /** @return an axis-aligned box holding the shape ({@link Bounds#INFINITE} when unbounded) */
    Bounds bounds();

    /**
     * The number of leaves the shape expands to when every use of a shared sub-shape is
     * counted (what a ray may have to visit), saturating at {@link Long#MAX_VALUE}.
     *
     * @return the number of leaves
     */
    default long leafCount() {
        return 1;
    }

    /**
     * The depth of the shape in the scene graph (see {@link ShapeDepth}): 1 for a leaf, one
     * more than its deepest member for a shape made of others. An implementation that holds
     * other shapes overrides this with {@link ShapeDepth#above}, computed once when built.
     *
     * @return the depth, at most {@link ShapeDepth#MAX}
     */
    default int depth() {
        return 1;
    }

    /**
     * Pushes every acne-corrected crossing of every leaf with {@code 0 < t < tMax} on the
     * candidate stack of {@code state}.
     *
     * @param ray the ray
     * @param tMax the exclusive bound on the distance
     * @param state the calling thread's scratch space
     */
    void collectCandidates(Ray ray, double tMax, IntersectionState state);

    /**
     * Whether a point of the boundary of the basic form {@code on} lies on the boundary of
     * this shape; if so, records in {@code out} the leaf that supplies it and whether the
     * normal is reversed there.
     *
     * @param x point x
     * @param y point y
     * @param z point z
     * @param on the basic form the point lies on
     * @param out receives leaf and flip
     * @return whether the point is on this boundary
     */
    boolean boundary(double x, double y, double z, FormSet on, Hit out);

    /**
     * The nearest boundary point on a ray, with its textures.
     *
     * @param ray a ray
     * @return the local geometry of the nearest hit with t &gt; 0, or null
     */
    default TexturedLocalGeometry intersection(Ray ray) {
        Hit hit = new Hit();
        if (!nearestHit(ray, Double.POSITIVE_INFINITY, new IntersectionState(), hit)) {
            return null;
        }
        return hit.toTexturedLocalGeometry(ray);
    }

    @Override
    default boolean intersects(LightRay ray) {
        return nearestHit(ray, ray.getDistance(), new IntersectionState(), new Hit());
    }
}
