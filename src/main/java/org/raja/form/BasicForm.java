package org.raja.form;

import java.util.List;
import org.raja.InvalidArgumentException;
import org.raja.LightRay;
import org.raja.Limits;
import org.raja.Point3D;
import org.raja.Ray;
import org.raja.Surface;
import org.raja.Vector3D;
import org.raja.geometry.LocalGeometry;
import org.raja.shape.Bounds;

/**
 * An elementary form, the leaf of every constructive shape. Subclasses implement
 * {@link #roots}, {@link #normal}, {@link #closedContains} and {@link #openContains};
 * this class turns them into acne-corrected intersections and identity-aware
 * containment, as the package documentation states.
 */
public abstract class BasicForm implements Form, Surface, FormSet {
    /**
     * The checking mode of forms, for the authors of their own: with the system property
     * {@code raja.checkForms=true} (read once, when this class loads), every crossing a form
     * gives the tracer is checked, and a {@link FormContractException} naming the form's class
     * is thrown when its {@link #roots} are not in ascending order, hold NaN or are more than
     * {@link #maxRoots()}, or its {@link #normal} there is not of unit length. Off by default,
     * it costs nothing: the branch on this constant is compiled away.
     */
    static final boolean CHECK_FORMS = Boolean.getBoolean("raja.checkForms");

    // A hash of the surface, equal for forms that are the same surface (isSameSurface); by
    // default the object's own, so that only the form itself matches. Set once by the
    // constructors of the forms that know their copies; compared before isSameSurface.
    private int surfaceHash = System.identityHashCode(this);

    /** Constructor for subclasses. */
    protected BasicForm() {
        // stateless base
    }

    /**
     * For the constructor of a form that overrides {@link #isSameSurface}: a hash of its
     * canonical equation, equal for any two forms that are the same surface.
     *
     * @param parts the numbers of the canonical equation (-0.0 counts as 0.0)
     */
    protected final void surfaceHash(double... parts) {
        // Each number's 64 bits mixed in (a multiply and shift per number): the 31·h + hash
        // of Double.hashCode folds a double's halves together, and forms of round numbers
        // (a grid of spheres at 12, 24, 16.5, ...) then shared hashes, which made the
        // aggregate ask them at every face a ray leaves whether they touch.
        long h = getClass().hashCode();
        for (double p : parts) {
            h = (h ^ Double.doubleToLongBits(p == 0 ? 0.0 : p)) * 0x9E3779B97F4A7C15L;
            h ^= h >>> 29;
        }
        surfaceHash = (int) (h ^ (h >>> 32));
    }

    /** @return a hash equal for forms that are the same surface ({@link #isSameSurface}) */
    public final int surfaceHash() {
        return surfaceHash;
    }

    /**
     * Every parameter at which the line {@code o + t d} crosses the boundary.
     *
     * @param ox origin x
     * @param oy origin y
     * @param oz origin z
     * @param dx unit direction x
     * @param dy unit direction y
     * @param dz unit direction z
     * @param out where to write the roots, in ascending order; its length is at least
     *        {@link #maxRoots()}
     * @return the number of roots written
     */
    public abstract int roots(double ox, double oy, double oz, double dx, double dy, double dz, double[] out);

    /**
     * An axis-aligned box holding the form (its boundary and interior), for the
     * acceleration structures. The default, {@link Bounds#INFINITE}, is always correct;
     * a bounded form should return a finite box so that it can go in a hierarchy.
     *
     * @return the bounds
     */
    public Bounds bounds() {
        return Bounds.INFINITE;
    }

    /** @return the largest number of roots {@link #roots} may write; 2 for quadrics */
    public int maxRoots() {
        return 2;
    }

    /**
     * The outer unit normal at a boundary point.
     *
     * @param x point x
     * @param y point y
     * @param z point z
     * @return the outer unit normal
     */
    public abstract Vector3D normal(double x, double y, double z);

    /**
     * The dot product of the outer normal at a boundary point with a direction.
     * Subclasses may override it to avoid building the normal.
     *
     * @param x point x
     * @param y point y
     * @param z point z
     * @param dx direction x
     * @param dy direction y
     * @param dz direction z
     * @return {@code normal(x, y, z) · d}
     */
    public double normalDot(double x, double y, double z, double dx, double dy, double dz) {
        Vector3D n = normal(x, y, z);
        return n.getX() * dx + n.getY() * dy + n.getZ() * dz;
    }

    /**
     * @param x point x
     * @param y point y
     * @param z point z
     * @return membership of the closed set, by arithmetic
     */
    protected abstract boolean closedContains(double x, double y, double z);

    /**
     * @param x point x
     * @param y point y
     * @param z point z
     * @return membership of the interior, by arithmetic
     */
    protected abstract boolean openContains(double x, double y, double z);

    /**
     * The acne-corrected boundary crossings with {@code 0 < t < tMax}, in ascending order.
     * For a ray that starts on a hit point of this very form the crossings come from
     * {@link #rootsFromOwnSurface}, which removes the starting point; otherwise from
     * {@link #roots}.
     *
     * @param ray the ray
     * @param tMax the exclusive upper bound (may be infinite)
     * @param out a buffer of length at least {@link #maxRoots()}
     * @return the number of crossings written to {@code out}
     */
    public final int intersections(Ray ray, double tMax, double[] out) {
        int n;
        Surface start = ray.getOriginSurface();
        if (start == this) {
            n = rootsFromOwnSurface(ray, out);
        } else {
            Point3D o = ray.getOrigin();
            double rdx = ray.getDirectionX();
            double rdy = ray.getDirectionY();
            double rdz = ray.getDirectionZ();
            n = roots(o.getX(), o.getY(), o.getZ(), rdx, rdy, rdz, out);
            if (start instanceof BasicForm && ((BasicForm) start).surfaceHash == surfaceHash
                    && start.getClass() == getClass() && isSameSurface((BasicForm) start)) {
                n = rootsFromCoincidentSurface(o.getX(), o.getY(), o.getZ(), rdx, rdy, rdz,
                        ray.getOriginDot(), n, out);
            }
        }
        if (CHECK_FORMS) {
            FormCheck.check(this, ray, n, out, tMax);
        }
        int k = 0;
        for (int i = 0; i < n; i++) {
            double t = out[i];
            if (!(t > 0) || !(t < tMax)) {
                continue;
            }
            out[k++] = t;
        }
        return k;
    }

    /**
     * Whether another basic form is the same surface as this one: the same point set as
     * boundary, whatever the orientation of its normal, as far as their fields tell it
     * exactly (see the package documentation, "Coincident surfaces"). Two such forms are one
     * boundary: a point on either is on both ({@link #isOn}), and a ray that starts on one
     * sees the other as its own starting surface ({@link #intersections}). The default
     * knows only the form itself; {@link Plane}, {@link Sphere} and {@link Cylinder} compare
     * their canonical equations.
     *
     * @param other a basic form, of this form's class
     * @return whether it is the same surface
     */
    public boolean isSameSurface(BasicForm other) {
        return other == this;
    }

    /**
     * The form's class and parameters as a value, for {@code raja check}: two forms of one
     * class with equal keys are copies of one form. The default is the form itself when its
     * class defines {@code equals}, else null (the form cannot be compared).
     *
     * @return a key compared by {@code equals}, or null
     */
    public Object valueKey() {
        try {
            return getClass().getMethod("equals", Object.class).getDeclaringClass() != Object.class ? this : null;
        } catch (NoSuchMethodException e) {
            return null;
        }
    }

    /**
     * The form described for messages, by its class and parameters. The default is the
     * class's simple name and {@link #toString()}.
     *
     * @return the description
     */
    public String describe() {
        return getClass().getSimpleName() + " " + this;
    }

    /**
     * For {@link #valueKey}: a point's or vector's coordinates as a value.
     *
     * @param x the x coordinate
     * @param y the y coordinate
     * @param z the z coordinate
     * @return the list of the three
     */
    protected static List<Double> coordinates(double x, double y, double z) {
        return List.of(x, y, z);
    }

    /**
     * The crossings of a ray that starts on a point of a form that {@link #isSameSurface is
     * the same surface} as this one, from the roots of {@link #roots}: the starting point is
     * removed as the acne correction removes it from a ray starting on this form itself (with
     * this form's own normal at the start), and, when the ray goes into this form's region
     * there ({@code normal · direction < 0}) out of the coincident form's, the starting point
     * is a crossing into it, at the smallest positive distance. So two solids that touch
     * along a face behave as the limit of a gap closing between them: a ray leaving one
     * through the face meets the other at once, and a ray turning back meets nothing there.
     *
     * <p>The crossing into this form at the start is added only where the two forms face
     * each other (their normals opposite at the start, as a floor's and the bottom face of
     * a block standing on it): their regions lie on the two sides of the surface. Where the
     * normals agree, the regions lie on the same side (two solids sharing a volume there, or
     * a solid in a hole shaped by a complement): only the start is removed.
     *
     * @param ox origin x, a point of the coincident form
     * @param oy origin y
     * @param oz origin z
     * @param dx unit direction x
     * @param dy unit direction y
     * @param dz unit direction z
     * @param originDot the coincident form's own normal at the start dotted with the direction
     * @param n the number of roots {@link #roots} wrote to {@code out}
     * @param out the roots, rewritten in place
     * @return the number of crossings written to {@code out}
     */
    private int rootsFromCoincidentSurface(double ox, double oy, double oz, double dx, double dy, double dz,
            double originDot, int n, double[] out) {
        double startDot = normalDot(ox, oy, oz, dx, dy, dz);
        int k = 0;
        for (int i = 0; i < n; i++) {
            double t = out[i];
            if (!(t > 0) || startDot * normalDot(ox + t * dx, oy + t * dy, oz + t * dz, dx, dy, dz) > 0) {
                continue; // the starting point found again, or behind the start
            }
            out[k++] = t;
        }
        if (startDot < 0 && originDot > 0 && k < out.length) {
            System.arraycopy(out, 0, out, 1, k);
            out[0] = Double.MIN_VALUE;
            k++;
        }
        return k;
    }

    /**
     * The crossings of a ray that starts on a hit point of this very form
     * ({@code ray.getOriginSurface() == this}), with the starting point removed: in ascending
     * order, at most {@link #maxRoots()} of them; roots with {@code t <= 0} may be left in,
     * {@link #intersections} keeps only {@code 0 < t < tMax}.
     *
     * <p>The default passes the ray's coordinates to
     * {@link #rootsFromOwnSurface(double, double, double, double, double, double, double, double[])},
     * whose default is the exact acne correction of the package documentation: the roots of
     * {@link #roots}, less every root {@code t > 0} whose outer normal faces the same way as
     * the normal at the start ({@code ray.getOriginDot() * normalDot(candidate) > 0}). It is
     * exact for forms that a line crosses at most twice, with opposite orientations (planes
     * and quadrics). A form that a line may cross more often overrides this method or that
     * one, since a genuine crossing further along may face the same way as the start:
     * {@link Torus} removes the start by deflating its quartic instead.
     *
     * @param ray a ray whose origin lies on this form
     * @param out a buffer of length at least {@link #maxRoots()}
     * @return the number of roots written to {@code out}
     */
    protected int rootsFromOwnSurface(Ray ray, double[] out) {
        Point3D o = ray.getOrigin();
        double rdx = ray.getDirectionX();
        double rdy = ray.getDirectionY();
        double rdz = ray.getDirectionZ();
        return rootsFromOwnSurface(o.getX(), o.getY(), o.getZ(), rdx, rdy, rdz, ray.getOriginDot(),
                out);
    }

    /**
     * {@link #rootsFromOwnSurface(Ray, double[])} on primitive coordinates, which that method
     * calls with the ray's origin, direction and {@link Ray#getOriginDot() origin dot}. The
     * default is the acne correction described there: the roots of {@link #roots}, less
     * every root {@code t > 0} with {@code originDot * normalDot(candidate) > 0}.
     *
     * @param ox origin x, a point of this form
     * @param oy origin y
     * @param oz origin z
     * @param dx unit direction x
     * @param dy unit direction y
     * @param dz unit direction z
     * @param originDot the dot product of the outer normal at the origin with the direction,
     *        as {@link Ray#getOriginDot()} gives it
     * @param out a buffer of length at least {@link #maxRoots()}
     * @return the number of roots written to {@code out}
     */
    protected int rootsFromOwnSurface(double ox, double oy, double oz, double dx, double dy, double dz,
            double originDot, double[] out) {
        int n = roots(ox, oy, oz, dx, dy, dz, out);
        int k = 0;
        for (int i = 0; i < n; i++) {
            double t = out[i];
            if (t > 0 && originDot * normalDot(ox + t * dx, oy + t * dy, oz + t * dz, dx, dy, dz) > 0) {
                continue; // the starting point found again
            }
            out[k++] = t;
        }
        return k;
    }

    /**
     * Closed containment, exact for this form's own hit points.
     *
     * @param x point x
     * @param y point y
     * @param z point z
     * @param on the basic form the point is known to lie on, or null
     * @return true when the closed set holds the point
     */
    public final boolean contains(double x, double y, double z, FormSet on) {
        return isOn(this, on) || closedContains(x, y, z);
    }

    /**
     * A basic form, as a {@link FormSet}, is the set of itself.
     *
     * @param form a basic form
     * @return true when {@code form} is this form
     */
    @Override
    public final boolean includes(BasicForm form) {
        return form == this;
    }

    /**
     * @param form a basic form
     * @param on the form (or {@link FormSet} of coincident forms) a point is known to lie on, or null
     * @return whether the point is known to lie on {@code form}
     */
    public static boolean isOn(BasicForm form, FormSet on) {
        // A single form is the set of itself: only a set of several forms is asked (an
        // interface call on every candidate would be megamorphic across the form classes).
        if (on == form || on == null) {
            return on != null;
        }
        if (on instanceof BasicForm) {
            // a point of a coincident form is a point of this one (see isSameSurface)
            BasicForm b = (BasicForm) on;
            return b.surfaceHash == form.surfaceHash && b.getClass() == form.getClass() && form.isSameSurface(b);
        }
        return on.includes(form);
    }

    /**
     * Open containment, exact for this form's own hit points.
     *
     * @param x point x
     * @param y point y
     * @param z point z
     * @param on the basic form the point is known to lie on, or null
     * @return true when the interior holds the point
     */
    public final boolean strictlyContains(double x, double y, double z, FormSet on) {
        return !isOn(this, on) && openContains(x, y, z);
    }

    /**
     * @param p a point
     * @return the form {@code p} is known to lie on, when it is a hit point, else null
     */
    public static BasicForm formOf(Point3D p) {
        return p instanceof LocalGeometry && ((LocalGeometry) p).getSurface() instanceof BasicForm
                ? (BasicForm) ((LocalGeometry) p).getSurface() : null;
    }

    @Override
    public final boolean contains(Point3D p) {
        return contains(p.getX(), p.getY(), p.getZ(), formOf(p));
    }

    @Override
    public final boolean strictlyContains(Point3D p) {
        return strictlyContains(p.getX(), p.getY(), p.getZ(), formOf(p));
    }

    @Override
    public boolean intersects(LightRay ray) {
        return intersections(ray, ray.getDistance(), new double[maxRoots()]) > 0;
    }

    @Override
    public LocalGeometry intersection(Ray ray) {
        double[] buffer = new double[maxRoots()];
        if (intersections(ray, Double.POSITIVE_INFINITY, buffer) == 0) {
            return null;
        }
        Point3D p = ray.pointAt(buffer[0]);
        return LocalGeometry.of(p.getX(), p.getY(), p.getZ(), this, false);
    }

    /**
     * The outer unit normal at a boundary point.
     *
     * @param p a point of the boundary
     * @return the outer unit normal there
     */
    public final Vector3D normal(Point3D p) {
        return normal(p.getX(), p.getY(), p.getZ());
    }

    /**
     * Validation helper for subclasses.
     *
     * @param p a point
     * @param what the field name, for the message
     * @return {@code p}
     * @throws IllegalArgumentException when {@code p} is null or not finite, or a coordinate
     *     is beyond {@link Limits#MAX_MAGNITUDE} (the bound of a scene file's numbers)
     */
    protected static Point3D requireFinite(Point3D p, String what) {
        return Limits.requirePoint(p, what);
    }

    /**
     * Validation helper for subclasses.
     *
     * @param v a vector
     * @param what the field name, for the message
     * @return {@code v} normalised
     * @throws IllegalArgumentException when {@code v} is null, zero or not finite
     */
    protected static Vector3D requireDirection(Vector3D v, String what) {
        if (v == null || !v.isFinite()) {
            throw new InvalidArgumentException(what, v, what + " must be a finite vector, was " + v);
        }
        if (v.norm() == 0) {
            throw new InvalidArgumentException(what, v, what + " must not have length zero");
        }
        return v.normalize();
    }

    /**
     * Validation helper for subclasses.
     *
     * @param r a length
     * @param what the field name, for the message
     * @return {@code r}
     * @throws IllegalArgumentException when {@code r} is not positive and finite, or is beyond
     *     {@link Limits#MAX_MAGNITUDE} (the bound of a scene file's numbers)
     */
    protected static double requirePositive(double r, String what) {
        return Limits.requirePositive(r, what);
    }
}
