package org.raja.texturedform;

import java.util.ArrayList;
import java.util.List;
import org.raja.Point3D;
import org.raja.Vector3D;
import org.raja.form.BasicForm;
import org.raja.form.Cone;
import org.raja.form.Cylinder;
import org.raja.form.Plane;
import org.raja.shape.Bounds;

/**
 * The box of an intersection where a cylinder or a cone is capped by half-spaces: a tilted
 * rod, a straw, an hourglass. Each member alone is unbounded (or bounded along the axes it
 * is perpendicular to only), so the box of their boxes is all of space, and every ray would
 * meet its leaves; between its caps the solid is finite.
 *
 * <p>For a point {@code O + s a + w} of the solid ({@code a} the unit axis, {@code w}
 * perpendicular to it, {@code |w| <= R(s)}: the radius, or {@code |s| tan θ} for a cone),
 * each cap {@code n · (X - P) <= 0} with {@code n · a != 0} bounds {@code s}, the part of
 * {@code n} across the axis being at worst against it. The box holds the disks of the two
 * ends, widened by {@link #MARGIN} of the scene's scale: far more than the rounding of the
 * forms' own containment tests, so that no point they accept lies outside it. The box is
 * only used to skip what a ray cannot meet; a looser one changes no answer.
 */
final class CappedBounds {
    /** The widening of each side, relative to the largest coordinate involved. */
    static final double MARGIN = 1e-9;
    /** A cap more nearly parallel to the axis than this cosine bounds nothing here. */
    private static final double MIN_COSINE = 1e-3;
    /** The most cylinder and cap pairs compared. */
    private static final int MAX_PAIRS = 1 << 16;

    private CappedBounds() {
    }

    /**
     * @param members an intersection's members
     * @return a box holding their intersection, {@link Bounds#INFINITE} when no capped
     *     cylinder or cone is found
     */
    static Bounds of(List<TexturedForm> members) {
        List<Plane> caps = new ArrayList<>();
        List<BasicForm> axial = new ArrayList<>();
        for (TexturedForm m : members) {
            if (m instanceof BasicTexturedForm && ((BasicTexturedForm) m).isBasic()) {
                Object f = ((BasicTexturedForm) m).getForm();
                if (f instanceof Plane) {
                    caps.add((Plane) f);
                } else if (f instanceof Cylinder || f instanceof Cone) {
                    axial.add((BasicForm) f);
                }
            }
        }
        Bounds b = Bounds.INFINITE;
        if (caps.size() < 2 || axial.isEmpty() || (long) caps.size() * axial.size() > MAX_PAIRS) {
            return b;
        }
        for (BasicForm f : axial) {
            b = b.intersection(capped(f, caps));
        }
        return b;
    }

    /** The box of one cylinder or cone between the caps, or all of space. */
    private static Bounds capped(BasicForm f, List<Plane> caps) {
        boolean cone = f instanceof Cone;
        Point3D o = cone ? ((Cone) f).getOrigin() : ((Cylinder) f).getOrigin();
        Vector3D a = cone ? ((Cone) f).getDirection() : ((Cylinder) f).getDirection();
        double r = cone ? 0 : ((Cylinder) f).getRadius();
        double tan = cone ? Math.tan(((Cone) f).getAngle()) : 0;
        double lo = Double.NEGATIVE_INFINITY;
        double hi = Double.POSITIVE_INFINITY;
        double scale = Math.max(Math.max(Math.abs(o.getX()), Math.abs(o.getY())), Math.max(Math.abs(o.getZ()), r));
        for (Plane p : caps) {
            Vector3D n = p.getNormal();
            double na = n.getX() * a.getX() + n.getY() * a.getY() + n.getZ() * a.getZ();
            if (!(Math.abs(na) >= MIN_COSINE)) {
                continue;
            }
            Point3D q = p.getOrigin();
            double c = n.getX() * (q.getX() - o.getX()) + n.getY() * (q.getY() - o.getY())
                    + n.getZ() * (q.getZ() - o.getZ());
            double across = Math.sqrt(Math.max(0, 1 - na * na));
            // s·na - k|s| <= c (a cone, k = across·tan) or s·na <= c + across·r (a cylinder),
            // written for the axis pointing into the cap (na > 0), then turned back.
            double m = Math.abs(na);
            double bound;
            if (cone) {
                double k = across * tan;
                if (!(k < m)) {
                    continue;
                }
                bound = c >= 0 ? c / (m - k) : c / (m + k);
            } else {
                bound = (c + across * r) / m;
            }
            if (na > 0) {
                hi = Math.min(hi, bound);
            } else {
                lo = Math.max(lo, -bound);
            }
            scale = Math.max(scale, Math.max(Math.max(Math.abs(q.getX()), Math.abs(q.getY())), Math.abs(q.getZ())));
        }
        if (!(Double.isFinite(lo) && Double.isFinite(hi) && lo <= hi)) {
            return Bounds.INFINITE;
        }
        double radius = cone ? Math.max(Math.abs(lo), Math.abs(hi)) * tan : r;
        double[] ends = {o.getX() + lo * a.getX(), o.getY() + lo * a.getY(), o.getZ() + lo * a.getZ(),
            o.getX() + hi * a.getX(), o.getY() + hi * a.getY(), o.getZ() + hi * a.getZ()};
        double[] axis = {a.getX(), a.getY(), a.getZ()};
        double[] box = new double[6];
        scale = Math.max(scale, Math.max(Math.abs(lo), Math.abs(hi)) + radius);
        for (double e : ends) {
            scale = Math.max(scale, Math.abs(e));
        }
        double margin = MARGIN * scale;
        for (int j = 0; j < 3; j++) {
            double e = radius * Math.sqrt(Math.max(0, 1 - axis[j] * axis[j]));
            box[j] = Math.min(ends[j], ends[3 + j]) - e - margin;
            box[3 + j] = Math.max(ends[j], ends[3 + j]) + e + margin;
        }
        for (double v : box) {
            if (!Double.isFinite(v)) {
                return Bounds.INFINITE;
            }
        }
        return new Bounds(box[0], box[1], box[2], box[3], box[4], box[5]);
    }
}
