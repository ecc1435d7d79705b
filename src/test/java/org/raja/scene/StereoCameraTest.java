package org.raja.scene;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.light.PointLightSource;
import org.raja.renderer.GridSampler;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.solid.Aggregate;
import org.raja.solid.BasicSolid;
import org.raja.solid.DirectedGraph;
import org.raja.texture.DamierTexture;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.volume.IsotropicVolume;

class StereoCameraTest {

    private static final StereoCamera VECTORS_CAMERA = new StereoCamera(new Point3D(1, 2, 3), new Vector3D(2, 1, -0.5),
            1.5, 2, 1.5, 0.4);

    private static void assertBits(double[] expected, Vector3D actual, String what) {
        assertEquals(expected[0], actual.getX(), 0.0, what + " x");
        assertEquals(expected[1], actual.getY(), 0.0, what + " y");
        assertEquals(expected[2], actual.getZ(), 0.0, what + " z");
    }

    private static Vector3D pos(Point3D p) {
        return new Vector3D(p.getX(), p.getY(), p.getZ());
    }

    /** Pixel (i, j) of an 8x6 image: origin and direction of the original's ray. */
    private static final double[][][] VECTORS = {
        {{0, 0}, {2.0064419348095615, 3.5653532567171804, 3.2826107102388447},
            {0.6123192343675128, 0.7746809028495744, 0.15790710555181345}},
        {{3, 2}, {2.5796723207646446, 2.1749174665698803, 2.7946606737645783},
            {0.9925147508355918, -0.0023594960681042336, -0.12210201534810093}},
        {{4, 2}, {2.087737365714691, 3.1587873766697876, 2.7946606737645783},
            {0.5936212536468717, 0.7954274983093359, -0.1221020153481009}},
        {{7, 5}, {2.612172748022348, 1.743954084698774, 2.0627356190531785},
            {0.8508166275819679, -0.043112971874834254, -0.5236910710391834}},
    };

    @Test
    void rayOriginsAreTheOriginalsToTheBit() {
        for (double[][] v : VECTORS) {
            Ray r = VECTORS_CAMERA.ray((v[0][0] + 0.5) / 8, (v[0][1] + 0.5) / 6);
            assertBits(v[1], pos(r.getOrigin()), "origin of pixel " + (int) v[0][0] + "," + (int) v[0][1]);
        }
    }

    @Test
    void rayDirectionsAreTheOriginalsThroughRaysNormalisation() {
        // A Ray normalises its direction again, dividing by its length. That leaves the
        // original's unit vector unchanged for the first three pixels; for the last it moves
        // x and y by about an ulp.
        for (int k = 0; k < VECTORS.length; k++) {
            double[][] v = VECTORS[k];
            String what = "direction of pixel " + (int) v[0][0] + "," + (int) v[0][1];
            Vector3D actual = VECTORS_CAMERA.ray((v[0][0] + 0.5) / 8, (v[0][1] + 0.5) / 6).getDirection();
            Vector3D throughRay = new Ray(Point3D.ORIGIN, new Vector3D(v[2][0], v[2][1], v[2][2])).getDirection();
            assertEquals(throughRay, actual, what + ": the original's unit vector, as a Ray keeps it");
            if (k < 3) {
                assertBits(v[2], actual, what);
            } else {
                assertEquals(v[2][0], actual.getX(), 4 * Math.ulp(v[2][0]), what);
                assertEquals(v[2][1], actual.getY(), 4 * Math.ulp(v[2][1]), what);
                assertEquals(v[2][2], actual.getZ(), 4 * Math.ulp(v[2][2]), what);
            }
        }
    }

    @Test
    void translationIsHalfTheStepTowardsTheLeft() {
        Vector3D t = VECTORS_CAMERA.getTranslation();
        double s = 0.2 / Math.sqrt(5);
        assertEquals(-1 * s, t.getX(), 1e-16);
        assertEquals(2 * s, t.getY(), 1e-16);
        assertEquals(0, t.getZ(), 0.0);
        // looking along +x with z up, the left is +y
        StereoCamera along = new StereoCamera(Point3D.ORIGIN, new Vector3D(3, 0, 0), 1, 2, 1, 0.5);
        assertEquals(0, along.getTranslation().getX(), 0.0);
        assertEquals(0.25, along.getTranslation().getY(), 0.0);
        assertEquals(0, along.getTranslation().getZ(), 0.0);
        Ray left = along.ray(0.25, 0.5);
        Ray right = along.ray(0.75, 0.5);
        assertEquals(new Point3D(1, 0.25, 0), left.getOrigin());
        assertEquals(new Point3D(1, -0.25, 0), right.getOrigin());
        assertEquals(new Vector3D(1, 0, 0), left.getDirection());
        assertEquals(new Vector3D(1, 0, 0), right.getDirection());
    }

    @Test
    void eachHalfIsTheUnshiftedScreenMovedByTrans() {
        Random rnd = new Random(16003);
        for (int n = 0; n < 500; n++) {
            Point3D origin = new Point3D(20 * rnd.nextDouble() - 10, 20 * rnd.nextDouble() - 10, 5 * rnd.nextDouble());
            Vector3D dir = new Vector3D(rnd.nextGaussian(), rnd.nextGaussian(), rnd.nextGaussian());
            if (Math.hypot(dir.getX(), dir.getY()) < 0.05 * dir.norm()) {
                continue;
            }
            double focal = 0.2 + 3 * rnd.nextDouble();
            double w = 0.2 + 3 * rnd.nextDouble();
            double h = 0.2 + 3 * rnd.nextDouble();
            double step = 2 * rnd.nextDouble() - 1;
            StereoCamera stereo = new StereoCamera(origin, dir, focal, w, h, step);
            HorizontalCamera one = new HorizontalCamera(origin, dir, focal, w, h);
            Vector3D t = stereo.getTranslation();
            double scale = 20 + focal + w + h;
            for (double x : new double[] {0, 0.25, Math.nextDown(0.5), 0.5, Math.nextUp(0.5), 0.75, 1,
                rnd.nextDouble()}) {
                double y = rnd.nextDouble();
                boolean left = x < 0.5;
                Ray r = stereo.ray(x, y);
                Ray e = one.ray(left ? 2 * x : 2 * x - 1, y);
                Point3D expected = left ? e.getOrigin().add(t) : e.getOrigin().add(t.negate());
                assertEquals(0, pos(r.getOrigin()).subtract(pos(expected)).norm(), 1e-14 * scale, "at x = " + x);
                assertEquals(0, r.getDirection().subtract(e.getDirection()).norm(), 1e-14 * scale / focal);
            }
        }
    }

    @Test
    void theMiddleOfTheImageBelongsToTheRightEye() {
        Ray middle = VECTORS_CAMERA.ray(0.5, 0.5);
        Ray rightEdge = VECTORS_CAMERA.ray(1.0, 0.5);
        Ray leftEdge = VECTORS_CAMERA.ray(0.0, 0.5);
        Vector3D twoTrans = VECTORS_CAMERA.getTranslation().scale(2);
        // x = 0.5 is the right eye's left edge, the same screen point as x = 0 minus 2 trans
        Vector3D gap = pos(leftEdge.getOrigin()).subtract(pos(middle.getOrigin()));
        assertEquals(0, gap.subtract(twoTrans).norm(), 1e-15);
        assertEquals(leftEdge.getDirection(), middle.getDirection());
        assertNotEquals(rightEdge.getDirection(), middle.getDirection());
    }

    @Test
    void negativeStepSwapsTheEyesAndZeroGivesTwoEqualHalves() {
        StereoCamera plus = new StereoCamera(new Point3D(1, 2, 3), new Vector3D(2, 1, -0.5), 1.5, 2, 1.5, 0.4);
        StereoCamera minus = new StereoCamera(new Point3D(1, 2, 3), new Vector3D(2, 1, -0.5), 1.5, 2, 1.5, -0.4);
        StereoCamera zero = new StereoCamera(new Point3D(1, 2, 3), new Vector3D(2, 1, -0.5), 1.5, 2, 1.5, 0);
        for (double y : new double[] {0, 0.3, 1}) {
            assertEquals(plus.ray(0.1, y).getOrigin(), minus.ray(0.6, y).getOrigin());
            assertEquals(plus.ray(0.6, y).getOrigin(), minus.ray(0.1, y).getOrigin());
            assertEquals(zero.ray(0.1, y).getOrigin(), zero.ray(0.6, y).getOrigin());
            assertEquals(zero.ray(0.1, y).getDirection(), zero.ray(0.6, y).getDirection());
        }
    }

    @Test
    void constructorRefusesWhatAHorizontalCameraRefusesAndANonFiniteStep() {
        Point3D o = Point3D.ORIGIN;
        Vector3D x = new Vector3D(1, 0, 0);
        IllegalArgumentException vertical = assertThrows(IllegalArgumentException.class,
                () -> new StereoCamera(o, new Vector3D(0, 0, 2), 1, 1, 1, 0.1));
        assertTrue(vertical.getMessage().contains("vertical"), vertical.getMessage());
        assertThrows(IllegalArgumentException.class, () -> new StereoCamera(o, Vector3D.ZERO, 1, 1, 1, 0.1));
        assertThrows(IllegalArgumentException.class, () -> new StereoCamera(null, x, 1, 1, 1, 0.1));
        for (double bad : new double[] {0, -1, Double.NaN, Double.POSITIVE_INFINITY}) {
            assertThrows(IllegalArgumentException.class, () -> new StereoCamera(o, x, bad, 1, 1, 0.1));
            assertThrows(IllegalArgumentException.class, () -> new StereoCamera(o, x, 1, bad, 1, 0.1));
            assertThrows(IllegalArgumentException.class, () -> new StereoCamera(o, x, 1, 1, bad, 0.1));
        }
        for (double bad : new double[] {Double.NaN, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY}) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                    () -> new StereoCamera(o, x, 1, 1, 1, bad));
            assertTrue(e.getMessage().startsWith("step "), e.getMessage());
        }
        StereoCamera c = new StereoCamera(new Point3D(1, 2, 3), new Vector3D(2, 1, -0.5), 1.5, 2, 1.25, -0.4);
        assertEquals(new Point3D(1, 2, 3), c.getOrigin());
        assertEquals(new Vector3D(2, 1, -0.5), c.getDirection());
        assertEquals(1.5, c.getFocal());
        assertEquals(2, c.getScreenWidth());
        assertEquals(1.25, c.getScreenHeight());
        assertEquals(-0.4, c.getStep());
    }

    // ------------------------------------------------------------------ images

    /** A small scene: a checkered floor, three spheres (one a mirror), two lights. */
    private static World world() {
        LocalTexture red = new LocalTexture(new RGB(0.8, 0.2, 0.15), RGB.grey(0.3), RGB.BLACK, RGB.BLACK, RGB.BLACK,
                20, 0);
        LocalTexture mirror = new LocalTexture(RGB.grey(0.1), RGB.grey(0.5), RGB.grey(0.6), RGB.BLACK, RGB.BLACK, 40,
                0);
        LocalTexture green = LocalTexture.diffuse(new RGB(0.2, 0.7, 0.3));
        BasicSolid floor = new BasicSolid(new BasicTexturedForm(new Plane(Point3D.ORIGIN, new Vector3D(0, 0, 1)),
                new DamierTexture(RGB.grey(0.9), new RGB(0.2, 0.2, 0.35), RGB.grey(0.2), RGB.BLACK, 10, 0, 0.7, 0.1,
                        -0.2)));
        BasicSolid a = new BasicSolid(new BasicTexturedForm(new Sphere(new Point3D(0, 0, 1), 1),
                new PlainTexture(red)));
        BasicSolid b = new BasicSolid(new BasicTexturedForm(new Sphere(new Point3D(1.8, 1.4, 0.6), 0.6),
                new PlainTexture(mirror)));
        BasicSolid c = new BasicSolid(new BasicTexturedForm(new Sphere(new Point3D(-1.5, 1.9, 0.5), 0.5),
                new PlainTexture(green)));
        Aggregate all = new Aggregate(List.of(floor, a, b, c), DirectedGraph.empty());
        return new World(all, List.of(new PointLightSource(new Point3D(-3, -4, 6), RGB.grey(0.8)),
                new PointLightSource(new Point3D(4, -1, 5), new RGB(0.4, 0.4, 0.3))), new RGB(0.3, 0.4, 0.6),
                RGB.grey(0.2), IsotropicVolume.VACUUM);
    }

    private static BufferedImage render(Camera camera, int w, int h, int level) {
        RenderOptions.Builder o = RenderOptions.builder().size(w, h).depth(6).threads(2);
        if (level > 0) {
            o.sampler(new GridSampler(level));
        }
        return new Renderer(o.build()).render(new Scene(world(), camera));
    }

    private static int differingPixels(BufferedImage stereo, int x0, BufferedImage eye) {
        int n = 0;
        for (int i = 0; i < eye.getWidth(); i++) {
            for (int j = 0; j < eye.getHeight(); j++) {
                if (stereo.getRGB(x0 + i, j) != eye.getRGB(i, j)) {
                    n++;
                }
            }
        }
        return n;
    }

    @Test
    void theHalvesOfAStereoImageAreTheTwoEyesImages() {
        Point3D origin = new Point3D(-4.5, -5.2, 2.6);
        Vector3D dir = new Vector3D(4.5, 5.8, -2.1);
        double focal = 1.5;
        double w = 1.2;
        double h = 0.9;
        StereoCamera stereo = new StereoCamera(origin, dir, focal, w, h, 0.6);
        Vector3D t = stereo.getTranslation();
        HorizontalCamera leftEye = new HorizontalCamera(origin.add(t), dir, focal, w, h);
        HorizontalCamera rightEye = new HorizontalCamera(origin.add(t.negate()), dir, focal, w, h);
        for (int level : new int[] {0, 2}) {
            BufferedImage pair = render(stereo, 160, 60, level);
            BufferedImage left = render(leftEye, 80, 60, level);
            BufferedImage right = render(rightEye, 80, 60, level);
            assertEquals(0, differingPixels(pair, 0, left), "left half against the left eye, level " + level);
            assertEquals(0, differingPixels(pair, 80, right), "right half against the right eye, level " + level);
            // the eyes are not interchangeable
            assertTrue(differingPixels(pair, 0, right) > 80 * 60 / 10, "left half against the right eye");
            assertTrue(differingPixels(pair, 80, left) > 80 * 60 / 10, "right half against the left eye");
        }
    }
}
