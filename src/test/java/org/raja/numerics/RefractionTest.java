package org.raja.numerics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.math.BigDecimal;
import java.math.MathContext;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.golden.ImageMetrics;
import org.raja.renderer.AdvancedRayTracer;
import org.raja.scene.HorizontalCamera;
import org.raja.scene.Scene;
import org.raja.scene.World;
import org.raja.solid.Aggregate;
import org.raja.solid.BasicSolid;
import org.raja.solid.DirectedGraph;
import org.raja.solid.Solid;
import org.raja.texture.DamierTexture;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.volume.IsotropicVolume;

/**
 * Refraction at the extremes. The reflectance is compared with the Fresnel
 * amplitude formulas evaluated in 50-digit arithmetic (whose R + T = 1 is checked too);
 * traced rays check energy conservation and total internal reflection.
 */
class RefractionTest {
    private static final MathContext MC = new MathContext(50);
    static final double[][] INDICES = {{1, 1}, {1.5, 1.5}, {1.5, 1}, {1, 1.5}, {1, 1e3}, {1e3, 1}, {1, 1e-3},
        {1e-3, 1}, {0.5, 3}, {3, 0.5}};
    static final double[] COSINES = {1e-16, 1e-12, 1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-3, 0.01, 0.1, 0.3, 0.5,
        0.7, 0.9, 0.99, 1 - 1e-9, 1 - 1e-16, 1};

    /** Exact unpolarised Fresnel reflectance and transmittance, {R, T}; R = 1, T = 0 under TIR. */
    static double[] fresnel(double cosI, double n1, double n2) {
        BigDecimal c = new BigDecimal(cosI);
        BigDecimal a1 = new BigDecimal(n1);
        BigDecimal a2 = new BigDecimal(n2);
        BigDecimal k = a1.divide(a2, MC);
        BigDecimal cos2T = BigDecimal.ONE.subtract(k.multiply(k).multiply(BigDecimal.ONE.subtract(c.multiply(c))));
        if (cos2T.signum() < 0) {
            return new double[] {1, 0};
        }
        BigDecimal ct = cos2T.sqrt(MC);
        BigDecimal sDen = a1.multiply(c).add(a2.multiply(ct));
        BigDecimal pDen = a2.multiply(c).add(a1.multiply(ct));
        if (sDen.signum() == 0 || pDen.signum() == 0) {
            return n1 == n2 ? new double[] {0, 1} : new double[] {1, 0};
        }
        BigDecimal rs = a1.multiply(c).subtract(a2.multiply(ct)).divide(sDen, MC);
        BigDecimal rp = a2.multiply(c).subtract(a1.multiply(ct)).divide(pDen, MC);
        BigDecimal two = BigDecimal.valueOf(2);
        BigDecimal r = rs.multiply(rs).add(rp.multiply(rp)).divide(two, MC);
        // Transmittance from the amplitude transmission coefficients, independently of R.
        BigDecimal ts = two.multiply(a1).multiply(c).divide(sDen, MC);
        BigDecimal tp = two.multiply(a1).multiply(c).divide(pDen, MC);
        BigDecimal t = BigDecimal.ZERO;
        if (c.signum() > 0) {
            BigDecimal factor = a2.multiply(ct).divide(a1.multiply(c), MC);
            t = factor.multiply(ts.multiply(ts).add(tp.multiply(tp))).divide(two, MC);
        }
        return new double[] {r.doubleValue(), t.doubleValue()};
    }

    @Test
    void referenceFresnelConservesEnergy() {
        for (double[] n : INDICES) {
            for (double c : COSINES) {
                double[] rt = fresnel(c, n[0], n[1]);
                assertEquals(1, rt[0] + rt[1], 1e-15, "R + T at cos " + c + " for " + n[0] + " -> " + n[1]);
            }
        }
    }

    /** R in [0, 1] and equal to the exact value, for index ratios from 1e-3 to 1e3, every angle. */
    @Test
    void reflectanceIsExactAndInRangeExceptForEqualIndices() {
        for (double[] n : INDICES) {
            if (n[0] == n[1]) {
                continue; // see reflectanceIsZeroBetweenEqualIndices
            }
            for (double c : COSINES) {
                double r = AdvancedRayTracer.reflectance(c, n[0], n[1]);
                assertTrue(r >= 0 && r <= 1, "R = " + r);
                assertEquals(fresnel(c, n[0], n[1])[0], r, 1e-12, "R at cos " + c + " for " + n[0] + " -> " + n[1]);
            }
        }
    }

    /**
     * Between equal indices nothing is reflected, at any angle. The tracer's R goes through
     * sin θi = sqrt(1 - cos²θi) and cos θt = sqrt(1 - sin²θt), which loses cos θt entirely
     * when cos²θi is below the rounding of 1.
     */
    @Test
    void reflectanceIsZeroBetweenEqualIndices() {
        for (double n : new double[] {1, 1.5, 1e3}) {
            for (double c : COSINES) {
                assertEquals(0, AdvancedRayTracer.reflectance(c, n, n), 1e-12, "R at cos " + c + ", index " + n);
            }
        }
    }

    @Test
    void totalInternalReflectionAtAndAroundTheCriticalAngle() {
        double n1 = 1.5;
        double n2 = 1;
        double critical = Math.sqrt(1 - 1 / (n1 * n1)); // the cosine of the critical angle
        double previous = 0;
        for (int k = 1; k <= 15; k++) {
            double delta = Math.pow(10, -k);
            double below = AdvancedRayTracer.reflectance(critical * (1 + delta), n1, n2); // partial
            double beyond = AdvancedRayTracer.reflectance(critical * (1 - delta), n1, n2); // total
            assertEquals(1, beyond, 0, "beyond the critical angle by 1e-" + k);
            assertTrue(below >= 0 && below <= 1, "R = " + below);
            assertTrue(below >= previous, "R grows towards the critical angle: 1e-" + k);
            // R = 1 - O(sqrt(delta)): conditioned like 1/sqrt(delta)
            double tol = 1e-12 + 4 * Exact.EPS / Math.sqrt(delta) + 4 * Exact.EPS / delta * Math.sqrt(delta);
            assertEquals(fresnel(critical * (1 + delta), n1, n2)[0], below, tol, "R below the critical angle by 1e-" + k);
            previous = below;
        }
        double at = AdvancedRayTracer.reflectance(critical, n1, n2);
        assertTrue(at >= 0.9999 && at <= 1, "R at the critical angle: " + at);
    }

    // ------------------------------------------------------------ traced rays

    private static LocalTexture glass() {
        return new LocalTexture(RGB.BLACK, RGB.BLACK, RGB.BLACK, RGB.BLACK, RGB.WHITE, 0, 0);
    }

    private static AdvancedRayTracer sphereAlone(double index, int depth, double accuracy) {
        BasicSolid s = new BasicSolid(new BasicTexturedForm(new Sphere(Point3D.ORIGIN, 1), new PlainTexture(glass())),
                new IsotropicVolume(index));
        World w = new World(s, List.of(), RGB.WHITE, RGB.BLACK, IsotropicVolume.VACUUM);
        return new AdvancedRayTracer(w, depth, accuracy);
    }

    private static void finiteAndNonNegative(RGB c, String what) {
        assertTrue(c.isValid(), what + ": " + c);
    }

    /**
     * A clear sphere alone against a white background: every ray's colour is the energy that
     * escapes, at most 1 (R + T = 1 at every interface), and close to 1 with enough depth.
     */
    @Test
    void clearSphereConservesEnergy() {
        List<String> lines = new ArrayList<>();
        for (double index : new double[] {1, 1.5, 3, 0.5, 1e3, 1e-3}) {
            AdvancedRayTracer tracer = sphereAlone(index, 60, 0); // exact: no energy cut off
            double min = 1;
            double max = 0;
            for (int i = 0; i <= 200; i++) {
                double b = i / 200.0; // impact parameter: from the centre to grazing
                Ray ray = new Ray(new Point3D(-5, b * 0.6, b * 0.8), new Vector3D(1, 0, 0));
                RGB c = tracer.trace(ray);
                finiteAndNonNegative(c, "index " + index + " b " + b);
                min = Math.min(min, c.getRed());
                max = Math.max(max, c.getRed());
            }
            lines.add(String.format(Locale.ROOT, "  index %-6s escaping energy in [%.6f, %.15f]", index, min, max));
            assertTrue(max <= 1 + 1e-12, "energy created: " + max + " for index " + index);
            assertTrue(min >= 0.99, "energy lost: " + min + " for index " + index);
        }
        System.out.println("Clear sphere against a white background, depth 60, exact mode:\n" + String.join("\n", lines));
    }

    /**
     * Rays starting inside a sphere of index 1.5 meet its wall at incidence θ with sin θ = b
     * (impact parameter b): beyond the critical angle every bounce is total, nothing escapes
     * and the colour is black; just below it a little escapes at each bounce.
     */
    @Test
    void tracedTotalInternalReflection() {
        AdvancedRayTracer tracer = sphereAlone(1.5, 20, 0);
        double sinC = 1 / 1.5;
        for (int k = 3; k <= 12; k++) {
            double delta = Math.pow(10, -k);
            RGB beyond = tracer.trace(new Ray(new Point3D(0, sinC * (1 + delta), 0), new Vector3D(1, 0, 0)));
            RGB below = tracer.trace(new Ray(new Point3D(0, sinC * (1 - delta), 0), new Vector3D(1, 0, 0)));
            finiteAndNonNegative(beyond, "beyond");
            finiteAndNonNegative(below, "below");
            assertEquals(0, beyond.getRed(), 0, "TIR beyond the critical angle by 1e-" + k);
            assertTrue(below.getRed() > 0 && below.getRed() <= 1, "escape below the critical angle by 1e-" + k
                    + ": " + below);
        }
        RGB at = tracer.trace(new Ray(new Point3D(0, sinC, 0), new Vector3D(1, 0, 0)));
        finiteAndNonNegative(at, "at the critical angle");
        assertTrue(at.getRed() <= 1);
    }

    // ------------------------------------------------------------ images

    private static Solid floorAndBall(Solid extra) {
        BasicSolid floor = new BasicSolid(new BasicTexturedForm(new Plane(new Point3D(0, 0, 0), new Vector3D(0, 0, 1)),
                new DamierTexture(new RGB(0.9, 0.9, 0.8), new RGB(0.2, 0.3, 0.5), RGB.BLACK, RGB.BLACK, 1, 1, 0.7,
                        0, 0)), IsotropicVolume.VACUUM);
        BasicSolid ball = new BasicSolid(new BasicTexturedForm(new Sphere(new Point3D(4, 1, 1), 1),
                Numerics.matt(new RGB(0.8, 0.2, 0.1))), IsotropicVolume.VACUUM);
        List<Solid> all = new ArrayList<>(List.of(floor, ball));
        if (extra != null) {
            all.add(extra);
        }
        return new Aggregate(all, DirectedGraph.empty());
    }

    private static Scene scene(Solid solid) {
        // Ambient light only: a transparent solid casts no shadow that could show it.
        World w = new World(solid, List.of(), new RGB(0.1, 0.15, 0.3), RGB.grey(0.9), IsotropicVolume.VACUUM);
        return new Scene(w, new HorizontalCamera(new Point3D(-6, -0.5, 2.5), new Vector3D(1, 0.1, -0.2), 1, 1, 0.75));
    }

    private static BasicSolid clearBall(double index) {
        return new BasicSolid(new BasicTexturedForm(new Sphere(new Point3D(0, 0.2, 1.3), 1.2), new PlainTexture(glass())),
                new IsotropicVolume(index));
    }

    /** A clear sphere of index 1 in an ambient volume of index 1 is invisible. */
    @Test
    void indexOneSphereIsInvisible() {
        BufferedImage without = Numerics.render(scene(floorAndBall(null)));
        BufferedImage with = Numerics.render(scene(floorAndBall(clearBall(1))));
        double psnr = ImageMetrics.filteredPsnr(without, with);
        int max = ImageMetrics.maxDifference(without, with);
        double mismatch = ImageMetrics.neighbourhoodMismatch(without, with, 1);
        System.out.printf(Locale.ROOT, "Index-1 sphere: %s, max difference %d/255, %.3f%% off neighbourhood%n",
                Numerics.db(psnr), max, 100 * mismatch);
        assertTrue(psnr >= 50, Numerics.db(psnr));
        assertEquals(0, mismatch, 0, "pixels off their neighbourhood");
    }

    /** Index ratios 1e3 and 1e-3: raw traced colours are finite and non-negative. */
    @Test
    void extremeIndexRatiosGiveFiniteColours() {
        for (double index : new double[] {1e3, 1e-3}) {
            Scene s = scene(floorAndBall(clearBall(index)));
            AdvancedRayTracer tracer = new AdvancedRayTracer(s.getWorld(), 8, 0);
            for (int i = 0; i < 40; i++) {
                for (int j = 0; j < 30; j++) {
                    RGB c = tracer.trace(s.getCamera().ray((i + 0.5) / 40, (j + 0.5) / 30));
                    finiteAndNonNegative(c, "index " + index + " pixel " + i + "," + j);
                    assertTrue(c.getRed() <= 1 && c.getGreen() <= 1 && c.getBlue() <= 1, "brighter than any source: " + c);
                }
            }
        }
    }
}
