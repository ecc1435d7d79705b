package org.raja.form;

import java.util.List;
import org.raja.Point3D;
import org.raja.Vector3D;
import org.raja.shape.Bounds;

/** The half-space {@code n·(p - o) <= 0}; outer normal {@code n}. */
public final class Plane extends BasicForm {
    private final Point3D origin;
    private final Vector3D normal;
    private final Vector3D given;
    private final double nx;
    private final double ny;
    private final double nz;
    // The plane's equation in a canonical form, for isSameSurface: the unit normal turned so
    // that its first non-zero component is positive, and that normal dotted with the origin.
    private final double cx;
    private final double cy;
    private final double cz;
    private final double offset;

    /**
     * @param origin a point of the boundary plane
     * @param normal the outer normal, of any non-zero length (normalised here)
     * @throws IllegalArgumentException on a non-finite origin or a zero or non-finite normal
     */
    public Plane(Point3D origin, Vector3D normal) {
        this.origin = requireFinite(origin, "origin");
        this.normal = requireDirection(normal, "normal");
        this.given = normal;
        this.nx = this.normal.getX();
        this.ny = this.normal.getY();
        this.nz = this.normal.getZ();
        double sign = nx != 0 ? Math.signum(nx) : ny != 0 ? Math.signum(ny) : Math.signum(nz);
        this.cx = sign * nx;
        this.cy = sign * ny;
        this.cz = sign * nz;
        this.offset = sign * (nx * origin.getX() + ny * origin.getY() + nz * origin.getZ());
        surfaceHash(cx, cy, cz, offset);
    }


    /**
     * The same plane: unit normals equal or opposite, and the same offset along the normal,
     * both exactly (as this plane's own normal and origin compute them). Exact for planes
     * along the axes, and for planes given by the same origin with equal or opposite normals;
     * two descriptions of one tilted plane whose normals or offsets round differently are not
     * detected.
     */
    @Override
    public boolean isSameSurface(BasicForm other) {
        if (other == this) {
            return true;
        }
        if (!(other instanceof Plane)) {
            return false;
        }
        Plane p = (Plane) other;
        return cx == p.cx && cy == p.cy && cz == p.cz && offset == p.offset;
    }

    /** @return the point of the plane given at construction */
    public Point3D getOrigin() {
        return origin;
    }

    /** @return the unit outer normal */
    public Vector3D getNormal() {
        return normal;
    }

    /** @return the normal as given at construction (of any length), which scene files keep */
    public Vector3D getGivenNormal() {
        return given;
    }

    /** @return a half-space box when the normal is along an axis, else all of space */
    @Override
    public Bounds bounds() {
        double inf = Double.POSITIVE_INFINITY;
        if (nx == 0 && ny == 0) {
            return nz > 0 ? new Bounds(-inf, -inf, -inf, inf, inf, origin.getZ())
                    : new Bounds(-inf, -inf, origin.getZ(), inf, inf, inf);
        }
        if (nx == 0 && nz == 0) {
            return ny > 0 ? new Bounds(-inf, -inf, -inf, inf, origin.getY(), inf)
                    : new Bounds(-inf, origin.getY(), -inf, inf, inf, inf);
        }
        if (ny == 0 && nz == 0) {
            return nx > 0 ? new Bounds(-inf, -inf, -inf, origin.getX(), inf, inf)
                    : new Bounds(origin.getX(), -inf, -inf, inf, inf, inf);
        }
        return Bounds.INFINITE;
    }

    @Override
    public int maxRoots() {
        return 1;
    }

    @Override
    public int roots(double ox, double oy, double oz, double dx, double dy, double dz, double[] out) {
        double denom = nx * dx + ny * dy + nz * dz;
        if (denom == 0) {
            return 0;
        }
        out[0] = (nx * (origin.getX() - ox) + ny * (origin.getY() - oy) + nz * (origin.getZ() - oz)) / denom;
        return 1;
    }

    @Override
    public Vector3D normal(double x, double y, double z) {
        return normal;
    }

    @Override
    public double normalDot(double x, double y, double z, double dx, double dy, double dz) {
        return nx * dx + ny * dy + nz * dz;
    }

    private double side(double x, double y, double z) {
        return nx * (x - origin.getX()) + ny * (y - origin.getY()) + nz * (z - origin.getZ());
    }

    @Override
    protected boolean closedContains(double x, double y, double z) {
        return side(x, y, z) <= 0;
    }

    @Override
    protected boolean openContains(double x, double y, double z) {
        return side(x, y, z) < 0;
    }

    /** Its class, centre or origin, unit vector and numbers, for {@code raja check}. */
    @Override
    public Object valueKey() {
        return List.of("Plane", coordinates(origin.getX(), origin.getY(), origin.getZ()),
                coordinates(normal.getX(), normal.getY(), normal.getZ()));
    }

    @Override
    public String describe() {
        return "Plane (origin " + origin + ", normal " + normal + ")";
    }

    @Override
    public String toString() {
        return "Plane[origin=" + origin + ", normal=" + normal + "]";
    }
}
