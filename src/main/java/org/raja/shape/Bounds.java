package org.raja.shape;

/**
 * An axis-aligned box that holds a shape's boundary and interior, possibly unbounded along
 * some axes (infinite extents). Immutable. {@link #INFINITE} is the bounds of a shape that
 * cannot be bounded (a plane, an infinite cylinder, a complement); {@link #EMPTY} holds
 * nothing.
 */
public final class Bounds {
    /** All of space. */
    public static final Bounds INFINITE = new Bounds(Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY,
            Double.NEGATIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY);
    /** Nothing. */
    public static final Bounds EMPTY = new Bounds(Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY,
            Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY);

    private final double minX;
    private final double minY;
    private final double minZ;
    private final double maxX;
    private final double maxY;
    private final double maxZ;

    /**
     * @param minX lower x
     * @param minY lower y
     * @param minZ lower z
     * @param maxX upper x
     * @param maxY upper y
     * @param maxZ upper z
     * @throws IllegalArgumentException on a NaN bound
     */
    public Bounds(double minX, double minY, double minZ, double maxX, double maxY, double maxZ) {
        if (Double.isNaN(minX) || Double.isNaN(minY) || Double.isNaN(minZ) || Double.isNaN(maxX)
                || Double.isNaN(maxY) || Double.isNaN(maxZ)) {
            throw new IllegalArgumentException("bounds must not be NaN");
        }
        this.minX = minX;
        this.minY = minY;
        this.minZ = minZ;
        this.maxX = maxX;
        this.maxY = maxY;
        this.maxZ = maxZ;
    }

    /**
     * The bounds of a ball.
     *
     * @param x centre x
     * @param y centre y
     * @param z centre z
     * @param r radius
     * @return the box
     */
    public static Bounds ofBall(double x, double y, double z, double r) {
        return new Bounds(x - r, y - r, z - r, x + r, y + r, z + r);
    }

    /** @return lower x */
    public double getMinX() {
        return minX;
    }

    /** @return lower y */
    public double getMinY() {
        return minY;
    }

    /** @return lower z */
    public double getMinZ() {
        return minZ;
    }

    /** @return upper x */
    public double getMaxX() {
        return maxX;
    }

    /** @return upper y */
    public double getMaxY() {
        return maxY;
    }

    /** @return upper z */
    public double getMaxZ() {
        return maxZ;
    }

    /** @return whether the box holds nothing */
    public boolean isEmpty() {
        return minX > maxX || minY > maxY || minZ > maxZ;
    }

    /** @return whether every extent is finite (such a box can go in a hierarchy) */
    public boolean isFinite() {
        return Double.isFinite(minX) && Double.isFinite(minY) && Double.isFinite(minZ) && Double.isFinite(maxX)
                && Double.isFinite(maxY) && Double.isFinite(maxZ);
    }

    /**
     * @param b another box
     * @return the smallest box holding both
     */
    public Bounds union(Bounds b) {
        if (isEmpty()) {
            return b;
        }
        if (b.isEmpty()) {
            return this;
        }
        return new Bounds(Math.min(minX, b.minX), Math.min(minY, b.minY), Math.min(minZ, b.minZ),
                Math.max(maxX, b.maxX), Math.max(maxY, b.maxY), Math.max(maxZ, b.maxZ));
    }

    /**
     * @param b another box
     * @return the common part
     */
    public Bounds intersection(Bounds b) {
        Bounds r = new Bounds(Math.max(minX, b.minX), Math.max(minY, b.minY), Math.max(minZ, b.minZ),
                Math.min(maxX, b.maxX), Math.min(maxY, b.maxY), Math.min(maxZ, b.maxZ));
        return r.isEmpty() ? EMPTY : r;
    }

    /**
     * @param x point x
     * @param y point y
     * @param z point z
     * @return whether the closed box holds the point
     */
    public boolean contains(double x, double y, double z) {
        return x >= minX && x <= maxX && y >= minY && y <= maxY && z >= minZ && z <= maxZ;
    }

    @Override
    public String toString() {
        return "Bounds[(" + minX + ", " + minY + ", " + minZ + ") - (" + maxX + ", " + maxY + ", " + maxZ + ")]";
    }
}
