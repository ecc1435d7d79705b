package org.raja.examples.user;

import org.raja.InvalidArgumentException;
import org.raja.Point3D;
import org.raja.Vector3D;
import org.raja.form.BasicForm;
import org.raja.shape.Bounds;

/**
 * The solid axis-aligned box between two corners: the points with
 * {@code min.x <= x <= max.x}, and the same along y and z. A user's own form, written against
 * the four hooks of {@link BasicForm} alone. The box is convex, so the acne correction that
 * {@code BasicForm} applies by default is exact for it.
 */
public final class Box extends BasicForm {
    private final double[] min;
    private final double[] max;

    /**
     * @param min the corner of the smallest coordinates
     * @param max the corner of the largest coordinates, larger than {@code min} on each axis
     * @throws IllegalArgumentException when a corner is not finite or the box is empty or flat
     */
    public Box(Point3D min, Point3D max) {
        requireFinite(min, "min");
        requireFinite(max, "max");
        if (!(min.getX() < max.getX() && min.getY() < max.getY() && min.getZ() < max.getZ())) {
            throw new InvalidArgumentException("min", min,
                    "min " + min + " must be below max " + max + " on every axis");
        }
        this.min = new double[] {min.getX(), min.getY(), min.getZ()};
        this.max = new double[] {max.getX(), max.getY(), max.getZ()};
    }

    /** @return the corner of the smallest coordinates */
    public Point3D getMin() {
        return new Point3D(min[0], min[1], min[2]);
    }

    /** @return the corner of the largest coordinates */
    public Point3D getMax() {
        return new Point3D(max[0], max[1], max[2]);
    }

    /** Slabs: the line is inside between the largest entry and the smallest exit of the three. */
    @Override
    public int roots(double ox, double oy, double oz, double dx, double dy, double dz, double[] out) {
        double[] o = {ox, oy, oz};
        double[] d = {dx, dy, dz};
        double near = Double.NEGATIVE_INFINITY;
        double far = Double.POSITIVE_INFINITY;
        for (int a = 0; a < 3; a++) {
            if (d[a] == 0) {
                if (o[a] < min[a] || o[a] > max[a]) {
                    return 0; // parallel to this slab, and outside it
                }
                continue;
            }
            double t1 = (min[a] - o[a]) / d[a];
            double t2 = (max[a] - o[a]) / d[a];
            near = Math.max(near, Math.min(t1, t2));
            far = Math.min(far, Math.max(t1, t2));
        }
        if (!(near < far) || Double.isInfinite(near)) {
            return 0; // misses, or grazes an edge (no interior crossed)
        }
        out[0] = near;
        out[1] = far;
        return 2;
    }

    /** The outer normal of the face the point is nearest to (relative to the box's size). */
    @Override
    public Vector3D normal(double x, double y, double z) {
        double[] p = {x, y, z};
        int best = 0;
        double bestExcess = Double.NEGATIVE_INFINITY;
        double sign = 1;
        for (int a = 0; a < 3; a++) {
            double size = max[a] - min[a];
            double below = (min[a] - p[a]) / size;
            double above = (p[a] - max[a]) / size;
            if (below > bestExcess) {
                bestExcess = below;
                best = a;
                sign = -1;
            }
            if (above > bestExcess) {
                bestExcess = above;
                best = a;
                sign = 1;
            }
        }
        return new Vector3D(best == 0 ? sign : 0, best == 1 ? sign : 0, best == 2 ? sign : 0);
    }

    @Override
    protected boolean closedContains(double x, double y, double z) {
        return x >= min[0] && x <= max[0] && y >= min[1] && y <= max[1] && z >= min[2] && z <= max[2];
    }

    @Override
    protected boolean openContains(double x, double y, double z) {
        return x > min[0] && x < max[0] && y > min[1] && y < max[1] && z > min[2] && z < max[2];
    }

    /** The box itself, so that the aggregate's hierarchy can skip it. */
    @Override
    public Bounds bounds() {
        return new Bounds(min[0], min[1], min[2], max[0], max[1], max[2]);
    }

    @Override
    public String toString() {
        return "Box[min=" + getMin() + ", max=" + getMax() + "]";
    }
}
