package org.raja.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.form.BasicForm;
import org.raja.form.Sphere;
import org.raja.golden.Conformance;
import org.raja.scene.HorizontalCamera;
import org.raja.scene.Scene;
import org.raja.solid.Aggregate;
import org.raja.solid.BasicSolid;
import org.raja.solid.Solid;
import org.raja.texture.DamierTexture;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.texturedform.Union;
import org.raja.volume.IsotropicVolume;

/**
 * Writing objects back in the Raja object notation: read → write → read gives an equal
 * scene, the text is parseable, and sharing through labels survives.
 */
class SceneWriterTest {

    private static final SceneReader READER = SceneReader.standard();
    private static final SceneWriter WRITER = SceneWriter.standard();

    private static final String WRITER_BUG = "suspected bug: SceneWriter's first (counting) pass returns null nodes, "
            + "and ObjectWriter.list/graph wrap them in ListNode/Edge, which reject null: toNode/write throw "
            + "NullPointerException for any object holding a list (every World, Aggregate, Union, Intersection)";

    private static final String NORMALISE_BUG = "suspected bug: Plane, Cylinder, Cone and DirectionalLightSource "
            + "keep only their normalised vector and the writer writes that; reading it back normalises again, and "
            + "Vector3D.normalize (x / sqrt(x*x + y*y + z*z)) is not idempotent, so slanted directions change in the "
            + "last bit at each read -> write -> read";

    private static final String ROUND_TRIP_BUGS = WRITER_BUG + "; once that is fixed, scenes with slanted "
            + "directions (csg.raj's directional light, several project scenes) still differ: " + NORMALISE_BUG;

    /** read → write → read, asserting along the way that the written text parses. */
    private static <T> T roundTrip(T value, Class<T> type) {
        String text = WRITER.write(value);
        SceneNode parsed = SceneParser.parse(text, "written.raj");
        assertEquals(WRITER.toNode(value), parsed, "the text is what toNode gives");
        return READER.read(text, "written.raj", type);
    }

    private static void assertRoundTripEqual(Scene s1, String what) {
        String text = WRITER.write(s1);
        Scene s2 = READER.read(text, what + " (written)");
        assertEquals(WRITER.toNode(s1), WRITER.toNode(s2), what);
        assertEquals(SceneReaderTest.fingerprint(s1), SceneReaderTest.fingerprint(s2), what);
        assertNotSame(s1.getWorld().getSolid(), s2.getWorld().getSolid());
    }

    private static int count(String text, String regex) {
        Matcher m = Pattern.compile(regex).matcher(text);
        int n = 0;
        while (m.find()) {
            n++;
        }
        return n;
    }

    // ------------------------------------------------------------------ whole scenes

    @ParameterizedTest
    @ValueSource(strings = {"nested.raj", "csg.raj", "transparency.raj"})
    @Conformance
    void sharedScenesRoundTripToAnEqualScene(String name) {
        assertRoundTripEqual(READER.read(SceneReaderTest.original(name)), name);
    }

    @TestFactory
    Stream<DynamicTest> projectScenesRoundTripToAnEqualScene() {
        return SceneReaderTest.rajFiles(SceneReaderTest.projectScenes()).stream().map(p -> DynamicTest.dynamicTest(
                p.getFileName().toString(), () -> assertRoundTripEqual(READER.read(p), p.toString())));
    }

    @Test
    @Conformance
    void writtenTextOfASharedSceneParsesAndNamesTheOriginalClasses() {
        Scene s = READER.read(SceneReaderTest.original("nested.raj"));
        String text = WRITER.write(s);
        SceneNode root = SceneParser.parse(text, "nested-written.raj");
        ObjectNode top = assertInstanceOf(ObjectNode.class, root);
        assertEquals("raja.renderer.Scene", top.className());
        assertTrue(text.contains("raja.shape.Aggregate"), text);
        assertTrue(text.contains("raja.shape.BasicSolid (@glass)"), text);
        assertTrue(text.contains("@water >> @glass"), text);
        assertTrue(text.contains("@bubble >> @water"), text);
        assertTrue(text.contains("@bubble >> @glass"), text);
        // and reading it gives the labels and priorities back, between the very members
        Aggregate a = (Aggregate) READER.read(text, "w.raj").getWorld().getSolid();
        List<Solid> m = a.getSolids();
        assertEquals(List.of("glass", "water", "bubble"),
                List.of(m.get(1).getLabel(), m.get(2).getLabel(), m.get(3).getLabel()));
        assertTrue(a.getPriorities().hasEdge(m.get(2), m.get(1)));
        assertTrue(a.getPriorities().hasEdge(m.get(3), m.get(2)));
        assertTrue(a.getPriorities().hasEdge(m.get(3), m.get(1)));
        assertEquals(3, a.getPriorities().getEdges().size());
    }

    @Test
    @Conformance
    void transparencyKeepsItsSharedColoursThroughTheRoundTrip() {
        Scene s1 = READER.read(SceneReaderTest.original("transparency.raj"));
        Scene s2 = READER.read(WRITER.write(s1), "w.raj");
        DamierTexture floor = (DamierTexture) ((BasicTexturedForm) ((BasicSolid) ((Aggregate) s2.getWorld()
                .getSolid()).getSolids().get(0)).getTexturedForm()).getTextureIn();
        assertSame(floor.getKdDeux(), floor.getKr());
        assertSame(floor.getKdDeux(), floor.getKt());
        assertSame(floor.getKdUn(), s2.getWorld().getLights().get(0).getMax());
    }

    @Test
    void aFormUsedTwiceIsOneObjectAfterTheRoundTrip() {
        String text = "raja.shape.Union { texturedForms = [\n"
                + "  raja.shape.BasicTexturedForm { form = raja.shape.Sphere (@ball) { center = raja.Point3D"
                + " { 0 ; 0 ; 0 } radius = 1 }\n"
                + "    texture = raja.shape.PlainTexture (@t) { localTexture = raja.shape.LocalTexture { kd = 1 } } },\n"
                + "  raja.shape.BasicTexturedForm { form = @ball texture = @t }\n"
                + "] }";
        Union u1 = READER.read(text, "t.raj", Union.class);
        BasicTexturedForm a1 = (BasicTexturedForm) u1.getTexturedForms().get(0);
        BasicTexturedForm b1 = (BasicTexturedForm) u1.getTexturedForms().get(1);
        assertSame(a1.getForm(), b1.getForm(), "the file's sharing");
        Union u2 = roundTrip(u1, Union.class);
        BasicTexturedForm a2 = (BasicTexturedForm) u2.getTexturedForms().get(0);
        BasicTexturedForm b2 = (BasicTexturedForm) u2.getTexturedForms().get(1);
        assertSame(a2.getForm(), b2.getForm(), "the form is still one object");
        assertSame(a2.getTextureIn(), b2.getTextureIn(), "the texture is still one object");
        assertNotSame(a1.getForm(), a2.getForm());
        assertEquals(1, count(WRITER.write(u1), "raja\\.shape\\.Sphere"), "the form is written once");
    }

    @Test
    @Conformance
    void writeToAFileReplacesItWholeAndReadsBack(@TempDir Path dir) throws IOException {
        Scene s = READER.read(SceneReaderTest.original("csg.raj"));
        Path f = dir.resolve("out.raj");
        Files.writeString(f, "old content");
        WRITER.write(s, f);
        String text = Files.readString(f, StandardCharsets.UTF_8);
        assertTrue(text.startsWith("raja.renderer.Scene"), text);
        assertEquals(WRITER.toNode(s), WRITER.toNode(READER.read(f)));
        try (Stream<Path> left = Files.list(dir)) {
            assertEquals(List.of(f), left.toList(), "no temporary file is left behind");
        }
    }

    // ------------------------------------------------------------------ objects without lists

    @Test
    void aSphereRoundTripsWithExactNumbers() {
        Sphere s1 = READER.read("Sphere { center = Point3D { 1e-9 ; -2.5E12 ; 0.1 } radius = 0.3333333333333333 }",
                "t.raj", Sphere.class);
        Sphere s2 = roundTrip(s1, Sphere.class);
        assertNotSame(s1, s2);
        assertEquals(1e-9, s2.getCenter().getX());
        assertEquals(-2.5e12, s2.getCenter().getY());
        assertEquals(0.1, s2.getCenter().getZ());
        assertEquals(0.3333333333333333, s2.getRadius());
        assertEquals(WRITER.toNode(s1), WRITER.toNode(s2));
    }

    @Test
    void slantedDirectionsRoundTripUnchanged() {
        String[] texts = {
            "raja.shape.Plane { origin = raja.Point3D { 0 ; 0 ; 0 } normal = raja.Vector3D { 0.3 ; -0.5 ; -1 } }",
            "raja.shape.Cylinder { origin = raja.Point3D { 0 ; 0 ; 0 } direction = raja.Vector3D { 1 ; 1.7 ; 0 }"
                    + " radius = 1 }",
            "raja.shape.Cone { origin = raja.Point3D { 0 ; 0 ; 0 } direction = raja.Vector3D { 1 ; 1.7 ; 0 }"
                    + " angle = 0.3 }",
            "raja.light.DirectionalLightSource { direction = raja.Vector3D { 0.3 ; -0.5 ; -1.0 } }",
        };
        for (String text : texts) {
            Object once = READER.read(text, "t.raj", Object.class);
            Object twice = READER.read(WRITER.write(once), "w.raj", Object.class);
            assertEquals(WRITER.toNode(once), WRITER.toNode(twice), text);
        }
    }

    @Test
    void axisAlignedDirectionsRoundTripUnchanged() {
        String[] texts = {
            "raja.shape.Plane { origin = raja.Point3D { 0 ; 0 ; -1.6 } normal = raja.Vector3D { 0 ; 0 ; 3 } }",
            "raja.shape.Cylinder { origin = raja.Point3D { 3 ; -3 ; 0 } direction = raja.Vector3D { 0 ; 0 ; 1 }"
                    + " radius = 0.8 }",
            "raja.shape.Cone { origin = raja.Point3D { 4 ; -0.5 ; 2.2 } direction = raja.Vector3D { 0 ; -2 ; 0 }"
                    + " angle = 0.35 }",
            "raja.light.DirectionalLightSource { direction = raja.Vector3D { -4 ; 0 ; 0 } light = raja.RGB"
                    + " { 0.3 ; 0.3 ; 0.35 } }",
        };
        for (String text : texts) {
            Object once = READER.read(text, "t.raj", Object.class);
            Object twice = roundTrip(once, Object.class);
            assertEquals(WRITER.toNode(once), WRITER.toNode(twice), text);
            assertNotSame(once, twice);
        }
    }

    @Test
    void negativeZeroAndExtremeNumbersRoundTrip() {
        // The largest magnitude a scene accepts is 1e100 (ObjectReader.MAX_MAGNITUDE).
        Point3D p1 = new Point3D(-0.0, Double.MIN_VALUE, -ObjectReader.MAX_MAGNITUDE);
        Point3D p2 = roundTrip(p1, Point3D.class);
        assertEquals(Double.doubleToRawLongBits(-0.0), Double.doubleToRawLongBits(p2.getX()));
        assertEquals(Double.MIN_VALUE, p2.getY());
        assertEquals(-ObjectReader.MAX_MAGNITUDE, p2.getZ());
        // Beyond it, the written text is refused when read back, with the position.
        String text = WRITER.write(new Point3D(0, 0, -Double.MAX_VALUE));
        SceneException e = assertThrows(SceneException.class, () -> READER.read(text, "big.raj", Point3D.class));
        assertTrue(e.getMessage().startsWith("big.raj:1:") && e.getMessage().contains("out of range"), e.getMessage());
    }

    @Test
    void writerUsesTheQualifiedOriginalNames() {
        Sphere s = READER.read("Sphere { center = Point3D { 1 ; 2 ; 3 } radius = 4 }", "t.raj", Sphere.class);
        String text = WRITER.write(s);
        assertTrue(text.startsWith("raja.shape.Sphere"), text);
        assertTrue(text.contains("raja.Point3D"), text);
        ObjectNode n = assertInstanceOf(ObjectNode.class, WRITER.toNode(s));
        assertEquals("raja.shape.Sphere", n.className());
        assertEquals(4.0, ((NumberNode) n.value("radius")).value());
    }

    @Test
    void sharedColoursStayOneObjectAndAreWrittenOnce() {
        String text = "raja.shape.LocalTexture { kd = raja.RGB { 0.5 ; 0.5 ; 0.5 }\n"
                + "  krl = raja.RGB (@grey) { 0.2 ; 0.3 ; 0.4 } krg = @grey\n"
                + "  ktl = raja.RGB { 0.2 ; 0.3 ; 0.4 } ktg = raja.RGB { 0.1 ; 0.1 ; 0.1 } ns = 12 nt = 3 }";
        LocalTexture t1 = READER.read(text, "t.raj", LocalTexture.class);
        assertSame(t1.getKrl(), t1.getKrg());
        String written = WRITER.write(t1);
        LocalTexture t2 = roundTrip(t1, LocalTexture.class);
        assertSame(t2.getKrl(), t2.getKrg(), "sharing survives the round trip");
        assertNotSame(t2.getKrl(), t2.getKtl(), "an equal colour that was not shared stays distinct");
        assertEquals(t1, t2);
        assertEquals(4, count(written, "raja\\.RGB"), "the shared colour is written once: " + written);
        assertEquals(1, count(written, "\\(@\\w+\\)"), "one label definition: " + written);
        assertEquals(2, count(written, "@\\w+"), "one definition and one reference: " + written);
    }

    @Test
    void sharedColoursOfADamierTextureRoundTrip() {
        DamierTexture d1 = READER.read("raja.test.DamierTexture { kdUn = raja.RGB { 1 ; 1 ; 1 }"
                + " kdDeux = raja.RGB (@k) { 0 ; 0 ; 0 } kr = @k kt = @k ns = 1 nt = 1 step = 25 x = 0.5 y = -2 }",
                "t.raj", DamierTexture.class);
        DamierTexture d2 = roundTrip(d1, DamierTexture.class);
        assertSame(d2.getKdDeux(), d2.getKr());
        assertSame(d2.getKdDeux(), d2.getKt());
        assertNotSame(d2.getKdUn(), d2.getKdDeux());
        assertEquals(25.0, d2.getStep());
        assertEquals(0.5, d2.getX());
        assertEquals(-2.0, d2.getY());
        assertEquals(WRITER.toNode(d1), WRITER.toNode(d2));
    }

    @Test
    void colourVariantIsWrittenAsColours() {
        LocalTexture t1 = READER.read("LocalTexture { color = RGB { 1 ; 0.5 ; 0.25 } kd = 0.5 krl = 0.2 ns = 7 }",
                "t.raj", LocalTexture.class);
        LocalTexture t2 = roundTrip(t1, LocalTexture.class);
        assertEquals(new RGB(0.5, 0.25, 0.125), t2.getKd());
        assertEquals(RGB.grey(0.2), t2.getKrl());
        assertEquals(7, t2.getNs());
        assertEquals(t1, t2);
    }

    @Test
    void texturedFormWithOneTextureOrTwo() {
        String sphere = "raja.shape.Sphere { center = raja.Point3D { 0 ; 0 ; 0 } radius = 1 }";
        String plain = "raja.shape.PlainTexture { localTexture = raja.shape.LocalTexture { kd = 0.5 } }";
        String other = "raja.shape.PlainTexture { localTexture = raja.shape.LocalTexture { kd = 0.7 } }";
        BasicTexturedForm one = READER.read("raja.shape.BasicTexturedForm { form = " + sphere + " texture = " + plain
                + " }", "t.raj", BasicTexturedForm.class);
        ObjectNode n1 = (ObjectNode) WRITER.toNode(one);
        assertTrue(n1.fields().containsKey("texture"), n1.toString());
        assertTrue(!n1.fields().containsKey("textureIn") && !n1.fields().containsKey("textureOut"), n1.toString());
        BasicTexturedForm one2 = roundTrip(one, BasicTexturedForm.class);
        assertSame(one2.getTextureIn(), one2.getTextureOut());

        BasicTexturedForm two = READER.read("raja.shape.BasicTexturedForm { form = " + sphere + " textureIn = " + plain
                + " textureOut = " + other + " }", "t.raj", BasicTexturedForm.class);
        ObjectNode n2 = (ObjectNode) WRITER.toNode(two);
        assertTrue(n2.fields().containsKey("textureIn") && n2.fields().containsKey("textureOut"), n2.toString());
        BasicTexturedForm two2 = roundTrip(two, BasicTexturedForm.class);
        assertNotSame(two2.getTextureIn(), two2.getTextureOut());
        assertEquals(RGB.grey(0.5), ((PlainTexture) two2.getTextureIn()).getLocalTexture().getKd());
        assertEquals(RGB.grey(0.7), ((PlainTexture) two2.getTextureOut()).getLocalTexture().getKd());
        assertNotEquals(WRITER.toNode(one), WRITER.toNode(two));
    }

    @Test
    void solidKeepsItsLabelAndVolume() {
        BasicSolid s1 = READER.read("BasicSolid (@glass) { texturedForm = BasicTexturedForm { form = Sphere {"
                + " center = Point3D { 0 ; 0 ; 0 } radius = 1 } texture = PlainTexture { localTexture = LocalTexture"
                + " { kd = 1 } } } volume = IsotropicVolume { 1.5 } }", "t.raj", BasicSolid.class);
        String text = WRITER.write(s1);
        assertTrue(text.startsWith("raja.shape.BasicSolid (@glass)"), text);
        BasicSolid s2 = roundTrip(s1, BasicSolid.class);
        assertEquals("glass", s2.getLabel());
        assertEquals(1.5, ((IsotropicVolume) s2.getVolume()).getIndex());
    }

    @Test
    void cameraRoundTrips() {
        HorizontalCamera c1 = READER.read("HorizontalCamera { origin = Point3D { -6 ; 0 ; 1.2 } direction = Vector3D"
                + " { 1 ; 0 ; -0.2 } focal = 2.2 screenWidth = 2 screenHeight = 1.5 pixelWidth = 7 }", "t.raj",
                HorizontalCamera.class);
        HorizontalCamera c2 = roundTrip(c1, HorizontalCamera.class);
        assertEquals(c1.getOrigin(), c2.getOrigin());
        assertEquals(c1.getDirection(), c2.getDirection());
        assertEquals(2.2, c2.getFocal());
        assertEquals(2.0, c2.getScreenWidth());
        assertEquals(1.5, c2.getScreenHeight());
        assertTrue(!WRITER.write(c1).contains("pixelWidth"), "the ignored field is not written");
    }

    @Test
    void positionalObjectsAreWrittenPositionally() {
        IsotropicVolume v = READER.read("IsotropicVolume { 1.33 }", "t.raj", IsotropicVolume.class);
        ObjectNode n = assertInstanceOf(ObjectNode.class, WRITER.toNode(v));
        assertTrue(n.isPositional());
        assertEquals(1, n.numbers().size());
        assertEquals(1.33, n.numbers().get(0).value());
        assertEquals(1.33, roundTrip(v, IsotropicVolume.class).getIndex());
    }

    @Test
    void objectsOfUnregisteredClassesAreRefused() {
        BasicForm stranger = new BasicForm() {
            @Override
            public int roots(double ox, double oy, double oz, double dx, double dy, double dz, double[] out) {
                return 0;
            }

            @Override
            public org.raja.Vector3D normal(double x, double y, double z) {
                return new org.raja.Vector3D(0, 0, 1);
            }

            @Override
            protected boolean closedContains(double x, double y, double z) {
                return false;
            }

            @Override
            protected boolean openContains(double x, double y, double z) {
                return false;
            }
        };
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> WRITER.toNode(stranger));
        assertTrue(e.getMessage().contains("no scene type writes"), e.getMessage());
        BasicTexturedForm holder = new BasicTexturedForm(stranger, new PlainTexture(LocalTexture.diffuse(RGB.WHITE)));
        assertThrows(IllegalArgumentException.class, () -> WRITER.write(holder));
        assertThrows(NullPointerException.class, () -> WRITER.toNode(null));
    }
}
