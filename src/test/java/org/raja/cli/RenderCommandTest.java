package org.raja.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.raja.cli.MainTest.original;
import static org.raja.cli.MainTest.run;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.raja.cli.MainTest.Run;
import org.raja.golden.Conformance;
import org.raja.golden.Shared;
import org.raja.io.SceneReader;
import org.raja.renderer.BasicSampler;
import org.raja.renderer.DiadicSampler;
import org.raja.renderer.GridSampler;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.scene.Scene;

/** {@code raja render}: options, output, and every way it can fail. */
class RenderCommandTest {

    private static final Path NESTED = original("nested.raj");
    private static Scene nested;

    @TempDir
    Path dir;

    @BeforeAll
    static void readScene() {
        // without ../shared only the tests that need no scene of it run (the others are @Conformance)
        nested = Shared.isPresent() ? SceneReader.standard().read(NESTED) : null;
    }

    static int[] pixels(BufferedImage image) {
        return image.getRGB(0, 0, image.getWidth(), image.getHeight(), null, 0, image.getWidth());
    }

    static BufferedImage readPng(Path p) throws IOException {
        assertTrue(Files.isRegularFile(p), "no image at " + p);
        BufferedImage image = ImageIO.read(p.toFile());
        assertNotNull(image, "not a readable image: " + p);
        return image;
    }

    /**
     * The library's options with the command line's defaults, {@link RenderOptions#recommended()}
     * (adaptive level 4, depth 8): the library's own defaults stay the original's (basic sampler,
     * depth 5).
     */
    static RenderOptions.Builder cli() {
        return RenderOptions.recommended().toBuilder();
    }

    /** The pixels the library gives for these options (the command line must give the same). */
    static int[] expected(Scene scene, RenderOptions.Builder options) {
        return pixels(new Renderer(options.build()).render(scene));
    }

    private Run render(String... args) {
        return run(Stream.concat(Stream.of("render"), Arrays.stream(args)).toArray(String[]::new));
    }

    private List<Path> filesIn(Path d) throws IOException {
        try (Stream<Path> s = Files.list(d)) {
            return s.sorted().toList();
        }
    }

    /** Two transparent spheres that overlap, with no priority between them. */
    static final String OVERLAP = "Scene {\n"
            + "  world = World {\n"
            + "    solid = Aggregate { solids = [\n"
            + "      BasicSolid (@left) { texturedForm = BasicTexturedForm {\n"
            + "        form = Sphere { center = Point3D { 10 ; 0.6 ; 0 } radius = 1 }\n"
            + "        texture = PlainTexture { localTexture = LocalTexture { kd = 0.05 krg = 0.1 ktg = 0.85 } } }\n"
            + "        volume = IsotropicVolume { 1.5 } },\n"
            + "      BasicSolid (@right) { texturedForm = BasicTexturedForm {\n"
            + "        form = Sphere { center = Point3D { 10 ; -0.6 ; 0 } radius = 1 }\n"
            + "        texture = PlainTexture { localTexture = LocalTexture { kd = 0.05 krg = 0.1 ktg = 0.85 } } }\n"
            + "        volume = IsotropicVolume { 1.33 } }\n"
            + "    ] }\n"
            + "    lights = [ PointLightSource { origin = Point3D { 0 ; 3 ; 5 } } ]\n"
            + "    backgroundLight = RGB { 0.3 ; 0.4 ; 0.6 }\n"
            + "  }\n"
            + "  camera = HorizontalCamera { origin = Point3D { 0 ; 0 ; 0 } direction = Vector3D { 1 ; 0 ; 0 }\n"
            + "    focal = 2 screenWidth = 2 screenHeight = 1.5 }\n"
            + "}\n";

    // ------------------------------------------------------------------ success

    @Test
    @Conformance
    void rendersAScene() throws IOException {
        Path out = dir.resolve("nested.png");
        Run r = render(NESTED.toString(), "-o", out.toString(), "-r", "64x48", "-q");
        assertEquals(0, r.code(), r::toString);
        assertEquals("", r.out(), r::toString);
        assertEquals("", r.err(), "quiet: no summary " + r);
        BufferedImage image = readPng(out);
        assertEquals(64, image.getWidth());
        assertEquals(48, image.getHeight());
        assertArrayEquals(expected(nested, cli().size(64, 48)), pixels(image),
                "the library's image with the command line's defaults: depth 8, accuracy 1, adaptive 2");
        assertEquals(List.of(out), filesIn(dir), "no temporary file is left behind");
    }

    @Test
    void statsPrintEveryPhaseOfTheProcessWithANumber() {
        // where a process's time goes: JVM start to main, setup (arguments and output checked), read (parse and bind in one pass), build, render (with
        // the JIT's warm-up), encode, write; no timed assertion, only that each is a number
        Path scene = java.nio.file.Paths.get("scenes", "nested-glass.raj");
        Run r = render(scene.toString(), "-o", dir.resolve("s.png").toString(), "-r", "40x30", "-q", "--stats");
        assertEquals(0, r.code(), r::toString);
        String number = "[0-9][0-9,]*(\\.[0-9]+)?";
        for (String phase : new String[] {"jvm start", "setup", "read", "build", "render", "encode", "write", "total"}) {
            assertTrue(java.util.regex.Pattern.compile("(?m)^" + phase + " +" + number + " s").matcher(r.err()).find(),
                    phase + " in:\n" + r.err());
        }
        assertTrue(java.util.regex.Pattern.compile("(?m)^warm-up +" + number + " rays/s per thread in the first tiles, "
                + number + " later").matcher(r.err()).find(), r.err());
        assertTrue(java.util.regex.Pattern.compile("(?m)^total .*; " + number + " classes loaded\\)").matcher(r.err())
                .find(), r.err());
    }

    @Test
    void theCommandLinesPngIsTheLibrarysRecommendedPngByteForByte() throws IOException {
        // the README's first scene, shipped with the project
        Path scene = java.nio.file.Paths.get("scenes", "nested-glass.raj");
        Path cli = dir.resolve("cli.png");
        Run r = render(scene.toString(), "-o", cli.toString(), "-r", "40x30", "-q");
        assertEquals(0, r.code(), r::toString);
        Path library = dir.resolve("library.png");
        new Renderer(RenderOptions.recommended().toBuilder().size(40, 30).build())
                .renderToPng(SceneReader.standard().read(scene), library);
        assertArrayEquals(Files.readAllBytes(library), Files.readAllBytes(cli));
    }

    @Test
    @Conformance
    void longOptionNames() throws IOException {
        Path out = dir.resolve("long.png");
        Run r = render(NESTED.toString(), "--output", out.toString(), "--resolution", "40X30", "--quiet",
                "--depth", "2");
        assertEquals(0, r.code(), r::toString);
        BufferedImage image = readPng(out);
        assertEquals(40, image.getWidth());
        assertEquals(30, image.getHeight());
        assertArrayEquals(expected(nested, cli().size(40, 30).depth(2)), pixels(image));
    }

    @Test
    @Conformance
    void withoutQuietASummaryGoesToStandardError() throws IOException {
        Path out = dir.resolve("summary.png");
        Run r = render(NESTED.toString(), "-o", out.toString(), "-r", "16x12");
        assertEquals(0, r.code(), r::toString);
        assertEquals("", r.out(), r::toString);
        assertTrue(r.err().startsWith("nested.raj: 16x12, "), r::toString);
        assertTrue(r.err().contains("depth 8"), r::toString);
        assertTrue(r.err().contains(out.toString()), r::toString);
        r.assertNoStackTrace();
        assertEquals(16, readPng(out).getWidth());
    }

    @Test
    void withoutSceneRendersTheEmbeddedDefaultScene() throws IOException {
        Path out = dir.resolve("default.png");
        Run r = render("-o", out.toString(), "-r", "32x24", "-q");
        assertEquals(0, r.code(), r::toString);
        BufferedImage image = readPng(out);
        assertEquals(32, image.getWidth());
        assertEquals(24, image.getHeight());
        Scene embedded = SceneReader.standard().read(RenderCommand.defaultSceneText(), RenderCommand.DEFAULT_SCENE);
        int[] px = pixels(image);
        assertArrayEquals(expected(embedded, cli().size(32, 24)), px);
        assertTrue(Arrays.stream(px).distinct().count() > 10, "a real picture, not a blank");
    }

    @Test
    void embeddedDefaultSceneIsAValidScene() {
        String text = RenderCommand.defaultSceneText();
        assertTrue(text.contains("Scene"), text);
        Scene s = SceneReader.standard().read(text, RenderCommand.DEFAULT_SCENE);
        assertNotNull(s.getWorld().getSolid());
    }

    @Test
    @Conformance
    void antialiasingUsesTheGridSampler() throws IOException {
        Path out = dir.resolve("a2.png");
        Run r = render(NESTED.toString(), "-o", out.toString(), "-r", "48x36", "-q", "-a", "2");
        assertEquals(0, r.code(), r::toString);
        int[] px = pixels(readPng(out));
        assertArrayEquals(expected(nested, cli().size(48, 36).sampler(new GridSampler(2))), px);
        assertFalse(Arrays.equals(expected(nested, cli().size(48, 36).sampler(BasicSampler.INSTANCE)), px),
                "supersampling changes the edges");
    }

    @Test
    @Conformance
    void antialiasLevelZeroIsTheBasicSampler() throws IOException {
        Path out = dir.resolve("a0.png");
        Run r = render(NESTED.toString(), "-o", out.toString(), "-r", "32x24", "-q", "-a", "0");
        assertEquals(0, r.code(), r::toString);
        assertArrayEquals(expected(nested, cli().size(32, 24).sampler(BasicSampler.INSTANCE)),
                pixels(readPng(out)));
    }

    @Test
    @Conformance
    void diadicGivesTheSamePixelsAsBasicAndOverridesAntialiasing() throws IOException {
        Path basic = dir.resolve("basic.png");
        Path diadic = dir.resolve("diadic.png");
        Path both = dir.resolve("both.png");
        assertEquals(0, render(NESTED.toString(), "-o", basic.toString(), "-r", "48x36", "-q", "--sampler", "basic")
                .code());
        Run r = render(NESTED.toString(), "-o", diadic.toString(), "-r", "48x36", "-q", "-D");
        assertEquals(0, r.code(), r::toString);
        Run r2 = render(NESTED.toString(), "-o", both.toString(), "-r", "48x36", "-q", "-D", "-a", "3");
        assertEquals(0, r2.code(), r2::toString);
        int[] b = pixels(readPng(basic));
        assertArrayEquals(b, pixels(readPng(diadic)));
        assertArrayEquals(b, pixels(readPng(both)), "-D overrides -a");
        assertArrayEquals(expected(nested, cli().size(48, 36).sampler(DiadicSampler.INSTANCE)), b);
    }

    @Test
    @Conformance
    void exactMode() throws IOException {
        Path out = dir.resolve("exact.png");
        Run r = render(NESTED.toString(), "-o", out.toString(), "-r", "32x24", "-q", "-e");
        assertEquals(0, r.code(), r::toString);
        assertArrayEquals(expected(nested, cli().size(32, 24).accuracy(0)), pixels(readPng(out)));
        Path both = dir.resolve("exact2.png");
        assertEquals(0, render(NESTED.toString(), "-o", both.toString(), "-r", "32x24", "-q", "-e", "--accuracy", "5")
                .code());
        assertArrayEquals(pixels(readPng(out)), pixels(readPng(both)), "-e wins over --accuracy");
    }

    @Test
    @Conformance
    void accuracyOption() throws IOException {
        Path out = dir.resolve("acc.png");
        Run r = render(NESTED.toString(), "-o", out.toString(), "-r", "32x24", "-q", "--accuracy", "0.5");
        assertEquals(0, r.code(), r::toString);
        assertArrayEquals(expected(nested, cli().size(32, 24).accuracy(0.5)), pixels(readPng(out)));
    }

    @Test
    @Conformance
    void threadsOptionDoesNotChangeThePixels() throws IOException {
        Path out = dir.resolve("t1.png");
        Run r = render(NESTED.toString(), "-o", out.toString(), "-r", "32x24", "-q", "--threads", "1");
        assertEquals(0, r.code(), r::toString);
        assertArrayEquals(expected(nested, cli().size(32, 24)), pixels(readPng(out)));
    }

    @Test
    @Conformance
    void depthOption() throws IOException {
        Path out = dir.resolve("d3.png");
        Run r = render(NESTED.toString(), "-o", out.toString(), "-r", "32x24", "-q", "-d", "3");
        assertEquals(0, r.code(), r::toString);
        int[] px = pixels(readPng(out));
        assertArrayEquals(expected(nested, cli().size(32, 24).depth(3)), px);
        Path one = dir.resolve("d1.png");
        assertEquals(0, render(NESTED.toString(), "-o", one.toString(), "-r", "32x24", "-q", "-d", "1").code());
        assertFalse(Arrays.equals(px, pixels(readPng(one))), "depth 1 has no reflection or refraction");
    }

    @Test
    @Conformance
    void existingOutputIsReplaced() throws IOException {
        Path out = dir.resolve("replace.png");
        Files.writeString(out, "not a png");
        Run r = render(NESTED.toString(), "-o", out.toString(), "-r", "8x6", "-q");
        assertEquals(0, r.code(), r::toString);
        assertEquals(8, readPng(out).getWidth());
    }

    @Test
    void helpOfRender() {
        Run r = render("--help");
        assertEquals(0, r.code(), r::toString);
        assertTrue(r.out().contains("Usage: raja render"), r::toString);
        for (String option : new String[] {"-o, --output=FILE", "-r, --resolution=WxH", "-d, --depth=DEPTH",
            "-a, --antialias=LEVEL", "-D, --diadic", "-e, --exact", "--accuracy=X", "--threads=N", "-q, --quiet",
            "--debug"}) {
            assertTrue(r.out().contains(option), () -> option + " missing from\n" + r);
        }
        assertEquals("", r.err(), r::toString);
    }

    // ------------------------------------------------------------------ usage errors (exit 2)

    @Test
    void badSceneFileExitsTwoWithItsPositionAndNoStackTrace() throws IOException {
        Path scene = dir.resolve("bad.raj");
        Files.writeString(scene, "raja.renderer.Scene {\n  world = raja.renderer.World {\n    solid = raja.shape.Sphre { }\n"
                + "  }\n}\n");
        Path out = dir.resolve("bad.png");
        Run r = render(scene.toString(), "-o", out.toString(), "-q");
        assertEquals(2, r.code(), r::toString);
        assertEquals(scene + ":3:13: unknown class raja.shape.Sphre (did you mean raja.shape.Sphere?)\n",
                r.err().replace("\r\n", "\n"), r::toString);
        r.assertNoStackTrace();
        assertFalse(Files.exists(out), "no image for a bad scene");
        assertEquals("", r.out());
    }

    @Test
    @Conformance
    void badValueInASceneExitsTwo() throws IOException {
        Path scene = dir.resolve("neg.raj");
        Files.writeString(scene, Files.readString(NESTED).replace("radius = 1.25", "radius = -1.25"));
        Run r = render(scene.toString(), "-o", dir.resolve("neg.png").toString(), "-q");
        assertEquals(2, r.code(), r::toString);
        String text = Files.readString(scene);
        int line = (int) text.substring(0, text.indexOf("-1.25")).chars().filter(c -> c == '\n').count() + 1;
        assertTrue(r.err().startsWith(scene + ":" + line + ":"), r::toString);
        assertTrue(r.err().contains("radius must be positive"), r::toString);
        r.assertNoStackTrace();
    }

    @Test
    void missingSceneFileExitsTwo() {
        Path scene = dir.resolve("nowhere.raj");
        Path out = dir.resolve("nowhere.png");
        Run r = render(scene.toString(), "-o", out.toString(), "-q");
        assertEquals(2, r.code(), r::toString);
        assertTrue(r.err().startsWith(scene + ": cannot read file"), r::toString);
        r.assertNoStackTrace();
        assertFalse(Files.exists(out));
    }

    @ParameterizedTest
    @ValueSource(strings = {"abc", "0x10", "10x", "x10", "10x0", "-5x10", "10x10x10", "", "1.5x2", "99999999999x1"})
    @Conformance
    void badResolutionExitsTwo(String resolution) throws IOException {
        Path out = dir.resolve("r.png");
        Run r = render(NESTED.toString(), "-o", out.toString(), "-q", "-r", resolution);
        assertEquals(2, r.code(), r::toString);
        assertTrue(r.err().contains("invalid value for -r"), r::toString);
        assertTrue(r.err().contains("'" + resolution + "'"), r::toString);
        assertTrue(r.err().contains("WxH"), r::toString);
        r.assertNoStackTrace();
        assertFalse(Files.exists(out));
        assertEquals(List.of(), filesIn(dir));
    }

    @Test
    @Conformance
    void tooManyPixelsExitsTwo() {
        Run r = render(NESTED.toString(), "-o", dir.resolve("huge.png").toString(), "-q", "-r", "100000x100000");
        assertEquals(2, r.code(), r::toString);
        assertTrue(r.err().startsWith("raja: "), r::toString);
        assertTrue(r.err().contains("100000x100000"), r::toString);
        r.assertNoStackTrace();
    }

    @ParameterizedTest
    @ValueSource(strings = {"-a=-1", "-a=65", "--threads=0", "-d=0", "-d=1001", "--accuracy=-1", "-d=x", "-a=two",
        "--accuracy=NaN", "--threads=-3"})
    @Conformance
    void badNumericOptionExitsTwo(String option) throws IOException {
        String[] kv = option.split("=", 2);
        Path out = dir.resolve("n.png");
        Run r = render(NESTED.toString(), "-o", out.toString(), "-q", "-r", "8x6", kv[0], kv[1]);
        assertEquals(2, r.code(), r::toString);
        assertTrue(r.err().startsWith("raja: "), r::toString);
        assertTrue(r.err().contains(kv[1]), r::toString);
        r.assertNoStackTrace();
        assertFalse(Files.exists(out));
    }

    @Test
    @Conformance
    void unknownOptionExitsTwo() {
        Run r = render(NESTED.toString(), "--frobnicate");
        assertEquals(2, r.code(), r::toString);
        assertTrue(r.err().contains("Unknown option: '--frobnicate'"), r::toString);
        assertTrue(r.err().contains("Try 'raja render --help' for more."), r::toString);
        r.assertNoStackTrace();
    }

    @Test
    @Conformance
    void twoScenesExitTwo() {
        Run r = render(NESTED.toString(), original("csg.raj").toString(), "-o", dir.resolve("x.png").toString());
        assertEquals(2, r.code(), r::toString);
        assertTrue(r.err().startsWith("raja: "), r::toString);
        r.assertNoStackTrace();
    }

    @Test
    @Conformance
    void outputOverTheSceneFileIsRefused() throws IOException {
        Path scene = dir.resolve("scene.raj");
        Files.copy(NESTED, scene);
        byte[] before = Files.readAllBytes(scene);
        Run r = render(scene.toString(), "-o", scene.toString(), "-r", "8x6", "-q");
        assertEquals(2, r.code(), r::toString);
        assertTrue(r.err().contains("refusing to write the image over the scene file"), r::toString);
        r.assertNoStackTrace();
        assertArrayEquals(before, Files.readAllBytes(scene), "the scene file is untouched");
        // the same file under another spelling
        Path other = dir.resolve(".").resolve("sub").resolve("..").resolve("scene.raj");
        Files.createDirectories(dir.resolve("sub"));
        Run r2 = render(scene.toString(), "-o", other.toString(), "-r", "8x6", "-q");
        assertEquals(2, r2.code(), r2::toString);
        assertArrayEquals(before, Files.readAllBytes(scene), "the scene file is untouched");
        assertEquals(List.of(scene, dir.resolve("sub")), filesIn(dir));
    }

    // ------------------------------------------------------------------ outputs refused before the render (exit 2)

    @Test
    @Conformance
    void unwritableOutputDirectoryExitsTwoBeforeRendering() throws IOException {
        Path out = dir.resolve("no").resolve("such").resolve("dir").resolve("x.png");
        Run r = render(NESTED.toString(), "-o", out.toString(), "-r", "8x6", "-q");
        assertEquals(2, r.code(), r::toString);
        assertEquals("raja: cannot write " + out + ": directory " + out.getParent() + " does not exist", r.err().strip());
        r.assertNoStackTrace();
        assertEquals(List.of(), filesIn(dir));
    }

    @Test
    @Conformance
    void outputBelowARegularFileExitsTwo() throws IOException {
        Path file = dir.resolve("plain.txt");
        Files.writeString(file, "hello");
        Path out = file.resolve("x.png");
        Run r = render(NESTED.toString(), "-o", out.toString(), "-r", "8x6", "-q");
        assertEquals(2, r.code(), r::toString);
        assertEquals("raja: cannot write " + out + ": not a directory", r.err().strip());
        r.assertNoStackTrace();
        assertEquals("hello", Files.readString(file));
    }

    @Test
    @Conformance
    void outputThatIsADirectoryExitsTwoAndKeepsTheDirectory() throws IOException {
        Path target = Files.createDirectory(dir.resolve("images"));
        Run r = render(NESTED.toString(), "-o", target.toString(), "-r", "8x6", "-q");
        assertEquals(2, r.code(), r::toString);
        assertEquals("raja: cannot write " + target + ": is a directory", r.err().strip());
        r.assertNoStackTrace();
        assertTrue(Files.isDirectory(target), "the directory is still there");
        assertEquals(List.of(target), filesIn(dir), "no temporary file is left behind");
    }

    @Test
    void sceneThatIsADirectoryExitsTwo() throws IOException {
        Path scene = Files.createDirectory(dir.resolve("scene.raj"));
        Run r = render(scene.toString(), "-o", dir.resolve("x.png").toString(), "-q");
        assertEquals(2, r.code(), r::toString);
        assertTrue(r.err().startsWith(scene + ": cannot read file"), r::toString);
        r.assertNoStackTrace();
        assertEquals(List.of(scene), filesIn(dir));
    }

    @Test
    @Conformance
    void debugShowsTheStackTrace() throws IOException {
        Path out = dir.resolve("no").resolve("x.png");
        for (String flag : new String[] {"--debug", "-v"}) {
            Run r = render(NESTED.toString(), "-o", out.toString(), "-r", "8x6", "-q", flag);
            assertEquals(2, r.code(), r::toString);
            assertTrue(r.err().startsWith("raja: cannot write"), r::toString);
            assertTrue(r.err().contains("UsageException"), r::toString);
            assertTrue(r.err().contains("\tat org.raja."), r::toString);
        }
        Path overlap = dir.resolve("overlap.raj");
        Files.writeString(overlap, OVERLAP, StandardCharsets.UTF_8);
        Run failed = render(overlap.toString(), "-o", dir.resolve("o.png").toString(), "-r", "32x24", "-q", "--debug");
        assertEquals(1, failed.code(), failed::toString);
        assertTrue(failed.err().startsWith("raja: render failed: "), failed::toString);
        assertTrue(failed.err().contains("\tat org.raja."), failed::toString);
        Path scene = dir.resolve("bad.raj");
        Files.writeString(scene, "raja.renderer.Scene { world = 1 }");
        Run r = render(scene.toString(), "-o", dir.resolve("b.png").toString(), "--debug");
        assertEquals(2, r.code(), r::toString);
        assertTrue(r.err().startsWith(scene + ":1:31: "), r::toString);
        assertTrue(r.err().contains("org.raja.io.SceneException"), r::toString);
        assertTrue(r.err().contains("\tat org.raja."), r::toString);
    }

    @Test
    void overlapWithoutPriorityFailsNamingBothSolids() throws IOException {
        Path scene = dir.resolve("overlap.raj");
        Files.writeString(scene, OVERLAP, StandardCharsets.UTF_8);
        Path out = dir.resolve("overlap.png");
        Run r = render(scene.toString(), "-o", out.toString(), "-r", "32x24", "-q");
        assertEquals(1, r.code(), r::toString);
        assertTrue(r.err().startsWith("raja: render failed: "), r::toString);
        assertTrue(r.err().contains("no priority between"), r::toString);
        assertTrue(r.err().contains("@left"), r::toString);
        assertTrue(r.err().contains("@right"), r::toString);
        r.assertNoStackTrace();
        assertFalse(Files.exists(out), "no image is written when the render fails");
        assertEquals(List.of(scene), filesIn(dir), "and no temporary file either");
    }

    @Test
    @Conformance
    void overlapFailureLeavesAnExistingOutputUntouched() throws IOException {
        Path scene = dir.resolve("overlap.raj");
        Files.writeString(scene, OVERLAP, StandardCharsets.UTF_8);
        Path out = dir.resolve("previous.png");
        Path good = dir.resolve("good.png");
        assertEquals(0, render(NESTED.toString(), "-o", good.toString(), "-r", "8x6", "-q").code());
        Files.copy(good, out);
        byte[] before = Files.readAllBytes(out);
        Run r = render(scene.toString(), "-o", out.toString(), "-r", "32x24", "-q", "--threads", "1");
        assertEquals(1, r.code(), r::toString);
        assertArrayEquals(before, Files.readAllBytes(out), "the previous image is untouched");
    }

    @Test
    void theOverlapSceneRendersOnceAPriorityIsGiven() throws IOException {
        // guards the test above: the only fault of OVERLAP is the missing priority
        Path scene = dir.resolve("fixed.raj");
        Files.writeString(scene, OVERLAP.replace("    ] }\n", "    ] priorities = [[ @left >> @right ]] }\n"));
        Path out = dir.resolve("fixed.png");
        Run r = render(scene.toString(), "-o", out.toString(), "-r", "32x24", "-q");
        assertEquals(0, r.code(), r::toString);
        assertEquals(32, readPng(out).getWidth());
    }

    // ------------------------------------------------------------------ helpers of the command

    @Test
    void parseResolution() {
        assertArrayEquals(new int[] {640, 480}, RenderCommand.parseResolution("640x480"));
        assertArrayEquals(new int[] {1, 1}, RenderCommand.parseResolution("1X1"));
        assertArrayEquals(new int[] {64, 48}, RenderCommand.parseResolution(" 64 x 48 "));
        for (String bad : new String[] {"640", "640x", "x480", "0x1", "1x0", "axb", "1x2x3", "-1x5"}) {
            UsageException e = assertThrows(UsageException.class, () -> RenderCommand.parseResolution(bad));
            assertTrue(e.getMessage().contains("'" + bad + "'"), e.getMessage());
        }
    }

    @Test
    void baseName() {
        assertEquals("scene", RenderCommand.baseName("scene.raj"));
        assertEquals("a.b", RenderCommand.baseName("a.b.raj"));
        assertEquals("noext", RenderCommand.baseName("noext"));
        assertEquals(".hidden", RenderCommand.baseName(".hidden"));
        assertEquals("default", RenderCommand.baseName(RenderCommand.DEFAULT_SCENE));
    }
}
