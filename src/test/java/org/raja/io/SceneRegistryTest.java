package org.raja.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.raja.io.SceneReaderTest.at;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.raja.InvalidArgumentException;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Vector3D;
import org.raja.form.BasicForm;
import org.raja.form.Sphere;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.scene.Scene;
import org.raja.solid.BasicSolid;
import org.raja.texturedform.BasicTexturedForm;

/**
 * The names a scene file may use: the standard registry knows the original's classes and
 * nothing else; extensions join explicitly (a type, or a {@link SceneExtension}, or a service
 * on the class path) and never by reflection.
 */
public class SceneRegistryTest {

    /**
     * The slab {@code min <= p·n <= max} between two parallel planes (n a unit vector): a
     * line crosses it at most twice, with opposite orientations.
     */
    public static final class Slab extends BasicForm {
        final Vector3D normal;
        final double min;
        final double max;

        Slab(Vector3D normal, double min, double max) {
            this.normal = requireDirection(normal, "normal");
            if (!(max > min)) {
                throw new InvalidArgumentException("max", max, "max must exceed min, were " + min + " and " + max);
            }
            this.min = min;
            this.max = max;
        }

        private double level(double x, double y, double z) {
            return x * normal.getX() + y * normal.getY() + z * normal.getZ();
        }

        @Override
        public int roots(double ox, double oy, double oz, double dx, double dy, double dz, double[] out) {
            double s = level(ox, oy, oz);
            double ds = level(dx, dy, dz);
            if (ds == 0) {
                return 0;
            }
            double t1 = (min - s) / ds;
            double t2 = (max - s) / ds;
            out[0] = Math.min(t1, t2);
            out[1] = Math.max(t1, t2);
            return 2;
        }

        @Override
        public Vector3D normal(double x, double y, double z) {
            double s = level(x, y, z);
            return Math.abs(s - max) <= Math.abs(s - min) ? normal : normal.negate();
        }

        @Override
        protected boolean closedContains(double x, double y, double z) {
            double s = level(x, y, z);
            return s >= min && s <= max;
        }

        @Override
        protected boolean openContains(double x, double y, double z) {
            double s = level(x, y, z);
            return s > min && s < max;
        }
    }

    static final String SLAB = "com.example.geometry.Slab";

    static ObjectType<Slab> slabType(String name) {
        return ObjectType.builder(name, Slab.class)
                .fields("normal", "min", "max")
                .reader(r -> r.build(() -> new Slab(r.vector("normal"), r.number("min"), r.number("max"))))
                .writer((s, w) -> w.object("normal", s.normal).number("min", s.min).number("max", s.max))
                .build();
    }

    /** The extension a library would ship; public with a public constructor, for the ServiceLoader. */
    public static final class SlabExtension implements SceneExtension {
        /** For the ServiceLoader. */
        public SlabExtension() {
        }

        @Override
        public List<ObjectType<?>> types() {
            return List.of(slabType(SLAB));
        }
    }

    static final String SLAB_TEXT = "Slab { normal = Vector3D { 0 ; 0 ; 2 } min = 1 max = 2 }";

    /** A red slab 1 <= z <= 2 above a camera at the origin that looks along x, on blue. */
    static String slabScene(String className) {
        return "raja.renderer.Scene {\n"
                + "  world = raja.renderer.World {\n"
                + "    solid = BasicSolid { texturedForm = BasicTexturedForm {\n"
                + "      form = " + className + " { normal = Vector3D { 0 ; 0 ; 1 } min = 1 max = 2 }\n"
                + "      texture = PlainTexture { localTexture = LocalTexture { kd = RGB { 0.9 ; 0.1 ; 0.1 } } }\n"
                + "    } }\n"
                + "    lights = [ PointLightSource { origin = Point3D { 0 ; 0 ; 0 } } ]\n"
                + "    backgroundLight = RGB { 0 ; 0 ; 1 }\n"
                + "    ambiantLight = RGB { 0.2 ; 0.2 ; 0.2 }\n"
                + "  }\n"
                + "  camera = HorizontalCamera { origin = Point3D { 0 ; 0 ; 0 } direction = Vector3D { 1 ; 0 ; 0 }\n"
                + "    focal = 2 screenWidth = 2 screenHeight = 1.5 }\n"
                + "}\n";
    }

    static final Set<String> ORIGINAL_CLASSES = Set.of("raja.renderer.Scene", "raja.renderer.World",
            "raja.renderer.HorizontalCamera", "raja.shape.Aggregate", "raja.shape.BasicSolid",
            "raja.shape.BasicTexturedForm", "raja.shape.Union", "raja.shape.Intersection", "raja.shape.Complement",
            "raja.shape.Sphere", "raja.shape.Plane", "raja.shape.Cylinder", "raja.shape.Cone",
            "raja.shape.IsotropicVolume", "raja.shape.PlainTexture", "raja.shape.LocalTexture",
            "raja.test.DamierTexture", "raja.light.PointLightSource", "raja.light.DirectionalLightSource",
            "raja.Point3D", "raja.Vector3D", "raja.RGB", "raja.renderer.StereoCamera", "raja.test.HamierTexture",
            "raja.test.MamierTexture");
    /** The standard registry: the original's classes, and the torus and camera path, which it did not have. */
    static final Set<String> STANDARD_CLASSES = new TreeSet<>(List.of("raja.shape.Torus", "raja.renderer.CameraPath",
            "raja.renderer.CameraKey"));

    static {
        STANDARD_CLASSES.addAll(ORIGINAL_CLASSES);
    }

    private static Set<String> names(SceneRegistry r) {
        Set<String> out = new TreeSet<>();
        for (ObjectType<?> t : r.getTypes()) {
            out.add(t.getName());
        }
        return out;
    }

    // ------------------------------------------------------------------ the standard registry

    @Test
    void standardRegistryKnowsExactlyTheStandardClasses() {
        assertEquals(STANDARD_CLASSES, names(SceneRegistry.standard()));
        assertEquals(STANDARD_CLASSES.size(), SceneRegistry.standard().getTypes().size(), "no name twice");
        assertSame(SceneRegistry.standard(), SceneReader.standard().getRegistry());
    }

    @Test
    void findsQualifiedAndShortNames() {
        SceneRegistry r = SceneRegistry.standard();
        ObjectType<?> sphere = r.find("raja.shape.Sphere");
        assertSame(Sphere.class, sphere.getJavaClass());
        assertSame(sphere, r.find("Sphere"));
        assertSame(RGB.class, r.find("RGB").getJavaClass());
        assertSame(Point3D.class, r.find("raja.Point3D").getJavaClass());
        assertNull(r.find("raja.shape.Ellipsoid"));
        assertNull(r.find("Ellipsoid"));
        assertNull(r.find("shape.Sphere"), "a partly qualified name is not a name");
        assertNull(r.find("org.raja.form.Sphere"), "the Java class name is not a name");
        assertNull(r.find("sphere"), "names are case-sensitive");
    }

    @Test
    void typesAreImmutable() {
        List<ObjectType<?>> types = SceneRegistry.standard().getTypes();
        assertThrows(UnsupportedOperationException.class, () -> types.add(slabType(SLAB)));
    }

    @Test
    void forClassFindsTheWriter() {
        SceneRegistry r = SceneRegistry.standard();
        assertEquals("raja.shape.Sphere", r.forClass(Sphere.class).getName());
        assertEquals("raja.RGB", r.forClass(RGB.class).getName());
        assertNull(r.forClass(Object.class));
        assertNull(r.forClass(Slab.class));
        assertEquals(SLAB, r.with(slabType(SLAB)).forClass(Slab.class).getName());
    }

    @Test
    void noJavaClassIsReachableByName() {
        SceneReader reader = new SceneReader(SceneRegistry.standard().with(slabType(SLAB)));
        for (String name : new String[] {"java.lang.Runtime", "java.lang.System", "org.raja.form.Sphere",
            "org.raja.cli.Main", "org.raja.io.SceneRegistryTest.Slab", "javax.script.ScriptEngineManager"}) {
            String text = "  " + name + " { }";
            SceneException e = assertThrows(SceneException.class, () -> reader.read(text, "t.raj", Object.class));
            assertTrue(e.getMessage().startsWith("t.raj:1:3: unknown class " + name), e.getMessage());
        }
    }

    // ------------------------------------------------------------------ adding types

    @Test
    void withAddsATypeAndLeavesTheOriginalAlone() {
        SceneRegistry standard = SceneRegistry.standard();
        SceneRegistry extended = standard.with(slabType(SLAB));
        assertNotSame(standard, extended);
        assertEquals(SLAB, extended.find(SLAB).getName());
        assertEquals(SLAB, extended.find("Slab").getName());
        assertNull(standard.find(SLAB));
        assertNull(standard.find("Slab"));
        assertEquals(STANDARD_CLASSES.size() + 1, extended.getTypes().size());
        assertEquals(SLAB, extended.getTypes().get(extended.getTypes().size() - 1).getName(), "registration order");
        // the original classes still resolve in the extended registry
        assertSame(standard.find("raja.shape.Sphere"), extended.find("Sphere"));
    }

    @Test
    void readsTheCustomFormByQualifiedAndShortName() {
        SceneReader reader = new SceneReader(SceneRegistry.standard().with(slabType(SLAB)));
        Slab a = reader.read(SLAB_TEXT, "t.raj", Slab.class);
        Slab b = reader.read(SLAB_TEXT.replace("Slab", SLAB), "t.raj", Slab.class);
        for (Slab s : new Slab[] {a, b}) {
            assertEquals(new Vector3D(0, 0, 1), s.normal, "normalised");
            assertEquals(1.0, s.min);
            assertEquals(2.0, s.max);
        }
        SceneException e = assertThrows(SceneException.class,
                () -> SceneReader.standard().read(SLAB_TEXT, "t.raj", Object.class));
        assertTrue(e.getMessage().startsWith("t.raj:1:1: unknown class Slab"), e.getMessage());
        SceneException q = assertThrows(SceneException.class,
                () -> SceneReader.standard().read(SLAB_TEXT.replace("Slab", SLAB), "t.raj", Object.class));
        assertEquals("t.raj:1:1: unknown class " + SLAB + ": no standard type, and no extension registered with "
                + "this reader names it (is the extension's jar on the class path? docs/extending.md, \"Joining "
                + "scene files\")", q.getMessage());
    }

    @Test
    void customValidationPointsAtTheField() {
        SceneReader reader = new SceneReader(SceneRegistry.standard().with(slabType(SLAB)));
        String text = "Slab {\n  normal = Vector3D { 0 ; 0 ; 1 }\n  min = 2\n  max = 1\n}";
        SceneException e = assertThrows(SceneException.class, () -> reader.read(text, "t.raj", Object.class));
        assertEquals("t.raj:" + at(text, "1\n}") + ": invalid " + SLAB + ": max must exceed min, were 2.0 and 1.0",
                e.getMessage());
        String zero = "Slab {\n  normal = Vector3D { 0 ; 0 ; 0 }\n  min = 1\n  max = 2\n}";
        SceneException z = assertThrows(SceneException.class, () -> reader.read(zero, "t.raj", Object.class));
        assertTrue(z.getMessage().startsWith("t.raj:" + at(zero, "Vector3D") + ": invalid " + SLAB + ": normal"),
                z.getMessage());
    }

    @Test
    void registeringTheSameQualifiedNameTwiceFails() {
        SceneRegistry once = SceneRegistry.standard().with(slabType(SLAB));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> once.with(slabType(SLAB)));
        assertTrue(e.getMessage().contains(SLAB), e.getMessage());
        ObjectType<Slab> same = slabType("com.example.Other");
        IllegalArgumentException f = assertThrows(IllegalArgumentException.class,
                () -> SceneRegistry.standard().with(same).with(same));
        assertTrue(f.getMessage().contains("com.example.Other"), f.getMessage());
    }

    @Test
    void anExtensionCannotReplaceAnOriginalClass() {
        ObjectType<Slab> impostor = slabType("raja.shape.Sphere");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> SceneRegistry.standard().with(impostor));
        assertTrue(e.getMessage().contains("raja.shape.Sphere"), e.getMessage());
        SceneExtension ext = () -> List.of(slabType(SLAB), slabType("raja.RGB"));
        assertThrows(IllegalArgumentException.class, () -> SceneRegistry.standard().with(ext));
    }

    @Test
    void anExtensionWithTheSameTypeTwiceFails() {
        SceneExtension ext = () -> List.of(slabType(SLAB), slabType(SLAB));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> SceneRegistry.standard().with(ext));
        assertTrue(e.getMessage().contains(SLAB), e.getMessage());
    }

    @Test
    void ambiguousShortNameGivesAClearError() {
        SceneRegistry r = SceneRegistry.standard().with(slabType(SLAB)).with(slabType("org.other.Slab"));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> r.find("Slab"));
        assertTrue(e.getMessage().contains("ambiguous"), e.getMessage());
        assertTrue(e.getMessage().contains(SLAB) && e.getMessage().contains("org.other.Slab"), e.getMessage());

        SceneReader reader = new SceneReader(r);
        String text = "\n   " + SLAB_TEXT;
        SceneException s = assertThrows(SceneException.class, () -> reader.read(text, "t.raj", Object.class));
        assertEquals("t.raj:2:4: short class name 'Slab' is ambiguous: " + SLAB + ", org.other.Slab", s.getMessage());
        // the qualified names still work
        assertInstanceOf(Slab.class, reader.read(SLAB_TEXT.replace("Slab", "org.other.Slab"), "t.raj", Object.class));
        assertInstanceOf(Slab.class, reader.read(SLAB_TEXT.replace("Slab", SLAB), "t.raj", Object.class));
    }

    @Test
    void anExtensionSharingAnOriginalShortNameMakesItAmbiguousButLeavesTheQualifiedName() {
        SceneReader reader = new SceneReader(SceneRegistry.standard().with(slabType("com.example.Sphere")));
        SceneException e = assertThrows(SceneException.class, () -> reader.read("Sphere { center = Point3D"
                + " { 0 ; 0 ; 0 } radius = 1 }", "t.raj", Object.class));
        assertTrue(e.getMessage().contains("short class name 'Sphere' is ambiguous: raja.shape.Sphere, com.example.Sphere"),
                e.getMessage());
        assertInstanceOf(Sphere.class, reader.read("raja.shape.Sphere { center = raja.Point3D { 0 ; 0 ; 0 }"
                + " radius = 1 }", "t.raj", Object.class));
        assertInstanceOf(Slab.class, reader.read(SLAB_TEXT.replace("Slab", "com.example.Sphere"), "t.raj", Object.class));
    }

    @Test
    void suggestionsIncludeExtensions() {
        SceneRegistry r = SceneRegistry.standard().with(slabType(SLAB));
        assertEquals(SLAB, r.suggest("Slabb"));
        assertEquals("raja.shape.Sphere", r.suggest("raja.shape.Spere"));
        assertNull(r.suggest("Xyzzyplugh"));
        SceneException e = assertThrows(SceneException.class,
                () -> new SceneReader(r).read("com.example.geometry.Slap { }", "t.raj", Object.class));
        assertEquals("t.raj:1:1: unknown class com.example.geometry.Slap (did you mean " + SLAB + "?)", e.getMessage());
    }

    // ------------------------------------------------------------------ extensions

    @Test
    void sceneExtensionAddsItsTypes() {
        SceneRegistry r = SceneRegistry.standard().with(new SlabExtension());
        assertEquals(SLAB, r.find("Slab").getName());
        Slab s = new SceneReader(r).read(SLAB_TEXT, "t.raj", Slab.class);
        assertEquals(2.0, s.max);
    }

    @Test
    void theCustomFormRendersThroughAnExtension() {
        SceneReader reader = new SceneReader(SceneRegistry.standard().with(new SlabExtension()));
        for (String name : new String[] {"Slab", SLAB}) {
            Scene scene = reader.read(slabScene(name), "slab.raj");
            Slab slab = assertInstanceOf(Slab.class,
                    ((BasicTexturedForm) ((BasicSolid) scene.getWorld().getSolid()).getTexturedForm()).getForm());
            assertEquals(1.0, slab.min);
            BufferedImage image = new Renderer(RenderOptions.builder().size(32, 24).build()).render(scene);
            assertEquals(32, image.getWidth());
            assertEquals(24, image.getHeight());
            // the upper half looks up at the slab's underside, the lower half into the blue background
            for (int x : new int[] {0, 16, 31}) {
                assertTrue(ObjectTypeTest.reddish(image.getRGB(x, 2)),
                        "row 2 shows the red slab at column " + x + ": " + Integer.toHexString(image.getRGB(x, 2)));
                assertEquals(0x0000FF, image.getRGB(x, 20) & 0xFFFFFF, "row 20 shows the background at column " + x);
            }
        }
    }

    @Test
    void installedExtensionsComeFromServiceFiles(@TempDir Path dir) throws IOException {
        Path services = dir.resolve("META-INF").resolve("services");
        Files.createDirectories(services);
        Files.writeString(services.resolve(SceneExtension.class.getName()),
                "# a test extension\n" + SlabExtension.class.getName() + "\n", StandardCharsets.UTF_8);
        try (URLClassLoader loader = new URLClassLoader(new URL[] {dir.toUri().toURL()},
                SceneRegistryTest.class.getClassLoader())) {
            SceneRegistry r = SceneRegistry.withInstalledExtensions(loader);
            assertEquals(SLAB, r.find("Slab").getName());
            assertTrue(names(r).containsAll(ORIGINAL_CLASSES));
            assertEquals(STANDARD_CLASSES.size() + 1, r.getTypes().size());
            assertInstanceOf(Slab.class, new SceneReader(r).read(SLAB_TEXT, "t.raj", Object.class));
        }
    }

    @Test
    void withoutServiceFilesTheInstalledRegistryIsTheStandardOne() {
        List<String> installed = new ArrayList<>();
        for (ObjectType<?> t : SceneRegistry.withInstalledExtensions(SceneRegistryTest.class.getClassLoader())
                .getTypes()) {
            installed.add(t.getName());
        }
        assertFalse(installed.contains(SLAB));
        assertTrue(installed.containsAll(ORIGINAL_CLASSES));
    }
}
