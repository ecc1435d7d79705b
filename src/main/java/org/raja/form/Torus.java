package org.raja.form;

import java.util.List;
import org.raja.InvalidArgumentException;
import org.raja.Point3D;
import org.raja.Vector3D;
import org.raja.math.QuarticSolver;
import org.raja.shape.Bounds;

/**
 * The solid ring torus: the points within {@code minorRadius} of the circle of radius
 * {@code majorRadius} about {@code center} in the plane perpendicular to {@code axis}. With
 * {@code q = p - center}, {@code h = q·a} (a the unit axis) and {@code ρ = |q - h a|}, the
 * region is {@code (ρ - R)² + h² <= r²}; the outer normal at p is the unit vector from the
 * nearest point of the circle to p. Only ring tori ({@code 0 < r < R}) are accepted: for
 * {@code r >= R} the quartic below also vanishes on the inner, self-intersecting sheet,
 * which is no boundary of the region.
 *
 * <p>A line {@code o + t d} meets the boundary where a quartic in t vanishes; with
 * {@code R = 1} (lengths are divided by R) and {@code K = 1 - r²},
 * {@code f(t) = (|q(t)|² + K)² - 4 ρ(t)² = φ(t) ψ(t)}, where
 * {@code φ = (ρ - 1)² + h² - r²} is the squared distance to the core circle less r² and
 * {@code ψ = (ρ + 1)² + h² - r² > 0}. The roots are found in the torus's own frame, the origin
 * moved to the point of the line nearest the centre (so that a far origin costs no digits
 * and a line that passes farther than {@code R + r} is rejected at once), by the
 * {@link QuarticSolver} of the torus; each root is then Newton-polished on φ, the factor of
 * the quartic that carries its roots, which is free of the cancellation of the expanded
 * coefficients.
 *
 * <p><b>Acne.</b> A line may cross a torus four times, and a crossing further along may face
 * the same way as the one a ray starts from (leave the tube, cross the hole, enter and leave
 * the other side): the orientation rule of {@link BasicForm} alone would drop that last
 * crossing. A ray starting on this torus
 * ({@link #rootsFromOwnSurface(double, double, double, double, double, double, double, double[])})
 * therefore solves the quartic from its own origin, where t = 0 is a root: the constant
 * coefficient is set to zero and the quartic divided by t, and the remaining cubic gives
 * the other crossings, so the start is removed exactly whatever the orientations. The orientation rule is then
 * applied to the first root ahead only: crossings alternate in orientation along a line,
 * so a first crossing that faces the same way as the start cannot be genuine; it is the
 * other half of a near-double root at a start where the ray leaves almost tangentially.
 *
 * <p>Immutable and thread-safe.
 */
public final class Torus extends BasicForm {
    private final Point3D center;
    private final Vector3D axis;
    private final Vector3D givenAxis;
    private final double majorRadius;
    private final double minorRadius;
    private final QuarticSolver solver;
    private final double cx;
    private final double cy;
    private final double cz;
    private final double ax;
    private final double ay;
    private final double az;
    /** The minor radius in units of the major one. */
    private final double rr;
    private final double rr2;
    /** {@code 1 - rr²}. */
    private final double k;

    /**
     * A torus solved by {@link QuarticSolver#FAST}.
     *
     * @param center the centre
     * @param axis the axis of revolution, of any non-zero length (normalised here)
     * @param majorRadius the radius R of the core circle, positive
     * @param minorRadius the radius r of the tube, {@code 0 < r < R}
     * @throws IllegalArgumentException on invalid arguments
     */
    public Torus(Point3D center, Vector3D axis, double majorRadius, double minorRadius) {
        this(center, axis, majorRadius, minorRadius, QuarticSolver.FAST);
    }

    /**
     * @param center the centre
     * @param axis the axis of revolution, of any non-zero length (normalised here)
     * @param majorRadius the radius R of the core circle, positive
     * @param minorRadius the radius r of the tube, {@code 0 < r < R}
     * @param solver how the quartic is solved
     * @throws IllegalArgumentException on invalid arguments
     */
    public Torus(Point3D center, Vector3D axis, double majorRadius, double minorRadius, QuarticSolver solver) {
        this.center = requireFinite(center, "center");
        this.axis = requireDirection(axis, "axis");
        this.givenAxis = axis;
        this.majorRadius = requirePositive(majorRadius, "majorRadius");
        this.minorRadius = requirePositive(minorRadius, "minorRadius");
        if (!(minorRadius < majorRadius)) {
            throw new InvalidArgumentException("minorRadius", minorRadius,
                    "minorRadius must be less than majorRadius (a ring torus), was "
                    + minorRadius + " with majorRadius " + majorRadius);
        }
        if (solver == null) {
            throw new InvalidArgumentException("solver", null, "solver must not be null");
        }
        this.solver = solver;
        this.cx = center.getX();
        this.cy = center.getY();
        this.cz = center.getZ();
        this.ax = this.axis.getX();
        this.ay = this.axis.getY();
        this.az = this.axis.getZ();
        this.rr = minorRadius / majorRadius;
        this.rr2 = rr * rr;
        this.k = (1 - rr) * (1 + rr);
    }

    /**
     * @param other a solver
     * @return this torus solved by {@code other} (this one when it is its solver already)
     */
    public Torus withSolver(QuarticSolver other) {
        return other == solver ? this : new Torus(center, givenAxis, majorRadius, minorRadius, other);
    }

    /** @return the centre */
    public Point3D getCenter() {
        return center;
    }

    /** @return the unit axis */
    public Vector3D getAxis() {
        return axis;
    }

    /** @return the axis as given at construction (of any length), which scene files keep */
    public Vector3D getGivenAxis() {
        return givenAxis;
    }

    /** @return the radius R of the core circle */
    public double getMajorRadius() {
        return majorRadius;
    }

    /** @return the radius r of the tube */
    public double getMinorRadius() {
        return minorRadius;
    }

    /** @return the solver of the quartic */
    public QuarticSolver getSolver() {
        return solver;
    }

    @Override
    public int maxRoots() {
        return 4;
    }

    /**
     * The box of the torus: along a coordinate axis e the core circle reaches
     * {@code R·sqrt(1 - (a·e)²)} from the centre and the tube r more; rounded outwards.
     */
    @Override
    public Bounds bounds() {
        double ex = extent(ay, az);
        double ey = extent(ax, az);
        double ez = extent(ax, ay);
        return new Bounds(Math.nextDown(cx - ex), Math.nextDown(cy - ey), Math.nextDown(cz - ez),
                Math.nextUp(cx + ex), Math.nextUp(cy + ey), Math.nextUp(cz + ez));
    }

    private double extent(double u, double v) {
        double s = Math.min(1, Math.sqrt(u * u + v * v));
        return Math.nextUp((majorRadius * s + minorRadius) * (1 + 0x1p-50));
    }

    @Override
    public int roots(double ox, double oy, double oz, double dx, double dy, double dz, double[] out) {
        double fx = ox - cx;
        double fy = oy - cy;
        double fz = oz - cz;
        // The point of the line nearest the centre, refined once so that q·d is rounding only.
        double t0 = -(fx * dx + fy * dy + fz * dz);
        double qx = fx + t0 * dx;
        double qy = fy + t0 * dy;
        double qz = fz + t0 * dz;
        double b = qx * dx + qy * dy + qz * dz;
        t0 -= b;
        qx -= b * dx;
        qy -= b * dy;
        qz -= b * dz;
        qx /= majorRadius;
        qy /= majorRadius;
        qz /= majorRadius;
        double g = qx * qx + qy * qy + qz * qz;
        double reach = 1 + rr;
        if (!(g <= reach * reach)) {
            return 0; // the line passes outside the bounding sphere (or is not finite)
        }
        int n = crossings(qx, qy, qz, dx, dy, dz, g, false, out);
        for (int i = 0; i < n; i++) {
            out[i] = t0 + out[i] * majorRadius;
        }
        return n;
    }

    /**
     * Deflation: the quartic from the ray's own origin, which lies on this torus, has the
     * root t = 0; its constant term is set to zero and it is divided by t, and the cubic left
     * gives the other crossings. See the class documentation.
     */
    @Override
    protected int rootsFromOwnSurface(double ox, double oy, double oz, double dx, double dy, double dz,
            double originDot, double[] out) {
        double qx = (ox - cx) / majorRadius;
        double qy = (oy - cy) / majorRadius;
        double qz = (oz - cz) / majorRadius;
        double g = qx * qx + qy * qy + qz * qz;
        int m = crossings(qx, qy, qz, dx, dy, dz, g, true, out);
        int kept = 0;
        boolean first = true;
        for (int i = 0; i < m; i++) {
            double t = out[i] * majorRadius;
            if (!(t > 0)) {
                continue;
            }
            if (first) {
                first = false;
                if (originDot * normalDot(ox + t * dx, oy + t * dy, oz + t * dz, dx, dy, dz) > 0) {
                    continue; // the first crossing ahead faces the way the start does: the start again
                }
            }
            out[kept++] = t;
        }
        return kept;
    }

    /**
     * The polished crossings y (in units of R, ascending) of the line {@code q + y d} with
     * this torus, for {@code q} the origin relative to the centre in units of R and d a unit
     * direction. From a general origin the depressed quartic is solved, q being the point
     * of the line nearest the centre. From an origin on the torus ({@code fromOwnSurface})
     * the quartic is deflated by its root y = 0 and only the roots y &gt; 0 of the cubic
     * left are kept; none when the origin is no point of a ring torus.
     *
     * @param g {@code |q|²}
     * @return the number of roots written to {@code out}
     */
    private int crossings(double qx, double qy, double qz, double dx, double dy, double dz, double g,
            boolean fromOwnSurface, double[] out) {
        double h0 = qx * ax + qy * ay + qz * az;
        double px = qx - h0 * ax;
        double py = qy - h0 * ay;
        double pz = qz - h0 * az;
        double rho = Math.sqrt(px * px + py * py + pz * pz);
        double da = dx * ax + dy * ay + dz * az;
        double ux = dx - da * ax;
        double uy = dy - da * ay;
        double uz = dz - da * az;
        double dp2 = ux * ux + uy * uy + uz * uz;
        int n;
        if (fromOwnSurface) {
            if (!(rho > 0) || !Double.isFinite(g)) {
                return 0; // not a point of a ring torus
            }
            double bq = qx * dx + qy * dy + qz * dz;
            // f(y) = (y² + 2 bq y + g + k)² - 4 |p + y u|² = y (y³ + c3 y² + c2 y + c1) when f(0) = 0;
            // c1 = f'(0) = φ'(0) ψ(0), from the factors, exact in sign with the start's normal.
            double c3 = 4 * bq;
            double c2 = 4 * bq * bq + 2 * (g + k) - 4 * dp2;
            double dphi = 2 * (rho - 1) * ((px * ux + py * uy + pz * uz) / rho) + 2 * h0 * da;
            double c1 = dphi * (g + k + 2 * rho);
            int found = solver.solveCubic(c3, c2, c1, out);
            // Keep the roots ahead, polished on φ without crossing the removed root at 0.
            n = 0;
            for (int i = 0; i < found; i++) {
                if (out[i] > 0) {
                    out[n++] = out[i];
                }
            }
        } else {
            double phi0 = phi(rho, h0);
            // The depressed quartic y⁴ + p y² + q y + r (q ⟂ d, |d| = 1), with r = φψ at y = 0.
            double p = 2 * (g + k) - 4 * dp2;
            double q = 8 * h0 * da;
            double r = phi0 * (phi0 + 4 * rho);
            n = solver.solveQuartic(0, p, q, r, out);
        }
        polish(px, py, pz, h0, ux, uy, uz, da, out, n, fromOwnSurface);
        return n;
    }

    /** {@code (ρ - 1)² + h² - r²}, the factor φ of the quartic, in units of R. */
    private double phi(double rho, double h) {
        double w = rho - 1;
        double dist = Math.sqrt(w * w + h * h);
        return (dist - rr) * (dist + rr);
    }

    /**
     * Newton polishing of sorted roots y (in units of R, along the line {@code p + y u} in the
     * plane of the circle and {@code h0 + y da} along the axis) on φ: a step is taken only
     * while |φ| decreases and the root stays between the midpoints to its neighbours (and
     * to 0, the removed start, when {@code fromZero}).
     */
    private void polish(double px, double py, double pz, double h0, double ux, double uy, double uz, double da,
            double[] y, int n, boolean fromZero) {
        for (int i = 0; i < n; i++) {
            double lo = i > 0 ? (y[i - 1] + y[i]) / 2 : fromZero ? y[i] / 2 : Double.NEGATIVE_INFINITY;
            double hi = i + 1 < n ? (y[i] + y[i + 1]) / 2 : Double.POSITIVE_INFINITY;
            double yi = y[i];
            double f = Double.NaN;
            for (int step = 0; step < 3; step++) {
                double wx = px + yi * ux;
                double wy = py + yi * uy;
                double wz = pz + yi * uz;
                double rho = Math.sqrt(wx * wx + wy * wy + wz * wz);
                double h = h0 + yi * da;
                double v = phi(rho, h);
                if (step > 0 && !(Math.abs(v) < Math.abs(f))) {
                    break; // no better than the last accepted root
                }
                y[i] = yi;
                f = v;
                if (v == 0 || !(rho > 0)) {
                    break;
                }
                double dv = 2 * (rho - 1) * ((wx * ux + wy * uy + wz * uz) / rho) + 2 * h * da;
                double next = yi - v / dv;
                if (!(next > lo && next < hi) || next == yi) {
                    break;
                }
                yi = next;
            }
        }
    }

    @Override
    public Vector3D normal(double x, double y, double z) {
        double fx = x - cx;
        double fy = y - cy;
        double fz = z - cz;
        double h = fx * ax + fy * ay + fz * az;
        double px = fx - h * ax;
        double py = fy - h * ay;
        double pz = fz - h * az;
        double rho = Math.sqrt(px * px + py * py + pz * pz);
        if (!(rho > 0)) {
            return h >= 0 ? axis : axis.negate(); // on the axis: no point of a ring torus
        }
        double s = 1 - majorRadius / rho;
        double nx = px * s + h * ax;
        double ny = py * s + h * ay;
        double nz = pz * s + h * az;
        if (nx == 0 && ny == 0 && nz == 0) {
            return new Vector3D(px, py, pz).normalize(); // on the core circle: no boundary point
        }
        return new Vector3D(nx, ny, nz).normalize();
    }

    @Override
    public double normalDot(double x, double y, double z, double dx, double dy, double dz) {
        double fx = x - cx;
        double fy = y - cy;
        double fz = z - cz;
        double h = fx * ax + fy * ay + fz * az;
        double px = fx - h * ax;
        double py = fy - h * ay;
        double pz = fz - h * az;
        double rho = Math.sqrt(px * px + py * py + pz * pz);
        if (!(rho > 0)) {
            return normal(x, y, z).dot(new Vector3D(dx, dy, dz));
        }
        double s = 1 - majorRadius / rho;
        double nx = px * s + h * ax;
        double ny = py * s + h * ay;
        double nz = pz * s + h * az;
        double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
        if (!(len > 0)) {
            return normal(x, y, z).dot(new Vector3D(dx, dy, dz));
        }
        return (nx * dx + ny * dy + nz * dz) / len;
    }

    /** @return {@code (ρ - R)² + h² - r²}, negative inside */
    private double excess(double x, double y, double z) {
        double fx = x - cx;
        double fy = y - cy;
        double fz = z - cz;
        double h = fx * ax + fy * ay + fz * az;
        double px = fx - h * ax;
        double py = fy - h * ay;
        double pz = fz - h * az;
        double w = Math.sqrt(px * px + py * py + pz * pz) - majorRadius;
        double dist = Math.sqrt(w * w + h * h);
        return (dist - minorRadius) * (dist + minorRadius);
    }

    @Override
    protected boolean closedContains(double x, double y, double z) {
        return excess(x, y, z) <= 0;
    }

    @Override
    protected boolean openContains(double x, double y, double z) {
        return excess(x, y, z) < 0;
    }

    /** Its class, centre or origin, unit vector and numbers, for {@code raja check}. */
    @Override
    public Object valueKey() {
        return List.of("Torus", coordinates(center.getX(), center.getY(), center.getZ()),
                coordinates(axis.getX(), axis.getY(), axis.getZ()), majorRadius, minorRadius);
    }

    @Override
    public String describe() {
        return "Torus (center " + center + ", axis " + axis + ", radii " + majorRadius + " and " + minorRadius + ")";
    }

    @Override
    public String toString() {
        return "Torus[center=" + center + ", axis=" + axis + ", majorRadius=" + majorRadius + ", minorRadius="
                + minorRadius + ", solver=" + solver.id() + "]";
    }
}
