package org.raja.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.raja.scene.Scene;

/** {@link SceneReader#read(Path)} streams, with the results and errors of reading the text as a tree. */
class StreamingReadTest {

    @TempDir
    Path dir;

    private final SceneReader reader = SceneReader.standard();

    @Test
    void readsEveryShippedSceneAsTheTreeDoes() throws IOException {
        SceneWriter writer = SceneWriter.standard();
        List<Path> scenes = TestSupport.shippedScenes();
        for (Path p : scenes) {
            Scene streamed = reader.read(p);
            Scene tree = reader.bind(SceneParser.parse(p), Scene.class);
            assertEquals(writer.write(tree), writer.write(streamed), p.toString());
        }
        assertEquals(true, scenes.size() >= 3, "scenes found: " + scenes);
    }

    private Path file(String text) throws IOException {
        Path p = dir.resolve("s.raj");
        Files.write(p, text.getBytes(StandardCharsets.UTF_8));
        return p;
    }

    private static final String SPHERE = "Sphere { center = Point3D { 0 ; 0 ; 0 } radius = 1 }";

    private static String scene(String solids, String priorities) {
        return "Scene { world = World { solid = Aggregate { solids = [ " + solids + " ] priorities = [[ "
                + priorities + " ]] } }\n camera = HorizontalCamera { origin = Point3D { -5 ; 0 ; 0 }"
                + " direction = Vector3D { 1 ; 0 ; 0 } focal = 1 screenWidth = 1 screenHeight = 1 } }";
    }

    private static String solid(String label, String texture) {
        return "BasicSolid (@" + label + ") { texturedForm = BasicTexturedForm { form = " + SPHERE
                + " texture = " + texture + " } }";
    }

    @Test
    void labelsAreSharedWhetherUsedBeforeOrAfterTheirDefinition() throws IOException {
        String before = scene(solid("a", "PlainTexture (@t) { localTexture = LocalTexture { kd = 0.5 } }")
                + ", " + solid("b", "@t"), "@a >> @b");
        String after = scene(solid("a", "@t") + ", "
                + solid("b", "PlainTexture (@t) { localTexture = LocalTexture { kd = 0.5 } }"), "@b >> @a");
        for (String text : List.of(before, after)) {
            Scene s = reader.read(file(text));
            assertEquals(SceneWriter.standard().write(reader.read(text, "s.raj")), SceneWriter.standard().write(s));
            org.raja.solid.Aggregate agg = (org.raja.solid.Aggregate) s.getWorld().getSolid();
            assertSame(texture(agg, 0), texture(agg, 1));
        }
    }

    private static Object texture(org.raja.solid.Aggregate agg, int i) {
        return ((org.raja.texturedform.BasicTexturedForm) ((org.raja.solid.BasicSolid) agg.getSolids().get(i))
                .getTexturedForm()).getTextureOut();
    }

    /** Texts with one error each: the streaming pass itself gives the tree's message. */
    private static final List<String> ONE_ERROR = List.of(
            scene(solid("a", "@nowhere"), ""),
            scene(solid("a", "PlainTexture (@t) { localTexture = @t }"), ""),
            scene(solid("a", "PlainTexture { localTexture = LocalTexture { kd = 0.5 } }") + ", @a", ""),
            scene(solid("a", "PlainTexture { localTexture = LocalTexture { kd = -1 } }"), ""),
            scene(solid("a", "PlainTexture { localTexture = LocalTexture { kd = 0.5 colour = 1 } }"), ""),
            scene(solid("a", "PlainTexture { localTexture = LocalTexture { kd = 1e101 } }"), ""),
            scene(solid("a", "@t") + ", " + solid("b", "PlainTexture (@t) { localTexture = Sphere { } }"), ""),
            scene(solid("a", "PlainTexture (@t) { localTexture = LocalTexture { } }") + ", "
                    + solid("b", "PlainTexture (@t) { localTexture = LocalTexture { } }"), ""),
            scene(solid("a", "PlainTexture { localTexture = LocalTexture { } }"), "@a >> @a"),
            scene(solid("a", "PlainTexture { localTexture = LocalTexture { } }"), "@a >> @z"),
            scene(solid("a", "PlainTexture { localTexture = LocalTexture { ns = 2147483648 } }"), ""),
            scene(solid("a", "PlainTexture { localTexture = LocalTexture { } }") + ", 1", ""),
            scene(solid("a", "Nothing { }"), ""),
            scene(solid("a", "PlainTexture { localTexture = LocalTexture { kd = 1.2.3 } }"), ""),
            scene(solid("a", "PlainTexture { localTexture = LocalTexture { kd = RGB { 1 ; 2 } } }"), ""),
            "Scene { world = World { solid = Aggregate { solids = [ ] } }",
            "Scene { world = @w } World (@w) { }",
            "Scene { world = World { solid = Aggregate { solids = [ ] } } camera = @c }",
            "\uFEFF// comment\r\nScene {\r  world = \u00e9 }",
            "[[[[[[ @a ]]",
            "");

    @Test
    void theStreamingPassReportsTheTreesErrors() throws IOException {
        SceneReader streaming = reader;
        for (String text : ONE_ERROR) {
            SceneException tree = assertThrows(SceneException.class, () -> reader.read(text, file(text).toString()));
            SceneException streamed = assertThrows(SceneException.class, () -> streaming.read(file(text)), text);
            assertEquals(tree.getMessage(), streamed.getMessage(), text);
            SceneException reread = assertThrows(SceneException.class, () -> reader.read(file(text)), text);
            assertEquals(tree.getMessage(), reread.getMessage(), text);
        }
    }

    @Test
    void reportsInvalidUtf8WhereTheTextStops() throws IOException {
        byte[][] cases = {
            "Scene { world = ".getBytes(StandardCharsets.UTF_8),
            "Scene {\n world = World {\r\n".getBytes(StandardCharsets.UTF_8),
            "Scene {\r".getBytes(StandardCharsets.UTF_8),
            "// \u00e9\n Sce".getBytes(StandardCharsets.UTF_8),
        };
        SceneReader streaming = reader;
        for (byte[] head : cases) {
            for (byte[] bad : new byte[][] {{(byte) 0xC3, '('}, {(byte) 0xFF}, {(byte) 0xE2, (byte) 0x82}}) {
                byte[] all = new byte[head.length + bad.length + 1];
                System.arraycopy(head, 0, all, 0, head.length);
                System.arraycopy(bad, 0, all, head.length, bad.length);
                all[all.length - 1] = ' ';
                Path p = dir.resolve("u.raj");
                Files.write(p, all);
                SceneException tree = assertThrows(SceneException.class, () -> SceneParser.parse(p));
                assertEquals(tree.getMessage(), assertThrows(SceneException.class, () -> streaming.read(p)).getMessage());
                assertEquals(tree.getMessage(), assertThrows(SceneException.class, () -> reader.read(p)).getMessage());
            }
        }
    }

    @Test
    void aFieldGivenTwiceDropsTheLabelsOfItsFirstValue() throws IOException {
        String text = scene("BasicSolid { texturedForm = BasicTexturedForm { form = Sphere (@f) { center = "
                + "Point3D { 0 ; 0 ; 0 } radius = 1 } form = " + SPHERE + " texture = PlainTexture { localTexture ="
                + " LocalTexture { } } } }, BasicSolid { texturedForm = BasicTexturedForm { form = @f texture ="
                + " PlainTexture { localTexture = LocalTexture { } } } }", "");
        SceneException tree = assertThrows(SceneException.class, () -> reader.read(text, file(text).toString()));
        assertEquals(tree.getMessage(), assertThrows(SceneException.class, () -> reader.read(file(text))).getMessage());
    }

    @Test
    void readsTextsLongerThanItsBuffer() throws IOException {
        StringBuilder solids = new StringBuilder();
        for (int i = 0; i < 2000; i++) {
            solids.append(i == 0 ? "" : ",\n// a comment to lengthen the text\n\t").append(
                    "BasicSolid { texturedForm = BasicTexturedForm { form = Sphere { center = Point3D { ")
                    .append(i * 3).append(" ; 0.1 ; -1e-3 } radius = 1.25 } texture = PlainTexture { localTexture"
                    + " = LocalTexture { kd = 0.333333333333333314829616256247390992939472198486328125 } } } }");
        }
        String text = scene(solids.toString(), "");
        assertEquals(true, text.length() > 4 * SceneLexer.WINDOW);
        Scene streamed = reader.read(file(text));
        assertEquals(SceneWriter.standard().write(reader.read(text, "s.raj")), SceneWriter.standard().write(streamed));
        String broken = text.substring(0, text.length() - 300) + " ] ; ";
        SceneException tree = assertThrows(SceneException.class, () -> reader.read(broken, file(broken).toString()));
        assertEquals(tree.getMessage(), assertThrows(SceneException.class,
                () -> reader.read(file(broken))).getMessage());
    }

    @Test
    void aMissingFileIsReportedAsTheTreeReportsIt() {
        Path p = dir.resolve("none.raj");
        SceneException tree = assertThrows(SceneException.class, () -> SceneParser.parse(p));
        assertEquals(tree.getMessage(), assertThrows(SceneException.class, () -> reader.read(p)).getMessage());
        SceneException d = assertThrows(SceneException.class, () -> SceneParser.parse(dir));
        assertEquals(d.getMessage(), assertThrows(SceneException.class, () -> reader.read(dir)).getMessage());
    }
}
