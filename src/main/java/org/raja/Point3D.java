package org.raja;

/**
 * A point of space. Immutable; subclasses (the local geometries of
 * {@link org.raja.geometry}) add what is known of a surface at the point.
 */
public class Point3D {
    /** The origin (0, 0, 0). */
    public static final Point3D ORIGIN = new Point3D(0, 0, 0);

    private final double x;
    private final double y;
    private final double z;

    /**
     * Creates a point.
     *
     * @param x abscissa
     * @param y ordinate
     * @param z height
     */
    public Point3D(double x, double y, double z) {
        this.x = x;
        this.y = y;
        this.z = z;
    }

    /**
     * A copy of a point, the original's copy constructor. Points are immutable, so a copy is
     * only needed where a plain point is wanted in place of a local geometry.
     *
     * @param p the point to copy
     */
    public Point3D(Point3D p) {
        this(p.x, p.y, p.z);
    }

    /**
     * The point {@code p} moved by {@code v}, the original's translated-point constructor
     * (the same as {@code p.add(v)}).
     *
     * @param p a point
     * @param v a displacement
     */
    public Point3D(Point3D p, Vector3D v) {
        this(p.x + v.getX(), p.y + v.getY(), p.z + v.getZ());
    }

    /**
     * The original's name for {@link #distance(Point3D)}.
     *
     * @param p a point
     * @param q another point
     * @return the Euclidean distance between them
     */
    public static double distance(Point3D p, Point3D q) {
        return p.distance(q);
    }

    /**
     * The original's square of the distance.
     *
     * @param p a point
     * @param q another point
     * @return the square of the Euclidean distance between them
     */
    public static double distanceSq(Point3D p, Point3D q) {
        double dx = p.x - q.x;
        double dy = p.y - q.y;
        double dz = p.z - q.z;
        return dx * dx + dy * dy + dz * dz;
    }

    /** @return the x coordinate */
    public final double getX() {
        return x;
    }

    /** @return the y coordinate */
    public final double getY() {
        return y;
    }

    /** @return the z coordinate */
    public final double getZ() {
        return z;
    }

    /**
     * @param v a displacement
     * @return this point moved by {@code v}
     */
    public Point3D add(Vector3D v) {
        return new Point3D(x + v.getX(), y + v.getY(), z + v.getZ());
    }

    /**
     * @param v a direction
     * @param t a scale
     * @return this point moved by {@code t v}
     */
    public Point3D add(double t, Vector3D v) {
        return new Point3D(x + t * v.getX(), y + t * v.getY(), z + t * v.getZ());
    }

    /**
     * @param p another point
     * @return the vector from {@code p} to this point
     */
    public Vector3D subtract(Point3D p) {
        return new Vector3D(x - p.x, y - p.y, z - p.z);
    }

    /**
     * @param p another point
     * @return the Euclidean distance between the points
     */
    public double distance(Point3D p) {
        return Math.sqrt((x - p.x) * (x - p.x) + (y - p.y) * (y - p.y) + (z - p.z) * (z - p.z));
    }

    /** @return true when every coordinate is finite */
    public final boolean isFinite() {
        return Double.isFinite(x) && Double.isFinite(y) && Double.isFinite(z);
    }

    /**
     * Two points are equal when their coordinates are (as {@link Double#equals}); a local
     * geometry equals the plain point at the same place only through {@link #sameLocation}.
     */
    @Override
    public boolean equals(Object o) {
        if (this == o) {
            return true;
        }
        if (o == null || o.getClass() != getClass()) {
            return false;
        }
        return sameLocation((Point3D) o);
    }

    /**
     * @param p another point
     * @return true when both points have bitwise-equal coordinates
     */
    public final boolean sameLocation(Point3D p) {
        return Double.compare(x, p.x) == 0 && Double.compare(y, p.y) == 0 && Double.compare(z, p.z) == 0;
    }

    @Override
    public int hashCode() {
        return Double.hashCode(x) * 31 * 31 + Double.hashCode(y) * 31 + Double.hashCode(z);
    }

    @Override
    public String toString() {
        return "(" + x + ", " + y + ", " + z + ")";
    }
}
