package org.raja.numerics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.form.Cylinder;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.golden.ImageMetrics;
import org.raja.light.PointLightSource;
import org.raja.renderer.AdvancedRayTracer;
import org.raja.scene.HorizontalCamera;
import org.raja.scene.Scene;
import org.raja.scene.World;
import org.raja.solid.Aggregate;
import org.raja.solid.BasicSolid;
import org.raja.solid.DirectedGraph;
import org.raja.solid.Solid;
import org.raja.texture.Texture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.texturedform.Complement;
import org.raja.texturedform.Intersection;
import org.raja.texturedform.TexturedForm;
import org.raja.texturedform.Union;
import org.raja.volume.IsotropicVolume;

/**
 * Coincident surfaces in constructive geometry. Scenes are lit by a white
 * ambient light only, so that a pixel is exactly the diffuse colour of what it sees: every
 * pixel can then be classified (background, or which texture) without tolerance, and compared
 * with an analytic classification of its primary ray.
 */
@Tag("slow")
class CoincidentCsgTest {
    static final RGB BACKGROUND = new RGB(0.1, 0.15, 0.3);
    static final RGB SIDE = new RGB(0.8, 0.1, 0.1);
    static final RGB CAP = new RGB(0.1, 0.7, 0.2);
    static final int W = 64;
    static final int H = 48;

    private static World flatWorld(Solid solid) {
        return new World(solid, List.of(), BACKGROUND, RGB.WHITE, IsotropicVolume.VACUUM);
    }

    private static BasicSolid solid(TexturedForm f) {
        return new BasicSolid(f, IsotropicVolume.VACUUM);
    }

    /** A camera at distance {@code dist} from {@code target}, at azimuth and elevation (degrees). */
    private static HorizontalCamera camera(Point3D target, double dist, double azimuth, double elevation,
            double screen) {
        double az = Math.toRadians(azimuth);
        double el = Math.toRadians(elevation);
        Vector3D back = new Vector3D(Math.cos(el) * Math.cos(az), Math.cos(el) * Math.sin(az), Math.sin(el));
        Point3D eye = target.add(dist, back);
        return new HorizontalCamera(eye, back.negate(), 1, screen, screen * H / W);
    }

    private static Ray pixelRay(HorizontalCamera cam, int i, int j) {
        return cam.ray((i + 0.5) / W, (j + 0.5) / H);
    }

    // ------------------------------------------------------------ capped cylinder

    /**
     * The crossings of a line with an infinite cylinder, in double precision (the classification
     * only needs them to 1e-9): {@code out[0..1]} the roots, returns the squared half-chord
     * across the axis (negative: a miss).
     */
    private static double cylinder(Ray ray, Point3D base, Vector3D axis, double r, double[] out) {
        Vector3D f = ray.getOrigin().subtract(base);
        Vector3D d = ray.getDirection();
        Vector3D fp = f.subtract(axis.scale(f.dot(axis)));
        Vector3D dp = d.subtract(axis.scale(d.dot(axis)));
        double a = dp.dot(dp);
        if (a == 0) {
            return -1;
        }
        double b = fp.dot(dp) / a;
        Vector3D q = fp.add(-b, dp);
        double h2 = r * r - q.dot(q);
        if (h2 >= 0) {
            double h = Math.sqrt(h2 / a);
            out[0] = -b - h;
            out[1] = -b + h;
        }
        return h2;
    }

    /** What a primary ray sees of a capped cylinder: 0 background, 1 side, 2 cap, -1 ambiguous. */
    private static int classifyCapped(Ray ray, Point3D base, Vector3D axis, double r, double height) {
        double tol = 1e-9;
        double[] side = new double[2];
        double h2 = cylinder(ray, base, axis, r, side);
        if (Math.abs(h2) < tol * r * r) {
            return -1; // tangent to the side
        }
        double best = Double.POSITIVE_INFINITY;
        int what = 0;
        boolean ambiguous = false;
        for (int k = 0; k < (h2 > 0 ? 2 : 0); k++) {
            double t = side[k];
            if (t <= 0) {
                continue;
            }
            double z = ray.pointAt(t).subtract(base).dot(axis);
            if (Math.abs(z) < tol * height || Math.abs(z - height) < tol * height) {
                ambiguous |= t < best;
            }
            if (z >= 0 && z <= height && t < best) {
                best = t;
                what = 1;
            }
        }
        for (double zc : new double[] {0, height}) {
            double den = axis.dot(ray.getDirection());
            double t = axis.dot(base.add(zc, axis).subtract(ray.getOrigin())) / den;
            if (!(t > 0) || Double.isInfinite(t)) {
                continue;
            }
            Vector3D w = ray.pointAt(t).subtract(base);
            double rho = w.subtract(axis.scale(w.dot(axis))).norm();
            if (Math.abs(rho - r) < tol * r || Math.abs(den) < tol) {
                ambiguous |= t < best + tol * t;
            }
            if (rho <= r && t < best) {
                best = t;
                what = 2;
            }
        }
        return ambiguous ? -1 : what;
    }

    private static int classifyColour(RGB c) {
        if (c.equals(BACKGROUND)) {
            return 0;
        }
        if (c.equals(SIDE)) {
            return 1;
        }
        if (c.equals(CAP)) {
            return 2;
        }
        return 3;
    }

    /**
     * A cylinder capped by two planes, the bottom one through the cylinder's own origin point
     * (the same object), the top one through a point of the axis: the rims are where side and
     * cap meet. Seen from 12 azimuths and 7 elevations (0: the caps edge-on), axis-aligned and
     * oblique: every pixel is the side, a cap or the background, as the analytic answer says.
     */
    @Test
    void cappedCylinderHasNoHolesOrSpecklesFromAnyAngle() {
        Vector3D[] axes = {new Vector3D(0, 0, 1), new Vector3D(1, 0.3, 0.2).normalize()};
        Point3D[] bases = {new Point3D(0, 0, -1), new Point3D(3.7, -2.1, 0.4)};
        int views = 0;
        int pixels = 0;
        int ambiguous = 0;
        int[] seen = new int[3];
        List<String> bad = new ArrayList<>();
        for (int c = 0; c < axes.length; c++) {
            Vector3D axis = axes[c];
            Point3D base = bases[c];
            double r = 1;
            double height = 2;
            Cylinder cyl = new Cylinder(base, axis, r);
            Texture side = Numerics.matt(SIDE);
            Texture cap = Numerics.matt(CAP);
            Intersection capped = new Intersection(List.of(
                    new BasicTexturedForm(cyl, side),
                    new BasicTexturedForm(new Plane(cyl.getOrigin(), axis.negate()), cap),
                    new BasicTexturedForm(new Plane(base.add(height, cyl.getDirection()), axis), cap)));
            AdvancedRayTracer tracer = new AdvancedRayTracer(flatWorld(solid(capped)), 1, 1);
            Point3D centre = base.add(height / 2, cyl.getDirection());
            for (double az = 0; az < 360; az += 30) {
                for (double el : new double[] {-75, -30, -5, 0, 5, 30, 75}) {
                    // elevation 0 for the aligned cylinder with the eye at cap height: caps edge-on
                    Point3D target = c == 0 && el == 0 ? base.add(height, axis) : centre;
                    HorizontalCamera cam = camera(target, 8, az + 7.5 * c, el, 0.45);
                    views++;
                    for (int i = 0; i < W; i++) {
                        for (int j = 0; j < H; j++) {
                            Ray ray = pixelRay(cam, i, j);
                            int got = classifyColour(tracer.trace(ray));
                            int want = classifyCapped(ray, base, cyl.getDirection(), r, height);
                            pixels++;
                            if (want >= 0) {
                                seen[want]++;
                            }
                            if (want < 0) {
                                ambiguous++;
                                if (got == 3) {
                                    bad.add("view " + views + " pixel " + i + "," + j + ": colour of no texture");
                                }
                            } else if (got != want) {
                                bad.add(String.format(Locale.ROOT, "cylinder %d az %.1f el %.0f pixel %d,%d: got %d want %d",
                                        c, az, el, i, j, got, want));
                            }
                        }
                    }
                }
            }
        }
        System.out.printf(Locale.ROOT, "Capped cylinder: %d views, %d pixels (%d background, %d side, %d cap),"
                + " %d ambiguous, %d wrong%n", views, pixels, seen[0], seen[1], seen[2], ambiguous, bad.size());
        assertTrue(seen[1] > pixels / 20 && seen[2] > pixels / 20, "the views must show both side and caps");
        assertTrue(bad.isEmpty(), bad.size() + " wrong pixels, first: " + bad.subList(0, Math.min(10, bad.size())));
    }

    // ------------------------------------------------------------ equal spheres

    /** Counts, inside the disc of a sphere (away from its rim), the pixels by class. */
    private static int[] discCensus(Solid solid, Point3D c, double r, RGB a, RGB b) {
        AdvancedRayTracer tracer = new AdvancedRayTracer(flatWorld(solid), 1, 1);
        int[] census = new int[4]; // background, a, b, other
        for (double az = 10; az < 360; az += 45) {
            for (double el : new double[] {-40, 0, 35}) {
                HorizontalCamera cam = camera(c, 6 * r, az, el, 0.4);
                for (int i = 0; i < W; i++) {
                    for (int j = 0; j < H; j++) {
                        Ray ray = pixelRay(cam, i, j);
                        Vector3D f = ray.getOrigin().subtract(c);
                        Vector3D q = f.add(-f.dot(ray.getDirection()), ray.getDirection());
                        if (r * r - q.dot(q) < 1e-3 * r * r) {
                            continue; // outside the disc or on its rim
                        }
                        RGB got = tracer.trace(ray);
                        census[got.equals(BACKGROUND) ? 0 : got.equals(a) ? 1 : got.equals(b) ? 2 : 3]++;
                    }
                }
            }
        }
        return census;
    }

    private static String census(String what, int[] n) {
        int all = n[0] + n[1] + n[2] + n[3];
        return String.format(Locale.ROOT, "%s: of %d disc pixels, background %.2f%%, first %.2f%%, second %.2f%%,"
                + " other %.2f%%", what, all, 100.0 * n[0] / all, 100.0 * n[1] / all, 100.0 * n[2] / all,
                100.0 * n[3] / all);
    }

    /** @return whether one class holds at least 99.9% of the pixels */
    private static boolean consistent(int[] n) {
        int all = n[0] + n[1] + n[2] + n[3];
        int max = Math.max(Math.max(n[0], n[1]), Math.max(n[2], n[3]));
        return max >= 0.999 * all;
    }

    private static final Point3D C = new Point3D(0.3, -1.7, 2.9);
    private static final double R = 1.3;

    private static int[] sphereCase(String op, boolean sameObject) {
        Sphere a = new Sphere(C, R);
        Sphere b = sameObject ? a : new Sphere(C, R);
        TexturedForm ta = new BasicTexturedForm(a, Numerics.matt(SIDE));
        TexturedForm tb = new BasicTexturedForm(b, Numerics.matt(CAP));
        TexturedForm f = switch (op) {
            case "minus" -> new Intersection(List.of(ta, new Complement(tb)));
            case "union" -> new Union(List.of(ta, tb));
            case "intersection" -> new Intersection(List.of(ta, tb));
            default -> throw new IllegalArgumentException(op);
        };
        int[] n = discCensus(solid(f), C, R, SIDE, CAP);
        System.out.println(census("Sphere " + op + " " + (sameObject ? "the same sphere object" : "an equal sphere"), n));
        return n;
    }

    /**
     * A minus the same object: the exact containment of a form's own hit points makes A's
     * boundary lie in the closed complement of A, so the non-regularised intersection is the
     * sphere's surface and every disc pixel shows it (A's texture).
     */
    @Test
    void sphereMinusItselfShowsItsSurfaceConsistently() {
        int[] n = sphereCase("minus", true);
        assertTrue(consistent(n), census("minus itself", n));
        assertTrue(n[1] >= 0.999 * (n[0] + n[1] + n[2] + n[3]), "the surface of A: " + census("minus itself", n));
    }

    /**
     * A minus an equal but distinct sphere: which of the two coincident boundaries counts is
     * decided by arithmetic containment of rounded hit points: the goal is a consistent
     * image (all background, or all one texture).
     */
    @Test
    void sphereMinusAnEqualSphereIsConsistent() {
        int[] n = sphereCase("minus", false);
        assertTrue(consistent(n), census("minus an equal sphere", n));
    }

    /**
     * A minus an equal sphere never shows a hole: at each point one of the two coincident
     * boundaries counts (which one is decided by rounding: see the disabled test above).
     */
    @Test
    void sphereMinusAnEqualSphereShowsTheSurfaceEverywhere() {
        int[] n = sphereCase("minus", false);
        assertEquals(0, n[0] + n[3], census("minus an equal sphere", n));
    }

    @Test
    void unionWithItselfIsTheSphere() {
        int[] n = sphereCase("union", true);
        assertEquals(0, n[0] + n[3], census("union with itself", n));
    }

    @Test
    void intersectionWithItselfIsTheSphere() {
        int[] n = sphereCase("intersection", true);
        assertEquals(0, n[0] + n[3], census("intersection with itself", n));
    }

    @Test
    void unionWithAnEqualSphereHasNoHoles() {
        int[] n = sphereCase("union", false);
        assertEquals(0, n[0] + n[3], census("union with an equal sphere", n));
    }

    @Test
    void intersectionWithAnEqualSphereHasNoHoles() {
        int[] n = sphereCase("intersection", false);
        assertEquals(0, n[0] + n[3], census("intersection with an equal sphere", n));
    }

    // ------------------------------------------------------------ touching spheres

    /**
     * Two spheres touching at one point, as a Union and as two separate solids of an
     * aggregate, lit by a point light (shadows included): the images must be the same, in a
     * wide view and in a view zoomed a million times on the point of contact.
     */
    @Test
    void touchingSpheresUnionHasNoSeam() {
        Point3D c1 = new Point3D(-1, 0.25, 0.5);
        Point3D c2 = new Point3D(1, 0.25, 0.5);
        Point3D contact = new Point3D(0, 0.25, 0.5);
        Texture red = Numerics.plain(SIDE, 0.5, 0, 20);
        Texture green = Numerics.plain(CAP, 0.5, 0, 20);
        Sphere s1 = new Sphere(c1, 1);
        Sphere s2 = new Sphere(c2, 1);
        Solid union = solid(new Union(List.of(new BasicTexturedForm(s1, red), new BasicTexturedForm(s2, green))));
        Solid apart = new Aggregate(List.of(solid(new BasicTexturedForm(s1, red)), solid(new BasicTexturedForm(s2, green))),
                DirectedGraph.empty());
        PointLightSource light = new PointLightSource(new Point3D(0.5, -4, 5), RGB.grey(0.9));
        for (double zoom : new double[] {1, 1e-6}) {
            for (double el : new double[] {0, 20, 80}) {
                HorizontalCamera cam = camera(contact, 8, -90, el, 0.6 * zoom);
                Scene a = new Scene(new World(union, List.of(light), BACKGROUND, RGB.grey(0.1), IsotropicVolume.VACUUM), cam);
                Scene b = new Scene(new World(apart, List.of(light), BACKGROUND, RGB.grey(0.1), IsotropicVolume.VACUUM), cam);
                BufferedImage ia = Numerics.render(a, 160, 120);
                BufferedImage ib = Numerics.render(b, 160, 120);
                int differ = 0;
                for (int y = 0; y < 120; y++) {
                    for (int x = 0; x < 160; x++) {
                        if (ia.getRGB(x, y) != ib.getRGB(x, y)) {
                            differ++;
                        }
                    }
                }
                System.out.printf(Locale.ROOT, "Touching spheres, zoom %g, elevation %.0f: %d pixels differ, %s%n", zoom,
                        el, differ, Numerics.db(ImageMetrics.filteredPsnr(ib, ia)));
                assertTrue(differ <= 1, differ + " pixels differ (zoom " + zoom + ", elevation " + el + ")");
            }
        }
    }
}
