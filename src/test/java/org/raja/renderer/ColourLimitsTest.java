package org.raja.renderer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Vector3D;
import org.raja.form.Sphere;
import org.raja.image.FloatRaster;
import org.raja.io.SceneException;
import org.raja.io.SceneReader;
import org.raja.light.DirectionalLightSource;
import org.raja.light.LightSource;
import org.raja.light.PointLightSource;
import org.raja.scene.HorizontalCamera;
import org.raja.scene.Scene;
import org.raja.scene.World;
import org.raja.solid.BasicSolid;
import org.raja.texture.DamierTexture;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.volume.IsotropicVolume;

/**
 * The bound on colours ({@link RGB#MAX_COMPONENT}): every colour a scene holds is refused beyond
 * it, in Java and in files alike, and at the bound nothing a render writes overflows a float.
 */
class ColourLimitsTest {
    private static final double MAX = RGB.MAX_COMPONENT;
    private static final RGB TOO_BRIGHT = new RGB(0, Math.nextUp(MAX), 0);

    @Test
    void everyColourOfAScenePassesTheBoundAndNothingBeyond() {
        RGB top = RGB.grey(MAX);
        assertTrue(top.isValid());
        assertTrue(!TOO_BRIGHT.isValid() && !new RGB(1e50, 0, 0).isValid() && !new RGB(0, 0, Double.POSITIVE_INFINITY).isValid());
        new LocalTexture(top, top, top, top, top, 1, 1);
        new PointLightSource(Point3D.ORIGIN, top);
        String[] kd = {"kd", "krl", "krg", "ktl", "ktg"};
        for (int i = 0; i < kd.length; i++) {
            RGB[] c = {RGB.BLACK, RGB.BLACK, RGB.BLACK, RGB.BLACK, RGB.BLACK};
            c[i] = TOO_BRIGHT;
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                    () -> new LocalTexture(c[0], c[1], c[2], c[3], c[4], 1, 1));
            assertTrue(e.getMessage().startsWith(kd[i] + " must have finite, non-negative components of at most 1e6"),
                    e.getMessage());
        }
        assertRefused("light", () -> new PointLightSource(Point3D.ORIGIN, TOO_BRIGHT));
        assertRefused("light", () -> new DirectionalLightSource(new Vector3D(0, 0, -1), TOO_BRIGHT));
        assertRefused("kdUn", () -> new DamierTexture(new RGB(1e50, 0, 0), RGB.BLACK, RGB.BLACK, RGB.BLACK, 1, 0, 1,
                0, 0));
        assertRefused("kt", () -> new DamierTexture(RGB.WHITE, RGB.BLACK, RGB.BLACK, TOO_BRIGHT, 1, 0, 1, 0, 0));
        BasicSolid s = new BasicSolid(new BasicTexturedForm(new Sphere(Point3D.ORIGIN, 1),
                new PlainTexture(LocalTexture.diffuse(RGB.WHITE))));
        assertRefused("backgroundLight", () -> new World(s, List.of(), TOO_BRIGHT, RGB.BLACK, IsotropicVolume.VACUUM));
        assertRefused("ambiantLight", () -> new World(s, List.of(), RGB.BLACK, TOO_BRIGHT, IsotropicVolume.VACUUM));
    }

    private static void assertRefused(String name, org.junit.jupiter.api.function.Executable build) {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, build);
        assertTrue(e.getMessage().startsWith(name + " must have finite, non-negative components of at most 1e6"),
                e.getMessage());
    }

    @Test
    void filesAreRefusedAtTheColourThatPassesTheBound() {
        String damier = "raja.test.DamierTexture { step = 1\n  kdUn = 1e50 }";
        SceneException e = assertThrows(SceneException.class,
                () -> SceneReader.standard().read(damier, "c.raj", Object.class));
        assertEquals("c.raj:2:10: invalid raja.test.DamierTexture: kdUn must have finite, non-negative components of"
                + " at most 1e6 (RGB.MAX_COMPONENT), was RGB(1.0E50, 1.0E50, 1.0E50)", e.getMessage());
        String grey = "raja.shape.LocalTexture { krg = 1000000.5 }";
        e = assertThrows(SceneException.class, () -> SceneReader.standard().read(grey, "c.raj", Object.class));
        assertTrue(e.getMessage().startsWith("c.raj:1:33: invalid raja.shape.LocalTexture: krg must have"),
                e.getMessage());
        String rgb = "raja.light.PointLightSource { origin = raja.Point3D { 0 ; 0 ; 0 } light = raja.RGB { 1 ; 2e6 ; 1 } }";
        e = assertThrows(SceneException.class, () -> SceneReader.standard().read(rgb, "c.raj", Object.class));
        assertEquals("c.raj:1:" + (rgb.indexOf("raja.RGB") + 1) + ": raja.RGB components must be finite, non-negative and at most 1e6 (RGB.MAX_COMPONENT),"
                + " found 1.0 ; 2000000.0 ; 1.0", e.getMessage());
        assertEquals(RGB.grey(MAX), SceneReader.standard().read("raja.shape.LocalTexture { kd = 1e6 }", "c.raj",
                LocalTexture.class).getKd());
    }

    /**
     * A camera inside a mirror ball lit from inside, under a sky and an ambient light at the bound:
     * every ray bounces to the maximum depth.
     */
    private static Scene mirrorBall(LocalTexture t, List<LightSource> lights) {
        RGB top = RGB.grey(MAX);
        BasicSolid ball = new BasicSolid(new BasicTexturedForm(new Sphere(Point3D.ORIGIN, 3), new PlainTexture(t)));
        return new Scene(new World(ball, lights, top, top, IsotropicVolume.VACUUM),
                new HorizontalCamera(new Point3D(-1, 0.1, 0.2), new Vector3D(1, 0.2, 0.1), 1, 1, 1));
    }

    private static List<LightSource> lights(int n) {
        LightSource[] l = new LightSource[n];
        for (int i = 0; i < n; i++) {
            l[i] = new PointLightSource(new Point3D(0.3 * Math.cos(i), 0.3 * Math.sin(i), 0.5), RGB.grey(MAX));
        }
        return List.of(l);
    }

    private static float[] render(Scene scene, int depth) {
        FloatRaster r = new Renderer(RenderOptions.builder().size(4, 3).depth(depth).accuracy(0).threads(1).build())
                .renderRaster(scene);
        return r.getRgb();
    }

    @Test
    void atTheBoundATextureThatGivesBackNoMoreThanItReceivesStaysFiniteAtTheDeepestDepth() {
        // krg + ktg = 1: weights never grow, and a pixel is at most depth x (ambient + lights) x (kd + krl).
        LocalTexture t = new LocalTexture(RGB.grey(MAX), RGB.grey(MAX), RGB.grey(0.5), RGB.BLACK, RGB.grey(0.5), 0, 0);
        float[] f = render(mirrorBall(t, lights(8)), RenderOptions.MAX_DEPTH);
        double bound = RenderOptions.MAX_DEPTH * (9 * MAX) * (2 * MAX) + MAX;
        for (float v : f) {
            assertTrue(v >= 0 && v <= bound, () -> "value " + v);
        }
        assertTrue(bound < Float.MAX_VALUE / 1e10, "with room to spare: " + bound);
    }

    @Test
    void aTextureThatAmplifiesLightSaturatesTheRasterInsteadOfOverflowingIt() {
        // krg = 1e6: a ray's weight grows by 1e6 a bounce; the colour is huge but never NaN, and the
        // raster holds the largest float, not an infinity.
        LocalTexture t = new LocalTexture(RGB.grey(1), RGB.BLACK, RGB.grey(MAX), RGB.BLACK, RGB.BLACK, 0, 0);
        float[] f = render(mirrorBall(t, lights(1)), 200);
        for (float v : f) {
            assertEquals(Float.MAX_VALUE, v);
        }
        // A zero coefficient times an exhausted weight must not make NaN: kd = 0, only mirrors.
        LocalTexture mirror = new LocalTexture(RGB.BLACK, RGB.BLACK, RGB.grey(MAX), RGB.BLACK, RGB.BLACK, 0, 0);
        for (float v : render(mirrorBall(mirror, List.of()), 200)) {
            assertTrue(v >= 0 && !Float.isNaN(v) && !Float.isInfinite(v), () -> "value " + v);
        }
    }
}
