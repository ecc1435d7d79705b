package org.raja.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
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
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.raja.InvalidArgumentException;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Vector3D;
import org.raja.form.BasicForm;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.scene.Scene;
import org.raja.solid.DirectedGraph;
import org.raja.solid.Solid;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;
import org.raja.texturedform.BasicTexturedForm;

/**
 * The extension point: an {@link ObjectType} describes a class of the notation; a form of
 * the user's own (here an axis-aligned ellipsoid) joins scene files through it, is read with
 * positioned errors, renders, and is written back.
 */
class ObjectTypeTest {

    /**
     * The solid ellipsoid {@code sum(((p - c)_i / r_i)^2) <= 1} with axis-aligned semi-axes,
     * following the contract of {@code org.raja.form}: ascending roots (at most two), the outer
     * unit normal, and containment agreeing with the roots.
     */
    static final class Ellipsoid extends BasicForm {
        final Point3D center;
        final Vector3D radii;
        private final double cx;
        private final double cy;
        private final double cz;
        private final double ax;
        private final double ay;
        private final double az;

        Ellipsoid(Point3D center, Vector3D radii) {
            this.center = requireFinite(center, "center");
            if (radii == null || !(radii.getX() > 0 && radii.getY() > 0 && radii.getZ() > 0) || !radii.isFinite()) {
                throw new InvalidArgumentException("radii", radii, "radii must be positive and finite, was " + radii);
            }
            this.radii = radii;
            cx = center.getX();
            cy = center.getY();
            cz = center.getZ();
            ax = radii.getX();
            ay = radii.getY();
            az = radii.getZ();
        }

        private double level(double x, double y, double z) {
            double fx = (x - cx) / ax;
            double fy = (y - cy) / ay;
            double fz = (z - cz) / az;
            return fx * fx + fy * fy + fz * fz;
        }

        @Override
        public int roots(double ox, double oy, double oz, double dx, double dy, double dz, double[] out) {
            double fx = (ox - cx) / ax;
            double fy = (oy - cy) / ay;
            double fz = (oz - cz) / az;
            double gx = dx / ax;
            double gy = dy / ay;
            double gz = dz / az;
            double a = gx * gx + gy * gy + gz * gz;
            double b = fx * gx + fy * gy + fz * gz;
            double c = fx * fx + fy * fy + fz * fz - 1;
            double disc = b * b - a * c;
            if (!(disc >= 0)) {
                return 0;
            }
            double sq = Math.sqrt(disc);
            out[0] = (-b - sq) / a;
            out[1] = (-b + sq) / a;
            return 2;
        }

        @Override
        public Vector3D normal(double x, double y, double z) {
            return new Vector3D((x - cx) / (ax * ax), (y - cy) / (ay * ay), (z - cz) / (az * az)).normalize();
        }

        @Override
        protected boolean closedContains(double x, double y, double z) {
            return level(x, y, z) <= 1;
        }

        @Override
        protected boolean openContains(double x, double y, double z) {
            return level(x, y, z) < 1;
        }
    }

    static final String NAME = "com.example.Ellipsoid";

    static final ObjectType<Ellipsoid> ELLIPSOID = ObjectType.builder(NAME, Ellipsoid.class)
            .fields("center", "radii")
            .reader(r -> r.build(() -> new Ellipsoid(r.point("center"), r.vector("radii"))))
            .writer((e, w) -> w.object("center", e.center).object("radii", e.radii))
            .build();

    static final SceneRegistry REGISTRY = SceneRegistry.standard().with(ELLIPSOID);
    static final SceneReader READER = new SceneReader(REGISTRY);

    /** A red ellipsoid of semi-axes (1, 3, 2) at (10, 0, 0), seen from the origin along x, on blue. */
    static String ellipsoidScene(String className) {
        return "Scene {\n"
                + "  world = World {\n"
                + "    solid = BasicSolid { texturedForm = BasicTexturedForm {\n"
                + "      form = " + className + " { center = Point3D { 10 ; 0 ; 0 } radii = Vector3D { 1 ; 3 ; 2 } }\n"
                + "      texture = PlainTexture { localTexture = LocalTexture { kd = RGB { 0.9 ; 0.1 ; 0.1 } } }\n"
                + "    } }\n"
                + "    lights = [ PointLightSource { origin = Point3D { 0 ; 0 ; 0 } } ]\n"
                + "    backgroundLight = RGB { 0 ; 0 ; 1 }\n"
                + "    ambiantLight = RGB { 0.1 ; 0.1 ; 0.1 }\n"
                + "  }\n"
                + "  camera = HorizontalCamera { origin = Point3D { 0 ; 0 ; 0 } direction = Vector3D { 1 ; 0 ; 0 }\n"
                + "    focal = 2 screenWidth = 2 screenHeight = 1.5 }\n"
                + "}\n";
    }

    static boolean reddish(int rgb) {
        int r = rgb >> 16 & 0xFF;
        int g = rgb >> 8 & 0xFF;
        int b = rgb & 0xFF;
        return r > 40 && r > 2 * g && r > 2 * b;
    }

    // ------------------------------------------------------------------ the builder

    @Test
    void describesItsClass() {
        assertEquals(NAME, ELLIPSOID.getName());
        assertEquals("Ellipsoid", ELLIPSOID.getShortName());
        assertSame(Ellipsoid.class, ELLIPSOID.getJavaClass());
        assertEquals(List.of("center", "radii"), ELLIPSOID.getFields());
        assertEquals(0, ELLIPSOID.getPositional());
        assertTrue(ELLIPSOID.isWritable());
    }

    @Test
    void shortNameOfAnUndottedName() {
        ObjectType<String> t = ObjectType.builder("Thing", String.class).reader(r -> "x").build();
        assertEquals("Thing", t.getShortName());
        assertEquals("Thing", t.getName());
        assertFalse(t.isWritable());
        assertEquals(List.of(), t.getFields());
    }

    @Test
    void positionalTypes() {
        ObjectType<double[]> t = ObjectType.builder("com.example.Pair", double[].class).positional(2)
                .reader(ObjectReader::numbers).build();
        assertEquals(2, t.getPositional());
        assertEquals(List.of(), t.getFields());
        // fields() after positional() makes it a named-field type again, and back
        ObjectType<double[]> f = ObjectType.builder("com.example.Pair", double[].class).positional(2).fields("a")
                .reader(ObjectReader::numbers).build();
        assertEquals(0, f.getPositional());
        assertEquals(List.of("a"), f.getFields());
        ObjectType<double[]> p = ObjectType.builder("com.example.Pair", double[].class).fields("a").positional(3)
                .reader(ObjectReader::numbers).build();
        assertEquals(3, p.getPositional());
        assertEquals(List.of(), p.getFields());
    }

    @ParameterizedTest
    @ValueSource(strings = {"", "1abc", "a..b", "a.b.", ".a", "has space", "a-b", "é"})
    void badTypeNamesAreRefused(String name) {
        assertThrows(IllegalArgumentException.class, () -> ObjectType.builder(name, Object.class));
    }

    @Test
    void nullNameOrClassIsRefused() {
        assertThrows(IllegalArgumentException.class, () -> ObjectType.builder(null, Object.class));
        assertThrows(NullPointerException.class, () -> ObjectType.builder("a.B", null));
    }

    @ParameterizedTest
    @ValueSource(strings = {"", "a.b", "1x", "x y", "x-y"})
    void badFieldNamesAreRefused(String field) {
        ObjectType.Builder<Object> b = ObjectType.builder("com.example.X", Object.class);
        assertThrows(IllegalArgumentException.class, () -> b.fields("ok", field));
    }

    @ParameterizedTest
    @ValueSource(ints = {0, -1})
    void positionalCountMustBePositive(int count) {
        ObjectType.Builder<Object> b = ObjectType.builder("com.example.X", Object.class);
        assertThrows(IllegalArgumentException.class, () -> b.positional(count));
    }

    @Test
    void aReaderIsRequired() {
        ObjectType.Builder<Object> b = ObjectType.builder("com.example.X", Object.class).fields("a");
        assertThrows(NullPointerException.class, b::build);
    }

    @Test
    void fieldListIsImmutable() {
        assertThrows(UnsupportedOperationException.class, () -> ELLIPSOID.getFields().add("x"));
    }

    // ------------------------------------------------------------------ the form itself honours the contract

    @Test
    void ellipsoidHonoursTheFormContract() {
        Ellipsoid e = new Ellipsoid(new Point3D(10, 0, 0), new Vector3D(1, 3, 2));
        double[] out = new double[e.maxRoots()];
        assertEquals(2, e.roots(0, 0, 0, 1, 0, 0, out));
        assertArrayEquals(new double[] {9, 11}, out, 1e-12);
        assertEquals(0, e.roots(0, 0, 5, 1, 0, 0, out), "misses above it");
        assertArrayEquals(new double[] {1, 0, 0}, toArray(e.normal(11, 0, 0)), 1e-12);
        assertArrayEquals(new double[] {0, 0, -1}, toArray(e.normal(10, 0, -2)), 1e-12);
        assertTrue(e.contains(new Point3D(10, 2.9, 0)));
        assertFalse(e.contains(new Point3D(10, 0, 2.1)));
        assertTrue(e.contains(new Point3D(10, 3, 0)), "closed");
        assertFalse(e.strictlyContains(new Point3D(10, 3, 0)), "open");
        // containment agrees with the roots along a slanted line
        double n = Math.sqrt(1 + 0.04 + 0.01);
        int k = e.roots(0, 0, 0, 1 / n, 0.2 / n, 0.1 / n, out);
        assertEquals(2, k);
        assertTrue(out[0] < out[1]);
        double mid = (out[0] + out[1]) / 2;
        assertTrue(e.contains(new Point3D(mid / n, 0.2 * mid / n, 0.1 * mid / n)));
        assertFalse(e.contains(new Point3D((out[1] + 1) / n, 0.2 * (out[1] + 1) / n, 0.1 * (out[1] + 1) / n)));
    }

    private static double[] toArray(Vector3D v) {
        return new double[] {v.getX(), v.getY(), v.getZ()};
    }

    // ------------------------------------------------------------------ reading it

    @Test
    void readsTheCustomFormByQualifiedAndShortName() {
        for (String name : new String[] {NAME, "Ellipsoid"}) {
            Ellipsoid e = READER.read(name + " { center = raja.Point3D { 1 ; 2 ; 3 } radii = raja.Vector3D { 4 ; 5 ; 6 } }",
                    "t.raj", Ellipsoid.class);
            assertEquals(new Point3D(1, 2, 3), e.center);
            assertEquals(new Vector3D(4, 5, 6), e.radii);
        }
    }

    @Test
    void theCustomFormGoesWhereverAFormGoes() {
        Scene s = READER.read(ellipsoidScene(NAME), "e.raj");
        BasicTexturedForm t = (BasicTexturedForm) ((org.raja.solid.BasicSolid) s.getWorld().getSolid()).getTexturedForm();
        assertInstanceOf(Ellipsoid.class, t.getForm());
    }

    @Test
    void theStandardRegistryDoesNotKnowIt() {
        SceneException e = assertThrows(SceneException.class,
                () -> SceneReader.standard().read(ellipsoidScene(NAME), "e.raj"));
        assertEquals("e.raj:" + at(ellipsoidScene(NAME), NAME) + ": unknown class " + NAME + ": no standard type, and "
                + "no extension registered with this reader names it (is the extension's jar on the class path? "
                + "docs/extending.md, \"Joining scene files\")", e.getMessage());
        SceneException s = assertThrows(SceneException.class,
                () -> SceneReader.standard().read(ellipsoidScene("Ellipsoid"), "e.raj"));
        assertTrue(s.getMessage().startsWith("e.raj:4:14: unknown class Ellipsoid"), s.getMessage());
        assertNull(SceneRegistry.standard().find(NAME));
    }

    @Test
    void theJavaClassNameOfTheFormIsNotAName() {
        String javaName = Ellipsoid.class.getName().replace('$', '.');
        SceneException e = assertThrows(SceneException.class, () -> READER.read(javaName
                + " { center = raja.Point3D { 1 ; 2 ; 3 } radii = raja.Vector3D { 4 ; 5 ; 6 } }", "t.raj", Object.class));
        assertTrue(e.getMessage().startsWith("t.raj:1:1: unknown class " + javaName), e.getMessage());
    }

    @Test
    void customFieldErrorsArePositioned() {
        String missing = "Ellipsoid { center = raja.Point3D { 1 ; 2 ; 3 } }";
        SceneException m = assertThrows(SceneException.class, () -> READER.read(missing, "t.raj", Object.class));
        assertEquals("t.raj:1:1: com.example.Ellipsoid is missing required field 'radii'", m.getMessage());

        String unknown = "Ellipsoid { center = raja.Point3D { 1 ; 2 ; 3 } axes = raja.Vector3D { 1 ; 1 ; 1 } }";
        SceneException u = assertThrows(SceneException.class, () -> READER.read(unknown, "t.raj", Object.class));
        assertEquals("t.raj:" + at(unknown, "axes") + ": unknown field 'axes' of com.example.Ellipsoid"
                + " (expected one of center, radii)", u.getMessage());

        String wrong = "Ellipsoid { center = raja.Vector3D { 1 ; 2 ; 3 } radii = raja.Vector3D { 1 ; 1 ; 1 } }";
        SceneException w = assertThrows(SceneException.class, () -> READER.read(wrong, "t.raj", Object.class));
        assertTrue(w.getMessage().startsWith("t.raj:1:22: field 'center' of com.example.Ellipsoid expects a Point3D,"
                + " found an object raja.Vector3D"), w.getMessage());
    }

    @Test
    void constructorErrorsPointAtTheFieldTheyName() {
        String text = "Ellipsoid {\n  center = raja.Point3D { 1 ; 2 ; 3 }\n  radii = raja.Vector3D { 1 ; 0 ; 1 }\n}";
        SceneException e = assertThrows(SceneException.class, () -> READER.read(text, "t.raj", Object.class));
        assertEquals("t.raj:3:11: invalid com.example.Ellipsoid: radii must be positive and finite, was "
                + new Vector3D(1, 0, 1), e.getMessage());
        assertInstanceOf(IllegalArgumentException.class, e.getCause());
    }

    @Test
    void positionalCustomTypeChecksItsCount() {
        ObjectType<double[]> pair = ObjectType.builder("com.example.Pair", double[].class).positional(2)
                .reader(ObjectReader::numbers).build();
        SceneReader r = new SceneReader(SceneRegistry.standard().with(pair));
        assertArrayEquals(new double[] {1.5, -2}, r.read("Pair { 1.5 ; -2 }", "t.raj", double[].class));
        SceneException e = assertThrows(SceneException.class, () -> r.read("Pair { 1 }", "t.raj", Object.class));
        assertTrue(e.getMessage().startsWith("t.raj:1:"), e.getMessage());
        assertTrue(e.getMessage().contains("com.example.Pair takes 2 numbers, found 1"), e.getMessage());
        SceneException f = assertThrows(SceneException.class, () -> r.read("Pair { a = 1 }", "t.raj", Object.class));
        assertTrue(f.getMessage().contains("found field 'a'"), f.getMessage());
    }

    /** What a custom reader saw through its {@link ObjectReader}. */
    record Seen(String label, boolean hasA, boolean hasB, double a, double b, int n, int m, RGB grey, RGB colour,
            List<Solid> list, DirectedGraph<Solid> graph, Position position, Position positionOfA,
            Position positionOfMissing, Point3D point, Point3D defaulted) {
    }

    @Test
    void objectReaderGivesTypedAccessWithDefaults() {
        ObjectType<Seen> probe = ObjectType.builder("com.example.Probe", Seen.class)
                .fields("a", "b", "n", "m", "grey", "colour", "list", "graph", "point", "other")
                .reader(r -> new Seen(r.label(), r.has("a"), r.has("b"), r.number("a"), r.number("b", 7.5),
                        r.integer("n"), r.integer("m", 42), r.colourOrGrey("grey", RGB.WHITE),
                        r.colourOrGrey("colour", RGB.BLACK), r.list("list", Solid.class, List.of()),
                        r.graph("graph", Solid.class), r.position(), r.position("a"), r.position("b"),
                        r.point("point"), r.object("other", Point3D.class, Point3D.ORIGIN)))
                .build();
        SceneReader reader = new SceneReader(SceneRegistry.standard().with(probe));
        String text = "\n  Probe (@p) {\n    a = 2.5 n = 9.9 grey = 0.25\n    point = raja.Point3D { 1 ; 2 ; 3 }\n  }";
        Seen s = reader.read(text, "t.raj", Seen.class);
        assertEquals("p", s.label());
        assertTrue(s.hasA());
        assertFalse(s.hasB());
        assertEquals(2.5, s.a());
        assertEquals(7.5, s.b(), "default");
        assertEquals(9, s.n(), "integer part");
        assertEquals(42, s.m(), "default");
        assertEquals(RGB.grey(0.25), s.grey());
        assertSame(RGB.BLACK, s.colour(), "default");
        assertTrue(s.list().isEmpty());
        assertTrue(s.graph().getEdges().isEmpty());
        assertEquals(new Position("t.raj", 2, 3), s.position());
        assertEquals(new Position("t.raj", 3, 9), s.positionOfA());
        assertEquals(s.position(), s.positionOfMissing(), "an absent field is placed at its object");
        assertEquals(new Point3D(1, 2, 3), s.point());
        assertSame(Point3D.ORIGIN, s.defaulted());

        SceneException e = assertThrows(SceneException.class,
                () -> reader.read("Probe { a = 1 n = 1 grey = raja.Point3D { 1 ; 1 ; 1 } point = raja.Point3D"
                        + " { 0 ; 0 ; 0 } }", "t.raj", Object.class));
        assertTrue(e.getMessage().startsWith("t.raj:1:28: field 'grey' of com.example.Probe"), e.getMessage());
        SceneException g = assertThrows(SceneException.class,
                () -> reader.read("Probe { a = 1 n = 1 graph = [ ] point = raja.Point3D { 0 ; 0 ; 0 } }", "t.raj",
                        Object.class));
        assertTrue(g.getMessage().startsWith("t.raj:1:29: field 'graph' of com.example.Probe expects a priority graph"),
                g.getMessage());
    }

    @Test
    void aSceneExceptionFromACustomReaderPassesThroughUnchanged() {
        ObjectType<Object> strict = ObjectType.builder("com.example.Strict", Object.class).fields("x")
                .reader(r -> {
                    throw new SceneException(r.position("x"), "x is not to my liking");
                }).build();
        SceneReader reader = new SceneReader(SceneRegistry.standard().with(strict));
        SceneException e = assertThrows(SceneException.class, () -> reader.read("Strict {\n x = 3 }", "t.raj",
                Object.class));
        assertEquals("t.raj:2:6: x is not to my liking", e.getMessage());
    }

    // ------------------------------------------------------------------ rendering it

    @Test
    void theCustomFormRenders() {
        for (String name : new String[] {NAME, "Ellipsoid"}) {
            Scene s = READER.read(ellipsoidScene(name), "e.raj");
            BufferedImage image = new Renderer(RenderOptions.builder().size(32, 24).build()).render(s);
            assertEquals(32, image.getWidth());
            assertEquals(24, image.getHeight());
            int background = 0x0000FF;
            assertTrue(reddish(image.getRGB(16, 12)), "the centre shows the red ellipsoid: "
                    + Integer.toHexString(image.getRGB(16, 12)));
            assertEquals(background, image.getRGB(0, 0) & 0xFFFFFF, "a corner shows the background");
            assertEquals(background, image.getRGB(31, 23) & 0xFFFFFF, "a corner shows the background");
            // its silhouette is wider than tall (semi-axes 3 across, 2 up): not a sphere
            assertTrue(reddish(image.getRGB(7, 12)), "9 pixels left of the centre is still the ellipsoid");
            assertEquals(background, image.getRGB(16, 4) & 0xFFFFFF, "8 pixels above the centre is beyond it");
            assertEquals(background, image.getRGB(3, 12) & 0xFFFFFF, "13 pixels left is beyond it");
        }
    }

    // ------------------------------------------------------------------ writing it

    @Test
    void theCustomFormIsWrittenBackAndReadsAgain() {
        BasicTexturedForm f1 = READER.read("BasicTexturedForm { form = Ellipsoid { center = Point3D { 1 ; 2 ; 3 }"
                + " radii = Vector3D { 0.5 ; 1e-3 ; 2.5E2 } } texture = PlainTexture { localTexture = LocalTexture"
                + " { kd = 1 } } }", "t.raj", BasicTexturedForm.class);
        SceneWriter writer = new SceneWriter(REGISTRY);
        String text = writer.write(f1);
        assertTrue(text.contains(NAME + " {"), text);
        BasicTexturedForm f2 = READER.read(text, "w.raj", BasicTexturedForm.class);
        Ellipsoid e1 = (Ellipsoid) f1.getForm();
        Ellipsoid e2 = (Ellipsoid) f2.getForm();
        assertNotSame(e1, e2);
        assertEquals(e1.center, e2.center);
        assertEquals(e1.radii, e2.radii);
        assertEquals(writer.toNode(f1), writer.toNode(f2));
        // the standard writer does not know the form
        IllegalArgumentException x = assertThrows(IllegalArgumentException.class, () -> SceneWriter.standard().write(f1));
        assertTrue(x.getMessage().contains(Ellipsoid.class.getName()), x.getMessage());
    }

    @Test
    void aTypeWithoutWriterCannotBeWritten() {
        ObjectType<Ellipsoid> readOnly = ObjectType.builder("com.example.ReadOnlyEllipsoid", Ellipsoid.class)
                .fields("center", "radii")
                .reader(r -> new Ellipsoid(r.point("center"), r.vector("radii"))).build();
        SceneRegistry registry = SceneRegistry.standard().with(readOnly);
        assertNull(registry.forClass(Ellipsoid.class));
        Ellipsoid e = new SceneReader(registry).read("ReadOnlyEllipsoid { center = Point3D { 0 ; 0 ; 0 } radii ="
                + " Vector3D { 1 ; 1 ; 1 } }", "t.raj", Ellipsoid.class);
        assertThrows(IllegalArgumentException.class, () -> new SceneWriter(registry).toNode(e));
        BasicTexturedForm holder = new BasicTexturedForm(e, new PlainTexture(LocalTexture.diffuse(RGB.WHITE)));
        assertThrows(IllegalArgumentException.class, () -> new SceneWriter(registry).write(holder));
    }
}
