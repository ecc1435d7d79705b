package org.raja.solid;

import org.raja.LightRay;
import org.raja.Ray;
import org.raja.form.FormAwareShape;
import org.raja.form.ShapeDepth;
import org.raja.geometry.SolidLocalGeometry;
import org.raja.intersection.Hit;
import org.raja.intersection.IntersectionState;
import org.raja.shape.Bounds;
import org.raja.volume.Volume;

/**
 * A region of matter: a shape whose hits know the refractive indices on both sides, and a
 * volume. The methods taking an {@link IntersectionState} are the tracer's allocation-free
 * first phase.
 */
public interface Solid extends FormAwareShape, Volume {

    /**
     * Phase one: the nearest resolved hit with {@code 0 < t < tMax}.
     *
     * @param ray the ray
     * @param tMax the exclusive bound on the distance
     * @param state the calling thread's scratch space
     * @param out receives distance, surface and volumes (null = undefined)
     * @return whether there is such a hit
     * @throws UnknownPriorityException when overlapping members have no stated priority
     */
    boolean nearestHit(Ray ray, double tMax, IntersectionState state, Hit out);

    /** @return an axis-aligned box holding the solid ({@link Bounds#INFINITE} when unbounded) */
    Bounds bounds();

    /**
     * @return the number of basic-form leaves the solid expands to, every use of a shared
     *         part counted, saturating at {@link Long#MAX_VALUE}
     */
    default long leafCount() {
        return 1;
    }

    /**
     * The depth of the solid in the scene graph (see {@link ShapeDepth}): one more than its
     * shape's or its deepest member's. An implementation that holds other shapes overrides
     * this with {@link ShapeDepth#above}, computed once when built.
     *
     * @return the depth, at most {@link ShapeDepth#MAX}
     */
    default int depth() {
        return 1;
    }

    /**
     * Phase one for shadows: whether any resolved hit lies before {@code tMax}. The
     * default asks {@link #nearestHit}; an aggregate answers sooner when it can.
     *
     * @param ray the ray
     * @param tMax the exclusive bound on the distance
     * @param state the calling thread's scratch space
     * @param scratch a record the method may overwrite
     * @return whether something is hit before {@code tMax}
     */
    default boolean anyHit(Ray ray, double tMax, IntersectionState state, Hit scratch) {
        return nearestHit(ray, tMax, state, scratch);
    }

    /** @return the label the solid was given in its scene file, or null */
    String getLabel();

    /**
     * The nearest hit, with undefined indices left undefined (NaN).
     *
     * @param ray a ray
     * @return its local geometry, or null when the ray meets nothing
     */
    default SolidLocalGeometry intersection(Ray ray) {
        Hit hit = new Hit();
        if (!nearestHit(ray, Double.POSITIVE_INFINITY, new IntersectionState(), hit)) {
            return null;
        }
        return hit.toSolidLocalGeometry(ray, Double.NaN);
    }

    @Override
    default boolean intersects(LightRay ray) {
        return anyHit(ray, ray.getDistance(), new IntersectionState(), new Hit());
    }
}
