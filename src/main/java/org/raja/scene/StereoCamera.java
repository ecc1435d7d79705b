package org.raja.scene;

import org.raja.InvalidArgumentException;
import org.raja.RequiredFields;
import org.raja.Point3D;
import org.raja.Ray;
import org.raja.Vector3D;

/**
 * The original's side-by-side stereo camera: the left half of the image is the left eye,
 * the right half the right eye (the parallel-viewing, "wall-eyed" layout). It is the
 * {@link HorizontalCamera} of the same {@code origin}, {@code direction}, {@code focal},
 * {@code screenWidth} and {@code screenHeight}, whose rays are moved sideways by
 * {@code trans = (step/2) normalise(-direction.y, direction.x, 0)} (half the eye
 * separation, towards the viewer's left; {@code direction} as given, not normalised first):
 * <ul>
 * <li>for {@code x < 0.5}, the ray of that camera at {@code (2x, y)} with its origin moved
 *     by {@code +trans} (left eye);
 * <li>for {@code x >= 0.5}, the ray at {@code (2x - 1, y)} with its origin moved by
 *     {@code -trans} (right eye).
 * </ul>
 * Only the ray's origin moves; its direction is that of the unshifted camera. Each eye maps
 * its whole screen onto half the image's width, so undistorted pixels need
 * {@code screenWidth / screenHeight = (W/2) / H}. A negative step swaps the eyes; a step of 0
 * gives two identical halves.
 *
 * <p>The screen point is computed as the original computes it: with {@code d} the unit
 * direction, {@code u = normalise(-d.y, d.x, 0)}, {@code v = d × u},
 * {@code C = origin + focal d}, {@code hw = (w/2) u} and {@code hh = (h/2) v}, the corners
 * {@code TL = C + (hw + hh)}, {@code TR = C + (-hw + hh)} and {@code BL = C + (hw + -hh)}, and
 * {@code P = TL + x (TR - TL) + y (BL - TL)}, each component summed left to right; the
 * direction is {@code normalise(P - origin)} and the ray starts at {@code P ± trans}.
 * Here {@code normalise(a)} multiplies by {@code 1 / sqrt(a.x² + a.y² + a.z²)}, as the
 * original does. The ray origins are therefore the original's to the bit. The direction is
 * the original's passed through {@link Ray}'s own normalisation (a division by its length),
 * which leaves most unit vectors unchanged and moves the others by an ulp or so.
 * (HorizontalCamera computes its screen points from the basis instead, so its rays and
 * these agree only up to rounding.)
 *
 * <p>The original's {@code cross} option (the opposite {@code trans}, a cross-eyed pair)
 * could not be reached from a scene file; it is not offered here.
 */
public final class StereoCamera implements Camera {
    private final Point3D origin;
    private final Vector3D direction;
    private final double focal;
    private final double screenWidth;
    private final double screenHeight;
    private final double step;
    private final Vector3D trans;
    // the top-left corner of the unshifted screen, and its edges TR - TL and BL - TL
    private final double tlx;
    private final double tly;
    private final double tlz;
    private final double ax;
    private final double ay;
    private final double az;
    private final double bx;
    private final double by;
    private final double bz;

    /**
     * @param origin the point midway between the eyes
     * @param direction where the eyes look; must not be vertical
     * @param focal distance from the eyes to their screens, positive
     * @param screenWidth width of each eye's screen, positive
     * @param screenHeight height of each eye's screen, positive
     * @param step the distance between the eyes, any finite number (negative: the eyes are
     *        swapped)
     * @throws IllegalArgumentException on arguments a {@link HorizontalCamera} refuses, or a
     *         step that is not finite or beyond {@link org.raja.Limits#MAX_MAGNITUDE}
     */
    public StereoCamera(Point3D origin, Vector3D direction, double focal, double screenWidth,
            double screenHeight, double step) {
        // the same checks, and messages, as the camera of one eye
        new HorizontalCamera(origin, direction, focal, screenWidth, screenHeight);
        org.raja.Limits.requireWithin(step, "step");
        Vector3D t = originalNormalise(new Vector3D(-direction.getY(), direction.getX(), 0)).scale(step / 2);
        if (!t.isFinite()) {
            throw new InvalidArgumentException("direction", direction, "direction " + direction
                    + " has too small a horizontal component to place the eyes");
        }
        this.origin = origin;
        this.direction = direction;
        this.focal = focal;
        this.screenWidth = screenWidth;
        this.screenHeight = screenHeight;
        this.step = step;
        this.trans = t;

        Vector3D d = originalNormalise(direction);
        Vector3D u = originalNormalise(new Vector3D(-d.getY(), d.getX(), 0));
        Vector3D v = d.cross(u);
        Point3D c = new Point3D(origin.getX() + focal * d.getX(), origin.getY() + focal * d.getY(),
                origin.getZ() + focal * d.getZ());
        Vector3D hw = u.scale(screenWidth / 2);
        Vector3D hh = v.scale(screenHeight / 2);
        Point3D tl = c.add(hw.add(hh));
        Point3D tr = c.add(hw.negate().add(hh));
        Point3D bl = c.add(hw.add(hh.negate()));
        this.tlx = tl.getX();
        this.tly = tl.getY();
        this.tlz = tl.getZ();
        this.ax = tr.getX() - tlx;
        this.ay = tr.getY() - tly;
        this.az = tr.getZ() - tlz;
        this.bx = bl.getX() - tlx;
        this.by = bl.getY() - tly;
        this.bz = bl.getZ() - tlz;
    }

    /** The original's normalisation: the vector times the reciprocal of its length. */
    private static Vector3D originalNormalise(Vector3D a) {
        double n = Math.sqrt(a.getX() * a.getX() + a.getY() * a.getY() + a.getZ() * a.getZ());
        return a.scale(1 / n);
    }

    /**
     * A builder under the scene format's names ({@code StereoCamera { origin = ... direction = ...
     * focal = ... }}). As in a file, every field is required: {@link Builder#build()} names
     * those left out.
     *
     * <pre>{@code
     * StereoCamera camera = StereoCamera.builder().origin(new Point3D(-6, 0, 2))
     *         .direction(new Vector3D(1, 0,
     * -0.2)).focal(2).screenWidth(2).screenHeight(1.5).step(0.2).build();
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
                .screenHeight(screenHeight).step(step);
    }

    /**
     * Builds a {@link StereoCamera} field by field, under the names of the scene format; every
     * field is required. The values are checked by {@link #build()} with the constructor's
     * rules. Not thread-safe.
     */
    public static final class Builder {
        private Point3D origin;
        private Vector3D direction;
        private Double focal;
        private Double screenWidth;
        private Double screenHeight;
        private Double step;

        private Builder() {
        }

        /**
         * @param origin the point midway between the eyes; required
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
         * @param screenWidth the width of each eye's screen, positive; for square pixels {@code
         *        screenWidth / screenHeight} is (W/2)/H of the image; required
         * @return this builder
         */
        public Builder screenWidth(double screenWidth) {
            this.screenWidth = screenWidth;
            return this;
        }

        /**
         * @param screenHeight the height of each eye's screen, positive; required
         * @return this builder
         */
        public Builder screenHeight(double screenHeight) {
            this.screenHeight = screenHeight;
            return this;
        }

        /**
         * @param step the distance between the eyes, any finite number (negative swaps them, 0
         *        gives two identical halves); required
         * @return this builder
         */
        public Builder step(double step) {
            this.step = step;
            return this;
        }

        /**
         * @return the camera
         * @throws IllegalStateException when a field was not set (the message names every
         *         field left out)
         * @throws IllegalArgumentException on values the constructor refuses
         */
        public StereoCamera build() {
            RequiredFields.check("StereoCamera", "origin", origin, "direction", direction, "focal", focal,
                    "screenWidth", screenWidth, "screenHeight", screenHeight, "step", step);
            return new StereoCamera(origin, direction, focal, screenWidth, screenHeight, step);
        }
    }

    /** @return the point midway between the eyes */
    public Point3D getOrigin() {
        return origin;
    }

    /** @return the direction as given */
    public Vector3D getDirection() {
        return direction;
    }

    /** @return the distance from the eyes to their screens */
    public double getFocal() {
        return focal;
    }

    /** @return the width of each eye's screen */
    public double getScreenWidth() {
        return screenWidth;
    }

    /** @return the height of each eye's screen */
    public double getScreenHeight() {
        return screenHeight;
    }

    /** @return the distance between the eyes */
    public double getStep() {
        return step;
    }

    /**
     * @return how far the left eye's rays are moved, {@code (step/2) normalise(-D.y, D.x, 0)}
     *         (the right eye's are moved by its opposite)
     */
    public Vector3D getTranslation() {
        return trans;
    }

    @Override
    public Ray ray(double x, double y) {
        boolean left = x < 0.5;
        double sx = left ? 2 * x : 2 * x - 1;
        double px = tlx + sx * ax + y * bx;
        double py = tly + sx * ay + y * by;
        double pz = tlz + sx * az + y * bz;
        Vector3D dir = originalNormalise(new Vector3D(px - origin.getX(), py - origin.getY(), pz - origin.getZ()));
        Point3D start = left
                ? new Point3D(px + trans.getX(), py + trans.getY(), pz + trans.getZ())
                : new Point3D(px - trans.getX(), py - trans.getY(), pz - trans.getZ());
        return new Ray(start, dir);
    }
}
