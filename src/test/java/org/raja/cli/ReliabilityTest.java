package org.raja.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.raja.cli.MainTest.Run;
import org.raja.golden.Conformance;

/**
 * Reliability at the command line: limits and validation with their messages and exit codes,
 * output that is never half-written, and pixels independent of the thread count.
 */
@Tag("slow")
class ReliabilityTest {

    private static final String SPHERE_SCENE = "Scene { world = World { solid = Aggregate { solids = [ %s ] "
            + "priorities = [[ %s ]] } lights = [ PointLightSource { origin = Point3D { -5 ; 5 ; 5 } } ] } "
            + "camera = HorizontalCamera { origin = Point3D { -6 ; 0 ; 0 } direction = Vector3D { 1 ; 0 ; 0 } "
            + "focal = 1 screenWidth = 1 screenHeight = 0.75 } }";

    private static String glass(String label, double x, double index) {
        return "BasicSolid (@" + label + ") { texturedForm = BasicTexturedForm { form = Sphere { center = Point3D { "
                + x + " ; 0 ; 0 } radius = 1 } texture = PlainTexture { localTexture = LocalTexture { kd = 0.1 "
                + "ktg = 0.8 } } } volume = IsotropicVolume { " + index + " } }";
    }

    private static Path write(Path dir, String name, String text) throws IOException {
        Path p = dir.resolve(name);
        Files.writeString(p, text, StandardCharsets.UTF_8);
        return p;
    }

    private static void assertUsage(Run r, String fragment) {
        assertEquals(Main.USAGE, r.code(), r::toString);
        assertTrue(r.err().contains(fragment), () -> "expected '" + fragment + "' in " + r);
        r.assertNoStackTrace();
    }

    @Test
    void imageSizeBeyondTwoTo28PixelsIsRefused(@TempDir Path dir) {
        Run r = MainTest.run("render", MainTest.original("csg.raj").toString(), "-r", "20000x20000", "-o",
                dir.resolve("x.png").toString());
        assertUsage(r, "exceeds 268435456 pixels");
        assertFalse(Files.exists(dir.resolve("x.png")));
    }

    @Test
    void depthAndSupersamplingLimits(@TempDir Path dir) {
        String scene = MainTest.original("csg.raj").toString();
        String out = dir.resolve("x.png").toString();
        assertUsage(MainTest.run("render", scene, "-d", "1001", "-o", out), "depth must lie in 1..1000");
        assertUsage(MainTest.run("render", scene, "-d", "0", "-o", out), "depth must lie in 1..1000");
        assertUsage(MainTest.run("render", scene, "-a", "65", "-o", out), "at most 64");
        assertUsage(MainTest.run("render", scene, "-a", "-1", "-o", out), "0 or more");
        assertUsage(MainTest.run("render", scene, "--threads", "0", "-o", out), "threads must be at least 1");
    }

    @Test
    void invalidValuesNameFieldAndPosition(@TempDir Path dir) throws IOException {
        String[][] cases = {
            {"Sphere { center = Point3D { 0 ; 0 ; 0 } radius = -1 }", "1:50", "radius must be positive"},
            {"Sphere { center = Point3D { 0 ; 0 ; 0 } radius = 0 }", "1:50", "radius must be positive"},
            {"Plane { origin = Point3D { 0 ; 0 ; 0 } normal = Vector3D { 0 ; 0 ; 0 } }", "1:49", "normal must not have length zero"},
            {"Cylinder { origin = Point3D { 0 ; 0 ; 0 } direction = Vector3D { 0 ; 0 ; 0 } radius = 1 }", "1:55",
                "direction must not have length zero"},
            {"Cone { origin = Point3D { 0 ; 0 ; 0 } direction = Vector3D { 0 ; 0 ; 1 } angle = 1.6 }", "1:79",
                "angle must lie in (0, pi/2)"},
            {"Cone { origin = Point3D { 0 ; 0 ; 0 } direction = Vector3D { 0 ; 0 ; 1 } angle = 0 }", "1:79",
                "angle must lie in (0, pi/2)"},
            {"Sphere { center = Point3D { 1e101 ; 0 ; 0 } radius = 1 }", "1:28", "out of range"},
            {"Sphere { center = Point3D { NaN ; 0 ; 0 } radius = 1 }", "1:28", "NaN"},
            {"Sphere { center = Point3D { 0 ; 0 ; 0 } radius = 1e999 }", "1:50", "bad number '1e999'"},
            {"RGB { -0.5 ; 0 ; 0 }", "1:1", "non-negative"},
        };
        for (String[] c : cases) {
            String text = "Scene { world = World { solid = BasicSolid { texturedForm = BasicTexturedForm { form = "
                    + "PLACE texture = PlainTexture { localTexture = LocalTexture { kd = 1 } } } } } camera = "
                    + "HorizontalCamera { origin = Point3D { -6 ; 0 ; 0 } direction = Vector3D { 1 ; 0 ; 0 } focal = 1 "
                    + "screenWidth = 1 screenHeight = 1 } }";
            String scene = c[0].startsWith("RGB")
                    ? text.replace("PLACE", "Sphere { center = Point3D { 0 ; 0 ; 0 } radius = 1 }")
                            .replace("kd = 1", "kd = " + c[0])
                    : text.replace("PLACE", c[0]);
            Path f = write(dir, "bad.raj", scene);
            Run r = MainTest.run("check", f.toString());
            assertEquals(Main.USAGE, r.code(), r::toString);
            assertTrue(r.err().contains(c[2]), () -> "expected '" + c[2] + "' in " + r);
            assertTrue(r.err().startsWith(f.toString() + ":1:"), r::toString);
            r.assertNoStackTrace();
        }
    }

    @Test
    @Conformance
    void refractiveIndexMustBePositiveWhereLightIsTransmitted(@TempDir Path dir) throws IOException {
        Path f = write(dir, "n.raj", String.format(SPHERE_SCENE, glass("g", 0, 0.0), ""));
        Run r = MainTest.run("check", f.toString());
        assertUsage(r, "refractive index must be positive");
        // The original's opaque floors with index 0 still load (transparency.raj).
        assertEquals(Main.OK, MainTest.run("check", MainTest.original("transparency.raj").toString()).code());
        Path neg = write(dir, "neg.raj", String.format(SPHERE_SCENE, glass("g", 0, -1.5), ""));
        assertUsage(MainTest.run("check", neg.toString()), "refractive index must be positive");
    }

    @Test
    void priorityGraphsAreCheckedWhenRead(@TempDir Path dir) throws IOException {
        String three = glass("a", 0, 1.5) + ", " + glass("b", 0.5, 1.3) + ", " + glass("c", 1, 1.2);
        assertUsage(MainTest.run("check", write(dir, "self.raj", String.format(SPHERE_SCENE, three, "@a >> @a")).toString()),
                "priority of @a over itself");
        assertUsage(MainTest.run("check", write(dir, "opp.raj",
                String.format(SPHERE_SCENE, three, "@a >> @b, @b >> @a")).toString()),
                "opposite priorities @b >> @a and @a >> @b");
        // A cycle is accepted when read: it is ambiguous only where all its solids overlap.
        assertEquals(Main.OK, MainTest.run("check", write(dir, "cyc.raj",
                String.format(SPHERE_SCENE, three, "@a >> @b, @b >> @c, @c >> @a")).toString()).code());
    }

    @Test
    void aCycleOfPrioritiesWhereAllItsSolidsOverlapFailsTheRenderNamingThem(@TempDir Path dir) throws IOException {
        String three = glass("a", 0, 1.5) + ", " + glass("b", 0.5, 1.3) + ", " + glass("c", 1, 1.2);
        Path f = write(dir, "cyc.raj", String.format(SPHERE_SCENE, three, "@a >> @b, @b >> @c, @c >> @a"));
        Path out = dir.resolve("cyc.png");
        Run r = MainTest.run("render", f.toString(), "-r", "40x30", "-o", out.toString(), "-q");
        assertEquals(Main.FAILURE, r.code(), r::toString);
        assertTrue(r.err().contains("ambiguous priorities") && r.err().contains("@a") && r.err().contains("@b")
                && r.err().contains("@c"), r::toString);
        assertEquals(1, r.err().strip().lines().count(), r::toString);
        r.assertNoStackTrace();
        assertFalse(Files.exists(out), "no image is written");
    }

    @Test
    void anOverlapWithoutPriorityFailsTheRenderNamingBothAndWritesNothing(@TempDir Path dir) throws IOException {
        Path f = write(dir, "overlap.raj", String.format(SPHERE_SCENE, glass("left", 0, 1.5) + ", " + glass("right", 0.8, 1.3), ""));
        Path out = dir.resolve("overlap.png");
        byte[] before = "an existing image".getBytes(StandardCharsets.UTF_8);
        Files.write(out, before);
        Run r = MainTest.run("render", f.toString(), "-r", "40x30", "-o", out.toString(), "-q");
        assertEquals(Main.FAILURE, r.code(), r::toString);
        assertTrue(r.err().contains("@left") && r.err().contains("@right") && r.err().contains("overlap at"), r::toString);
        r.assertNoStackTrace();
        assertArrayEquals(before, Files.readAllBytes(out));
        assertEquals(List.of(), temporaryFiles(dir));
    }

    @Test
    @Conformance
    void samePngBytesWhateverTheThreadCount(@TempDir Path dir) throws IOException {
        String scene = MainTest.original("nested.raj").toString();
        Path one = dir.resolve("one.png");
        Path many = dir.resolve("many.png");
        assertEquals(Main.OK, MainTest.run("render", scene, "-r", "160x120", "-d", "8", "--threads", "1", "-o",
                one.toString(), "-q").code());
        assertEquals(Main.OK, MainTest.run("render", scene, "-r", "160x120", "-d", "8", "--threads", "4", "-o",
                many.toString(), "-q").code());
        assertArrayEquals(Files.readAllBytes(one), Files.readAllBytes(many));
    }

    @Test
    @Conformance
    void refusesToWriteOverTheScene(@TempDir Path dir) throws IOException {
        Path scene = Files.copy(MainTest.original("csg.raj"), dir.resolve("csg.raj"));
        byte[] before = Files.readAllBytes(scene);
        assertUsage(MainTest.run("render", scene.toString(), "-o", scene.toString(), "-q"), "refusing to write");
        assertArrayEquals(before, Files.readAllBytes(scene));
    }

    /** A separate JVM, killed while it renders, leaves the old image and no temporary file. */
    @Test
    @Conformance
    void anInterruptedRenderLeavesTheOldFileAndNoTemporaryFile(@TempDir Path dir) throws Exception {
        Path out = dir.resolve("big.png");
        byte[] before = "the previous image".getBytes(StandardCharsets.UTF_8);
        Files.write(out, before);
        Process p = java("-Xmx512m", "render", MainTest.original("transparency.raj").toString(), "-r", "2400x1800",
                "-a", "3", "-o", out.toString(), "-q");
        Thread.sleep(1500);
        assertTrue(p.isAlive(), "the render ended too soon to be interrupted");
        p.destroy(); // SIGTERM: the JVM runs its shutdown hooks, as on Ctrl-C (SIGINT)
        assertTrue(p.waitFor(30, TimeUnit.SECONDS));
        assertNotEquals(0, p.exitValue());
        assertArrayEquals(before, Files.readAllBytes(out));
        assertEquals(List.of(), temporaryFiles(dir));
    }

    /** The heap check: an image the heap cannot hold is a usage error, not an OutOfMemoryError. */
    @Test
    void anImageBeyondTheHeapIsRefused(@TempDir Path dir) throws Exception {
        Process p = java("-Xmx64m", "render", MainTest.original("csg.raj").toString(), "-r", "8000x6000", "-o",
                dir.resolve("x.png").toString(), "-q");
        assertTrue(p.waitFor(60, TimeUnit.SECONDS));
        String err = new String(p.getErrorStream().readAllBytes(), StandardCharsets.UTF_8);
        assertEquals(Main.USAGE, p.exitValue(), err);
        assertTrue(err.contains("more than the") && err.contains("heap"), err);
        assertFalse(err.contains("OutOfMemoryError"), err);
    }

    private static Process java(String heap, String... args) throws IOException {
        List<String> cmd = new ArrayList<>();
        cmd.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        cmd.add(heap);
        cmd.add("-cp");
        cmd.add(System.getProperty("java.class.path"));
        cmd.add(Main.class.getName());
        cmd.addAll(List.of(args));
        return new ProcessBuilder(cmd).redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
    }

    private static List<String> temporaryFiles(Path dir) throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            return s.map(x -> x.getFileName().toString()).filter(n -> n.endsWith(".tmp")).toList();
        }
    }

}
