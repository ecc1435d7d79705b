package org.raja.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.Vector3D;
import org.raja.form.Torus;
import org.raja.golden.GoldenAssert;
import org.raja.math.QuarticSolver;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.scene.Scene;
import org.raja.solid.Aggregate;
import org.raja.solid.BasicSolid;
import org.raja.solid.Solid;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.texturedform.CompositeForm;
import org.raja.texturedform.TexturedForm;

/**
 * {@code raja.shape.Torus} in scene files: reading (the solver as the number 0 or 1),
 * errors, writing, the {@link SceneRegistry#withTorusSolver} of {@code raja render --solver}, and
 * {@code scenes/torus.raj} rendered by both solvers to the same image.
 */
class TorusSceneTest {
    static final Path SCENE = Path.of(System.getProperty("basedir", ".")).resolve("scenes").resolve("torus.raj");
    private static final String RING = "center = Point3D { 1 ; 2 ; 3 } axis = Vector3D { 0 ; 0 ; 2 } "
            + "majorRadius = 2 minorRadius = 0.5";

    private static Torus read(String text) {
        return SceneReader.standard().read(text, "t.raj", Torus.class);
    }

    @Test
    void readsATorusWithTheFastSolverByDefault() {
        for (String name : new String[] {"raja.shape.Torus", "Torus"}) {
            Torus t = read(name + " { " + RING + " }");
            assertEquals(new Point3D(1, 2, 3), t.getCenter());
            assertEquals(new Vector3D(0, 0, 2), t.getGivenAxis());
            assertEquals(2, t.getMajorRadius());
            assertEquals(0.5, t.getMinorRadius());
            assertSame(QuarticSolver.FAST, t.getSolver());
        }
        assertSame(QuarticSolver.FAST, read("Torus { " + RING + " solver = 0 }").getSolver());
        assertSame(QuarticSolver.ROBUST, read("Torus { " + RING + " solver = 1 }").getSolver());
    }

    @Test
    void badFieldsArePositionedErrors() {
        SceneException e = assertThrows(SceneException.class, () -> read("Torus { " + RING + " solver = 2 }"));
        assertEquals("t.raj:1:113: invalid raja.shape.Torus: solver must be 0 (fast) or 1 (robust), was 2.0",
                e.getMessage());
        e = assertThrows(SceneException.class, () -> read("Torus {\n  center = Point3D { 0 ; 0 ; 0 } axis = Vector3D "
                + "{ 0 ; 0 ; 1 }\n  majorRadius = 1\n  minorRadius = 1.5 }"));
        assertEquals("t.raj:4:17: invalid raja.shape.Torus: minorRadius must be less than majorRadius (a ring torus), "
                + "was 1.5 with majorRadius 1.0", e.getMessage());
        e = assertThrows(SceneException.class, () -> read("Torus { center = Point3D { 0 ; 0 ; 0 } minorRadius = 1 }"));
        assertTrue(e.getMessage().contains("missing required field"), e.getMessage());
        e = assertThrows(SceneException.class, () -> read("Torus { " + RING + " solver = Point3D { 0 ; 0 ; 0 } }"));
        assertTrue(e.getMessage().contains("field 'solver' of raja.shape.Torus expects a number"), e.getMessage());
        e = assertThrows(SceneException.class, () -> read("Torus { " + RING + " radius = 1 }"));
        assertTrue(e.getMessage().contains("radius"), e.getMessage());
    }

    @Test
    void writesAndReadsBack() {
        Torus t = new Torus(new Point3D(1, -2, 0.5), new Vector3D(0, 3, 4), 1.5, 0.25, QuarticSolver.ROBUST);
        String text = SceneWriter.standard().write(t);
        assertTrue(text.contains("raja.shape.Torus"), text);
        assertTrue(text.contains("solver = 1"), text);
        Torus back = read(text);
        assertEquals(t.getCenter(), back.getCenter());
        assertEquals(t.getGivenAxis(), back.getGivenAxis(), "the axis as given, not normalised");
        assertEquals(t.getMajorRadius(), back.getMajorRadius());
        assertEquals(t.getMinorRadius(), back.getMinorRadius());
        assertSame(QuarticSolver.ROBUST, back.getSolver());
        assertSame(QuarticSolver.FAST, read(SceneWriter.standard().write(t.withSolver(QuarticSolver.FAST))).getSolver());
    }

    /** @return every torus of the scene, in the order met, each once */
    static List<Torus> tori(Scene scene) {
        List<Torus> out = new ArrayList<>();
        Map<Object, Boolean> seen = new IdentityHashMap<>();
        List<Object> todo = new ArrayList<>(List.of(scene.getWorld().getSolid()));
        while (!todo.isEmpty()) {
            Object o = todo.remove(0);
            if (seen.put(o, true) != null) {
                continue;
            }
            if (o instanceof Aggregate a) {
                todo.addAll(a.getSolids());
            } else if (o instanceof BasicSolid s) {
                todo.add(s.getTexturedForm());
            } else if (o instanceof CompositeForm c) {
                todo.addAll(c.getTexturedForms());
            } else if (o instanceof org.raja.texturedform.Complement c) {
                todo.add(c.getTexturedForm());
            } else if (o instanceof BasicTexturedForm f) {
                org.raja.form.Form form = f.getForm();
                if (form instanceof Torus t && !out.contains(t)) {
                    out.add(t);
                }
            } else if (!(o instanceof Solid) && !(o instanceof TexturedForm)) {
                throw new AssertionError("unexpected " + o);
            }
        }
        return out;
    }

    @Test
    void theTorusSceneHasThreeTori() {
        List<Torus> t = tori(SceneReader.standard().read(SCENE));
        assertEquals(3, t.size());
        assertEquals(2, t.stream().filter(x -> x.getSolver() == QuarticSolver.FAST).count(), "fast, the default");
        assertEquals(1, t.stream().filter(x -> x.getSolver() == QuarticSolver.ROBUST).count(), "solver = 1");
    }

    @Test
    void theOverrideSetsTheSolverOfEveryTorus() {
        for (QuarticSolver s : QuarticSolver.values()) {
            Scene scene = new SceneReader(SceneRegistry.standard().withTorusSolver(s)).read(SCENE);
            List<Torus> t = tori(scene);
            assertEquals(3, t.size());
            for (Torus x : t) {
                assertSame(s, x.getSolver());
            }
        }
    }

    @Test
    void theOverrideTouchesNothingElse() {
        String text = "Aggregate { solids = [ BasicSolid { texturedForm = BasicTexturedForm {\n"
                + "  form = Torus (@ring) { " + RING + " } texture = PlainTexture (@t) { localTexture = LocalTexture { } } } },\n"
                + "  BasicSolid { texturedForm = BasicTexturedForm { form = @ring texture = @t } },\n"
                + "  BasicSolid { texturedForm = BasicTexturedForm { form = raja.shape.Torus { " + RING + " solver = 0 }"
                + " texture = @t } },\n"
                + "  BasicSolid { texturedForm = BasicTexturedForm { form = Sphere { center = Point3D { 0 ; 0 ; 0 } "
                + "radius = 1 } texture = @t } } ] }";
        SceneReader robust = new SceneReader(SceneRegistry.standard().withTorusSolver(QuarticSolver.ROBUST));
        Solid s = robust.read(text, "o.raj", Solid.class);
        assertEquals(SceneWriter.standard().write(SceneReader.standard().read(text, "o.raj", Solid.class)).replace(
                "solver = 0", "solver = 1"), SceneWriter.standard().write(s), "nothing but the solvers changes");
        Aggregate a = assertInstanceOf(Aggregate.class, s);
        Torus first = (Torus) ((BasicTexturedForm) ((BasicSolid) a.getSolids().get(0)).getTexturedForm()).getForm();
        Torus shared = (Torus) ((BasicTexturedForm) ((BasicSolid) a.getSolids().get(1)).getTexturedForm()).getForm();
        Torus third = (Torus) ((BasicTexturedForm) ((BasicSolid) a.getSolids().get(2)).getTexturedForm()).getForm();
        assertSame(first, shared, "a labelled torus stays one object");
        assertSame(QuarticSolver.ROBUST, first.getSolver());
        assertSame(QuarticSolver.ROBUST, third.getSolver(), "a solver given in the file is replaced");
        // An error elsewhere keeps its position.
        SceneException e = assertThrows(SceneException.class, () -> new SceneReader(SceneRegistry.standard()
                .withTorusSolver(QuarticSolver.FAST)).read("Scene { world = World { solid = BasicSolid { } } camera = @none }",
                "e.raj"));
        assertTrue(e.getMessage().startsWith("e.raj:1:"), e.getMessage());
    }

    /** Both solvers render the torus scene to the same image, within the reference tolerance. */
    @Test
    void bothSolversRenderTheTorusSceneAlike() {
        Renderer renderer = new Renderer(RenderOptions.builder().size(320, 240).threads(2).build());
        BufferedImage fast = renderer.render(new SceneReader(SceneRegistry.standard().withTorusSolver(QuarticSolver.FAST)).read(SCENE));
        BufferedImage robust = renderer.render(new SceneReader(SceneRegistry.standard()
                .withTorusSolver(QuarticSolver.ROBUST)).read(SCENE));
        GoldenAssert.assertFaithful(fast, robust, "torus-robust-vs-fast");
    }
}
