package org.raja.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.raja.cli.MainTest.original;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.raja.LightRay;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.golden.Conformance;
import org.raja.io.SceneReader;
import org.raja.light.LightSource;
import org.raja.scene.Camera;
import org.raja.scene.Scene;
import org.raja.scene.World;
import org.raja.solid.Solid;

/** What {@code raja check} says a scene holds. */
class SceneSummaryTest {

    private static final SceneReader READER = SceneReader.standard();

    private static final String TEXTURE = "PlainTexture { localTexture = LocalTexture { kd = 0.5 } }";
    private static final String CAMERA = "camera = HorizontalCamera { origin = Point3D { -5 ; 0 ; 0 }"
            + " direction = Vector3D { 1 ; 0 ; 0 } focal = 2 screenWidth = 2 screenHeight = 1.5 }";

    private static String ball(String label, double x) {
        return "BasicSolid" + (label == null ? "" : " (@" + label + ")") + " { texturedForm = BasicTexturedForm {"
                + " form = Sphere { center = Point3D { " + x + " ; 0 ; 0 } radius = 1 } texture = " + TEXTURE + " } }";
    }

    private static Scene scene(String solid, String lights) {
        return READER.read("Scene { world = World { solid = " + solid + " lights = " + lights + " } " + CAMERA + " }",
                "t.raj");
    }

    @Test
    @Conformance
    void nestedRaj() {
        SceneSummary s = SceneSummary.of(READER.read(original("nested.raj")));
        assertEquals(4, s.getSolids());
        assertEquals(4, s.getForms());
        assertEquals("  solids: 4 in 1 aggregate, 3 priorities\n"
                + "  forms: 4 (1 Plane, 3 Sphere)\n"
                + "  lights: 1 (1 point, 0 directional)\n"
                + "  camera: HorizontalCamera at (-6.0, 0.0, 1.2) looking along [1.0, 0.0, -0.2], focal 2.2,"
                + " screen 2.0 x 1.5\n"
                + "  depth: 3 levels of solids and textured forms (at most 50000)\n", s.describe());
    }

    @Test
    @Conformance
    void csgRajCountsTheMembersOfCompositesAndComplements() {
        SceneSummary s = SceneSummary.of(READER.read(original("csg.raj")));
        assertEquals(5, s.getSolids());
        assertEquals(11, s.getForms());
        assertEquals("  forms: 11 (1 Cone, 1 Cylinder, 5 Plane, 4 Sphere)", s.describe().split("\n")[1]);
        assertEquals("  lights: 2 (1 point, 1 directional)", s.describe().split("\n")[2]);
    }

    @Test
    void aSingleSolidWithoutAggregateOrLights() {
        SceneSummary s = SceneSummary.of(scene(ball(null, 0), "[ ]"));
        assertEquals(1, s.getSolids());
        assertEquals(1, s.getForms());
        assertEquals("  solids: 1\n"
                + "  forms: 1 (1 Sphere)\n"
                + "  lights: 0\n"
                + "  camera: HorizontalCamera at (-5.0, 0.0, 0.0) looking along [1.0, 0.0, 0.0], focal 2.0,"
                + " screen 2.0 x 1.5\n"
                + "  depth: 2 levels of solids and textured forms (at most 50000)\n", s.describe());
    }

    @Test
    void aFormSharedThroughALabelIsOneForm() {
        String union = "BasicSolid { texturedForm = Union { texturedForms = [\n"
                + "  BasicTexturedForm { form = Sphere (@ball) { center = Point3D { 0 ; 0 ; 0 } radius = 1 }"
                + " texture = " + TEXTURE + " },\n"
                + "  BasicTexturedForm { form = @ball texture = " + TEXTURE + " },\n"
                + "  Complement { texturedForm = BasicTexturedForm { form = @ball texture = " + TEXTURE + " } }\n"
                + "] } }";
        SceneSummary s = SceneSummary.of(scene(union, "[ ]"));
        assertEquals(1, s.getSolids());
        assertEquals(1, s.getForms());
        assertEquals("  forms: 1 (1 Sphere)", s.describe().split("\n")[1]);
    }

    @Test
    void aTexturedFormSharedByTwoSolidsCountsItsFormOnce() {
        String text = "Aggregate { solids = [\n"
                + "  BasicSolid { texturedForm = BasicTexturedForm (@tf) { form = Plane { origin = Point3D"
                + " { 0 ; 0 ; 0 } normal = Vector3D { 0 ; 0 ; 1 } } texture = " + TEXTURE + " } },\n"
                + "  BasicSolid { texturedForm = @tf }\n"
                + "] }";
        SceneSummary s = SceneSummary.of(scene(text, "[ ]"));
        assertEquals(2, s.getSolids());
        assertEquals(1, s.getForms());
        assertEquals("  solids: 2 in 1 aggregate, 0 priorities", s.describe().split("\n")[0]);
    }

    @Test
    void nestedAggregatesAndSingularWords() {
        String text = "Aggregate { solids = [\n"
                + "  Aggregate { solids = [ " + ball("a", 0) + ", " + ball("b", 0.5) + " ]"
                + " priorities = [[ @a >> @b ]] },\n"
                + "  " + ball("c", 5) + "\n"
                + "] }";
        SceneSummary s = SceneSummary.of(scene(text, "[ PointLightSource { origin = Point3D { 0 ; 0 ; 9 } },"
                + " PointLightSource { origin = Point3D { 1 ; 0 ; 9 } } ]"));
        assertEquals(3, s.getSolids());
        assertEquals(3, s.getForms());
        assertEquals("  solids: 3 in 2 aggregates, 1 priority", s.describe().split("\n")[0]);
        assertEquals("  forms: 3 (3 Sphere)", s.describe().split("\n")[1]);
        assertEquals("  lights: 2 (2 point, 0 directional)", s.describe().split("\n")[2]);
    }

    /** A light source the summary does not know. */
    static final class Lamp implements LightSource {
        @Override
        public LightRay getLightRay(Point3D p) {
            return null;
        }

        @Override
        public RGB getMax() {
            return RGB.WHITE;
        }
    }

    /** A camera the summary does not know. */
    static final class PinholeCamera implements Camera {
        @Override
        public Ray ray(double x, double y) {
            return null;
        }
    }

    @Test
    void otherLightsAndCameras() {
        Scene read = scene(ball(null, 0), "[ DirectionalLightSource { direction = Vector3D { 0 ; 0 ; -1 } } ]");
        Solid solid = read.getWorld().getSolid();
        List<LightSource> lights = List.of(read.getWorld().getLights().get(0), new Lamp(), new Lamp());
        Scene s = new Scene(new World(solid, lights), new PinholeCamera());
        String[] d = SceneSummary.of(s).describe().split("\n");
        assertEquals("  lights: 3 (0 point, 1 directional, 2 other)", d[2]);
        assertEquals("  camera: PinholeCamera", d[3]);
    }

    @Test
    void whatTheAnalysisFindsIsPrintedAfterTheCounts() {
        String glass = "PlainTexture { localTexture = LocalTexture { kd = 0.1 ktg = 0.8 } }";
        String twice = "BasicSolid (@u) { texturedForm = Union { texturedForms = [ BasicTexturedForm { form = Sphere {"
                + " center = Point3D { 0 ; 0 ; 0 } radius = 1 } texture = " + glass + " }, BasicTexturedForm { form ="
                + " Sphere { center = Point3D { 0 ; 0 ; 0 } radius = 1 } texture = " + glass + " } ] } volume ="
                + " IsotropicVolume { 1.5 } }";
        String other = "BasicSolid (@v) { texturedForm = BasicTexturedForm { form = Sphere { center = Point3D { 1 ; 0 ;"
                + " 0 } radius = 1 } texture = " + glass + " } volume = IsotropicVolume { 1.3 } }";
        String[] d = SceneSummary.of(scene("Aggregate { solids = [ " + twice + ", " + other + " ] }", "[ ]"))
                .describe().split("\n");
        // (the two equal spheres of @u are one surface: no acne to warn of)
        assertEquals(List.of("  depth: 4 levels of solids and textured forms (at most 50000)",
                "  priority: @u and @v overlap (at (0.03125, -0.1875, -0.0625)) with no priority between them: a ray"
                        + " meeting the overlap stops the render (add @u >> @v or the reverse)"),
                List.of(d).subList(4, d.length));
    }
}
