package org.raja.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.List;
import java.util.function.Function;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.light.PointLightSource;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.scene.Camera;
import org.raja.scene.HorizontalCamera;
import org.raja.scene.Scene;
import org.raja.scene.StereoCamera;
import org.raja.scene.World;
import org.raja.solid.Aggregate;
import org.raja.solid.BasicSolid;
import org.raja.solid.DirectedGraph;
import org.raja.texture.CellTextureBuilder;
import org.raja.texture.DamierTexture;
import org.raja.texture.HamierTexture;
import org.raja.texture.LocalTexture;
import org.raja.texture.MamierTexture;
import org.raja.texture.PlainTexture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.volume.IsotropicVolume;

/**
 * The builders of the model keep the scene format's names and defaults: what a file leaves
 * out, a builder left alone gives, field by field and pixel for pixel; what a file must
 * give, a builder must be given.
 */
class BuilderDefaultsTest {
    private static final SceneReader READER = SceneReader.standard();

    private static <T> T read(String text, Class<T> type) {
        return READER.read(text, "builder-defaults.raj", type);
    }

    private static final String BALL = "Sphere { center = Point3D { 0 ; 0 ; 1 } radius = 1 }";
    private static final String SOLID = "BasicSolid { texturedForm = BasicTexturedForm { form = " + BALL
            + " texture = PlainTexture { localTexture = LocalTexture { kd = 0.5 } } } }";

    // ------------------------------------------------------------------ local texture

    @Test
    void anEmptyLocalTextureIsTheBuilderLeftAlone() {
        LocalTexture read = read("LocalTexture { }", LocalTexture.class);
        assertEquals(read, LocalTexture.builder().build());
        assertEquals(LocalTexture.DEFAULT_NS, read.getNs());
        assertEquals(LocalTexture.DEFAULT_NT, read.getNt());
        assertEquals(LocalTexture.DEFAULT_COEFFICIENT, read.getKd());
    }

    @Test
    void eachLocalTextureFieldHasTheNameOfTheFile() {
        String[] fields = {"kd", "krl", "krg", "ktl", "ktg"};
        List<Function<LocalTexture.Builder, LocalTexture.Builder>> setters = List.of(b -> b.kd(0.25),
                b -> b.krl(0.25), b -> b.krg(0.25), b -> b.ktl(0.25), b -> b.ktg(0.25));
        for (int i = 0; i < fields.length; i++) {
            LocalTexture read = read("LocalTexture { " + fields[i] + " = 0.25 }", LocalTexture.class);
            LocalTexture built = setters.get(i).apply(LocalTexture.builder()).build();
            assertEquals(read, built, fields[i]);
            assertNotEquals(LocalTexture.builder().build(), built, fields[i]);
            RGB colour = new RGB(0.1, 0.2, 0.3);
            String text = "LocalTexture { " + fields[i] + " = RGB { 0.1 ; 0.2 ; 0.3 } ns = 7 nt = 3 }";
            assertEquals(read(text, LocalTexture.class), colourSetter(fields[i]).apply(LocalTexture.builder(), colour)
                    .ns(7).nt(3).build(), text);
        }
    }

    private static java.util.function.BiFunction<LocalTexture.Builder, RGB, LocalTexture.Builder> colourSetter(
            String field) {
        switch (field) {
            case "kd": return LocalTexture.Builder::kd;
            case "krl": return LocalTexture.Builder::krl;
            case "krg": return LocalTexture.Builder::krg;
            case "ktl": return LocalTexture.Builder::ktl;
            default: return LocalTexture.Builder::ktg;
        }
    }

    @Test
    void theLocalTextureBuilderChecksAsTheConstructorDoes() {
        assertThrows(IllegalArgumentException.class, () -> LocalTexture.builder().ns(-1).build());
        assertThrows(IllegalArgumentException.class, () -> LocalTexture.builder().kd(new RGB(-1, 0, 0)).build());
        NullPointerException e = assertThrows(NullPointerException.class,
                () -> LocalTexture.builder().krg((RGB) null).build());
        assertTrue(e.getMessage().contains("krg"), e.getMessage());
        LocalTexture t = LocalTexture.builder().kd(new RGB(0.3, 0.2, 0.1)).krl(0.4).krg(0.1).ktl(0.05).ktg(0.6)
                .ns(33).nt(2).build();
        assertEquals(t, t.toBuilder().build());
        assertEquals(new LocalTexture(new RGB(0.3, 0.2, 0.1), RGB.grey(0.4), RGB.grey(0.1), RGB.grey(0.05),
                RGB.grey(0.6), 33, 2), t);
    }

    @Test
    void plainTextureNeedsItsLocalTexture() {
        LocalTexture t = LocalTexture.builder().kd(0.5).build();
        assertEquals(new PlainTexture(t), PlainTexture.builder().localTexture(t).build());
        assertThrows(IllegalStateException.class, () -> PlainTexture.builder().build());
        assertThrows(SceneException.class, () -> read("PlainTexture { }", PlainTexture.class));
    }

    // ------------------------------------------------------------------ cell textures

    private static void assertSameGrid(DamierTexture a, DamierTexture b) {
        assertEquals(a.getKdUn(), b.getKdUn());
        assertEquals(a.getKdDeux(), b.getKdDeux());
        assertEquals(a.getKr(), b.getKr());
        assertEquals(a.getKt(), b.getKt());
        assertEquals(a.getNs(), b.getNs());
        assertEquals(a.getNt(), b.getNt());
        assertEquals(a.getStep(), b.getStep());
        assertEquals(a.getX(), b.getX());
        assertEquals(a.getY(), b.getY());
        for (double x = -2.1; x < 2; x += 0.37) {
            for (double y = -2.3; y < 2; y += 0.41) {
                Point3D p = new Point3D(x, y, 0);
                assertEquals(a.getLocalTexture(p), b.getLocalTexture(p), p.toString());
            }
        }
    }

    @Test
    void aDamierTextureWithOnlyItsStepIsTheBuilderWithOnlyItsStep() {
        DamierTexture read = read("DamierTexture { step = 0.5 }", DamierTexture.class);
        assertSameGrid(read, DamierTexture.builder().step(0.5).build());
        assertEquals(DamierTexture.DEFAULT_KD_UN, read.getKdUn());
        assertEquals(DamierTexture.DEFAULT_NS, read.getNs());
        assertSameGrid(read("DamierTexture { kdUn = 0.9 kdDeux = RGB { 0.1 ; 0.2 ; 0.3 } kr = 0.05 kt = 0.1 "
                + "ns = 12 nt = 1 step = 2 x = 0.5 y = -0.25 }", DamierTexture.class),
                DamierTexture.builder().kdUn(0.9).kdDeux(new RGB(0.1, 0.2, 0.3)).kr(0.05).kt(0.1).ns(12).nt(1)
                        .step(2).x(0.5).y(-0.25).build());
        DamierTexture t = DamierTexture.builder().kdDeux(0.2).step(1.5).x(1).build();
        assertSameGrid(t, t.toBuilder().build());
    }

    @Test
    void aDamierTextureNeedsItsStepInAFileAndInABuilder() {
        assertThrows(SceneException.class, () -> read("DamierTexture { }", DamierTexture.class));
        IllegalStateException e = assertThrows(IllegalStateException.class, () -> DamierTexture.builder().build());
        assertTrue(e.getMessage().contains("'step'"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> DamierTexture.builder().step(0).build());
    }

    private static final String[] CELL_FIELDS = {"kdUn", "kdDeux", "kr", "kt", "ns", "nt", "step", "x", "y"};
    private static final String[] CELL_VALUES = {"RGB { 0.9 ; 0.8 ; 0.7 }", "RGB { 0.1 ; 0.2 ; 0.3 }",
        "RGB { 0.05 ; 0.05 ; 0.05 }", "RGB { 0 ; 0 ; 0 }", "12", "0", "0.75", "0.25", "-0.5"};

    private static String cellText(String type, int without) {
        StringBuilder b = new StringBuilder(type).append(" { ");
        for (int i = 0; i < CELL_FIELDS.length; i++) {
            if (i != without) {
                b.append(CELL_FIELDS[i]).append(" = ").append(CELL_VALUES[i]).append(' ');
            }
        }
        return b.append('}').toString();
    }

    /** Sets every field but one on a cell texture builder (through the same setters as a user). */
    private interface CellBuilder<T> {
        T build(int without);
    }

    private static HamierTexture hamier(int without) {
        CellTextureBuilder<HamierTexture> b = HamierTexture.builder();
        RGB[] c = {new RGB(0.9, 0.8, 0.7), new RGB(0.1, 0.2, 0.3), RGB.grey(0.05), RGB.BLACK};
        if (without != 0) { b.kdUn(c[0]); }
        if (without != 1) { b.kdDeux(c[1]); }
        if (without != 2) { b.kr(c[2]); }
        if (without != 3) { b.kt(c[3]); }
        if (without != 4) { b.ns(12); }
        if (without != 5) { b.nt(0); }
        if (without != 6) { b.step(0.75); }
        if (without != 7) { b.x(0.25); }
        if (without != 8) { b.y(-0.5); }
        return b.build();
    }

    private static MamierTexture mamier(int without) {
        CellTextureBuilder<MamierTexture> b = MamierTexture.builder();
        RGB[] c = {new RGB(0.9, 0.8, 0.7), new RGB(0.1, 0.2, 0.3), RGB.grey(0.05), RGB.BLACK};
        if (without != 0) { b.kdUn(c[0]); }
        if (without != 1) { b.kdDeux(c[1]); }
        if (without != 2) { b.kr(c[2]); }
        if (without != 3) { b.kt(c[3]); }
        if (without != 4) { b.ns(12); }
        if (without != 5) { b.nt(0); }
        if (without != 6) { b.step(0.75); }
        if (without != 7) { b.x(0.25); }
        if (without != 8) { b.y(-0.5); }
        return b.build();
    }

    @Test
    void hamierAndMamierNeedEveryFieldInAFileAndInABuilder() {
        for (String type : new String[] {"HamierTexture", "MamierTexture"}) {
            CellBuilder<?> builder = type.equals("HamierTexture") ? BuilderDefaultsTest::hamier : BuilderDefaultsTest::mamier;
            Class<?> cls = type.equals("HamierTexture") ? HamierTexture.class : MamierTexture.class;
            Object full = builder.build(-1);
            Object read = read(cellText(type, -1), cls);
            for (double x = -2.1; x < 2; x += 0.37) {
                for (double y = -2.3; y < 2; y += 0.41) {
                    Point3D p = new Point3D(x, y, 0);
                    assertEquals(((org.raja.texture.Texture) read).getLocalTexture(p),
                            ((org.raja.texture.Texture) full).getLocalTexture(p), type + " at " + p);
                }
            }
            for (int i = 0; i < CELL_FIELDS.length; i++) {
                int without = i;
                String text = cellText(type, i);
                assertThrows(SceneException.class, () -> read(text, cls), text);
                IllegalStateException e = assertThrows(IllegalStateException.class, () -> builder.build(without));
                assertTrue(e.getMessage().contains("'" + CELL_FIELDS[i] + "'"), e.getMessage());
            }
        }
        HamierTexture h = hamier(-1);
        assertEquals(h.getX(), h.toBuilder().build().getX());
        IllegalStateException e = assertThrows(IllegalStateException.class, () -> MamierTexture.builder().step(1).build());
        assertTrue(e.getMessage().contains("'kdUn', 'kdDeux', 'kr', 'kt', 'ns', 'nt', 'x', 'y'"), e.getMessage());
    }

    // ------------------------------------------------------------------ world, cameras, scene

    @Test
    void aWorldWithOnlyItsSolidIsTheBuilderWithOnlyItsSolid() {
        World read = read("World { solid = " + SOLID + " }", World.class);
        World built = World.builder().solid(read.getSolid()).build();
        assertEquals(read.getLights(), built.getLights());
        assertEquals(read.getBackgroundLight(), built.getBackgroundLight());
        assertEquals(read.getAmbiantLight(), built.getAmbiantLight());
        assertEquals(read.getAmbiantVolume(), built.getAmbiantVolume());
        assertSame(World.DEFAULT_AMBIANT_VOLUME, built.getAmbiantVolume());
        assertEquals(List.of(), built.getLights());
        assertThrows(IllegalStateException.class, () -> World.builder().build());
        assertThrows(SceneException.class, () -> read("World { }", World.class));
        World variant = built.toBuilder().backgroundLight(RGB.WHITE).build();
        assertEquals(RGB.WHITE, variant.getBackgroundLight());
        assertSame(built.getSolid(), variant.getSolid());
    }

    @Test
    void lightsAreAddedOrReplaced() {
        BasicSolid s = new BasicSolid(new BasicTexturedForm(new Sphere(new Point3D(0, 0, 0), 1),
                new PlainTexture(LocalTexture.diffuse(RGB.WHITE))));
        PointLightSource a = new PointLightSource(new Point3D(1, 2, 3), RGB.WHITE);
        PointLightSource b = new PointLightSource(new Point3D(3, 2, 1), RGB.grey(0.5));
        assertEquals(List.of(a, b), World.builder().solid(s).light(a).light(b).build().getLights());
        assertEquals(List.of(b), World.builder().solid(s).light(a).lights(List.of(b)).build().getLights());
        assertThrows(IllegalArgumentException.class, () -> World.builder().solid(s).light(null).build());
    }

    private static void assertSameRays(Camera a, Camera b) {
        for (double x = 0; x <= 1; x += 0.125) {
            for (double y = 0; y <= 1; y += 0.25) {
                Ray r = a.ray(x, y);
                Ray s = b.ray(x, y);
                assertEquals(r.getOrigin(), s.getOrigin());
                assertEquals(r.getDirection(), s.getDirection());
            }
        }
    }

    @Test
    void camerasNeedEveryFieldInAFileAndInABuilder() {
        HorizontalCamera read = read("HorizontalCamera { origin = Point3D { -6 ; 0 ; 2 } direction = Vector3D "
                + "{ 1 ; 0 ; -0.2 } focal = 2 screenWidth = 2 screenHeight = 1.5 }", HorizontalCamera.class);
        HorizontalCamera built = HorizontalCamera.builder().origin(new Point3D(-6, 0, 2))
                .direction(new Vector3D(1, 0, -0.2)).focal(2).screenWidth(2).screenHeight(1.5).build();
        assertSameRays(read, built);
        assertSameRays(built, built.toBuilder().build());
        IllegalStateException e = assertThrows(IllegalStateException.class,
                () -> HorizontalCamera.builder().origin(new Point3D(0, 0, 0)).focal(1).build());
        assertTrue(e.getMessage().contains("'direction', 'screenWidth', 'screenHeight'"), e.getMessage());
        assertThrows(SceneException.class, () -> read("HorizontalCamera { origin = Point3D { 0 ; 0 ; 0 } }",
                HorizontalCamera.class));
        assertThrows(IllegalArgumentException.class, () -> built.toBuilder().direction(new Vector3D(0, 0, 1)).build());

        StereoCamera stereo = read("StereoCamera { origin = Point3D { -6 ; 0 ; 2 } direction = Vector3D "
                + "{ 1 ; 0 ; -0.2 } focal = 2 screenWidth = 2 screenHeight = 1.5 step = 0.3 }", StereoCamera.class);
        StereoCamera stereoBuilt = StereoCamera.builder().origin(new Point3D(-6, 0, 2))
                .direction(new Vector3D(1, 0, -0.2)).focal(2).screenWidth(2).screenHeight(1.5).step(0.3).build();
        assertSameRays(stereo, stereoBuilt);
        assertSameRays(stereoBuilt, stereoBuilt.toBuilder().build());
        e = assertThrows(IllegalStateException.class, () -> StereoCamera.builder().origin(new Point3D(-6, 0, 2))
                .direction(new Vector3D(1, 0, -0.2)).focal(2).screenWidth(2).screenHeight(1.5).build());
        assertTrue(e.getMessage().contains("'step'"), e.getMessage());
        assertThrows(SceneException.class, () -> read("StereoCamera { origin = Point3D { -6 ; 0 ; 2 } direction = "
                + "Vector3D { 1 ; 0 ; -0.2 } focal = 2 screenWidth = 2 screenHeight = 1.5 }", StereoCamera.class));
    }

    @Test
    void aSceneNeedsItsWorldAndItsCamera() {
        IllegalStateException e = assertThrows(IllegalStateException.class, () -> Scene.builder().build());
        assertTrue(e.getMessage().contains("'world', 'camera'"), e.getMessage());
    }

    // ------------------------------------------------------------------ a whole scene, pixel for pixel

    /** The small scene of docs/scene-format.md, every field it may leave out left out. */
    static final String SCENE = "Scene { world = World { solid = Aggregate { solids = [\n"
            + "  BasicSolid { texturedForm = BasicTexturedForm {\n"
            + "    form = Plane { origin = Point3D { 0 ; 0 ; 0 } normal = Vector3D { 0 ; 0 ; 1 } }\n"
            + "    texture = DamierTexture { kdDeux = RGB { 0.2 ; 0.2 ; 0.3 } step = 1 } } },\n"
            + "  BasicSolid { texturedForm = BasicTexturedForm {\n"
            + "    form = Sphere { center = Point3D { 0 ; 0 ; 1.001 } radius = 1 }\n"
            + "    texture = PlainTexture { localTexture = LocalTexture { kd = RGB { 0.8 ; 0.1 ; 0.1 } krl = 0.5 ns = 40 } } } },\n"
            + "  BasicSolid { texturedForm = BasicTexturedForm {\n"
            + "    form = Sphere { center = Point3D { 1.5 ; -1.8 ; 0.6 } radius = 0.6 }\n"
            + "    texture = PlainTexture { localTexture = LocalTexture { krl = 0.8 krg = 0.05 ktg = 0.9 ns = 80 } } }\n"
            + "    volume = IsotropicVolume { 1.5 } }\n"
            + "] }\n"
            + "  lights = [ PointLightSource { origin = Point3D { -4 ; -4 ; 8 } light = RGB { 1 ; 1 ; 1 } } ]\n"
            + "  ambiantLight = RGB { 0.1 ; 0.1 ; 0.1 } }\n"
            + "  camera = HorizontalCamera { origin = Point3D { -6 ; 0 ; 2 } direction = Vector3D { 1 ; 0 ; -0.2 }\n"
            + "    focal = 2 screenWidth = 2 screenHeight = 1.5 } }";

    @Test
    void aSceneReadWithFieldsLeftOutRendersAsOneBuiltWithThemLeftOut() {
        BasicSolid floor = new BasicSolid(new BasicTexturedForm(new Plane(new Point3D(0, 0, 0), new Vector3D(0, 0, 1)),
                DamierTexture.builder().kdDeux(new RGB(0.2, 0.2, 0.3)).step(1).build()));
        BasicSolid ball = new BasicSolid(new BasicTexturedForm(new Sphere(new Point3D(0, 0, 1.001), 1),
                PlainTexture.builder().localTexture(LocalTexture.builder().kd(new RGB(0.8, 0.1, 0.1)).krl(0.5).ns(40)
                        .build()).build()));
        BasicSolid glass = new BasicSolid(new BasicTexturedForm(new Sphere(new Point3D(1.5, -1.8, 0.6), 0.6),
                new PlainTexture(LocalTexture.builder().krl(0.8).krg(0.05).ktg(0.9).ns(80).build())),
                new IsotropicVolume(1.5));
        Scene built = Scene.builder()
                .world(World.builder().solid(new Aggregate(List.of(floor, ball, glass), DirectedGraph.empty()))
                        .light(new PointLightSource(new Point3D(-4, -4, 8), RGB.WHITE)).ambiantLight(RGB.grey(0.1))
                        .build())
                .camera(HorizontalCamera.builder().origin(new Point3D(-6, 0, 2)).direction(new Vector3D(1, 0, -0.2))
                        .focal(2).screenWidth(2).screenHeight(1.5).build())
                .build();
        Scene read = READER.read(SCENE, "left-out.raj");
        Renderer renderer = new Renderer(RenderOptions.builder().size(96, 72).threads(1).build());
        BufferedImage a = renderer.render(read);
        BufferedImage b = renderer.render(built);
        int[] pa = a.getRGB(0, 0, 96, 72, null, 0, 96);
        int[] pb = b.getRGB(0, 0, 96, 72, null, 0, 96);
        assertArrayEquals(pa, pb, "the scene read and the scene built differ");
        // The image is not trivially uniform: the red ball, the floor and the background all show.
        assertTrue(java.util.Arrays.stream(pa).distinct().count() > 100, "too few colours");
    }
}
