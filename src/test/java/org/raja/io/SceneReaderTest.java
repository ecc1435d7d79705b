package org.raja.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.CyclicBarrier;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.DisplayName;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Vector3D;
import org.raja.form.BasicForm;
import org.raja.form.Cone;
import org.raja.form.Cylinder;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.golden.Conformance;
import org.raja.light.DirectionalLightSource;
import org.raja.light.LightSource;
import org.raja.light.PointLightSource;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.scene.HorizontalCamera;
import org.raja.scene.Scene;
import org.raja.scene.StereoCamera;
import org.raja.scene.World;
import org.raja.solid.Aggregate;
import org.raja.solid.BasicSolid;
import org.raja.solid.Solid;
import org.raja.texture.DamierTexture;
import org.raja.texture.HamierTexture;
import org.raja.texture.LocalTexture;
import org.raja.texture.MamierTexture;
import org.raja.texture.PlainTexture;
import org.raja.texture.Texture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.texturedform.Complement;
import org.raja.texturedform.Intersection;
import org.raja.texturedform.TexturedForm;
import org.raja.texturedform.Union;
import org.raja.volume.IsotropicVolume;

/**
 * The binding of parsed scene files to the library's classes: the original scenes load
 * unchanged and mean what they say, every kind of error is reported at its position with a
 * message saying what was expected and found, and the extensions behave as documented.
 */
class SceneReaderTest {

    private static final SceneReader READER = SceneReader.standard();

    // ------------------------------------------------------------------ helpers

    static Path shared() {
        return Path.of(System.getProperty("raja.shared", "../shared"));
    }

    static Path original(String name) {
        return shared().resolve("scenes").resolve("original").resolve(name);
    }

    /** The project's own scenes directory (may be missing, empty, or still being filled). */
    static Path projectScenes() {
        return Path.of(System.getProperty("basedir", ".")).resolve("scenes");
    }

    /**
     * Every .raj file under a directory (subdirectories included) that exists now, sorted; none
     * when the directory is missing.
     */
    static List<Path> rajFiles(Path dir) {
        List<Path> out = new ArrayList<>();
        if (!Files.isDirectory(dir)) {
            return out;
        }
        try (Stream<Path> s = Files.walk(dir)) {
            s.filter(p -> p.getFileName().toString().endsWith(".raj") && Files.isRegularFile(p)).sorted()
                    .forEach(out::add);
        } catch (IOException e) {
            throw new AssertionError("cannot list " + dir, e);
        }
        return out;
    }

    static Scene readOriginal(String name) {
        return READER.read(original(name));
    }

    static <T> T read(String text, Class<T> type) {
        return READER.read(text, "t.raj", type);
    }

    /** The 1-based "line:column" of the first occurrence of {@code needle} in {@code text}. */
    static String at(String text, String needle) {
        return at(text, needle, 0);
    }

    /** The 1-based "line:column" of {@code needle} in {@code text}, searching from {@code from}. */
    static String at(String text, String needle, int from) {
        int i = text.indexOf(needle, from);
        if (i < 0) {
            throw new IllegalArgumentException("no " + needle + " in the test text");
        }
        int line = 1;
        int col = 1;
        for (int k = 0; k < i; k++) {
            if (text.charAt(k) == '\n') {
                line++;
                col = 1;
            } else {
                col++;
            }
        }
        return line + ":" + col;
    }

    /**
     * Asserts that reading fails with a message {@code t.raj:WHERE: ...} holding every fragment,
     * and that the exception's own fields agree with the prefix.
     */
    static SceneException assertError(String text, Class<?> type, String where, String... fragments) {
        SceneException e = assertThrows(SceneException.class, () -> READER.read(text, "t.raj", type));
        String m = e.getMessage();
        assertTrue(m.startsWith("t.raj:" + where + ": "), () -> "expected the prefix t.raj:" + where + ": in: " + m);
        assertEquals("t.raj", e.getFile());
        assertEquals(where, e.getLine() + ":" + e.getColumn());
        assertEquals(m, "t.raj:" + where + ": " + e.getDetail());
        for (String f : fragments) {
            assertTrue(m.contains(f), () -> "expected '" + f + "' in: " + m);
        }
        assertFalse(m.contains("Exception"), () -> "a Java exception name leaks into: " + m);
        return e;
    }

    static final String ORIGIN = "raja.Point3D { 0 ; 0 ; 0 }";

    static String sphere(double radius) {
        return "raja.shape.Sphere { center = " + ORIGIN + " radius = " + radius + " }";
    }

    static String solid(String label, String form) {
        return "raja.shape.BasicSolid" + (label == null ? "" : " (@" + label + ")") + " {\n"
                + "  texturedForm = raja.shape.BasicTexturedForm {\n"
                + "    form = " + form + "\n"
                + "    texture = raja.shape.PlainTexture { localTexture = raja.shape.LocalTexture { kd = 0.5 } }\n"
                + "  }\n"
                + "}";
    }

    static String scene(String solid, String lights) {
        return "raja.renderer.Scene {\n"
                + "  world = raja.renderer.World {\n"
                + "    solid = " + solid + "\n"
                + (lights == null ? "" : "    lights = " + lights + "\n")
                + "  }\n"
                + "  camera = raja.renderer.HorizontalCamera {\n"
                + "    origin = raja.Point3D { -5 ; 0 ; 0 }\n"
                + "    direction = raja.Vector3D { 1 ; 0 ; 0 }\n"
                + "    focal = 2 screenWidth = 2 screenHeight = 1.5\n"
                + "  }\n"
                + "}\n";
    }

    static BasicSolid basic(Solid s) {
        return assertInstanceOf(BasicSolid.class, s);
    }

    static BasicTexturedForm btf(Solid s) {
        return assertInstanceOf(BasicTexturedForm.class, basic(s).getTexturedForm());
    }

    static LocalTexture local(Texture t) {
        return assertInstanceOf(PlainTexture.class, t).getLocalTexture();
    }

    static double index(Solid s) {
        return assertInstanceOf(IsotropicVolume.class, basic(s).getVolume()).getIndex();
    }

    static void assertPoint(double x, double y, double z, Point3D p) {
        assertArrayEquals(new double[] {x, y, z}, new double[] {p.getX(), p.getY(), p.getZ()}, 0.0, "point " + p);
    }

    static void assertVector(double x, double y, double z, Vector3D v) {
        assertArrayEquals(new double[] {x, y, z}, new double[] {v.getX(), v.getY(), v.getZ()}, 0.0, "vector " + v);
    }

    static void assertRgb(double r, double g, double b, RGB c) {
        assertArrayEquals(new double[] {r, g, b}, new double[] {c.getRed(), c.getGreen(), c.getBlue()}, 0.0,
                "colour " + c);
    }

    static void assertUnitVector(double x, double y, double z, Vector3D v) {
        double n = Math.sqrt(x * x + y * y + z * z);
        assertArrayEquals(new double[] {x / n, y / n, z / n}, new double[] {v.getX(), v.getY(), v.getZ()}, 1e-12,
                "direction " + v);
    }

    // ------------------------------------------------------------------ the original scenes

    @ParameterizedTest
    @ValueSource(strings = {"nested.raj", "csg.raj", "transparency.raj"})
    @Conformance
    void everyOriginalSceneLoadsUnchanged(String name) throws IOException {
        Path p = original(name);
        assertTrue(Files.isRegularFile(p), "missing shared scene " + p.toAbsolutePath());
        Scene s = READER.read(p);
        assertNotNull(s.getWorld());
        assertInstanceOf(HorizontalCamera.class, s.getCamera());
        assertInstanceOf(Aggregate.class, s.getWorld().getSolid());
        // reading the text gives the same thing as reading the file
        Scene t = READER.read(Files.readString(p, StandardCharsets.UTF_8), name);
        assertEquals(((Aggregate) s.getWorld().getSolid()).getSolids().size(),
                ((Aggregate) t.getWorld().getSolid()).getSolids().size());
    }

    @TestFactory
    @DisplayName("every .raj file in the shared scenes directory loads")
    @Conformance
    Stream<DynamicTest> everySharedRajFileLoads() {
        List<Path> files = rajFiles(original("."));
        assertTrue(files.size() >= 3, "the three original scenes are expected, found " + files);
        return files.stream().map(p -> DynamicTest.dynamicTest(p.getFileName().toString(),
                () -> assertNotNull(READER.read(p).getWorld().getSolid())));
    }

    @TestFactory
    @DisplayName("every .raj file in the project's scenes/ directory loads")
    Stream<DynamicTest> everyProjectSceneLoads() {
        return rajFiles(projectScenes()).stream().map(p -> DynamicTest.dynamicTest(p.getFileName().toString(), () -> {
            Scene s = READER.read(p);
            assertNotNull(s.getWorld().getSolid());
            assertNotNull(s.getCamera());
        }));
    }

    @Test
    @Conformance
    void nestedRajHoldsWhatTheFileSays() {
        Scene s = readOriginal("nested.raj");
        World w = s.getWorld();
        Aggregate a = assertInstanceOf(Aggregate.class, w.getSolid());
        List<Solid> solids = a.getSolids();
        assertEquals(4, solids.size());
        Solid floor = solids.get(0);
        Solid glass = solids.get(1);
        Solid water = solids.get(2);
        Solid bubble = solids.get(3);
        assertNull(floor.getLabel());
        assertEquals("glass", glass.getLabel());
        assertEquals("water", water.getLabel());
        assertEquals("bubble", bubble.getLabel());

        // the priority graph: exactly the three edges of the file, between these very objects
        assertEquals(3, a.getPriorities().getEdges().size());
        assertTrue(a.getPriorities().hasEdge(water, glass));
        assertTrue(a.getPriorities().hasEdge(bubble, water));
        assertTrue(a.getPriorities().hasEdge(bubble, glass));
        assertFalse(a.getPriorities().hasEdge(glass, water));
        assertFalse(a.getPriorities().hasEdge(glass, bubble));

        // volumes
        assertEquals(1.0, index(floor));
        assertEquals(1.5, index(glass));
        assertEquals(1.33, index(water));
        assertEquals(1.0, index(bubble));

        // forms
        Plane plane = assertInstanceOf(Plane.class, btf(floor).getForm());
        assertPoint(0, 0, -1.6, plane.getOrigin());
        assertUnitVector(0, 0, 1, plane.getNormal());
        Sphere gs = assertInstanceOf(Sphere.class, btf(glass).getForm());
        assertPoint(0, 0, 0, gs.getCenter());
        assertEquals(1.5, gs.getRadius());
        Sphere ws = assertInstanceOf(Sphere.class, btf(water).getForm());
        assertPoint(0, 0, -0.2, ws.getCenter());
        assertEquals(1.25, ws.getRadius());
        Sphere bs = assertInstanceOf(Sphere.class, btf(bubble).getForm());
        assertPoint(-0.5, 0.4, 0.5, bs.getCenter());
        assertEquals(0.45, bs.getRadius());

        // textures: one texture both inside and outside; plain numbers are greys
        assertSame(btf(glass).getTextureIn(), btf(glass).getTextureOut());
        LocalTexture gt = local(btf(glass).getTextureIn());
        assertRgb(0.02, 0.02, 0.02, gt.getKd());
        assertRgb(0.8, 0.8, 0.8, gt.getKrl());
        assertRgb(0.05, 0.05, 0.05, gt.getKrg());
        assertRgb(0, 0, 0, gt.getKtl());
        assertRgb(0.9, 0.9, 0.9, gt.getKtg());
        assertEquals(60, gt.getNs());
        assertEquals(0, gt.getNt());
        LocalTexture wt = local(btf(water).getTextureIn());
        assertRgb(0.7, 0.85, 0.95, wt.getKtg());
        assertEquals(40, wt.getNs());

        DamierTexture d = assertInstanceOf(DamierTexture.class, btf(floor).getTextureIn());
        assertRgb(1, 1, 1, d.getKdUn());
        assertRgb(0.1, 0.1, 0.1, d.getKdDeux());
        assertSame(d.getKr(), d.getKt(), "@black is one object");
        assertRgb(0, 0, 0, d.getKr());
        assertEquals(1, d.getNs());
        assertEquals(1, d.getNt());
        assertEquals(0.5, d.getStep());

        // world and camera
        assertEquals(1, w.getLights().size());
        PointLightSource l = assertInstanceOf(PointLightSource.class, w.getLights().get(0));
        assertPoint(-6, 5, 8, l.getOrigin());
        assertRgb(1, 1, 1, l.getMax());
        assertRgb(0.25, 0.35, 0.5, w.getBackgroundLight());
        assertRgb(0.1, 0.1, 0.1, w.getAmbiantLight());
        assertEquals(1.0, assertInstanceOf(IsotropicVolume.class, w.getAmbiantVolume()).getIndex());
        HorizontalCamera c = assertInstanceOf(HorizontalCamera.class, s.getCamera());
        assertPoint(-6, 0, 1.2, c.getOrigin());
        assertVector(1, 0, -0.2, c.getDirection());
        assertEquals(2.2, c.getFocal());
        assertEquals(2.0, c.getScreenWidth());
        assertEquals(1.5, c.getScreenHeight());
    }

    @Test
    @Conformance
    void transparencyRajSharesLabelledObjects() {
        Scene s = readOriginal("transparency.raj");
        Aggregate a = assertInstanceOf(Aggregate.class, s.getWorld().getSolid());
        List<Solid> solids = a.getSolids();
        assertEquals(21, solids.size(), "a checkered plane and 20 spheres");
        assertTrue(a.getPriorities().getEdges().isEmpty());

        DamierTexture floor = assertInstanceOf(DamierTexture.class, btf(solids.get(0)).getTextureIn());
        // kdDeux = raja.RGB (@raja.RGB_1b22fb1e) {...}, kr = @raja.RGB_1b22fb1e, kt = @raja.RGB_1b22fb1e
        assertSame(floor.getKdDeux(), floor.getKr());
        assertSame(floor.getKdDeux(), floor.getKt());
        assertNotSame(floor.getKdUn(), floor.getKdDeux());
        assertEquals(25.0, floor.getStep());
        assertEquals(0.0, index(solids.get(0)), "the floor's volume is IsotropicVolume { 0.0 }");

        // the white of the floor (@raja.RGB_edb2fb1e) is the very colour of the light, 420 lines later
        PointLightSource light = assertInstanceOf(PointLightSource.class, s.getWorld().getLights().get(0));
        assertSame(floor.getKdUn(), light.getMax());
        assertPoint(150, 0, 150, light.getOrigin());

        for (int i = 1; i < solids.size(); i++) {
            Solid sp = solids.get(i);
            assertInstanceOf(Sphere.class, btf(sp).getForm());
            assertEquals(4.0, ((Sphere) btf(sp).getForm()).getRadius());
            assertEquals(1.5, index(sp));
            LocalTexture t = local(btf(sp).getTextureIn());
            assertSame(t.getKrl(), t.getKrg(), "krl and krg share a label in sphere " + i);
            assertSame(t.getKtl(), t.getKtg(), "ktl and ktg share a label in sphere " + i);
        }
        // different labels give different objects, even with equal values
        LocalTexture t1 = local(btf(solids.get(1)).getTextureIn());
        LocalTexture t2 = local(btf(solids.get(2)).getTextureIn());
        assertNotSame(t1.getKrl(), t2.getKrl());
        assertRgb(0, 0.6, 1, s.getWorld().getBackgroundLight());
        assertEquals(6.5, ((HorizontalCamera) s.getCamera()).getFocal());
    }

    @Test
    @Conformance
    void csgRajHoldsItsCompositesAndSharedTextures() {
        Scene s = readOriginal("csg.raj");
        Aggregate a = assertInstanceOf(Aggregate.class, s.getWorld().getSolid());
        List<Solid> solids = a.getSolids();
        assertEquals(5, solids.size(), "floor, union, sphere shell, capped cylinder, capped cone");
        assertTrue(a.getPriorities().getEdges().isEmpty());
        assertInstanceOf(Plane.class, btf(solids.get(0)).getForm());

        Union u = assertInstanceOf(Union.class, basic(solids.get(1)).getTexturedForm());
        assertEquals(2, u.getTexturedForms().size());
        BasicTexturedForm u1 = assertInstanceOf(BasicTexturedForm.class, u.getTexturedForms().get(0));
        BasicTexturedForm u2 = assertInstanceOf(BasicTexturedForm.class, u.getTexturedForms().get(1));
        assertSame(u1.getTextureIn(), u2.getTextureIn(), "@red");
        assertSame(u1.getTextureIn(), u1.getTextureOut());
        assertNotSame(u1.getForm(), u2.getForm());
        assertEquals(1.2, ((Sphere) u1.getForm()).getRadius());
        assertEquals(0.9, ((Sphere) u2.getForm()).getRadius());

        Intersection shell = assertInstanceOf(Intersection.class, basic(solids.get(2)).getTexturedForm());
        assertEquals(2, shell.getTexturedForms().size());
        BasicTexturedForm inOut = assertInstanceOf(BasicTexturedForm.class, shell.getTexturedForms().get(0));
        assertNotSame(inOut.getTextureIn(), inOut.getTextureOut(), "textureIn and textureOut differ");
        assertRgb(0.9, 0.8, 0.1, local(inOut.getTextureIn()).getKd());
        assertRgb(0.1, 0.3, 0.9, local(inOut.getTextureOut()).getKd());
        Complement comp = assertInstanceOf(Complement.class, shell.getTexturedForms().get(1));
        Sphere hole = assertInstanceOf(Sphere.class,
                assertInstanceOf(BasicTexturedForm.class, comp.getTexturedForm()).getForm());
        assertPoint(0, -0.6, 0.3, hole.getCenter());

        Intersection cylinder = assertInstanceOf(Intersection.class, basic(solids.get(3)).getTexturedForm());
        assertEquals(3, cylinder.getTexturedForms().size());
        BasicTexturedForm cyl = (BasicTexturedForm) cylinder.getTexturedForms().get(0);
        Cylinder c = assertInstanceOf(Cylinder.class, cyl.getForm());
        assertEquals(0.8, c.getRadius());
        assertPoint(3, -3, 0, c.getOrigin());
        assertUnitVector(0, 0, 1, c.getDirection());
        for (TexturedForm tf : cylinder.getTexturedForms()) {
            assertSame(cyl.getTextureIn(), ((BasicTexturedForm) tf).getTextureIn(), "@green");
        }
        Plane cap = assertInstanceOf(Plane.class, ((BasicTexturedForm) cylinder.getTexturedForms().get(2)).getForm());
        assertUnitVector(0, 0, -1, cap.getNormal());

        Intersection cone = assertInstanceOf(Intersection.class, basic(solids.get(4)).getTexturedForm());
        BasicTexturedForm coneForm = (BasicTexturedForm) cone.getTexturedForms().get(0);
        Cone k = assertInstanceOf(Cone.class, coneForm.getForm());
        assertEquals(0.35, k.getAngle());
        assertPoint(4, -0.5, 2.2, k.getOrigin());
        Texture blue = inOut.getTextureOut();
        for (TexturedForm tf : cone.getTexturedForms()) {
            assertSame(blue, ((BasicTexturedForm) tf).getTextureIn(), "@blue, defined as a textureOut above");
        }

        List<LightSource> lights = s.getWorld().getLights();
        assertEquals(2, lights.size());
        PointLightSource p = assertInstanceOf(PointLightSource.class, lights.get(0));
        assertPoint(-4, 4, 6, p.getOrigin());
        assertRgb(0.8, 0.8, 0.8, p.getMax());
        DirectionalLightSource d = assertInstanceOf(DirectionalLightSource.class, lights.get(1));
        assertUnitVector(0.3, -0.5, -1.0, d.getDirection());
        assertRgb(0.3, 0.3, 0.35, d.getMax());
    }

    // ------------------------------------------------------------------ errors

    @Test
    void unknownClassWithSuggestion() {
        String text = "raja.renderer.Scene {\n  world = raja.renderer.World {\n    solid = raja.shape.Sphre { }\n  }\n}";
        SceneException e = assertError(text, Scene.class, at(text, "raja.shape.Sphre"),
                "unknown class raja.shape.Sphre", "(did you mean raja.shape.Sphere?)");
        assertEquals(3, e.getLine());
    }

    @Test
    void unknownShortClassSuggestsTheQualifiedName() {
        assertError("Spher { }", Object.class, "1:1", "unknown class Spher", "did you mean raja.shape.Sphere?");
    }

    @Test
    void unknownClassWithoutAnyCloseNameHasNoSuggestion() {
        SceneException e = assertError("com.example.Xyzzy { }", Object.class, "1:1", "unknown class com.example.Xyzzy");
        assertFalse(e.getMessage().contains("did you mean"), e.getMessage());
    }

    @Test
    void unknownField() {
        String text = "raja.shape.Sphere {\n  center = " + ORIGIN + "\n  centre = " + ORIGIN + "\n  radius = 1\n}";
        assertError(text, Object.class, at(text, "centre"), "unknown field 'centre' of raja.shape.Sphere",
                "expected one of center, radius");
    }

    @Test
    void missingRequiredField() {
        String text = "\n  raja.shape.Sphere { center = " + ORIGIN + " }";
        assertError(text, Object.class, at(text, "raja.shape.Sphere"),
                "raja.shape.Sphere is missing required field 'radius'");
    }

    @Test
    void missingWorldOfScene() {
        String text = "raja.renderer.Scene { camera = raja.renderer.HorizontalCamera { } }";
        assertError(text, Scene.class, "1:1", "missing required field 'world'");
    }

    @Test
    void emptyFormIsAnErrorAsInTheOriginal() {
        assertError("raja.shape.Sphere { }", Object.class, "1:1", "missing required field");
    }

    @Test
    void numberWhereAnObjectIsExpected() {
        String text = "raja.shape.Sphere { center = 3 radius = 1 }";
        assertError(text, Object.class, at(text, "3"), "field 'center' of raja.shape.Sphere", "expects a Point3D",
                "found the number 3");
    }

    @Test
    void objectOfTheWrongClass() {
        String text = "raja.shape.Sphere { center = raja.Vector3D { 0 ; 0 ; 0 } radius = 1 }";
        assertError(text, Object.class, at(text, "raja.Vector3D"), "field 'center' of raja.shape.Sphere",
                "expects a Point3D", "found an object raja.Vector3D");
    }

    @Test
    void labelOfTheWrongClass() {
        String text = "raja.shape.Intersection { texturedForms = [\n"
                + "  raja.shape.BasicTexturedForm { form = raja.shape.Sphere { center = raja.Point3D (@c) { 0 ; 0 ; 0 }"
                + " radius = 1 }\n"
                + "    texture = raja.shape.PlainTexture { localTexture = raja.shape.LocalTexture { kd = 1 } } },\n"
                + "  raja.shape.BasicTexturedForm { form = @c\n"
                + "    texture = raja.shape.PlainTexture { localTexture = raja.shape.LocalTexture { kd = 1 } } }\n"
                + "] }";
        assertError(text, Object.class, at(text, "@c\n"), "field 'form' of raja.shape.BasicTexturedForm",
                "expects a Form", "found the label @c", "Point3D");
    }

    @Test
    void listWhereAnObjectIsExpected() {
        String text = "raja.shape.Sphere { center = [ " + ORIGIN + " ] radius = 1 }";
        assertError(text, Object.class, at(text, "["), "field 'center' of raja.shape.Sphere", "expects a Point3D",
                "found a list");
    }

    @Test
    void objectWhereAListIsExpected() {
        String text = "raja.shape.Union { texturedForms = raja.shape.Sphere { center = " + ORIGIN + " radius = 1 } }";
        assertError(text, Object.class, at(text, "raja.shape.Sphere"), "field 'texturedForms' of raja.shape.Union",
                "expects a list", "found an object raja.shape.Sphere");
    }

    @Test
    void objectWhereANumberIsExpected() {
        String text = "raja.shape.Sphere { center = " + ORIGIN + " radius = " + ORIGIN + " }";
        assertError(text, Object.class, at(text, "raja.Point3D", text.indexOf("radius")), "field 'radius' of raja.shape.Sphere",
                "expects a number", "found an object raja.Point3D");
    }

    @Test
    void wrongElementOfAList() {
        String text = scene(solid(null, sphere(1)), "[\n  raja.light.PointLightSource { origin = " + ORIGIN + " },\n  7\n]");
        assertError(text, Scene.class, at(text, "7\n]"),
                "element 2 of field 'lights' of raja.renderer.World", "expects a LightSource", "found the number 7");
    }

    @Test
    void wrongTopLevelValue() {
        String text = "  " + sphere(1);
        assertError(text, Scene.class, "1:3", "the top-level value expects a Scene", "found an object raja.shape.Sphere");
    }

    @Test
    void undefinedLabel() {
        String text = "raja.shape.Sphere {\n  center = @nowhere\n  radius = 1\n}";
        assertError(text, Object.class, at(text, "@nowhere"), "undefined label @nowhere");
    }

    @Test
    void labelsAreGlobalToTheFileWhateverTheOrderFieldsAreRead() {
        // The camera's label is used in the world, which the reader binds first.
        String text = "raja.renderer.Scene { camera = raja.renderer.HorizontalCamera { origin = raja.Point3D (@eye) "
                + "{ -5 ; 0 ; 1 } direction = raja.Vector3D { 1 ; 0 ; 0 } focal = 1 screenWidth = 1 screenHeight = 1 } "
                + "world = raja.renderer.World { solid = raja.shape.BasicSolid { texturedForm = "
                + "raja.shape.BasicTexturedForm { form = raja.shape.Sphere { center = raja.Point3D { 0 ; 0 ; 0 } "
                + "radius = 1 } texture = raja.shape.PlainTexture { localTexture = raja.shape.LocalTexture { kd = 1 } } } } "
                + "lights = [ raja.light.PointLightSource { origin = @eye } ] } }";
        org.raja.scene.Scene scene = SceneReader.standard().read(text, "t.raj");
        org.raja.light.PointLightSource light = (org.raja.light.PointLightSource) scene.getWorld().getLights().get(0);
        assertSame(((org.raja.scene.HorizontalCamera) scene.getCamera()).getOrigin(), light.getOrigin());
    }

    @Test
    void aLabelNoObjectDefinesIsAnError() {
        String text = "raja.shape.Sphere { center = @p radius = 1 }";
        assertError(text, Object.class, at(text, "@p"), "undefined label @p");
    }

    @Test
    void anObjectCannotReferToItself() {
        String text = "raja.shape.Complement (@me) { texturedForm = @me }";
        assertError(text, Object.class, at(text, "@me }"), "label @me is used inside the object it labels");
    }

    @Test
    void duplicateLabel() {
        String text = "raja.shape.Union { texturedForms = [\n"
                + "  raja.shape.BasicTexturedForm { form = raja.shape.Sphere { center = raja.Point3D (@p) { 0 ; 0 ; 0 }"
                + " radius = 1 }\n"
                + "    texture = raja.shape.PlainTexture { localTexture = raja.shape.LocalTexture { kd = 1 } } },\n"
                + "  raja.shape.BasicTexturedForm { form = raja.shape.Sphere { center = raja.Point3D (@p) { 1 ; 0 ; 0 }"
                + " radius = 1 }\n"
                + "    texture = raja.shape.PlainTexture { localTexture = raja.shape.LocalTexture { kd = 1 } } }\n"
                + "] }";
        int second = text.indexOf("@p)", text.indexOf("@p)") + 1);
        assertError(text, Object.class, at(text, "@p)", second), "duplicate label @p",
                "(first defined at " + at(text, "@p)") + ")");
    }

    @Test
    void duplicateLabelNamesTheFirstDefinition() {
        String text = "raja.shape.LocalTexture {\n  kd = raja.RGB (@x) { 1 ; 1 ; 1 }\n  krl = raja.RGB (@x) { 0 ; 0 ; 0 }\n}";
        SceneException e = assertThrows(SceneException.class, () -> read(text, Object.class));
        assertEquals(3, e.getLine(), e.getMessage());
        assertTrue(e.getMessage().matches("t\\.raj:3:\\d+: duplicate label @x \\(first defined at 2:\\d+\\)"),
                e.getMessage());
    }

    @Test
    void badNumberComesFromTheParserWithItsPosition() {
        String text = "raja.shape.Sphere {\n  center = " + ORIGIN + "\n  radius = 1.2.3\n}";
        assertError(text, Object.class, at(text, "1.2.3"), "bad number '1.2.3'");
    }

    @Test
    void tooLargeNumberIsABadNumber() {
        String text = "raja.shape.Sphere { center = " + ORIGIN + " radius = 1e999 }";
        assertError(text, Object.class, at(text, "1e999"), "bad number '1e999'");
    }

    @Test
    void unterminatedObject() {
        String text = "raja.shape.Sphere {\n  center = " + ORIGIN + "\n  radius = 1\n";
        assertError(text, Object.class, "4:1", "unterminated object raja.shape.Sphere opened at 1:1");
    }

    @Test
    void unterminatedList() {
        String text = "raja.shape.Union {\n  texturedForms = [\n";
        assertError(text, Object.class, "3:1", "unterminated list opened at " + at(text, "["));
    }

    @Test
    void negativeRadiusPointsAtTheValue() {
        String text = "raja.shape.Sphere {\n  center = " + ORIGIN + "\n  radius =\n      -1 }";
        assertError(text, Object.class, at(text, "-1"), "invalid raja.shape.Sphere", "radius must be positive",
                "-1");
    }

    @Test
    void zeroRadiusPointsAtTheValue() {
        String text = "raja.shape.Cylinder { origin = " + ORIGIN
                + " direction = raja.Vector3D { 0 ; 0 ; 1 } radius = 0 }";
        assertError(text, Object.class, at(text, "0 }", text.indexOf("radius")), "invalid raja.shape.Cylinder",
                "radius must be positive");
    }

    @Test
    void zeroNormalPointsAtTheValue() {
        String text = "raja.shape.Plane {\n  origin = " + ORIGIN + "\n  normal = raja.Vector3D { 0 ; 0 ; 0 }\n}";
        assertError(text, Object.class, at(text, "raja.Vector3D"), "invalid raja.shape.Plane", "normal",
                "length zero");
    }

    @Test
    void zeroDirectionOfCylinderAndConePointsAtTheValue() {
        String cyl = "raja.shape.Cylinder { origin = " + ORIGIN + "\n direction = raja.Vector3D { 0 ; 0 ; 0 } radius = 1 }";
        assertError(cyl, Object.class, at(cyl, "raja.Vector3D"), "invalid raja.shape.Cylinder", "direction");
        String cone = "raja.shape.Cone { origin = " + ORIGIN + "\n direction = raja.Vector3D { 0 ; 0 ; 0 } angle = 0.3 }";
        assertError(cone, Object.class, at(cone, "raja.Vector3D"), "invalid raja.shape.Cone", "direction");
    }

    @Test
    void zeroDirectionOfDirectionalLightPointsAtTheDirection() {
        String text = "raja.light.DirectionalLightSource {\n  direction = raja.Vector3D { 0 ; 0 ; 0 }\n"
                + "  light = raja.RGB { 1 ; 1 ; 1 }\n}";
        assertError(text, Object.class, at(text, "raja.Vector3D"), "invalid raja.light.DirectionalLightSource",
                "direction");
        String noLight = "raja.light.DirectionalLightSource {\n  direction = raja.Vector3D { 0 ; 0 ; 0 }\n}";
        assertError(noLight, Object.class, at(noLight, "raja.Vector3D"), "direction");
    }

    @Test
    void badCameraDirectionPointsAtTheDirection() {
        String zero = "raja.renderer.HorizontalCamera {\n  origin = " + ORIGIN
                + "\n  direction = raja.Vector3D { 0 ; 0 ; 0 }\n  focal = 1 screenWidth = 2 screenHeight = 1\n}";
        assertError(zero, Object.class, at(zero, "raja.Vector3D"), "direction");
        String vertical = zero.replace("{ 0 ; 0 ; 0 }\n  focal", "{ 0 ; 0 ; 1 }\n  focal");
        assertError(vertical, Object.class, at(vertical, "raja.Vector3D"), "direction", "vertical");
    }

    @Test
    void badCameraNumberPointsAtTheValue() {
        String text = "raja.renderer.HorizontalCamera {\n  origin = " + ORIGIN
                + "\n  direction = raja.Vector3D { 1 ; 0 ; 0 }\n  focal = -2 screenWidth = 2 screenHeight = 1\n}";
        assertError(text, Object.class, at(text, "-2"), "invalid raja.renderer.HorizontalCamera", "focal");
    }

    @Test
    void negativeExponentPointsAtTheValue() {
        String text = "raja.shape.LocalTexture {\n  kd = 1\n  ns = -3\n}";
        assertError(text, Object.class, at(text, "-3"), "ns", "-3");
    }

    @Test
    void negativeExponentIsRejected() {
        String text = "raja.shape.LocalTexture {\n  kd = 1\n  ns = -3\n}";
        SceneException e = assertThrows(SceneException.class, () -> read(text, Object.class));
        assertTrue(e.getMessage().startsWith("t.raj:"), e.getMessage());
        assertTrue(e.getMessage().contains("ns"), e.getMessage());
    }

    @ParameterizedTest
    @ValueSource(strings = {"0", "1.5708", "2", "-0.3"})
    void coneAngleOutsideTheOpenRangeIsRejectedAtTheValue(String angle) {
        String text = "raja.shape.Cone { origin = " + ORIGIN + "\n direction = raja.Vector3D { 0 ; 0 ; 1 }\n angle = "
                + angle + " }";
        assertError(text, Object.class, at(text, angle + " }", text.indexOf("angle")), "invalid raja.shape.Cone", "angle",
                "(0, pi/2)");
    }

    @Test
    void coneAngleJustInsideTheRangeIsAccepted() {
        String text = "raja.shape.Cone { origin = " + ORIGIN + " direction = raja.Vector3D { 0 ; 0 ; 1 } angle = 1.57 }";
        assertEquals(1.57, read(text, Cone.class).getAngle());
    }

    @Test
    void negativeRgbComponentIsRejectedAtTheColour() {
        String text = "raja.shape.LocalTexture {\n  kd = raja.RGB { 1 ; -0.5 ; 0 }\n}";
        assertError(text, Object.class, at(text, "raja.RGB"), "raja.RGB", "non-negative", "-0.5");
    }

    @Test
    void negativeGreyIsRejectedAtTheValue() {
        String text = "raja.shape.LocalTexture {\n  krl = -0.25\n}";
        assertError(text, Object.class, at(text, "-0.25"), "field 'krl' of raja.shape.LocalTexture", "-0.25");
    }

    @Test
    void negativeRgbComponentOfALightIsRejected() {
        String text = "raja.light.PointLightSource { origin = " + ORIGIN + "\n  light = raja.RGB { -1 ; 0 ; 0 } }";
        assertError(text, Object.class, at(text, "raja.RGB"), "raja.RGB", "non-negative");
    }

    @Test
    void positionalCountWrong() {
        String text = "raja.shape.Sphere {\n  center = raja.Point3D { 1 ; 2 }\n  radius = 1 }";
        // reported at the body of the point, where the numbers are
        assertError(text, Object.class, at(text, "{ 1 ; 2 }"), "raja.Point3D takes 3 numbers, found 2");
    }

    @Test
    void positionalCountWrongForVolumeAndColour() {
        assertThrowsWith("raja.shape.IsotropicVolume { 1 ; 2 }", "raja.shape.IsotropicVolume takes 1 number, found 2");
        assertThrowsWith("raja.RGB { 1 ; 2 ; 3 ; 4 }", "raja.RGB takes 3 numbers, found 4");
        assertThrowsWith("raja.Vector3D { }", "raja.Vector3D takes 3 numbers, found 0");
    }

    @Test
    void namedFieldInAPositionalObject() {
        String text = "raja.Point3D { x = 1 }";
        assertError(text, Object.class, at(text, "x"), "raja.Point3D takes 3 numbers", "found field 'x'");
    }

    @Test
    void numbersInANamedFieldObject() {
        String text = "raja.shape.Sphere { 1 ; 2 }";
        assertError(text, Object.class, at(text, "1"), "raja.shape.Sphere takes named fields (center, radius)",
                "found a number");
    }

    @Test
    void priorityErrors() {
        String two = "raja.shape.Aggregate { solids = [\n" + solid("a", sphere(1)) + ",\n" + solid("b", sphere(2))
                + "\n]\npriorities = [[ ";
        String self = two + "@a >> @a ]] }";
        assertError(self, Object.class, at(self, "@a >> @a"), "priority of @a over itself");
        String opposite = two + "@a >> @b, @b >> @a ]] }";
        assertError(opposite, Object.class, at(opposite, "@b >> @a"), "opposite priorities");
        String undefined = two + "@a >> @c ]] }";
        assertError(undefined, Object.class, at(undefined, "@c"), "undefined label @c");
        String wrongKind = "raja.shape.Aggregate { solids = [\n" + solid("a", "raja.shape.Sphere { center = raja.Point3D (@p)"
                + " { 0 ; 0 ; 0 } radius = 1 }") + "\n]\n priorities = [[ @a >> @p ]] }";
        assertError(wrongKind, Object.class, at(wrongKind, "@p ]]"), "expects a Solid", "found the label @p");
    }

    @Test
    void manyPrioritiesFromOneSolidAreReadAndTheOppositeOneIsPointedAt() {
        // Each edge is checked by a lookup, not against every edge before it (50,000 edges are
        // timed by hand in docs/reliability.md): the graph is read whole, and an opposite edge at
        // its end is reported where it is written.
        int n = 5_000;
        StringBuilder text = new StringBuilder("raja.shape.Aggregate { solids = [\n").append(solid("hub", sphere(1)));
        StringBuilder edges = new StringBuilder();
        for (int i = 0; i < n; i++) {
            text.append(",\n").append(solid("s" + i, "raja.shape.Sphere { center = raja.Point3D { " + (3 * i + 10)
                    + " ; 0 ; 0 } radius = 1 }"));
            edges.append(i == 0 ? "" : ", ").append("@hub >> @s").append(i);
        }
        text.append("\n]\npriorities = [[ ").append(edges);
        Aggregate a = assertInstanceOf(Aggregate.class, read(text + " ]] }", Object.class));
        assertEquals(n, a.getPriorities().getEdges().size());
        assertTrue(a.getPriorities().hasEdges(a.getSolids().get(0), a.getSolids().subList(1, n + 1)));
        String opposite = text + ", @s" + (n - 1) + " >> @hub ]] }";
        assertError(opposite, Object.class, at(opposite, "@s" + (n - 1) + " >> @hub"),
                "opposite priorities @s" + (n - 1) + " >> @hub and @hub >> @s" + (n - 1));
    }

    @Test
    void priorityCycleIsAcceptedAsTheOriginalAcceptedIt() {
        String text = "raja.shape.Aggregate { solids = [\n" + solid("a", sphere(1)) + ",\n" + solid("b", sphere(2))
                + ",\n" + solid("c", sphere(3)) + "\n]\npriorities = [[ @a >> @b, @b >> @c, @c >> @a ]] }";
        Aggregate a = assertInstanceOf(Aggregate.class, read(text, Object.class));
        assertEquals(3, a.getPriorities().getEdges().size());
    }

    @Test
    void priorityNamingANonMemberIsRejectedWithItsLabel() {
        String text = "raja.shape.Aggregate { solids = [\n raja.shape.Aggregate { solids = [ " + solid("x", sphere(1))
                + " ] },\n" + solid("a", sphere(2)) + "\n]\npriorities = [[ @a >> @x ]] }";
        SceneException e = assertThrows(SceneException.class, () -> read(text, Object.class));
        assertTrue(e.getMessage().startsWith("t.raj:"), e.getMessage());
        assertTrue(e.getMessage().contains("@x"), e.getMessage());
        assertTrue(e.getMessage().contains("not a member"), e.getMessage());
    }

    @Test
    void solidTwiceInAnAggregateIsRejected() {
        String text = "raja.shape.Aggregate { solids = [\n" + solid("a", sphere(1)) + ",\n @a\n] }";
        SceneException e = assertThrows(SceneException.class, () -> read(text, Object.class));
        assertTrue(e.getMessage().contains("@a appears twice"), e.getMessage());
    }

    @Test
    void emptyUnionIsAcceptedAsTheEmptySet() {
        Union u = assertInstanceOf(Union.class, read("raja.shape.Union { texturedForms = [ ] }", Object.class));
        assertEquals(List.of(), u.getTexturedForms());
    }

    @Test
    void basicTexturedFormNeedsATexture() {
        String none = "raja.shape.BasicTexturedForm { form = " + sphere(1) + " }";
        assertError(none, Object.class, "1:1", "missing required field 'texture'", "textureIn", "textureOut");
        String onlyIn = "raja.shape.BasicTexturedForm { form = " + sphere(1)
                + " textureIn = raja.shape.PlainTexture { localTexture = raja.shape.LocalTexture { kd = 1 } } }";
        assertError(onlyIn, Object.class, "1:1", "missing required field 'textureOut'");
    }

    @Test
    void integerOutOfRange() {
        String text = "raja.shape.LocalTexture { ns = 1e10 }";
        assertError(text, Object.class, at(text, "1e10"), "field 'ns' of raja.shape.LocalTexture",
                "expects an integer", "1e10");
    }

    @Test
    void damierStepMustBePositive() {
        String text = "raja.test.DamierTexture {\n step = 0 }";
        assertError(text, Object.class, at(text, "0 }"), "invalid raja.test.DamierTexture", "step");
        assertError("raja.test.DamierTexture { }", Object.class, "1:1", "missing required field 'step'");
    }

    @Test
    void unreadableFileGivesTheFileName(@TempDir Path dir) {
        Path missing = dir.resolve("missing.raj");
        SceneException e = assertThrows(SceneException.class, () -> READER.read(missing));
        assertTrue(e.getMessage().startsWith(missing.toString() + ": "), e.getMessage());
        assertTrue(e.getMessage().contains("cannot read"), e.getMessage());
    }

    @Test
    void errorsOfAFileCarryItsName(@TempDir Path dir) throws IOException {
        Path f = dir.resolve("bad.raj");
        Files.writeString(f, "raja.renderer.Scene {\n\n   world = 12\n}\n");
        SceneException e = assertThrows(SceneException.class, () -> READER.read(f));
        assertEquals(f + ":3:12: field 'world' of raja.renderer.Scene expects a World, found the number 12",
                e.getMessage());
    }

    @Test
    void namesOfJavaClassesAreNotLoaded() {
        assertError("java.lang.Runtime { }", Object.class, "1:1", "unknown class java.lang.Runtime");
        assertError("org.raja.form.Sphere { center = " + ORIGIN + " radius = 1 }", Object.class, "1:1",
                "unknown class org.raja.form.Sphere");
        assertError("java.lang.ProcessBuilder { command = 1 }", Object.class, "1:1", "unknown class");
    }

    private static void assertThrowsWith(String text, String fragment) {
        SceneException e = assertThrows(SceneException.class, () -> read(text, Object.class));
        assertTrue(e.getMessage().startsWith("t.raj:1:"), e.getMessage());
        assertTrue(e.getMessage().contains(fragment), () -> "expected '" + fragment + "' in: " + e.getMessage());
    }

    // ------------------------------------------------------------------ extensions and defaults

    @Test
    void numbersWithExponents() {
        Sphere s = read("raja.shape.Sphere { center = raja.Point3D { 1e-9 ; -2.5E12 ; 3E+2 } radius = 2.5E12 }",
                Sphere.class);
        assertEquals(1e-9, s.getCenter().getX());
        assertEquals(-2.5e12, s.getCenter().getY());
        assertEquals(300.0, s.getCenter().getZ());
        assertEquals(2.5e12, s.getRadius());
    }

    @Test
    void numbersOfTheOriginalForms() {
        Point3D p = read("raja.Point3D { .5 ; 5. ; -.5 }", Point3D.class);
        assertPoint(0.5, 5.0, -0.5, p);
    }

    @Test
    void shortClassNames() {
        Sphere s = read("Sphere { center = Point3D { 1 ; 2 ; 3 } radius = 4 }", Sphere.class);
        assertPoint(1, 2, 3, s.getCenter());
        assertEquals(4, s.getRadius());
        Scene scene = read(scene("BasicSolid { texturedForm = BasicTexturedForm { form = Plane { origin = Point3D"
                + " { 0 ; 0 ; 0 } normal = Vector3D { 0 ; 0 ; 1 } } texture = DamierTexture { step = 1 } } }", null)
                .replace("raja.renderer.", ""), Scene.class);
        assertInstanceOf(Plane.class, btf(scene.getWorld().getSolid()).getForm());
    }

    @Test
    void localTextureDefaults() {
        LocalTexture t = read("raja.shape.LocalTexture { kd = raja.RGB { 0.5 ; 0.25 ; 0.125 } }", LocalTexture.class);
        assertRgb(0.5, 0.25, 0.125, t.getKd());
        assertRgb(0, 0, 0, t.getKrl());
        assertRgb(0, 0, 0, t.getKrg());
        assertRgb(0, 0, 0, t.getKtl());
        assertRgb(0, 0, 0, t.getKtg());
        assertEquals(StandardTypes.DEFAULT_NS, t.getNs());
        assertEquals(0, t.getNt());
    }

    @Test
    void worldDefaults() {
        Scene s = read(scene(solid(null, sphere(1)), null), Scene.class);
        World w = s.getWorld();
        assertTrue(w.getLights().isEmpty());
        assertRgb(0, 0, 0, w.getBackgroundLight());
        assertRgb(0, 0, 0, w.getAmbiantLight());
        assertEquals(1.0, assertInstanceOf(IsotropicVolume.class, w.getAmbiantVolume()).getIndex());
    }

    @Test
    void basicSolidDefaultsToVacuum() {
        BasicSolid s = read(solid(null, sphere(1)), BasicSolid.class);
        assertEquals(1.0, index(s));
        assertNull(s.getLabel());
        BasicSolid g = read(solid("g", sphere(1)).replace("\n}", "\n  volume = raja.shape.IsotropicVolume { 1.5 }\n}"),
                BasicSolid.class);
        assertEquals(1.5, index(g));
        assertEquals("g", g.getLabel());
    }

    @Test
    void lightDefaultsToWhite() {
        PointLightSource l = read("raja.light.PointLightSource { origin = raja.Point3D { 1 ; 2 ; 3 } }",
                PointLightSource.class);
        assertRgb(1, 1, 1, l.getMax());
    }

    @Test
    void aggregateWithoutPriorities() {
        Aggregate a = read("raja.shape.Aggregate { solids = [ " + solid("a", sphere(1)) + " ] }", Aggregate.class);
        assertEquals(1, a.getSolids().size());
        assertTrue(a.getPriorities().getEdges().isEmpty());
    }

    @Test
    void localTextureColourVariant() {
        LocalTexture t = read("raja.shape.LocalTexture { color = raja.RGB { 1 ; 0.5 ; 0.25 } kd = 0.5 krl = 0.2"
                + " krg = 0.3 ktl = 0.4 ktg = 0.6 ns = 7 nt = 3 }", LocalTexture.class);
        assertRgb(0.5, 0.25, 0.125, t.getKd());
        assertRgb(0.2, 0.2, 0.2, t.getKrl());
        assertRgb(0.3, 0.3, 0.3, t.getKrg());
        assertRgb(0.4, 0.4, 0.4, t.getKtl());
        assertRgb(0.6, 0.6, 0.6, t.getKtg());
        assertEquals(7, t.getNs());
        assertEquals(3, t.getNt());
    }

    @Test
    void localTextureColourVariantTakesNumbersOnly() {
        String text = "raja.shape.LocalTexture { color = raja.RGB { 1 ; 1 ; 1 }\n kd = raja.RGB { 1 ; 1 ; 1 } }";
        assertError(text, Object.class, at(text, "raja.RGB", text.indexOf("kd")), "field 'kd' of raja.shape.LocalTexture",
                "expects a number", "found an object raja.RGB");
        String negative = "raja.shape.LocalTexture { color = raja.RGB { 1 ; 1 ; 1 }\n kd = -1 }";
        assertError(negative, Object.class, at(negative, "-1"), "field 'kd'", "non-negative");
        String notAColour = "raja.shape.LocalTexture { color = 0.5 kd = 1 }";
        assertError(notAColour, Object.class, at(notAColour, "0.5"), "field 'color'", "found the number 0.5");
    }

    @Test
    void integerFieldsTakeTheIntegerPart() {
        LocalTexture t = read("raja.shape.LocalTexture { kd = 1 ns = 30.7 nt = 2.999 }", LocalTexture.class);
        assertEquals(30, t.getNs());
        assertEquals(2, t.getNt());
        DamierTexture d = read("raja.test.DamierTexture { step = 1 ns = 5.5 nt = 1.2 }", DamierTexture.class);
        assertEquals(5, d.getNs());
        assertEquals(1, d.getNt());
    }

    @Test
    void plainNumbersAreGreysInLocalTexture() {
        LocalTexture t = read("raja.shape.LocalTexture { kd = 0.25 krl = 0.5 krg = 0 ktl = 1 ktg = .75 }",
                LocalTexture.class);
        assertRgb(0.25, 0.25, 0.25, t.getKd());
        assertRgb(0.5, 0.5, 0.5, t.getKrl());
        assertRgb(0, 0, 0, t.getKrg());
        assertRgb(1, 1, 1, t.getKtl());
        assertRgb(0.75, 0.75, 0.75, t.getKtg());
    }

    @Test
    void plainNumberIsNotAColourOutsideLocalTextures() {
        String text = "raja.light.PointLightSource { origin = " + ORIGIN + " light = 0.5 }";
        assertError(text, Object.class, at(text, "0.5"), "field 'light'", "expects a", "RGB", "found the number 0.5");
    }

    @Test
    void repeatedFieldKeepsItsLastValue() {
        LocalTexture t = read("raja.shape.LocalTexture { ns = 7 kd = 1 ns = 9 }", LocalTexture.class);
        assertEquals(9, t.getNs());
    }

    @Test
    void textAfterTheTopLevelValueIsIgnored() {
        Sphere s = read(sphere(2) + " this is ignored { [ @nothing", Sphere.class);
        assertEquals(2, s.getRadius());
    }

    @Test
    void cameraPixelSizesAreAcceptedAndIgnored() {
        HorizontalCamera c = read("raja.renderer.HorizontalCamera { origin = " + ORIGIN
                + " direction = raja.Vector3D { 1 ; 0 ; 0 } focal = 2 screenWidth = 2 screenHeight = 1.5"
                + " pixelWidth = 320 pixelHeight = 240 }", HorizontalCamera.class);
        assertEquals(2, c.getFocal());
        assertEquals(1.5, c.getScreenHeight());
    }

    @Test
    void readsAnyRegisteredObjectWithItsExpectedType() {
        BasicForm f = read(sphere(3), BasicForm.class);
        assertEquals(3, ((Sphere) f).getRadius());
        assertError(sphere(3), Texture.class, "1:1", "the top-level value expects a Texture",
                "found an object raja.shape.Sphere");
    }

    // ------------------------------------------------------------------ statelessness

    @Test
    void labelsDoNotLeakFromOneReadToTheNext() {
        read("raja.Point3D (@p) { 1 ; 2 ; 3 }", Point3D.class);
        assertError("raja.shape.Sphere { center = @p radius = 1 }", Object.class, "1:30", "undefined label @p");
        // and the same label may be defined again in another read
        assertPoint(4, 5, 6, read("raja.Point3D (@p) { 4 ; 5 ; 6 }", Point3D.class));
    }

    @Test
    @Conformance
    void eachReadMakesNewObjects() {
        Scene a = readOriginal("nested.raj");
        Scene b = readOriginal("nested.raj");
        assertNotSame(a, b);
        assertNotSame(a.getWorld().getSolid(), b.getWorld().getSolid());
    }

    @Test
    @Conformance
    void twoThreadsReadingAtOnceGetEqualScenes() throws Exception {
        String text = Files.readString(original("transparency.raj"), StandardCharsets.UTF_8);
        String csg = Files.readString(original("csg.raj"), StandardCharsets.UTF_8);
        int rounds = 6;
        CyclicBarrier barrier = new CyclicBarrier(2);
        ExecutorService pool = Executors.newFixedThreadPool(2);
        try {
            List<Future<List<Scene>>> futures = new ArrayList<>();
            for (int t = 0; t < 2; t++) {
                Callable<List<Scene>> job = () -> {
                    List<Scene> out = new ArrayList<>();
                    for (int i = 0; i < rounds; i++) {
                        barrier.await(10, TimeUnit.SECONDS);
                        out.add(READER.read(i % 2 == 0 ? text : csg, i % 2 == 0 ? "transparency.raj" : "csg.raj"));
                    }
                    return out;
                };
                futures.add(pool.submit(job));
            }
            List<Scene> first = futures.get(0).get(60, TimeUnit.SECONDS);
            List<Scene> second = futures.get(1).get(60, TimeUnit.SECONDS);
            Scene reference = READER.read(text, "transparency.raj");
            Scene csgReference = READER.read(csg, "csg.raj");
            for (int i = 0; i < rounds; i++) {
                Scene expected = i % 2 == 0 ? reference : csgReference;
                assertEquals(fingerprint(expected), fingerprint(first.get(i)), "thread 1, round " + i);
                assertEquals(fingerprint(expected), fingerprint(second.get(i)), "thread 2, round " + i);
                assertNotSame(first.get(i).getWorld().getSolid(), second.get(i).getWorld().getSolid());
            }
            // the same scene renders to the same pixels, whichever thread read it
            Renderer r = new Renderer(RenderOptions.builder().size(24, 18).threads(1).build());
            assertArrayEquals(pixels(r.render(reference)), pixels(r.render(first.get(0))));
            assertArrayEquals(pixels(r.render(reference)), pixels(r.render(second.get(0))));
        } finally {
            pool.shutdownNow();
        }
    }

    /** A description of what the scene holds, detailed enough to tell two differing scenes apart. */
    static String fingerprint(Scene s) {
        StringBuilder b = new StringBuilder();
        fingerprint(s.getWorld().getSolid(), b);
        World w = s.getWorld();
        b.append("|lights");
        for (LightSource l : w.getLights()) {
            b.append(l.getClass().getSimpleName()).append(l.getMax());
            if (l instanceof PointLightSource) {
                b.append(((PointLightSource) l).getOrigin());
            }
        }
        b.append("|").append(w.getBackgroundLight()).append(w.getAmbiantLight()).append(w.getAmbiantVolume());
        if (s.getCamera() instanceof StereoCamera) {
            StereoCamera c = (StereoCamera) s.getCamera();
            b.append("|stereo").append(c.getOrigin()).append(c.getDirection()).append(c.getFocal())
                    .append(c.getScreenWidth()).append(c.getScreenHeight()).append(c.getStep());
            return b.toString();
        }
        if (s.getCamera() instanceof org.raja.scene.CameraPath) {
            for (org.raja.scene.CameraPath.Key k : ((org.raja.scene.CameraPath) s.getCamera()).getKeys()) {
                HorizontalCamera c = k.getCamera();
                b.append("|key").append(k.getTime()).append(c.getOrigin()).append(c.getDirection()).append(c.getFocal())
                        .append(c.getScreenWidth()).append(c.getScreenHeight());
            }
            return b.toString();
        }
        HorizontalCamera c = (HorizontalCamera) s.getCamera();
        b.append("|cam").append(c.getOrigin()).append(c.getDirection()).append(c.getFocal())
                .append(c.getScreenWidth()).append(c.getScreenHeight());
        return b.toString();
    }

    private static void fingerprint(Object o, StringBuilder b) {
        if (o instanceof Aggregate) {
            Aggregate a = (Aggregate) o;
            b.append("Aggregate(").append(a.getLabel()).append(",").append(a.getPriorities().getEdges().size())
                    .append(")[");
            for (Solid m : a.getSolids()) {
                fingerprint(m, b);
                b.append(';');
            }
            b.append(']');
        } else if (o instanceof BasicSolid) {
            BasicSolid s = (BasicSolid) o;
            b.append("Solid(").append(s.getLabel()).append(",").append(s.getVolume()).append(")");
            fingerprint(s.getTexturedForm(), b);
        } else if (o instanceof Union || o instanceof Intersection) {
            b.append(o.getClass().getSimpleName()).append('[');
            for (TexturedForm t : ((org.raja.texturedform.CompositeForm) o).getTexturedForms()) {
                fingerprint(t, b);
                b.append(',');
            }
            b.append(']');
        } else if (o instanceof Complement) {
            b.append("Not(");
            fingerprint(((Complement) o).getTexturedForm(), b);
            b.append(')');
        } else if (o instanceof BasicTexturedForm) {
            BasicTexturedForm t = (BasicTexturedForm) o;
            b.append(t.getForm()).append(texture(t.getTextureIn())).append(texture(t.getTextureOut()));
        } else {
            b.append(o);
        }
    }

    private static String texture(Texture t) {
        if (t instanceof PlainTexture) {
            return String.valueOf(((PlainTexture) t).getLocalTexture());
        }
        if (t instanceof HamierTexture) {
            HamierTexture h = (HamierTexture) t;
            return "Hamier" + h.getKdUn() + h.getKdDeux() + h.getKr() + h.getKt() + h.getNs() + h.getNt() + h.getStep()
                    + h.getX() + h.getY();
        }
        if (t instanceof MamierTexture) {
            MamierTexture m = (MamierTexture) t;
            return "Mamier" + m.getKdUn() + m.getKdDeux() + m.getKr() + m.getKt() + m.getNs() + m.getNt() + m.getStep()
                    + m.getX() + m.getY();
        }
        DamierTexture d = (DamierTexture) t;
        return "Damier" + d.getKdUn() + d.getKdDeux() + d.getKr() + d.getKt() + d.getNs() + d.getNt() + d.getStep()
                + d.getX() + d.getY();
    }

    static int[] pixels(BufferedImage image) {
        return image.getRGB(0, 0, image.getWidth(), image.getHeight(), null, 0, image.getWidth());
    }

    @Test
    @Conformance
    void fingerprintTellsScenesApart() {
        // guards the fingerprint used above: differing scenes must give differing fingerprints
        assertFalse(fingerprint(readOriginal("nested.raj")).equals(fingerprint(readOriginal("csg.raj"))));
        Scene a = read(scene(solid(null, sphere(1)), null), Scene.class);
        Scene b = read(scene(solid(null, sphere(1.5)), null), Scene.class);
        assertFalse(fingerprint(a).equals(fingerprint(b)));
        assertEquals(fingerprint(a), fingerprint(read(scene(solid(null, sphere(1)), null), Scene.class)));
    }
}
