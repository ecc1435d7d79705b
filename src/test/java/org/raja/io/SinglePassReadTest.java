package org.raja.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.raja.Point3D;
import org.raja.scene.Scene;

/**
 * {@link SceneReader#read(Path)} reads every file in one pass over its bytes, regular or not, with
 * the value and the message of the tree way (parse the whole file, then bind the tree).
 */
class SinglePassReadTest {

    @TempDir
    Path dir;

    private final SceneReader reader = SceneReader.standard();
    /** The tree way: the file parsed whole into nodes, then bound; what the single pass must match. */
    private final Tree general = new Tree();

    private static final class Tree {
        <T> T read(Path p, Class<T> expected) {
            return SceneReader.standard().bind(SceneParser.parse(p), expected);
        }

        Scene read(Path p) {
            return read(p, Scene.class);
        }
    }

    /** The single pass over bytes, from a stream (no file). */
    private static <T> T onePass(String text, Class<T> expected) {
        return onePass(text.getBytes(StandardCharsets.UTF_8), expected);
    }

    private static <T> T onePass(byte[] bytes, Class<T> expected) {
        return SceneReader.standard().read(new ByteArrayInputStream(bytes), "s.raj", expected, null);
    }

    private Path file(String text) throws IOException {
        return file(text.getBytes(StandardCharsets.UTF_8));
    }

    private Path file(byte[] bytes) throws IOException {
        Path p = dir.resolve("s.raj");
        Files.write(p, bytes);
        return p;
    }

    @Test
    void readsEveryShippedSceneItselfWithTheGeneralReadersValue() throws IOException {
        SceneWriter writer = SceneWriter.standard();
        List<Path> scenes = TestSupport.shippedScenes();
        for (Path p : scenes) {
            Scene fast = onePass(Files.readAllBytes(p), Scene.class);
            assertNotNull(fast, "no scene read from " + p);
            assertEquals(writer.write(general.read(p)), writer.write(fast), p.toString());
        }
        assertTrue(scenes.size() >= 20, "scenes found: " + scenes);
    }

    private static final String CAMERA = " camera = HorizontalCamera { origin = Point3D { -5 ; 0 ; 0 }"
            + " direction = Vector3D { 1 ; 0 ; 0 } focal = 1 screenWidth = 1 screenHeight = 1 } }";

    private static String solid(String label, String texture) {
        return "BasicSolid" + (label == null ? "" : " (@" + label + ")") + " { texturedForm = BasicTexturedForm { form = "
                + "Sphere { center = Point3D { 0 ; 0 ; 0 } radius = 1 } texture = " + texture + " } }";
    }

    private static String scene(String solids, String priorities) {
        return "Scene { world = World { solid = Aggregate { solids = [ " + solids + " ] priorities = [[ "
                + priorities + " ]] } }\n" + CAMERA;
    }

    private static final String TEXTURE = "PlainTexture (@t) { localTexture = LocalTexture { kd = 0.5 } }";

    @Test
    void sharesLabelledObjectsAndBuildsPriorityGraphs() {
        Scene s = onePass(scene(solid("a", TEXTURE) + ", " + solid("b", "@t"), "@a >> @b"), Scene.class);
        assertNotNull(s);
        org.raja.solid.Aggregate agg = (org.raja.solid.Aggregate) s.getWorld().getSolid();
        assertSame(texture(agg, 0), texture(agg, 1));
        assertEquals(1, agg.getPriorities().getEdges().size());
        assertSame(agg.getSolids().get(0), agg.getPriorities().getEdges().get(0).getMajor());
    }

    private static Object texture(org.raja.solid.Aggregate agg, int i) {
        return ((org.raja.texturedform.BasicTexturedForm) ((org.raja.solid.BasicSolid) agg.getSolids().get(i))
                .getTexturedForm()).getTextureOut();
    }

    /** Texts the one-pass reader of old left to the general reader: the single pass gives the tree's outcome. */
    private static final List<String> IRREGULAR = List.of(
            // a label used before its definition, defined twice, used inside its own object
            scene(solid("a", "@t") + ", " + solid("b", TEXTURE), "@a >> @b"),
            scene(solid("a", TEXTURE) + ", " + solid("a", "@t"), ""),
            scene(solid("a", "PlainTexture (@t) { localTexture = @t }"), ""),
            // a field given twice, an unknown field, a missing field, a field of the wrong kind
            scene(solid(null, "PlainTexture { localTexture = LocalTexture { kd = 0.5 kd = 0.7 } }"), ""),
            scene(solid(null, "PlainTexture { localTexture = LocalTexture { kdd = 0.5 } }"), ""),
            scene(solid(null, "PlainTexture { }"), ""),
            scene(solid(null, "PlainTexture { localTexture = 3 }"), ""),
            // priorities: of a solid over itself, opposite, to an undefined label
            scene(solid("a", TEXTURE), "@a >> @a"),
            scene(solid("a", TEXTURE) + ", " + solid("b", "@t"), "@a >> @b, @b >> @a"),
            scene(solid("a", TEXTURE), "@a >> @z"),
            // classes, numbers and their shapes
            scene(solid(null, "NoSuchTexture { }"), ""),
            "Scene { world = World { solid = @x } " + CAMERA,
            "Point3D { 1 ; 2 }",
            "Point3D { 1 ; 2 ; 3 ; 4 }",
            "Point3D { 1 ; 2 ; 1e999 }",
            "Point3D { 1 ; 2 ; 1e200 }",
            "Point3D { 1 ; 2 ; 3x }",
            "Point3D { 1 ; 2 ; 1.2.3 }",
            "Point3D { 1 ; 2 ; - }",
            "Point3D { 1 ; 2 ; +3 }",
            "Point3D { x = 1 }",
            "Sphere { center = Point3D { 0 ; 0 ; 0 } radius = -1 }",
            // lists: a number in a list, a list in a list, a trailing comma
            scene("1", ""),
            scene("[ " + solid(null, TEXTURE) + " ]", ""),
            scene(solid(null, TEXTURE) + " , ", ""),
            // characters: non-ASCII in a name or a comment, a control character, an unterminated object
            "Scene { // caf\u00e9\n" + scene(solid(null, TEXTURE), "").substring("Scene {".length()),
            "Point3D { 1 ; // \u00e9t\u00e9\n 2 ; 3 }",
            "Point3D { 1 ;\u0001 2 ; 3 }",
            "Point3D { 1 ; 2 ; 3 ",
            // tokens past the length limit: the window never grows to hold them
            "Point3D { 1 ; 2 ; " + "9".repeat(5000) + " }",
            "Point3D { 1 ; 2 ; 0." + "0".repeat(5000) + "1 }",
            "Point" + "x".repeat(5000) + " { }",
            "");

    @Test
    void leavesIrregularTextsToTheGeneralReaderWhichGivesItsOwnMessage() throws IOException {
        for (String text : IRREGULAR) {
            Class<?> expected = text.startsWith("Point3D") ? Point3D.class
                    : text.startsWith("Sphere") ? org.raja.form.Sphere.class : Scene.class;
            String viaStream = outcome(() -> onePass(text, expected));
            Path p = file(text);
            assertEquals(viaStream.replace("s.raj", p.toString()), outcome(() -> reader.read(p, expected)), text);
            String viaRead = outcome(() -> reader.read(p, expected));
            String viaGeneral = outcome(() -> general.read(p, expected));
            assertEquals(viaGeneral, viaRead, text);
        }
    }

    /** A value's written text, or an error's message. */
    private static String outcome(java.util.function.Supplier<Object> read) {
        try {
            Object v = read.get();
            return v instanceof Scene ? SceneWriter.standard().write(v) : String.valueOf(v);
        } catch (SceneException e) {
            return "error: " + e.getMessage();
        }
    }

    @Test
    void readsAcrossTheWindowsEdgesWithEveryLineBreakAndIgnoresTrailingText() throws IOException {
        // blanks, comments and every line break around the 64 KiB window's edges: tokens cut in two
        StringBuilder b = new StringBuilder("\uFEFFScene { world = World { solid = Aggregate { solids = [\r\n");
        Random random = new Random(42);
        for (int i = 0; i < 3000; i++) {
            b.append(i == 0 ? "" : ",").append(i % 3 == 0 ? "\r" : i % 3 == 1 ? "\n" : "\r\n");
            b.append(" ".repeat(random.nextInt(40))).append("// solid ").append(i).append("\n\t\f");
            b.append(solid("s" + i, i == 0 ? TEXTURE : "@t"));
        }
        b.append(" ] priorities = [[ @s1 >> @s2 , @s2999 >> @s0 ]] } }").append(CAMERA).append(" trailing text ignored");
        byte[] bytes = b.toString().getBytes(StandardCharsets.UTF_8);
        assertTrue(bytes.length > 3 * SceneLexer.WINDOW);
        Scene fast = onePass(bytes, Scene.class);
        assertNotNull(fast);
        assertEquals(SceneWriter.standard().write(general.read(file(bytes))), SceneWriter.standard().write(fast));
    }

    @Test
    void readsEveryNumberAsDoubleParseDoubleDoes() {
        Random random = new Random(7);
        List<String> texts = new ArrayList<>(List.of("0", "-0", "-0.0", ".5", "5.", "-.5", "0.1", "0.3", "1e-9",
                "2.5E12", "1e+2", "123456789012345", "1234567890123456", "0.000000000000000000000001",
                "9007199254740993", "4.9e-324", "1.7976931348623157e308", "00000000000000000001", "1e-400"));
        for (int i = 0; i < 20000; i++) {
            StringBuilder s = new StringBuilder(random.nextBoolean() ? "-" : "");
            int before = random.nextInt(12);
            int after = random.nextInt(random.nextBoolean() ? 8 : 25);
            for (int k = 0; k < before; k++) {
                s.append((char) ('0' + random.nextInt(10)));
            }
            if (after > 0 || before == 0) {
                s.append('.');
                for (int k = 0; k < Math.max(after, before == 0 ? 1 : 0); k++) {
                    s.append((char) ('0' + random.nextInt(10)));
                }
            }
            if (random.nextInt(10) == 0) {
                s.append('e').append(random.nextInt(60) - 30);
            }
            texts.add(s.toString());
        }
        for (String t : texts) {
            double v = Double.parseDouble(t);
            if (Math.abs(v) > ObjectReader.MAX_MAGNITUDE) {
                assertThrows(SceneException.class, () -> onePass("Point3D { " + t + " ; 0 ; 0 }", Point3D.class), t);
            } else {
                Point3D p = onePass("Point3D { " + t + " ; 0 ; 0 }", Point3D.class);
                assertNotNull(p, t);
                assertEquals(Double.doubleToLongBits(v), Double.doubleToLongBits(p.getX()), t);
            }
        }
    }

    @Test
    @org.junit.jupiter.api.Tag("slow")
    void mutatedScenesReadAsTheGeneralReaderReadsThem() throws IOException {
        // a small fuzz of its own: whatever the text, read(Path) and the general way agree
        List<String> seeds = new ArrayList<>();
        for (Path p : TestSupport.shippedScenes()) {
            if (Files.size(p) < 20_000) {
                seeds.add(Files.readString(p));
            }
        }
        String[] tokens = {"{", "}", "[", "]", "[[", "]]", "(@a)", "@a", "@t", ">>", ";", ",", "=", "//", "\n", "1",
            "-", ".", "1e", "1.2.3", "1e999", "\u00e9", "\u0000", "Sphere { }", "radius = 2", "Point3D { 1 ; 2 ; 3 }"};
        Random random = new Random(2026);
        int fastRead = 0;
        for (int i = 0; i < 400; i++) {
            String text = seeds.get(random.nextInt(seeds.size()));
            int mutations = 1 + random.nextInt(3);
            for (int m = 0; m < mutations; m++) {
                int at = random.nextInt(text.length() + 1);
                text = random.nextBoolean()
                        ? text.substring(0, at) + tokens[random.nextInt(tokens.length)] + text.substring(at)
                        : text.substring(0, at) + text.substring(Math.min(text.length(), at + random.nextInt(8)));
            }
            Path p = file(text);
            String tree = outcome(() -> general.read(p));
            assertEquals(tree, outcome(() -> reader.read(p)), text);
            if (!tree.startsWith("error: ")) {
                fastRead++;
            }
        }
        assertTrue(fastRead > 0, "no mutated scene was regular");
    }

    @Test
    void aFileThatCannotBeReadGivesTheGeneralReadersMessage() {
        Path missing = dir.resolve("missing.raj");
        SceneException e = assertThrows(SceneException.class, () -> reader.read(missing));
        SceneException g = assertThrows(SceneException.class, () -> general.read(missing));
        assertEquals(g.getMessage(), e.getMessage());
    }

    /**
     * The launcher keeps C2 from inlining the reader's recursion into itself with a
     * {@code -XX:CompileCommand=dontinline,CLASS::METHOD} (the JVM ignores a name that matches
     * nothing, silently): every method it names must be one of this package's.
     */
    @Test
    void theLaunchersCompileCommandsNameMethodsThatExist() throws IOException, ReflectiveOperationException {
        String launcher = Files.readString(Path.of("raja"));
        java.util.regex.Matcher m = java.util.regex.Pattern.compile("dontinline,([\\w.$]+)::(\\w+)").matcher(launcher);
        int named = 0;
        while (m.find()) {
            Class<?> c = Class.forName(m.group(1));
            String method = m.group(2);
            assertTrue(java.util.Arrays.stream(c.getDeclaredMethods()).anyMatch(x -> x.getName().equals(method)),
                    m.group(0) + " names no method of " + c.getName());
            named++;
        }
        assertTrue(named > 0, "the launcher names no method to keep from inlining");
    }
}
