package org.raja;

/**
 * The bound on the numbers a scene holds, shared by the scene reader (a number of a file
 * beyond it is refused where it is written) and the constructors of the library (a position,
 * a length, an offset or an index beyond it is an {@link IllegalArgumentException}), so that a
 * scene built in Java is held to the limits of a scene read from a file.
 *
 * <p>Within the bound, squares and products of two numbers stay finite in double precision:
 * a sphere of radius 1e300 squared its radius to infinity and rendered as background only.
 * Directions are exempt: they are normalised when an object is built, and any finite,
 * non-zero vector gives a unit one. Colours have their own, tighter bound,
 * {@link RGB#MAX_COMPONENT}. docs/reliability.md ("Limits") lists every limit.
 */
public final class Limits {
    /** The largest magnitude of a number in a scene: {@value}. */
    public static final double MAX_MAGNITUDE = 1e100;

    private static final String BOUND = "1e100 (Limits.MAX_MAGNITUDE)";

    private Limits() {
    }

    /**
     * @param v a number
     * @return whether it is finite and at most {@link #MAX_MAGNITUDE} in magnitude
     */
    public static boolean isWithin(double v) {
        return Math.abs(v) <= MAX_MAGNITUDE;
    }

    /**
     * @param p a point
     * @return whether every coordinate is {@linkplain #isWithin(double) within} the bound
     */
    public static boolean isWithin(Point3D p) {
        return isWithin(p.getX()) && isWithin(p.getY()) && isWithin(p.getZ());
    }

    /**
     * The check of a number that may have any sign.
     *
     * @param v the number
     * @param name how the message names it
     * @return {@code v}
     * @throws InvalidArgumentException when it is not finite ({@code NAME must be finite, was
     *     NaN}) or beyond the bound ({@code NAME must lie within ±1e100 ..., was 1.0E300})
     */
    public static double requireWithin(double v, String name) {
        if (!Double.isFinite(v)) {
            throw new InvalidArgumentException(name, v, name + " must be finite, was " + v);
        }
        if (!isWithin(v)) {
            throw new InvalidArgumentException(name, v, name + " must lie within ±" + BOUND + ", was " + v);
        }
        return v;
    }

    /**
     * The check of a length, a distance or a size.
     *
     * @param v the number
     * @param name how the message names it
     * @return {@code v}
     * @throws InvalidArgumentException when it is not positive and finite ({@code NAME must be
     *     positive and finite, was 0.0}) or beyond the bound ({@code NAME must be at most 1e100
     *     ..., was 1.0E300})
     */
    public static double requirePositive(double v, String name) {
        if (!(v > 0) || v == Double.POSITIVE_INFINITY) {
            throw new InvalidArgumentException(name, v, name + " must be positive and finite, was " + v);
        }
        if (!isWithin(v)) {
            throw new InvalidArgumentException(name, v, name + " must be at most " + BOUND + ", was " + v);
        }
        return v;
    }

    /**
     * The check of a position.
     *
     * @param p the point
     * @param name how the message names it
     * @return {@code p}
     * @throws InvalidArgumentException when it is null or not finite ({@code NAME must be a
     *     finite point, was ...}) or a coordinate is beyond the bound ({@code NAME must have
     *     coordinates within ±1e100 ..., was ...})
     */
    public static Point3D requirePoint(Point3D p, String name) {
        if (p == null || !p.isFinite()) {
            throw new InvalidArgumentException(name, p, name + " must be a finite point, was " + p);
        }
        if (!isWithin(p)) {
            throw new InvalidArgumentException(name, p,
                    name + " must have coordinates within ±" + BOUND + ", was " + p);
        }
        return p;
    }
}
