package org.raja;

import org.raja.form.BasicForm;
import org.raja.geometry.LocalGeometry;

/**
 * A half-line: an origin and a unit direction (normalised on construction).
 *
 * <p>A ray that starts from a {@link LocalGeometry} (a hit point) remembers the
 * {@link BasicForm} that point lies on and the sign of that form's outer normal
 * against the direction. This is all the exact acne correction needs: a candidate
 * hit on the same form whose normal faces the same way is the starting point found
 * again and is rejected (see {@link BasicForm}). No epsilon is involved.
 */
public class Ray {
    private final Point3D origin;
    private final Vector3D direction;
    private final BasicForm originForm;
    private final double originDot;

    /**
     * Creates a ray. When {@code origin} is a hit point ({@link LocalGeometry}) the ray
     * takes part in the acne correction of the form it starts on.
     *
     * @param origin where the ray starts
     * @param direction its direction, of any non-zero finite length
     * @throws IllegalArgumentException when the origin is not finite or the direction
     *         is zero or not finite
     */
    public Ray(Point3D origin, Vector3D direction) {
        if (!origin.isFinite()) {
            throw new IllegalArgumentException("ray origin " + origin + " is not finite");
        }
        this.origin = origin;
        this.direction = direction.normalize();
        if (origin instanceof LocalGeometry) {
            LocalGeometry start = (LocalGeometry) origin;
            this.originForm = start.getForm();
            this.originDot = start.getFormNormal().dot(this.direction);
        } else {
            this.originForm = null;
            this.originDot = 0;
        }
    }

    /** @return where the ray starts */
    public final Point3D getOrigin() {
        return origin;
    }

    /** @return the unit direction */
    public final Vector3D getDirection() {
        return direction;
    }

    /**
     * @return the basic form the origin lies on, or null when the ray does not start on
     *         a hit point
     */
    public final BasicForm getOriginForm() {
        return originForm;
    }

    /**
     * @return the dot product of the origin form's own outer normal at the origin with
     *         the direction (0 when there is no origin form)
     */
    public final double getOriginDot() {
        return originDot;
    }

    /**
     * @param t a distance along the ray
     * @return the point {@code origin + t direction}
     */
    public final Point3D pointAt(double t) {
        return origin.add(t, direction);
    }

    @Override
    public String toString() {
        return "Ray[" + origin + " -> " + direction + "]";
    }
}
