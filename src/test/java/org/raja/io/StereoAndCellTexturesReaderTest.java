package org.raja.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.raja.io.SceneReaderTest.assertError;
import static org.raja.io.SceneReaderTest.at;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.scene.Scene;
import org.raja.scene.StereoCamera;
import org.raja.texture.HamierTexture;
import org.raja.texture.LocalTexture;
import org.raja.texture.MamierTexture;
import org.raja.texture.Texture;

/**
 * Reading and writing the original's StereoCamera, HamierTexture and MamierTexture: the
 * fields its reader took, what it accepted and ignored, and what is refused at load.
 */
class StereoAndCellTexturesReaderTest {

    private static final SceneReader READER = SceneReader.standard();
    private static final SceneWriter WRITER = SceneWriter.standard();

    private static final String CAMERA_FIELDS = "origin = raja.Point3D { 1 ; 2 ; 3 }\n"
            + " direction = raja.Vector3D { 2 ; 1 ; -.5 }\n focal = 1.5\n screenWidth = 2\n screenHeight = 1.5\n"
            + " step = 0.4\n";

    private static String camera(String extra) {
        return "raja.renderer.StereoCamera {\n " + CAMERA_FIELDS + extra + "}";
    }

    private static String texture(String name, String without, String extra) {
        String[] fields = {"kdUn = raja.RGB { 1 ; 0 ; 0 }", "kdDeux = raja.RGB { 0 ; 0 ; 1 }",
            "kr = raja.RGB { 0.25 ; 0.5 ; 0 }", "kt = raja.RGB { 0 ; 0 ; 0.5 }", "ns = 7.9", "nt = 2", "step = 0.5",
            "x = 0.5", "y = 0"};
        StringBuilder b = new StringBuilder("raja.test." + name + " {\n");
        for (String f : fields) {
            if (!f.startsWith(without + " ")) {
                b.append("  ").append(f).append('\n');
            }
        }
        return b.append(extra).append("}").toString();
    }

    @Test
    void stereoCameraLoadsFromTheOriginalsNotation() {
        StereoCamera c = READER.read(camera(""), "t.raj", StereoCamera.class);
        assertEquals(new Point3D(1, 2, 3), c.getOrigin());
        assertEquals(new Vector3D(2, 1, -0.5), c.getDirection());
        assertEquals(1.5, c.getFocal());
        assertEquals(2, c.getScreenWidth());
        assertEquals(1.5, c.getScreenHeight());
        assertEquals(0.4, c.getStep());
        // pixel (0, 0) of the original's 8x6 test vector
        assertEquals(new Point3D(2.0064419348095615, 3.5653532567171804, 3.2826107102388447),
                c.ray(0.0625, 1 / 12.0).getOrigin());
        assertInstanceOf(StereoCamera.class, READER.read("StereoCamera {\n " + CAMERA_FIELDS + "}", "t.raj",
                Object.class), "the short name");
    }

    @ParameterizedTest
    @ValueSource(strings = {"pixelwidth = 400 pixelheight = 300", "cross = 1", "cross = 0",
        "cross = raja.RGB { 1 ; 1 ; 1 }", "cross = @elsewhere", "pixelwidth = raja.Point3D { 1 ; 2 ; 3 } cross = [ ]"})
    void ignoredFieldsTakeAnyValueAndChangeNoRay(String extra) {
        StereoCamera plain = READER.read(camera(""), "t.raj", StereoCamera.class);
        String text = "raja.shape.Sphere (@elsewhere) { center = raja.Point3D { 0 ; 0 ; 0 } radius = 1 }";
        Object read = READER.read("raja.renderer.Scene { world = raja.renderer.World { solid = raja.shape.BasicSolid {"
                + " texturedForm = raja.shape.BasicTexturedForm { form = " + text + " texture = raja.shape.PlainTexture"
                + " { localTexture = raja.shape.LocalTexture { kd = 1 } } } } } camera = " + camera(extra + "\n")
                + " }", "t.raj", Scene.class);
        StereoCamera c = assertInstanceOf(StereoCamera.class, ((Scene) read).getCamera());
        for (double x : new double[] {0, 0.3, 0.5, 0.9}) {
            Ray a = plain.ray(x, 0.4);
            Ray b = c.ray(x, 0.4);
            assertEquals(a.getOrigin(), b.getOrigin());
            assertEquals(a.getDirection(), b.getDirection());
        }
    }

    @Test
    void theHorizontalCamerasSpellingOfPixelWidthIsUnknownHere() {
        String text = camera(" pixelWidth = 400\n");
        assertError(text, Object.class, at(text, "pixelWidth"), "unknown field 'pixelWidth' of raja.renderer.StereoCamera");
    }

    @ParameterizedTest
    @ValueSource(strings = {"origin", "direction", "focal", "screenWidth", "screenHeight", "step"})
    void everyFieldOfTheStereoCameraIsRequired(String field) {
        StringBuilder b = new StringBuilder("raja.renderer.StereoCamera {\n");
        for (String line : CAMERA_FIELDS.split("\n")) {
            if (!line.trim().startsWith(field + " ")) {
                b.append(line).append('\n');
            }
        }
        String text = b.append("}").toString();
        assertError(text, Object.class, "1:1", "raja.renderer.StereoCamera is missing required field '" + field + "'");
    }

    @Test
    void aVerticalDirectionOrAWrongKindIsRefusedWhereItIs() {
        String vertical = "raja.renderer.StereoCamera {\n origin = raja.Point3D { 0 ; 0 ; 0 }\n"
                + " direction = raja.Vector3D { 0 ; 0 ; -1 }\n focal = 1 screenWidth = 1 screenHeight = 1 step = 1 }";
        assertError(vertical, Object.class, at(vertical, "raja.Vector3D"), "invalid raja.renderer.StereoCamera",
                "vertical");
        String objectStep = camera("").replace("step = 0.4", "step = raja.RGB { 1 ; 1 ; 1 }");
        assertError(objectStep, Object.class, at(objectStep, "raja.RGB"),
                "field 'step' of raja.renderer.StereoCamera expects a number");
        String badFocal = camera("").replace("focal = 1.5", "focal = 0");
        assertError(badFocal, Object.class, at(badFocal, "0\n"), "invalid raja.renderer.StereoCamera", "focal");
    }

    @ParameterizedTest
    @ValueSource(strings = {"HamierTexture", "MamierTexture"})
    void cellTexturesLoadFromTheOriginalsNotation(String name) {
        Texture t = assertInstanceOf(Texture.class, READER.read(texture(name, "", ""), "t.raj", Object.class));
        Class<?> expected = name.startsWith("H") ? HamierTexture.class : MamierTexture.class;
        assertEquals(expected, t.getClass());
        LocalTexture lt = t.getLocalTexture(new Point3D(0.2, 0.1, 0));
        assertEquals(name.startsWith("H") ? new RGB(1, 0, 0) : new RGB(0, 0, 1), lt.getKd(), "the test vector (0.2, 0.1)");
        assertEquals(new RGB(0.25, 0.5, 0), lt.getKrl());
        assertEquals(new RGB(0.25, 0.5, 0), lt.getKrg());
        assertEquals(new RGB(0, 0, 0.5), lt.getKtl());
        assertEquals(new RGB(0, 0, 0.5), lt.getKtg());
        assertEquals(7, lt.getNs(), "ns = 7.9 is its integer part");
        assertEquals(2, lt.getNt());
        assertInstanceOf(t.getClass(), READER.read(texture(name, "", "").replace("raja.test.", ""), "t.raj",
                Object.class), "the short name");
        // a negative step and a step of 0 are allowed, as in the original
        Texture zero = READER.read(texture(name, "step", "  step = 0\n"), "t.raj", Texture.class);
        assertEquals(new RGB(0, 0, 1), zero.getLocalTexture(new Point3D(0.5, 0.5, 0)).getKd());
        READER.read(texture(name, "step", "  step = -2.5\n"), "t.raj", Texture.class);
    }

    @ParameterizedTest
    @ValueSource(strings = {"kdUn", "kdDeux", "kr", "kt", "ns", "nt", "step", "x", "y"})
    void everyFieldOfTheCellTexturesIsRequired(String field) {
        for (String name : List.of("HamierTexture", "MamierTexture")) {
            assertError(texture(name, field, ""), Object.class, "1:1",
                    "raja.test." + name + " is missing required field '" + field + "'");
        }
    }

    @ParameterizedTest
    @ValueSource(strings = {"kdUn", "kdDeux", "kr", "kt"})
    void aPlainNumberIsNotAColourHere(String field) {
        for (String name : List.of("HamierTexture", "MamierTexture")) {
            String text = texture(name, field, "  " + field + " = 0.5\n");
            assertError(text, Object.class, at(text, "0.5\n", text.indexOf(field + " = 0.5")),
                    "field '" + field + "' of raja.test." + name + " expects");
        }
    }

    @Test
    void wrongKindsAndBadValuesAreRefusedWhereTheyAre() {
        String objectStep = texture("HamierTexture", "step", "  step = raja.RGB { 1 ; 1 ; 1 }\n");
        assertError(objectStep, Object.class, at(objectStep, "raja.RGB { 1 ; 1"),
                "field 'step' of raja.test.HamierTexture expects a number");
        String negative = texture("MamierTexture", "ns", "  ns = -3\n");
        assertError(negative, Object.class, at(negative, "-3"), "invalid raja.test.MamierTexture", "ns");
        String badColour = texture("MamierTexture", "kdUn", "  kdUn = raja.RGB { -1 ; 0 ; 0 }\n");
        assertError(badColour, Object.class, at(badColour, "raja.RGB { -1"), "raja.RGB components must be finite");
        String unknown = texture("HamierTexture", "", "  z = 1\n");
        assertError(unknown, Object.class, at(unknown, "z = 1"), "unknown field 'z' of raja.test.HamierTexture");
    }

    @Test
    void theNewTypesRoundTrip() {
        StereoCamera c1 = READER.read(camera("  cross = 1 pixelwidth = 4\n"), "t.raj", StereoCamera.class);
        String written = WRITER.write(c1);
        assertTrue(written.startsWith("raja.renderer.StereoCamera"), written);
        assertTrue(!written.contains("cross") && !written.contains("pixelwidth"), "ignored fields are not written");
        StereoCamera c2 = READER.read(written, "w.raj", StereoCamera.class);
        assertEquals(c1.getOrigin(), c2.getOrigin());
        assertEquals(c1.getDirection(), c2.getDirection());
        assertEquals(c1.getStep(), c2.getStep());
        assertEquals(WRITER.toNode(c1), WRITER.toNode(c2));
        for (String name : List.of("HamierTexture", "MamierTexture")) {
            String text = texture(name, "kt", "  kt = @k\n").replace("kdDeux = raja.RGB {", "kdDeux = raja.RGB (@k) {");
            Texture t1 = READER.read(text, "t.raj", Texture.class);
            String w = WRITER.write(t1);
            assertTrue(w.startsWith("raja.test." + name), w);
            Texture t2 = READER.read(w, "w.raj", Texture.class);
            assertEquals(WRITER.toNode(t1), WRITER.toNode(t2));
            LocalTexture l2 = t2.getLocalTexture(new Point3D(-9, 3, 0));
            assertSame(l2.getKd(), l2.getKtg(), "the shared colour stays shared");
            assertEquals(7, l2.getNs());
        }
    }
}
