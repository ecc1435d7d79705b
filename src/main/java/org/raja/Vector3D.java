package org.raja;

/** A vector of space. Immutable. */
public final class Vector3D {
    /** The zero vector. */
    public static final Vector3D ZERO = new Vector3D(0, 0, 0);

    private final double x;
    private final double y;
    private final double z;

    /**
     * Creates a vector.
     *
     * @param x first component
     * @param y second component
     * @param z third component
     */
    public Vector3D(double x, double y, double z) {
        this.x = x;
        this.y = y;
        this.z = z;
    }

    /**
     * A copy of a vector, the original's copy constructor. Vectors are immutable, so a copy
     * is never needed; it is kept for ported code.
     *
     * @param v the vector to copy
     */
    public Vector3D(Vector3D v) {
        this(v.x, v.y, v.z);
    }

    /**
     * The vector from {@code from} to {@code to}, the original's two-point constructor (the
     * same as {@code to.subtract(from)}).
     *
     * @param from the start point
     * @param to the end point
     */
    public Vector3D(Point3D from, Point3D to) {
        this(to.getX() - from.getX(), to.getY() - from.getY(), to.getZ() - from.getZ());
    }

    /** @return the x component */
    public double getX() {
        return x;
    }

    /** @return the y component */
    public double getY() {
        return y;
    }

    /** @return the z component */
    public double getZ() {
        return z;
    }

    /**
     * @param v another vector
     * @return the dot product
     */
    public double dot(Vector3D v) {
        return x * v.x + y * v.y + z * v.z;
    }

    /**
     * @param v another vector
     * @return the cross product {@code this × v}
     */
    public Vector3D cross(Vector3D v) {
        return new Vector3D(y * v.z - z * v.y, z * v.x - x * v.z, x * v.y - y * v.x);
    }

    /**
     * @param v another vector
     * @return the sum
     */
    public Vector3D add(Vector3D v) {
        return new Vector3D(x + v.x, y + v.y, z + v.z);
    }

    /**
     * @param t a scale
     * @param v another vector
     * @return {@code this + t v}
     */
    public Vector3D add(double t, Vector3D v) {
        return new Vector3D(x + t * v.x, y + t * v.y, z + t * v.z);
    }

    /**
     * @param v another vector
     * @return the difference {@code this - v}
     */
    public Vector3D subtract(Vector3D v) {
        return new Vector3D(x - v.x, y - v.y, z - v.z);
    }

    /**
     * @param t a scale
     * @return {@code t this}
     */
    public Vector3D scale(double t) {
        return new Vector3D(t * x, t * y, t * z);
    }

    /** @return the opposite vector */
    public Vector3D negate() {
        return new Vector3D(-x, -y, -z);
    }

    /** @return the Euclidean norm, computed without overflow or underflow */
    public double norm() {
        double m = Math.max(Math.abs(x), Math.max(Math.abs(y), Math.abs(z)));
        if (m == 0 || !Double.isFinite(m)) {
            return m;
        }
        double a = x / m;
        double b = y / m;
        double c = z / m;
        return m * Math.sqrt(a * a + b * b + c * c);
    }

    /**
     * The square of the norm, the original's {@code normSq}.
     *
     * @return {@code x² + y² + z²}
     */
    public double normSq() {
        return x * x + y * y + z * z;
    }

    /**
     * The unit vector of the direction {@code (x, y, z)}: {@code new Vector3D(x, y, z).normalize()},
     * the same components, without the vector in between in the common case.
     *
     * @param x x
     * @param y y
     * @param z z
     * @return the unit vector
     * @throws IllegalArgumentException when the vector is zero or not finite
     */
    public static Vector3D unit(double x, double y, double z) {
        double n2 = x * x + y * y + z * z;
        if (n2 > 1e-300 && n2 < 1e300) {
            // The common case: no overflow or underflow is possible.
            double l = Math.sqrt(n2);
            return new Vector3D(x / l, y / l, z / l);
        }
        return new Vector3D(x, y, z).scaledUnit();
    }

    /**
     * @return the unit vector of the same direction
     * @throws IllegalArgumentException when the vector is zero or not finite
     */
    public Vector3D normalize() {
        return unit(x, y, z);
    }

    /** {@link #normalize()} for a vector whose squared norm may overflow or underflow. */
    private Vector3D scaledUnit() {
        double n = norm();
        if (!(n > 0) || !Double.isFinite(n)) {
            throw new IllegalArgumentException("cannot normalise the vector " + this
                    + (n == 0 ? ": it has length zero" : ": it is not finite"));
        }
        // Divide by the largest component first so that tiny and huge vectors keep their digits.
        double m = Math.max(Math.abs(x), Math.max(Math.abs(y), Math.abs(z)));
        double a = x / m;
        double b = y / m;
        double c = z / m;
        double l = Math.sqrt(a * a + b * b + c * c);
        return new Vector3D(a / l, b / l, c / l);
    }

    /** @return true when every component is finite */
    public boolean isFinite() {
        return Double.isFinite(x) && Double.isFinite(y) && Double.isFinite(z);
    }

    @Override
    public boolean equals(Object o) {
        if (this == o) {
            return true;
        }
        if (!(o instanceof Vector3D)) {
            return false;
        }
        Vector3D v = (Vector3D) o;
        return Double.compare(x, v.x) == 0 && Double.compare(y, v.y) == 0 && Double.compare(z, v.z) == 0;
    }

    @Override
    public int hashCode() {
        return Double.hashCode(x) * 31 * 31 + Double.hashCode(y) * 31 + Double.hashCode(z);
    }

    @Override
    public String toString() {
        return "[" + x + ", " + y + ", " + z + "]";
    }

    /**
     * The original's name for {@link #normalize()}.
     *
     * @param v a vector
     * @return the unit vector of the same direction
     * @throws IllegalArgumentException when the vector is zero or not finite
     */
    public static Vector3D normalization(Vector3D v) {
        return v.normalize();
    }

    /**
     * The original's name for {@link #dot(Vector3D)}.
     *
     * @param u a vector
     * @param v another vector
     * @return the dot product
     */
    public static double dotProduct(Vector3D u, Vector3D v) {
        return u.dot(v);
    }

    /**
     * The original's name for {@link #scale(double)}.
     *
     * @param v a vector
     * @param t a scale
     * @return {@code t v}
     */
    public static Vector3D product(Vector3D v, double t) {
        return v.scale(t);
    }

    /**
     * The original's name for {@link #cross(Vector3D)}.
     *
     * @param u a vector
     * @param v another vector
     * @return the cross product {@code u × v}
     */
    public static Vector3D crossProduct(Vector3D u, Vector3D v) {
        return u.cross(v);
    }

    /**
     * The original's name for {@link #add(Vector3D)}.
     *
     * @param u a vector
     * @param v another vector
     * @return the sum
     */
    public static Vector3D sum(Vector3D u, Vector3D v) {
        return u.add(v);
    }

    /**
     * The original's name for {@link #negate()}.
     *
     * @param v a vector
     * @return the opposite vector
     */
    public static Vector3D opposite(Vector3D v) {
        return v.negate();
    }
}
