package org.raja;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.LinkedHashMap;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.function.Executable;
import org.raja.form.Cylinder;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.form.Torus;
import org.raja.io.ObjectReader;
import org.raja.io.SceneException;
import org.raja.io.SceneReader;
import org.raja.light.PointLightSource;
import org.raja.scene.HorizontalCamera;
import org.raja.scene.StereoCamera;
import org.raja.texture.DamierTexture;
import org.raja.texture.HamierTexture;
import org.raja.volume.IsotropicVolume;

/**
 * The bound on a scene's numbers is one, {@link Limits#MAX_MAGNITUDE}: the reader refuses a
 * number of a file beyond it, and the constructors of the library refuse the same values (a
 * Sphere of radius 1e300 was built, squared its radius to infinity and rendered background).
 */
class LimitsTest {
    private static final Point3D O = Point3D.ORIGIN;
    private static final Vector3D X = new Vector3D(1, 0, 0);
    private static final Vector3D Y = new Vector3D(0, 1, 0);
    private static final Point3D FAR = new Point3D(0, 1.0000001e100, 0);

    @Test
    void theReaderAndTheLibraryShareTheBound() {
        assertEquals(1e100, Limits.MAX_MAGNITUDE);
        assertEquals(Limits.MAX_MAGNITUDE, ObjectReader.MAX_MAGNITUDE);
    }

    @Test
    void constructorsRefuseWhatTheReaderRefuses() {
        Map<String, Executable> refused = new LinkedHashMap<>();
        refused.put("radius must be at most 1e100 (Limits.MAX_MAGNITUDE), was 1.0E300", () -> new Sphere(O, 1e300));
        refused.put("center must have coordinates within ±1e100 (Limits.MAX_MAGNITUDE), was " + FAR,
                () -> new Sphere(FAR, 1));
        refused.put("origin must have coordinates within ±1e100 (Limits.MAX_MAGNITUDE), was " + FAR,
                () -> new Plane(FAR, X));
        refused.put("radius must be at most 1e100 (Limits.MAX_MAGNITUDE), was 1.0E101", () -> new Cylinder(O, X, 1e101));
        refused.put("majorRadius must be at most 1e100 (Limits.MAX_MAGNITUDE), was 1.0E200",
                () -> new Torus(O, X, 1e200, 1));
        refused.put("origin must have coordinates within ±1e100 (Limits.MAX_MAGNITUDE), was " + FAR,
                () -> new PointLightSource(FAR, RGB.WHITE));
        refused.put("focal must be at most 1e100 (Limits.MAX_MAGNITUDE), was 1.0E300",
                () -> new HorizontalCamera(O, X, 1e300, 1, 1));
        refused.put("origin must have coordinates within ±1e100 (Limits.MAX_MAGNITUDE), was " + FAR,
                () -> new HorizontalCamera(FAR, X, 1, 1, 1));
        refused.put("step must lie within ±1e100 (Limits.MAX_MAGNITUDE), was -1.0E300",
                () -> new StereoCamera(O, X, 1, 1, 1, -1e300));
        refused.put("refractive index must lie within ±1e100 (Limits.MAX_MAGNITUDE), was 1.0E300",
                () -> new IsotropicVolume(1e300));
        refused.put("step must be at most 1e100 (Limits.MAX_MAGNITUDE), was 1.0E300",
                () -> new DamierTexture(RGB.WHITE, RGB.BLACK, RGB.BLACK, RGB.BLACK, 1, 1, 1e300, 0, 0));
        refused.put("x must lie within ±1e100 (Limits.MAX_MAGNITUDE), was 1.0E101",
                () -> new HamierTexture(RGB.WHITE, RGB.BLACK, RGB.BLACK, RGB.BLACK, 1, 1, 1, 1e101, 0));
        for (Map.Entry<String, Executable> e : refused.entrySet()) {
            IllegalArgumentException x = assertThrows(IllegalArgumentException.class, e.getValue(), e.getKey());
            assertEquals(e.getKey(), x.getMessage());
        }
    }

    @Test
    void theBoundItselfIsAcceptedAndDirectionsAreExempt() {
        assertEquals(1e100, new Sphere(new Point3D(-1e100, 1e100, 0), 1e100).getRadius());
        new HorizontalCamera(O, new Vector3D(1e300, 1e300, 0), 1e100, 1, 1); // normalised: any finite direction
        new Plane(O, new Vector3D(0, 3e300, 4e300));
        new IsotropicVolume(-1e100);
        assertThrows(IllegalArgumentException.class, () -> new Sphere(O, -1), "and the old checks stand");
        assertEquals("radius must be positive and finite, was Infinity",
                assertThrows(IllegalArgumentException.class, () -> new Sphere(O, Double.POSITIVE_INFINITY)).getMessage());
    }

    /** The same value, in a file and in Java: both refused, both accepted. */
    @Test
    void aFileAndTheJavaApiAgreeOnTheSphere() {
        String scene = "Scene { world = World { solid = BasicSolid { texturedForm = BasicTexturedForm { "
                + "form = Sphere { center = Point3D { 0 ; 0 ; 0 } radius = R } texture = PlainTexture { "
                + "localTexture = LocalTexture { } } } } } camera = HorizontalCamera { origin = Point3D { -5 ; 0 ; 0 } "
                + "direction = Vector3D { 1 ; 0 ; 0 } focal = 1 screenWidth = 1 screenHeight = 1 } }";
        for (String r : new String[] {"1e100", "1.0000001e100", "1e300"}) {
            double v = Double.parseDouble(r);
            boolean java = accepted(() -> new Sphere(O, v));
            boolean file = accepted(() -> SceneReader.standard().read(scene.replace("R", r), "s.raj"));
            assertEquals(v <= 1e100, java, r);
            assertEquals(java, file, r + ": the reader and the constructor agree");
        }
        SceneException e = assertThrows(SceneException.class,
                () -> SceneReader.standard().read(scene.replace("R", "1e300"), "s.raj"));
        assertTrue(e.getMessage().contains("out of range"), e.getMessage());
    }

    private static boolean accepted(Executable e) {
        try {
            e.execute();
            return true;
        } catch (IllegalArgumentException x) {
            return false;
        } catch (Throwable t) {
            throw new AssertionError(t);
        }
    }
}
