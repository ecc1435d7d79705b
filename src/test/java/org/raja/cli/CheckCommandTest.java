package org.raja.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.raja.cli.MainTest.original;
import static org.raja.cli.MainTest.run;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;
import org.junit.jupiter.api.io.TempDir;
import org.raja.cli.MainTest.Run;
import org.raja.golden.Conformance;

/** {@code raja check}: validates a scene and prints what it holds. */
class CheckCommandTest {

    @TempDir
    Path dir;

    private static List<String> lines(String s) {
        return List.of(s.replace("\r\n", "\n").split("\n"));
    }

    @Test
    @Conformance
    void nestedRaj() {
        Path scene = original("nested.raj");
        Run r = run("check", scene.toString());
        assertEquals(0, r.code(), r::toString);
        assertEquals(List.of(scene + ": OK",
                "  solids: 4 in 1 aggregate, 3 priorities",
                "  forms: 4 (1 Plane, 3 Sphere)",
                "  lights: 1 (1 point, 0 directional)",
                "  camera: HorizontalCamera at (-6.0, 0.0, 1.2) looking along [1.0, 0.0, -0.2], focal 2.2,"
                        + " screen 2.0 x 1.5",
                "  depth: 3 levels of solids and textured forms (at most 50000)"), lines(r.out()));
        assertEquals("", r.err(), r::toString);
    }

    @Test
    @Conformance
    void csgRaj() {
        Path scene = original("csg.raj");
        Run r = run("check", scene.toString());
        assertEquals(0, r.code(), r::toString);
        List<String> l = lines(r.out());
        assertEquals(scene + ": OK", l.get(0));
        assertEquals("  solids: 5 in 1 aggregate, 0 priorities", l.get(1));
        assertEquals("  forms: 11 (1 Cone, 1 Cylinder, 5 Plane, 4 Sphere)", l.get(2));
        assertEquals("  lights: 2 (1 point, 1 directional)", l.get(3));
        assertTrue(l.get(4).startsWith("  camera: HorizontalCamera at (-9.0, 0.0, 2.5)"), r::toString);
        assertEquals("  depth: 5 levels of solids and textured forms (at most 50000)", l.get(5));
        // the floor (solid #1) and the two solids standing on it share its plane z = -2
        assertEquals(List.of("  contact: solid #1 of an aggregate and solid #4 of an aggregate touch along Plane"
                + " (origin (0.0, 0.0, -2.0), normal [0.0, 0.0, 1.0]): one boundary between them, no priority needed",
                "  contact: solid #1 of an aggregate and solid #5 of an aggregate touch along Plane (origin (0.0, 0.0,"
                        + " -2.0), normal [0.0, 0.0, 1.0]): one boundary between them, no priority needed"),
                l.subList(6, l.size()), "nothing else to warn of: #4 and #5 stand apart");
    }

    @Test
    @Conformance
    void transparencyRaj() {
        Path scene = original("transparency.raj");
        Run r = run("check", scene.toString());
        assertEquals(0, r.code(), r::toString);
        List<String> l = lines(r.out());
        assertEquals("  solids: 21 in 1 aggregate, 0 priorities", l.get(1));
        assertEquals("  forms: 21 (1 Plane, 20 Sphere)", l.get(2));
        assertEquals("  lights: 1 (1 point, 0 directional)", l.get(3));
        assertTrue(l.get(4).contains("focal 6.5"), r::toString);
    }

    @Test
    @Conformance
    void countsMatchTheFileText() throws IOException {
        // independent of the summary code: count the class names in the files
        for (String name : new String[] {"nested.raj", "csg.raj", "transparency.raj"}) {
            Path scene = original(name);
            String text = Files.readString(scene);
            int solids = count(text, "raja.shape.BasicSolid");
            int forms = count(text, "raja.shape.Sphere") + count(text, "raja.shape.Plane")
                    + count(text, "raja.shape.Cylinder") + count(text, "raja.shape.Cone");
            int lights = count(text, "raja.light.PointLightSource") + count(text, "raja.light.DirectionalLightSource");
            List<String> l = lines(run("check", scene.toString()).out());
            assertTrue(l.get(1).startsWith("  solids: " + solids + " "), name + ": " + l);
            assertTrue(l.get(2).startsWith("  forms: " + forms + " "), name + ": " + l);
            assertTrue(l.get(3).startsWith("  lights: " + lights + " "), name + ": " + l);
        }
    }

    private static int count(String text, String word) {
        int n = 0;
        for (int i = text.indexOf(word); i >= 0; i = text.indexOf(word, i + 1)) {
            char next = i + word.length() < text.length() ? text.charAt(i + word.length()) : ' ';
            if (!Character.isLetterOrDigit(next)) {
                n++;
            }
        }
        return n;
    }

    @TestFactory
    Stream<DynamicTest> everyProjectSceneChecks() {
        Path scenes = Path.of(System.getProperty("basedir", ".")).resolve("scenes");
        List<Path> files = new ArrayList<>();
        if (Files.isDirectory(scenes)) {
            try (Stream<Path> s = Files.walk(scenes)) {
                s.filter(p -> p.toString().endsWith(".raj") && Files.isRegularFile(p)).sorted().forEach(files::add);
            } catch (IOException e) {
                throw new AssertionError(e);
            }
        }
        return files.stream().map(p -> DynamicTest.dynamicTest(p.getFileName().toString(), () -> {
            Run r = run("check", p.toString());
            assertEquals(0, r.code(), r::toString);
            assertTrue(r.out().startsWith(p + ": OK"), r::toString);
        }));
    }

    @Test
    void badSceneExitsTwo() throws IOException {
        Path scene = dir.resolve("bad.raj");
        Files.writeString(scene, "raja.renderer.Scene {\n  world = raja.renderer.World {\n    solid = raja.shape.BasicSolid { }\n"
                + "  }\n}\n");
        Run r = run("check", scene.toString());
        assertEquals(2, r.code(), r::toString);
        assertEquals(scene + ":3:13: raja.shape.BasicSolid is missing required field 'texturedForm'\n",
                r.err().replace("\r\n", "\n"), r::toString);
        assertFalse(r.out().contains("OK"), r::toString);
        r.assertNoStackTrace();
        try (Stream<Path> s = Files.list(dir)) {
            assertEquals(List.of(scene), s.toList(), "check writes nothing");
        }
    }

    @Test
    void syntaxErrorExitsTwo() throws IOException {
        Path scene = dir.resolve("syntax.raj");
        Files.writeString(scene, "raja.renderer.Scene {\n  world = raja.renderer.World {\n");
        Run r = run("check", scene.toString());
        assertEquals(2, r.code(), r::toString);
        assertTrue(r.err().startsWith(scene + ":3:1: unterminated"), r::toString);
        r.assertNoStackTrace();
    }

    @Test
    void missingSceneExitsTwo() {
        Path scene = dir.resolve("missing.raj");
        Run r = run("check", scene.toString());
        assertEquals(2, r.code(), r::toString);
        assertTrue(r.err().startsWith(scene + ": cannot read file"), r::toString);
        r.assertNoStackTrace();
    }

    @Test
    void checkNeedsAScene() {
        Run r = run("check");
        assertEquals(2, r.code(), r::toString);
        assertTrue(r.err().startsWith("raja: "), r::toString);
        assertTrue(r.err().contains("SCENE"), r::toString);
        assertTrue(r.err().contains("Try 'raja check --help' for more."), r::toString);
        r.assertNoStackTrace();
    }

    @Test
    void debugShowsTheStackTrace() throws IOException {
        Path scene = dir.resolve("bad.raj");
        Files.writeString(scene, "raja.renderer.Scene { world = 1 }");
        Run r = run("check", "--debug", scene.toString());
        assertEquals(2, r.code(), r::toString);
        assertTrue(r.err().startsWith(scene + ":1:31: "), r::toString);
        assertTrue(r.err().contains("\tat org.raja."), r::toString);
    }

    @Test
    void helpOfCheck() {
        Run r = run("check", "--help");
        assertEquals(0, r.code(), r::toString);
        assertTrue(r.out().contains("Usage: raja check"), r::toString);
        assertTrue(r.out().contains("SCENE"), r::toString);
    }

    @Test
    void aLabelChainBeyondTheDepthLimitIsAPositionedErrorWhereItWasCalledOk() throws IOException {
        // 300,000 one-member Aggregates, each referring to the next through its label (defined in
        // the ignored textureIn of the floor): check said OK, and render overflowed its stack.
        int n = 300_000;
        StringBuilder b = new StringBuilder("Scene { world = World { solid = Aggregate { solids = [\n"
                + "BasicSolid { texturedForm = BasicTexturedForm { form = Plane { origin = Point3D { 0 ; 0 ; -5 }"
                + " normal = Vector3D { 0 ; 0 ; 1 } } texture = PlainTexture (@t) { localTexture = LocalTexture { } }"
                + " textureIn = [\n");
        for (int i = 0; i < n; i++) {
            b.append("Aggregate (@a").append(i).append(") { solids = [ @a").append(i + 1).append(" ] },\n");
        }
        b.append("BasicSolid (@a").append(n).append(") { texturedForm = BasicTexturedForm { form = Sphere { center ="
                + " Point3D { 0 ; 0 ; 0 } radius = 1 } texture = @t } }\n] } }, @a0 ] } }\n camera = HorizontalCamera {"
                + " origin = Point3D { -5 ; 0 ; 0 } direction = Vector3D { 1 ; 0 ; 0 } focal = 1 screenWidth = 1"
                + " screenHeight = 1 } }\n");
        Path scene = dir.resolve("chain.raj");
        Files.writeString(scene, b);
        Run r = run("check", scene.toString());
        assertEquals(2, r.code(), r::toString);
        // Binding follows @a0, @a1... down, and stops where objects nest past the limit and a margin:
        // at one of the chain's lines, each of which holds one Aggregate.
        String m = r.err().strip();
        String prefix = scene + ":";
        assertTrue(m.startsWith(prefix), m);
        int line = Integer.parseInt(m.substring(prefix.length(), m.indexOf(':', prefix.length())));
        assertTrue(line > org.raja.form.ShapeDepth.MAX && line < n, m);
        assertEquals(prefix + line + ":1: objects nested more than " + (org.raja.form.ShapeDepth.MAX + 64)
                + " deep through labels (a scene graph may be " + org.raja.form.ShapeDepth.MAX + " deep)", m);
        r.assertNoStackTrace();
    }

    // ------------------------------------------------------------------ several files (issue 30)

    private static final Path TORUS = Path.of("scenes", "torus.raj");

    @Test
    void oneFilesReportIsAsItWas() {
        // the output of raja check scenes/torus.raj before check took several files, byte for byte
        Run r = run("check", TORUS.toString());
        assertEquals(0, r.code(), r::toString);
        String n = System.lineSeparator();
        assertEquals(TORUS + ": OK" + n
                + "  solids: 5 in 1 aggregate, 0 priorities" + n
                + "  forms: 6 (2 Plane, 1 Sphere, 3 Torus)" + n
                + "  lights: 2 (1 point, 1 directional)" + n
                + "  camera: HorizontalCamera at (-7.5, -4.2, 3.4) looking along [8.0, 4.0, -2.9], focal 2.2, screen 2.0"
                + " x 1.5" + n
                + "  depth: 4 levels of solids and textured forms (at most 50000)" + n, r.out());
        assertEquals("", r.err());
    }

    @Test
    void severalFilesGetOneReportEachInOrder() throws IOException {
        // raja check scenes/*.raj: "Unmatched arguments from index 2" before
        List<Path> shipped;
        try (Stream<Path> s = Files.list(Path.of("scenes"))) {
            shipped = s.filter(p -> p.toString().endsWith(".raj")).sorted().toList();
        }
        assertTrue(shipped.size() >= 5, shipped::toString);
        List<String> args = new ArrayList<>(List.of("check"));
        StringBuilder expected = new StringBuilder();
        for (Path p : shipped) {
            args.add(p.toString());
            Run one = run("check", p.toString());
            assertEquals(0, one.code(), one::toString);
            expected.append(one.out());
        }
        Run r = run(args.toArray(new String[0]));
        assertEquals(0, r.code(), r::toString);
        assertEquals(expected.toString(), r.out(), "each file's report, as check alone prints it, in order");
        assertEquals(shipped.size(), lines(r.out()).stream().filter(l -> l.endsWith(": OK")).count());
        assertEquals("", r.err());
    }

    @Test
    void aBadFileDoesNotStopTheOthersAndTheWorstCodeWins() throws IOException {
        Path syntax = Files.writeString(dir.resolve("syntax.raj"), "raja.renderer.Scene {\n  world = raja.renderer.World {\n");
        Path missing = dir.resolve("missing.raj");
        Run r = run("check", TORUS.toString(), syntax.toString(), missing.toString(), TORUS.toString());
        assertEquals(Main.USAGE, r.code(), r::toString);
        Run good = run("check", TORUS.toString());
        assertEquals(good.out() + good.out(), r.out(), "both good files are reported");
        List<String> err = lines(r.err());
        assertEquals(2, err.size(), r::toString);
        assertEquals(run("check", syntax.toString()).err().strip(), err.get(0));
        assertEquals(run("check", missing.toString()).err().strip(), err.get(1));
        assertTrue(err.get(0).startsWith(syntax + ":3:1: unterminated"), r::toString);
        assertTrue(err.get(1).startsWith(missing + ": cannot read file"), r::toString);
        r.assertNoStackTrace();
        // all bad: still every file, still 2
        Run bad = run("check", missing.toString(), syntax.toString());
        assertEquals(Main.USAGE, bad.code(), bad::toString);
        assertEquals("", bad.out());
        assertEquals(2, lines(bad.err()).size(), bad::toString);
    }

    @Test
    void theWorstCodeIsAFailureThenABadFileThenSuccess() {
        assertEquals(Main.OK, CheckCommand.worse(Main.OK, Main.OK));
        assertEquals(Main.USAGE, CheckCommand.worse(Main.OK, Main.USAGE));
        assertEquals(Main.USAGE, CheckCommand.worse(Main.USAGE, Main.OK));
        assertEquals(Main.FAILURE, CheckCommand.worse(Main.USAGE, Main.FAILURE));
        assertEquals(Main.FAILURE, CheckCommand.worse(Main.FAILURE, Main.USAGE));
        assertEquals(Main.FAILURE, CheckCommand.worse(Main.OK, Main.FAILURE));
    }

    @Test
    void helpOfCheckSaysItTakesSeveralFiles() {
        Run r = run("check", "--help");
        assertEquals(0, r.code(), r::toString);
        assertTrue(r.out().contains("Usage: raja check [-hvV] SCENE..."), r::toString);
    }
}
