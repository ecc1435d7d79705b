package org.raja.texturedform;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.raja.TestGeometry.randomPoint;
import static org.raja.TestGeometry.randomUnit;
import static org.raja.texturedform.CsgFixtures.leaf;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.form.BasicForm;
import org.raja.form.Cone;
import org.raja.form.Cylinder;
import org.raja.form.Plane;
import org.raja.intersection.Hit;
import org.raja.intersection.IntersectionState;
import org.raja.shape.Bounds;

/**
 * The box of a capped cylinder or cone holds every point the forms' own tests put in the
 * intersection (its boundary points found by rays included), and is finite where each
 * member alone is not.
 */
class CappedBoundsTest {

    private static Vector3D scaled(Vector3D v, double k) {
        return new Vector3D(k * v.getX(), k * v.getY(), k * v.getZ());
    }

    private static Point3D along(Point3D o, Vector3D a, double s) {
        return new Point3D(o.getX() + s * a.getX(), o.getY() + s * a.getY(), o.getZ() + s * a.getZ());
    }

    /** A random axial form between two caps, oblique ones among them, at a random scale. */
    private static Intersection randomCapped(Random rnd, double scale) {
        Point3D o = randomPoint(rnd, 3 * scale);
        Vector3D a = randomUnit(rnd);
        BasicForm axial = rnd.nextBoolean() ? new Cylinder(o, a, scale * (0.05 + rnd.nextDouble()))
                : new Cone(o, a, 0.1 + 1.2 * rnd.nextDouble());
        List<TexturedForm> members = new ArrayList<>();
        members.add(leaf(axial, 1, 2));
        double s0 = -scale * (0.2 + 2 * rnd.nextDouble());
        double s1 = scale * (0.2 + 2 * rnd.nextDouble());
        for (int k = 0; k < 2; k++) {
            double s = k == 0 ? s1 : s0;
            Vector3D n = scaled(a, k == 0 ? 1 : -1);
            if (rnd.nextInt(3) == 0) {
                Vector3D tilt = randomUnit(rnd);
                n = new Vector3D(n.getX() + 0.4 * tilt.getX(), n.getY() + 0.4 * tilt.getY(), n.getZ() + 0.4 * tilt.getZ());
            }
            members.add(leaf(new Plane(along(o, a, s), n), 3, 4));
        }
        if (rnd.nextBoolean()) {
            members.add(new Complement(leaf(new Cylinder(o, a, scale * 0.03), 5, 6)));
        }
        java.util.Collections.shuffle(members, rnd);
        return new Intersection(members);
    }

    private static Point3D aroundBox(Random rnd, Bounds b) {
        double[] lo = {b.getMinX(), b.getMinY(), b.getMinZ()};
        double[] hi = {b.getMaxX(), b.getMaxY(), b.getMaxZ()};
        double[] p = new double[3];
        for (int k = 0; k < 3; k++) {
            double c = 0.5 * (lo[k] + hi[k]);
            double h = 0.75 * (hi[k] - lo[k]);
            p[k] = c + h * (2 * rnd.nextDouble() - 1);
        }
        return new Point3D(p[0], p[1], p[2]);
    }

    /** Whether every cap of the intersection is across the axis of its cone or cylinder. */
    private static boolean squareCaps(Intersection x) {
        Vector3D a = null;
        List<Vector3D> normals = new ArrayList<>();
        for (TexturedForm m : x.getTexturedForms()) {
            if (m instanceof BasicTexturedForm && ((BasicTexturedForm) m).getForm() instanceof Cone) {
                a = ((Cone) ((BasicTexturedForm) m).getForm()).getDirection();
            } else if (m instanceof BasicTexturedForm && ((BasicTexturedForm) m).getForm() instanceof Plane) {
                normals.add(((Plane) ((BasicTexturedForm) m).getForm()).getNormal());
            }
        }
        for (Vector3D n : normals) {
            if (Math.abs(Math.abs(n.dot(a)) - 1) > 1e-12) {
                return false;
            }
        }
        return true;
    }

    @Test
    void theBoxHoldsEveryPointOfTheSolidAndEveryHitOnIt() {
        Random rnd = new Random(2212);
        IntersectionState state = new IntersectionState();
        Hit hit = new Hit();
        int inside = 0;
        int hits = 0;
        for (double scale : new double[] {1e-6, 1, 1e6}) {
            for (int k = 0; k < 200; k++) {
                Intersection x = randomCapped(rnd, scale);
                Bounds b = x.bounds();
                boolean squareCone = x.getTexturedForms().stream().noneMatch(m -> m instanceof BasicTexturedForm
                        && ((BasicTexturedForm) m).getForm() instanceof Cone) || squareCaps(x);
                if (squareCone) {
                    // a cylinder between any caps, a cone between caps across its axis
                    assertTrue(b.isFinite(), "a capped form has a finite box: " + x);
                }
                for (int i = 0; i < 3000; i++) {
                    // a third anywhere about the solid, the rest in its box grown by half
                    Point3D p = i % 3 == 0 || !b.isFinite() ? randomPoint(rnd, 8 * scale) : aroundBox(rnd, b);
                    if (x.contains(p.getX(), p.getY(), p.getZ(), null)) {
                        inside++;
                        assertTrue(b.contains(p.getX(), p.getY(), p.getZ()), p + " of " + x + " outside " + b);
                    }
                }
                for (int i = 0; i < 300; i++) {
                    Ray ray = new Ray(randomPoint(rnd, 10 * scale), randomPoint(rnd, 2 * scale));
                    if (((CompositeForm) x).objectNearestHit(ray, Double.POSITIVE_INFINITY, state, hit)) {
                        hits++;
                        Point3D p = ray.pointAt(hit.getT());
                        assertTrue(b.contains(p.getX(), p.getY(), p.getZ()), p + " on " + x + " outside " + b);
                    }
                }
            }
        }
        assertTrue(inside > 5_000, "points inside: " + inside);
        assertTrue(hits > 5_000, "hits: " + hits);
    }

    @Test
    void aStrawBetweenItsCapsHasTheBoxOfItsEndDisks() {
        Vector3D a = new Vector3D(0, 0.6, 0.8);
        Point3D base = new Point3D(1, 2, 3);
        Intersection straw = new Intersection(List.of(leaf(new Cylinder(base, a, 0.1), 1, 2),
                leaf(new Plane(base, scaled(a, -1)), 3, 4), leaf(new Plane(along(base, a, 5), a), 3, 4)));
        Bounds b = straw.bounds();
        // the ends are (1, 2, 3) and (1, 5, 7); the disks reach 0.1 across x, 0.08 across y, 0.06 across z
        double m = 1e-8;
        assertEquals(0.9, b.getMinX(), m);
        assertEquals(1.1, b.getMaxX(), m);
        assertEquals(2 - 0.08, b.getMinY(), m);
        assertEquals(5 + 0.08, b.getMaxY(), m);
        assertEquals(3 - 0.06, b.getMinZ(), m);
        assertEquals(7 + 0.06, b.getMaxZ(), m);
        // across x the cylinder's own box is exact; along the tilted axes the caps' is widened
        assertEquals(0.9, b.getMinX());
        assertTrue(b.getMinY() < 2 - 0.08 && b.getMaxY() > 5 + 0.08, "widened, never narrowed");
        assertTrue(b.getMinZ() < 3 - 0.06 && b.getMaxZ() > 7 + 0.06, "widened, never narrowed");
    }

    @Test
    void anUncappedOrHalfCappedFormKeepsTheBoxOfItsMembers() {
        Vector3D a = new Vector3D(0, 0.6, 0.8);
        Point3D o = new Point3D(0, 0, 0);
        Cylinder c = new Cylinder(o, a, 1);
        assertTrue(!new Intersection(List.of(leaf(c, 1, 2), leaf(new Plane(o, a), 1, 2))).bounds().isFinite());
        Plane along = new Plane(o, new Vector3D(1, 0, 0)); // parallel to the axis: no cap
        assertTrue(!new Intersection(List.of(leaf(c, 1, 2), leaf(along, 1, 2),
                leaf(new Plane(new Point3D(2, 0, 0), new Vector3D(-1, 0, 0)), 1, 2))).bounds().isFinite());
        // a cone whose cap is too oblique for its angle is not bounded by it
        Cone wide = new Cone(o, new Vector3D(0, 0, 1), 1.4);
        Vector3D steep = new Vector3D(1, 0, 0.2);
        assertTrue(!new Intersection(List.of(leaf(wide, 1, 2), leaf(new Plane(new Point3D(0, 0, 1), steep), 1, 2),
                leaf(new Plane(new Point3D(0, 0, -1), scaled(steep, -1)), 1, 2))).bounds().isFinite());
    }
}
