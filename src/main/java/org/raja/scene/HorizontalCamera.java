package org.raja.scene;

import org.raja.InvalidArgumentException;
import org.raja.RequiredFields;
import org.raja.Limits;
import org.raja.Point3D;
import org.raja.Ray;
import org.raja.Vector3D;

/**
 * The original's camera: a screen of {@code screenWidth × screenHeight} at distance
 * {@code focal} along {@code direction}, kept horizontal. With {@code d} the unit
 * direction, {@code u = normalise(-d.y, d.x, 0)} (to the viewer's left) and
 * {@code v = d × u} (up), the image point (x, y) is
 * {@code P = origin + focal d + (w/2 - x w) u + (h/2 - y h) v}: the same point as the
 * original's corner interpolation, computed from the basis so that directions keep their
 * digits far from the origin. The ray starts at P (on the screen, not at the eye) with
 * direction {@code P - origin}.
 */
public final class HorizontalCamera implements Camera {
    private final Point3D origin;
    private final Vector3D direction;
    private final double focal;
    private final double screenWidth;
    private final double screenHeight;
    private final Vector3D d;
    private final Vector3D u;
    private final Vector3D v;

    /**
     * @param origin the eye
     * @param direction where it looks; must not be vertical
     * @param focal distance from the eye to the screen, positive
     * @param screenWidth width of the screen, positive
     * @param screenHeight height of the screen, positive
     * @throws IllegalArgumentException on invalid arguments; the origin and the lengths must
     *     lie within {@link Limits#MAX_MAGNITUDE}, as a scene file's numbers do
     */
    public HorizontalCamera(Point3D origin, Vector3D direction, double focal, double screenWidth,
            double screenHeight) {
        Limits.requirePoint(origin, "origin");
        if (direction == null || !direction.isFinite() || direction.norm() == 0) {
            throw new InvalidArgumentException("direction", direction,
                    "direction must be a finite, non-zero vector, was " + direction);
        }
        positive(focal, "focal");
        positive(screenWidth, "screenWidth");
        positive(screenHeight, "screenHeight");
        this.origin = origin;
        this.direction = direction;
        this.focal = focal;
        this.screenWidth = screenWidth;
        this.screenHeight = screenHeight;
        this.d = direction.normalize();
        Vector3D horizontal = new Vector3D(-d.getY(), d.getX(), 0);
        if (horizontal.norm() == 0) {
            throw new InvalidArgumentException("direction", direction, "direction " + direction
                    + " is vertical: a horizontal camera needs a horizontal component");
        }
        this.u = horizontal.normalize();
        this.v = d.cross(u);
    }

    private static void positive(double x, String name) {
        Limits.requirePositive(x, name);
    }

    /**
     * A builder under the scene format's names ({@code HorizontalCamera { origin = ... direction =
     * ...
     * focal = ... }}). As in a file, every field is required: {@link Builder#build()} names
     * those left out.
     *
     * <pre>{@code
     * HorizontalCamera camera = HorizontalCamera.builder().origin(new Point3D(-6, 0, 2))
     *         .direction(new Vector3D(1, 0,
     * -0.2)).focal(2).screenWidth(2).screenHeight(1.5).build();
     * }</pre>
     *
     * @return a new builder
     */
    public static Builder builder() {
        return new Builder();
    }

    /** @return a builder holding this camera's fields, to build a variant of it */
    public Builder toBuilder() {
        return new Builder().origin(origin).direction(direction).focal(focal).screenWidth(screenWidth)
                .screenHeight(screenHeight);
    }

    /**
     * Builds a {@link HorizontalCamera} field by field, under the names of the scene format; every
     * field is required. The values are checked by {@link #build()} with the constructor's
     * rules. Not thread-safe.
     */
    public static final class Builder {
        private Point3D origin;
        private Vector3D direction;
        private Double focal;
        private Double screenWidth;
        private Double screenHeight;

        private Builder() {
        }

        /**
         * @param origin the eye, where the rays come from; required
         * @return this builder
         */
        public Builder origin(Point3D origin) {
            this.origin = origin;
            return this;
        }

        /**
         * @param direction where the camera looks, of any non-zero length; must not be vertical
         *        (the camera keeps its screen horizontal); required
         * @return this builder
         */
        public Builder direction(Vector3D direction) {
            this.direction = direction;
            return this;
        }

        /**
         * @param focal the distance from the eye to the screen along {@code direction}, positive:
         *        with the screen's size it sets the field of view; required
         * @return this builder
         */
        public Builder focal(double focal) {
            this.focal = focal;
            return this;
        }

        /**
         * @param screenWidth the width of the screen, positive; for square pixels {@code
         *        screenWidth / screenHeight} is W/H of the image; required
         * @return this builder
         */
        public Builder screenWidth(double screenWidth) {
            this.screenWidth = screenWidth;
            return this;
        }

        /**
         * @param screenHeight the height of the screen, positive; required
         * @return this builder
         */
        public Builder screenHeight(double screenHeight) {
            this.screenHeight = screenHeight;
            return this;
        }

        /**
         * @return the camera
         * @throws IllegalStateException when a field was not set (the message names every
         *         field left out)
         * @throws IllegalArgumentException on values the constructor refuses
         */
        public HorizontalCamera build() {
            RequiredFields.check("HorizontalCamera", "origin", origin, "direction", direction, "focal", focal,
                    "screenWidth", screenWidth, "screenHeight", screenHeight);
            return new HorizontalCamera(origin, direction, focal, screenWidth, screenHeight);
        }
    }

    /** @return the eye */
    public Point3D getOrigin() {
        return origin;
    }

    /** @return the direction as given */
    public Vector3D getDirection() {
        return direction;
    }

    /** @return the distance from the eye to the screen */
    public double getFocal() {
        return focal;
    }

    /** @return the width of the screen */
    public double getScreenWidth() {
        return screenWidth;
    }

    /** @return the height of the screen */
    public double getScreenHeight() {
        return screenHeight;
    }

    @Override
    public Ray ray(double x, double y) {
        double a = screenWidth * (0.5 - x);
        double b = screenHeight * (0.5 - y);
        Vector3D dir = new Vector3D(
                focal * d.getX() + a * u.getX() + b * v.getX(),
                focal * d.getY() + a * u.getY() + b * v.getY(),
                focal * d.getZ() + a * u.getZ() + b * v.getZ());
        return new Ray(origin.add(dir), dir);
    }
}
