package org.raja.renderer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.raja.NestedScene;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.light.DirectionalLightSource;
import org.raja.light.LightSource;
import org.raja.light.PointLightSource;
import org.raja.scene.HorizontalCamera;
import org.raja.scene.Scene;
import org.raja.scene.World;
import org.raja.solid.Aggregate;
import org.raja.solid.BasicSolid;
import org.raja.solid.DirectedGraph;
import org.raja.solid.Solid;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.volume.IsotropicVolume;

class AdvancedRayTracerTest {
    private static final Vector3D X = new Vector3D(1, 0, 0);

    /**
     * The original's Fresnel reflectance written with inverse trigonometry, independently of
     * the tracer: θi = acos(cosI), θt = asin(n1/n2 sin θi); 1 beyond the critical angle.
     */
    private static double fresnel(double cosI, double n1, double n2) {
        double ti = Math.acos(cosI);
        double st = n1 / n2 * Math.sin(ti);
        if (st > 1) {
            return 1;
        }
        double tt = Math.asin(st);
        double sm = Math.sin(ti - tt);
        double sp = Math.sin(ti + tt);
        double cm = Math.cos(ti - tt);
        double cp = Math.cos(ti + tt);
        return 0.5 * (sm * sm) / (sp * sp) * (1 + (cp * cp) / (cm * cm));
    }

    private static LocalTexture texture(double kd, double krl, double krg, double ktg, int ns) {
        return new LocalTexture(RGB.grey(kd), RGB.grey(krl), RGB.grey(krg), RGB.BLACK, RGB.grey(ktg), ns, 0);
    }

    private static BasicSolid solid(org.raja.form.BasicForm f, LocalTexture t, double n) {
        return new BasicSolid(new BasicTexturedForm(f, new PlainTexture(t)), new IsotropicVolume(n));
    }

    /** A clear ball: no diffuse, no highlight, no mirror, full transmission. */
    private static BasicSolid clearBall(double n) {
        return solid(new Sphere(Point3D.ORIGIN, 1), texture(0, 0, 0, 1, 0), n);
    }

    private static World world(Solid s, List<? extends LightSource> lights, RGB background, RGB ambient) {
        return new World(s, lights, background, ambient, IsotropicVolume.VACUUM);
    }

    // ---------------------------------------------------------------- Fresnel

    @Test
    void reflectanceMatchesTheTrigonometricFormula() {
        double[][] pairs = {{1, 1.5}, {1.5, 1}, {1, 1.33}, {1.33, 1.5}, {1.5, 1.33}, {2.4, 1}, {1, 2.4}};
        int checked = 0;
        for (double[] p : pairs) {
            for (int k = 1; k < 200; k++) {
                double cosI = k / 200.0;
                double expected = fresnel(cosI, p[0], p[1]);
                if (expected == 1) {
                    continue; // beyond the critical angle: below
                }
                assertEquals(expected, AdvancedRayTracer.reflectance(cosI, p[0], p[1]), 1e-12,
                        "cosI " + cosI + " from " + p[0] + " to " + p[1]);
                // the sign of the cosine does not matter (from inside or outside)
                assertEquals(expected, AdvancedRayTracer.reflectance(-cosI, p[0], p[1]), 1e-12);
                checked++;
            }
        }
        assertTrue(checked > 700, "" + checked);
        // a classical value: glass at 45 degrees, about 5 %
        assertEquals(0.0502, AdvancedRayTracer.reflectance(Math.cos(Math.PI / 4), 1, 1.5), 1e-4);
    }

    @Test
    void reflectanceAtNormalIncidenceIsTheLimit() {
        double[][] pairs = {{1, 1.5}, {1.5, 1}, {1, 1.33}, {2.4, 1}, {1.0, 1.0001}};
        for (double[] p : pairs) {
            double q = (p[0] - p[1]) / (p[0] + p[1]);
            assertEquals(q * q, AdvancedRayTracer.reflectance(1, p[0], p[1]), 1e-17);
            assertEquals(q * q, AdvancedRayTracer.reflectance(-1, p[0], p[1]), 1e-17);
            assertEquals(q * q, AdvancedRayTracer.reflectance(Math.nextUp(1.0), p[0], p[1]), 1e-17, "clamped");
            // continuous: next to normal incidence the formula gives the same
            assertEquals(q * q, AdvancedRayTracer.reflectance(1 - 1e-12, p[0], p[1]), 1e-9);
            assertEquals(q * q, AdvancedRayTracer.reflectance(Math.nextDown(1.0), p[0], p[1]), 1e-9);
        }
    }

    @Test
    void totalInternalReflectionAtAndBeyondTheCriticalAngle() {
        double[][] pairs = {{1.5, 1}, {1.33, 1}, {2.4, 1.5}};
        for (double[] p : pairs) {
            double critical = Math.asin(p[1] / p[0]);
            double cosC = Math.cos(critical);
            assertEquals(1, AdvancedRayTracer.reflectance(cosC, p[0], p[1]), 1e-6, "at the critical angle");
            for (int k = 1; k <= 100; k++) {
                double cosI = cosC * k / 101.0; // beyond: more grazing
                assertEquals(1, AdvancedRayTracer.reflectance(cosI, p[0], p[1]), 0);
            }
            assertEquals(1, AdvancedRayTracer.reflectance(0, p[0], p[1]), 0);
            // just before the critical angle it is already close to 1, and below it
            double before = AdvancedRayTracer.reflectance(Math.cos(critical * 0.999), p[0], p[1]);
            assertTrue(before < 1 && before > 0.5, "" + before);
        }
        // grazing incidence onto a denser medium reflects everything too
        assertEquals(1, AdvancedRayTracer.reflectance(0, 1, 1.5), 1e-15);
    }

    @Test
    void reflectanceVanishesBetweenEqualIndices() {
        for (double n : new double[] {1, 1.33, 1.5, 2.4}) {
            for (int k = 0; k <= 100; k++) {
                assertEquals(0, AdvancedRayTracer.reflectance(k / 100.0, n, n), 1e-15, "n " + n + " cos " + k / 100.0);
            }
        }
    }

    // ---------------------------------------------------------------- energy

    /**
     * The colour of a ray through a clear ball against a white background when each surface
     * reflects r and transmits 1 - r (the same r at every internal hit: a sphere keeps the
     * angle). With maximum depth D, the entry hit is at depth D; its mirror ray escapes (r);
     * internal hit k (k = 0, 1, ...) is at depth D - 1 - k and, while that depth is at least
     * 2, lets (1 - r)² r^k out.
     */
    private static double throughBall(double r, int depth) {
        double sum = depth >= 2 ? r : 0;
        for (int k = 0; k <= depth - 3; k++) {
            sum += (1 - r) * (1 - r) * Math.pow(r, k);
        }
        return sum;
    }

    @Test
    void reflectedPlusTransmittedEnergyIsConservedAtNormalIncidence() {
        for (double n : new double[] {1.33, 1.5, 2.4}) {
            World w = world(clearBall(n), List.of(), RGB.WHITE, RGB.BLACK);
            HorizontalCamera camera = new HorizontalCamera(new Point3D(-5, 0, 0), X, 1, 1, 1);
            Ray centre = camera.ray(0.5, 0.5); // exactly along the x axis, through the centre
            double q = (1 - n) / (1 + n);
            double r = q * q;
            for (int depth : new int[] {1, 2, 3, 5, 10, 40}) {
                AdvancedRayTracer tracer = new AdvancedRayTracer(w, depth, 0);
                TraceContext ctx = new TraceContext();
                double[] acc = new double[3];
                tracer.trace(centre, ctx, acc);
                double expected = throughBall(r, depth);
                for (double c : acc) {
                    assertTrue(Double.isFinite(c), "no NaN at normal incidence");
                    assertEquals(expected, c, 1e-14, "n " + n + " depth " + depth);
                }
                // every hit of depth >= 2 sends one refracted and one mirror ray
                RenderStatistics st = ctx.getStatistics();
                assertEquals(1, st.getPrimary());
                assertEquals(0, st.getShadow());
                assertEquals(Math.max(0, depth - 1), st.getRefracted());
                assertEquals(Math.max(0, depth - 1), st.getReflected());
            }
            // deep enough, everything comes out: R + T = 1
            assertEquals(1, new AdvancedRayTracer(w, 60, 0).trace(centre).getRed(), 1e-14);
        }
    }

    @Test
    void reflectedPlusTransmittedEnergyIsConservedAtAnAngle() {
        for (double n : new double[] {1.33, 1.5, 2.4}) {
            World w = world(clearBall(n), List.of(), RGB.WHITE, RGB.BLACK);
            for (double h : new double[] {0.1, 0.5, 0.8, 0.95}) {
                double r = fresnel(Math.sqrt(1 - h * h), 1, n);
                Ray ray = new Ray(new Point3D(-4, h, 0), X);
                for (int depth : new int[] {2, 3, 6, 30}) {
                    RGB c = new AdvancedRayTracer(w, depth, 0).trace(ray);
                    assertEquals(throughBall(r, depth), c.getRed(), 1e-12, "n " + n + " h " + h + " depth " + depth);
                    assertEquals(c.getRed(), c.getBlue(), 0);
                }
            }
        }
    }

    @Test
    void totalInternalReflectionKeepsTheLightInside() {
        // From inside a ball of index 1.5, a ray at distance h from the centre meets the wall
        // at sin θi = h, and at the same angle after every reflection.
        World w = world(clearBall(1.5), List.of(), RGB.WHITE, RGB.BLACK);
        int depth = 12;
        // h = 0.9 > 1/1.5: total internal reflection for ever, nothing reaches the background
        TraceContext ctx = new TraceContext();
        double[] acc = new double[3];
        new AdvancedRayTracer(w, depth, 0).trace(new Ray(new Point3D(0, 0.9, 0), X), ctx, acc);
        assertEquals(0, acc[0], 0);
        assertEquals(0, ctx.getStatistics().getRefracted());
        assertEquals(depth - 1, ctx.getStatistics().getReflected());
        // h = 0.5 < 1/1.5: hit k (at depth D - k) lets (1 - r) r^k out while its depth is >= 2
        double r = fresnel(Math.sqrt(1 - 0.25), 1.5, 1);
        RGB c = new AdvancedRayTracer(w, depth, 0).trace(new Ray(new Point3D(0, 0.5, 0), X));
        assertEquals(1 - Math.pow(r, depth - 1), c.getGreen(), 1e-13);
    }

    // ---------------------------------------------------------------- local light

    @Test
    void diffuseLightAmbientAndBinaryShadows() {
        RGB kd = new RGB(0.5, 0.6, 0.7);
        BasicSolid floor = solid(new Plane(Point3D.ORIGIN, new Vector3D(0, 0, 1)),
                new LocalTexture(kd, RGB.BLACK, RGB.BLACK, RGB.BLACK, RGB.BLACK, 1, 0), 1);
        RGB light = new RGB(1, 0.5, 0.25);
        RGB ambient = RGB.grey(0.1);
        Ray ray = new Ray(new Point3D(-1, 0, 1), new Vector3D(1, 0, -1)); // hits the origin
        // a light straight above: cos = 1
        World lit = world(floor, List.of(new PointLightSource(new Point3D(0, 0, 10), light)), RGB.BLACK, ambient);
        RGB c = new AdvancedRayTracer(lit, 5, 0).trace(ray);
        assertEquals(0.1 * 0.5 + 1 * 0.5, c.getRed(), 1e-15);
        assertEquals(0.1 * 0.6 + 0.5 * 0.6, c.getGreen(), 1e-15);
        assertEquals(0.1 * 0.7 + 0.25 * 0.7, c.getBlue(), 1e-15);
        // a light at 60 degrees from the normal: cos = 0.5
        World slanted = world(floor, List.of(new DirectionalLightSource(
                new Vector3D(-Math.sin(Math.PI / 3), 0, -Math.cos(Math.PI / 3)), light)), RGB.BLACK, RGB.BLACK);
        assertEquals(0.5 * 0.5, new AdvancedRayTracer(slanted, 5, 0).trace(ray).getRed(), 1e-15);
        // an opaque ball between the point and the light: ambient only
        BasicSolid blocker = solid(new Sphere(new Point3D(0, 0, 5), 1), texture(1, 0, 0, 0, 1), 1);
        Aggregate both = new Aggregate(List.of(floor, blocker), DirectedGraph.empty());
        World shadowed = world(both, List.of(new PointLightSource(new Point3D(0, 0, 10), light)), RGB.BLACK, ambient);
        TraceContext ctx = new TraceContext();
        double[] acc = new double[3];
        new AdvancedRayTracer(shadowed, 5, 0).trace(ray, ctx, acc);
        assertEquals(0.1 * 0.5, acc[0], 1e-15);
        assertEquals(1, ctx.getStatistics().getShadow());
        // shadows are binary: a fully transparent ball casts the same full shadow
        BasicSolid glass = solid(new Sphere(new Point3D(0, 0, 5), 1), texture(0, 0, 0, 1, 0), 1);
        World clear = world(new Aggregate(List.of(floor, glass), DirectedGraph.empty()),
                List.of(new PointLightSource(new Point3D(0, 0, 10), light)), RGB.BLACK, ambient);
        assertEquals(0.1 * 0.5, new AdvancedRayTracer(clear, 5, 0).trace(ray).getRed(), 1e-15);
        // a light below the floor: cos < 0, no light and no shadow ray
        World below = world(floor, List.of(new PointLightSource(new Point3D(0, 0, -10), light)), RGB.BLACK, ambient);
        TraceContext ctx2 = new TraceContext();
        double[] acc2 = new double[3];
        new AdvancedRayTracer(below, 5, 0).trace(ray, ctx2, acc2);
        assertEquals(0.1 * 0.5, acc2[0], 1e-15);
        assertEquals(0, ctx2.getStatistics().getShadow());
    }

    @Test
    void highlightFollowsTheMirrorDirectionAndNsZeroLightsEverywhere() {
        // The floor z = 0 seen from (-1, 0, 1): at the origin the mirror direction is m = (1, 0, 1)/√2.
        Ray ray = new Ray(new Point3D(-1, 0, 1), new Vector3D(1, 0, -1));
        Vector3D m = new Vector3D(1, 0, 1).normalize();
        RGB light = RGB.grey(0.8);
        // L points up and back: n·L > 0 but L·m < 0
        Point3D behind = new Point3D(-1, 0, 0.1);
        Vector3D lb = new Vector3D(-1, 0, 0.1).normalize();
        assertTrue(lb.dot(m) < 0);
        // L along the mirror direction side: L·m > 0
        Point3D ahead = new Point3D(1, 0, 2);
        Vector3D la = new Vector3D(1, 0, 2).normalize();
        for (int ns : new int[] {0, 1, 2, 7}) {
            BasicSolid floor = solid(new Plane(Point3D.ORIGIN, new Vector3D(0, 0, 1)), texture(0, 0.5, 0, 0, ns), 1);
            double back = new AdvancedRayTracer(world(floor, List.of(new PointLightSource(behind, light)),
                    RGB.BLACK, RGB.BLACK), 5, 0).trace(ray).getRed();
            // 0^0 = 1: with ns = 0 the highlight is light × krl even where L·m <= 0
            assertEquals(ns == 0 ? 0.8 * 0.5 : 0, back, 1e-15, "ns " + ns);
            double front = new AdvancedRayTracer(world(floor, List.of(new PointLightSource(ahead, light)),
                    RGB.BLACK, RGB.BLACK), 5, 0).trace(ray).getRed();
            assertEquals(0.8 * 0.5 * Math.pow(la.dot(m), ns), front, 1e-15, "ns " + ns);
        }
    }

    @Test
    void raysFromInsideSeeTheInnerTexture() {
        BasicSolid ball = new BasicSolid(new BasicTexturedForm(new Sphere(Point3D.ORIGIN, 1),
                new PlainTexture(LocalTexture.diffuse(RGB.grey(0.8))), new PlainTexture(LocalTexture.diffuse(RGB.grey(0.2)))));
        World w = world(ball, List.of(), RGB.BLACK, RGB.WHITE);
        AdvancedRayTracer t = new AdvancedRayTracer(w, 5, 0);
        assertEquals(0.8, t.trace(new Ray(Point3D.ORIGIN, X)).getRed(), 0);
        assertEquals(0.2, t.trace(new Ray(new Point3D(-3, 0, 0), X)).getRed(), 0);
    }

    @Test
    void mirrorRaysNeedDepth() {
        BasicSolid mirror = solid(new Plane(Point3D.ORIGIN, new Vector3D(0, 0, 1)), texture(0, 0, 0.5, 0, 1), 1);
        World w = world(mirror, List.of(), RGB.grey(0.3), RGB.BLACK);
        Ray ray = new Ray(new Point3D(-1, 0, 1), new Vector3D(1, 0, -1));
        assertEquals(0, new AdvancedRayTracer(w, 1, 0).trace(ray).getRed(), 0, "depth 1: primary rays only");
        assertEquals(0.15, new AdvancedRayTracer(w, 2, 0).trace(ray).getRed(), 1e-16);
        assertEquals(0.3, new AdvancedRayTracer(w, 1, 0).trace(new Ray(ray.getOrigin(), new Vector3D(0, 0, 1))).getRed(),
                0, "background needs no depth");
    }

    // ---------------------------------------------------------------- cut level

    @Test
    void cutLevelIsAccuracyOverThreeTimes255TimesTheMaximumLight() {
        List<LightSource> lights = List.of(new PointLightSource(new Point3D(-4, 4, 6), RGB.grey(0.8)),
                new DirectionalLightSource(new Vector3D(0.3, -0.5, -1), new RGB(0.3, 0.3, 0.35)));
        World w = world(clearBall(1.5), lights, new RGB(0.1, 0.15, 0.3), RGB.grey(0.15));
        // maxLight = max(ambient, background) + Σ lights = (0.15, 0.15, 0.3) + (1.1, 1.1, 1.15)
        RGB cut = new AdvancedRayTracer(w, 5, 1).getCutLevel();
        assertEquals(1 / (765 * 1.25), cut.getRed(), 1e-18);
        assertEquals(1 / (765 * 1.25), cut.getGreen(), 1e-18);
        assertEquals(1 / (765 * 1.45), cut.getBlue(), 1e-18);
        assertEquals(0.5 / (765 * 1.45), new AdvancedRayTracer(w, 5, 0.5).getCutLevel().getBlue(), 1e-18);
        assertTrue(new AdvancedRayTracer(w, 5, 0).getCutLevel().isBlack());
        // a channel without light: infinite cut, or 0 in exact mode
        World red = world(clearBall(1.5), List.of(new PointLightSource(Point3D.ORIGIN, new RGB(1, 0, 0))),
                RGB.BLACK, RGB.BLACK);
        assertEquals(Double.POSITIVE_INFINITY, new AdvancedRayTracer(red, 5, 1).getCutLevel().getGreen());
        assertEquals(1 / 765.0, new AdvancedRayTracer(red, 5, 1).getCutLevel().getRed(), 1e-18);
        assertEquals(0, new AdvancedRayTracer(red, 5, 0).getCutLevel().getGreen(), 0);
        // no light at all: nothing is traced, black
        World dark = world(clearBall(1.5), List.of(), RGB.BLACK, RGB.BLACK);
        TraceContext ctx = new TraceContext();
        double[] acc = new double[3];
        new AdvancedRayTracer(dark, 5, 1).trace(new Ray(new Point3D(-3, 0, 0), X), ctx, acc);
        assertEquals(0, ctx.getStatistics().getPrimary());
        assertEquals(0, acc[0], 0);
    }

    @Test
    void cutLevelPrunesTheWeakRaysOfAClearBall() {
        // Through the clear ball at normal incidence with a white background: cut = 1/765.
        // Entry: mirror ray r, refracted 1 - r. Internal hit k has weight w_k = (1 - r) r^k;
        // it exists when w_k > cut, lets (1 - r) w_k out when that is > cut, and sends on w_{k+1}.
        double n = 1.5;
        double r = 0.04;
        double cut = 1 / 765.0;
        int depth = 30;
        World w = world(clearBall(n), List.of(), RGB.WHITE, RGB.BLACK);
        Ray ray = new Ray(new Point3D(-4, 0, 0), X);
        long refracted = 1;
        long reflected = r > cut ? 1 : 0;
        double colour = r;
        for (int k = 0; (1 - r) * Math.pow(r, k) > cut; k++) {
            double wk = (1 - r) * Math.pow(r, k);
            if ((1 - r) * wk > cut) {
                refracted++;
                colour += (1 - r) * wk;
            }
            if ((1 - r) * Math.pow(r, k + 1) > cut) {
                reflected++;
            }
        }
        TraceContext ctx = new TraceContext();
        double[] acc = new double[3];
        new AdvancedRayTracer(w, depth, 1).trace(ray, ctx, acc);
        assertEquals(refracted, ctx.getStatistics().getRefracted());
        assertEquals(reflected, ctx.getStatistics().getReflected());
        assertEquals(colour, acc[0], 1e-15);
        double exact = new AdvancedRayTracer(w, depth, 0).trace(ray).getRed();
        assertTrue(Math.abs(exact - acc[0]) <= 1 / 255.0, exact + " " + acc[0]);
        assertTrue(refracted < depth - 1);
    }

    @Test
    void accuracyOneTracesFewerRaysThanExactWithinOneLevel() {
        Scene scene = new NestedScene().scene();
        RenderOptions.Builder b = RenderOptions.builder().size(64, 48).depth(8).threads(2);
        RenderStatistics approx = new RenderStatistics();
        RenderStatistics exact = new RenderStatistics();
        BufferedImage a = new Renderer(b.accuracy(1).build()).render(scene, approx);
        BufferedImage e = new Renderer(b.exact().build()).render(scene, exact);
        assertEquals(64 * 48, approx.getPrimary());
        assertEquals(64 * 48, exact.getPrimary());
        assertTrue(approx.getTotal() < exact.getTotal(), approx + " vs " + exact);
        assertTrue(approx.getRefracted() + approx.getReflected() < 0.8 * (exact.getRefracted() + exact.getReflected()),
                approx + " vs " + exact);
        int worst = 0;
        for (int y = 0; y < 48; y++) {
            for (int x = 0; x < 64; x++) {
                int p = a.getRGB(x, y);
                int q = e.getRGB(x, y);
                for (int s = 0; s <= 16; s += 8) {
                    worst = Math.max(worst, Math.abs((p >> s & 255) - (q >> s & 255)));
                }
            }
        }
        assertTrue(worst <= 1, "pixels differ by " + worst + "/255");
    }

    @Test
    void nestedSceneColoursAreAlwaysFinite() {
        Scene scene = new NestedScene().scene();
        AdvancedRayTracer t = new AdvancedRayTracer(scene.getWorld(), 8, 0);
        int lit = 0;
        for (int i = 0; i <= 40; i++) {
            for (int j = 0; j <= 30; j++) {
                RGB c = t.trace(scene.getCamera().ray(i / 40.0, j / 30.0));
                assertTrue(c.isValid(), "at " + i + ", " + j + ": " + c);
                if (!c.isBlack()) {
                    lit++;
                }
            }
        }
        assertEquals(41 * 31, lit);
    }

    @Test
    void renderedCentrePixelThroughAClearBallIsTheAnalyticOne() {
        // 5x5 pixels: the centre pixel's ray is exactly the axis, at normal incidence.
        double n = 1.5;
        double q = (1 - n) / (1 + n);
        World w = world(clearBall(n), List.of(), RGB.grey(0.5), RGB.BLACK);
        Scene scene = new Scene(w, new HorizontalCamera(new Point3D(-5, 0, 0), X, 1, 1, 1));
        BufferedImage img = new Renderer(RenderOptions.builder().size(5, 5).depth(6).exact().threads(1).build())
                .render(scene);
        int expected = (int) Math.floor(0.5 * throughBall(q * q, 6) * 255 + 0.5);
        assertEquals(expected, img.getRGB(2, 2) & 255);
        assertTrue(expected > 100);
    }

    @Test
    void constructorRejectsInvalidSettings() {
        World w = world(clearBall(1.5), List.of(), RGB.WHITE, RGB.BLACK);
        assertThrows(IllegalArgumentException.class, () -> new AdvancedRayTracer(w, 0, 1));
        assertThrows(IllegalArgumentException.class, () -> new AdvancedRayTracer(w, 5, -1));
        assertThrows(IllegalArgumentException.class, () -> new AdvancedRayTracer(w, 5, Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> new AdvancedRayTracer(w, 5, Double.POSITIVE_INFINITY));
        AdvancedRayTracer t = new AdvancedRayTracer(w, 7, 0.5);
        assertEquals(7, t.getMaxDepth());
        assertEquals(0.5, t.getAccuracy());
    }
}
