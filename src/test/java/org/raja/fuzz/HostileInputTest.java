package org.raja.fuzz;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Random;
import java.util.function.IntFunction;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.raja.form.ShapeDepth;
import org.raja.golden.Conformance;
import org.raja.io.SceneException;
import org.raja.io.SceneReader;

/**
 * Targeted hostile inputs for the reader and the renderer, checked with the {@link Oracle} of the
 * fuzz test (read into a scene or a positioned SceneException; render, or UnknownPriorityException,
 * or IllegalArgumentException; never another throwable, never a hang). Each test prints what
 * happened ("HOSTILE ...") for docs/reliability.md.
 */
@Tag("slow")
class HostileInputTest {

    private static final long TIMEOUT_MILLIS = 20_000;

    static final String TEXTURE = "raja.shape.PlainTexture (@t) { localTexture = raja.shape.LocalTexture { kd = 0.5 } }";

    /** A sphere's textured form, centred at the origin, radius 1, texture @t. */
    static String sphere(String label) {
        return "raja.shape.BasicTexturedForm" + (label == null ? "" : " (@" + label + ")")
                + " { form = raja.shape.Sphere { center = raja.Point3D { 0 ; 0 ; 0 } radius = 1 } texture = @t }";
    }

    /**
     * A scene of two solids: a floor (a plane below z = -5) whose texture defines @t, and whose ignored
     * {@code textureIn} holds {@code hidden} (documented: "ignored, not even checked", but labels
     * defined there are defined), and a solid of textured form {@code texturedForm}.
     */
    static String scene(String texturedForm, String hidden) {
        return "raja.renderer.Scene { world = raja.renderer.World { solid = raja.shape.Aggregate { solids = [ "
                + "raja.shape.BasicSolid { texturedForm = raja.shape.BasicTexturedForm { form = raja.shape.Plane { "
                + "origin = raja.Point3D { 0 ; 0 ; -5 } normal = raja.Vector3D { 0 ; 0 ; 1 } } texture = " + TEXTURE
                + (hidden == null ? "" : " textureIn = " + hidden) + " } }, raja.shape.BasicSolid { texturedForm = "
                + texturedForm + " } ] priorities = [[ ]] } lights = [ raja.light.PointLightSource { origin = "
                + "raja.Point3D { -4 ; 4 ; 6 } } ] } camera = raja.renderer.HorizontalCamera { origin = raja.Point3D "
                + "{ -5 ; 0 ; 0 } direction = raja.Vector3D { 1 ; 0 ; 0 } focal = 1 screenWidth = 1 screenHeight = 1 } }";
    }

    /** Checks a text with the oracle (render included) and prints the outcome. */
    static Oracle.Result survives(String what, String text) {
        Oracle.Result r = Oracle.check(text, true, TIMEOUT_MILLIS, 0);
        System.out.println("HOSTILE " + what + " (" + text.length() + " chars): " + r.verdict()
                + (r.error() == null ? "" : " " + r.error().getClass().getSimpleName() + ": "
                        + SceneText.shorten(String.valueOf(r.error().getMessage()), 240))
                + String.format(" [%.0f ms]", r.nanos() / 1e6));
        assertFalse(r.failed(), () -> what + "\n" + r.describe() + "\ninput: " + SceneText.literal(text, 1500));
        return r;
    }

    static void assertSceneError(Oracle.Result r, String detailPart) {
        assertEquals(Oracle.Verdict.SCENE_ERROR, r.verdict());
        String detail = ((SceneException) r.error()).getDetail();
        assertTrue(detail.contains(detailPart), detail);
    }

    /** Replaces the numbers inside every raja.Point3D and raja.Vector3D body; k counts them. */
    static String coordinates(String s, IntFunction<String> value) {
        List<SceneText.Token> ts = SceneText.tokens(s);
        StringBuilder b = new StringBuilder();
        int done = 0;
        int k = 0;
        for (int i = 0; i + 1 < ts.size(); i++) {
            String x = ts.get(i).in(s);
            if ((x.equals("raja.Point3D") || x.equals("raja.Vector3D")) && ts.get(i + 1).in(s).equals("{")) {
                for (int j = i + 2; j < ts.size() && !ts.get(j).in(s).equals("}"); j++) {
                    if (ts.get(j).kind() == SceneText.Kind.NUMBER) {
                        b.append(s, done, ts.get(j).start()).append(value.apply(k++));
                        done = ts.get(j).end();
                    }
                }
            }
        }
        return b.append(s, done, s.length()).toString();
    }

    // ------------------------------------------------------------------ deep nesting

    @Test
    void fiftyThousandComplementsAroundASphereAreRefusedAtTheNestingLimit() {
        int n = 50_000;
        String tf = "raja.shape.Complement { texturedForm = ".repeat(n) + sphere(null) + " }".repeat(n);
        assertSceneError(survives("50,000 Complements around a sphere", scene(tf, null)), "nesting deeper than 4096");
    }

    @Test
    @Conformance
    void fiftyThousandComplementsAroundTheSpheresOfCsgAreRefusedAtTheNestingLimit() {
        String csg = FuzzSeeds.original("csg.raj");
        int fields = (int) SceneText.tokens(csg).stream().filter(t -> t.in(csg).equals("texturedForm")).count();
        assertEquals(6, fields);
        for (int which = 0; which < fields; which++) {
            String text = new Mutation.Nest(which, 50_000, 0).apply(csg);
            assertSceneError(survives("50,000 Complements around texturedForm #" + which + " of csg.raj", text),
                    "nesting deeper than 4096");
        }
    }

    @Test
    void complementsJustWithinTheNestingLimitLoadAndRender() {
        // The scene itself takes 7 levels (Scene, World, Aggregate, list, BasicSolid, BasicTexturedForm, Sphere...).
        for (int n : new int[] {4000, 4084}) {
            String tf = "raja.shape.Complement { texturedForm = ".repeat(n) + sphere(null) + " }".repeat(n);
            Oracle.Result r = survives(n + " Complements around a sphere", scene(tf, null));
            assertTrue(r.verdict() == Oracle.Verdict.RENDERED || r.verdict() == Oracle.Verdict.UNKNOWN_PRIORITY,
                    r::describe);
        }
    }

    @Test
    void complementsWithinTheNestingLimitRenderOnASmallStack() {
        // The renderer runs a one-thread render on the caller's thread: it must not need a deep stack.
        String tf = "raja.shape.Complement { texturedForm = ".repeat(4000) + sphere(null) + " }".repeat(4000);
        Oracle.Result r = Oracle.check(scene(tf, null), true, TIMEOUT_MILLIS, 256 * 1024);
        assertFalse(r.failed(), r::describe);
    }

    /**
     * {@code C (@c0) { field = @c1 }, C (@c1) { ... }, ..., last}: a chain of {@code n} objects
     * through labels, defined flat, the first referring to one defined after it (so that binding
     * follows the chain down), as a list for the ignored {@code textureIn} of the floor.
     */
    static String labelChain(int n, String open, String close, String last) {
        StringBuilder h = new StringBuilder("[ ");
        for (int i = 0; i < n; i++) {
            h.append(open.replace("#", "c" + i)).append("@c").append(i + 1).append(close).append(", ");
        }
        return h.append(last).append(" ]").toString();
    }

    static String complementChain(int n) {
        return labelChain(n, "raja.shape.Complement (@#) { texturedForm = ", " }", sphere("c" + n));
    }

    @Test
    void aLabelChainAtTheDepthLimitLoadsAndRenders() {
        // Complement (@c0) { texturedForm = @c1 }, ...: a CSG tree as deep as the limit (an even
        // chain of Complements, a one-member union of the sphere, the solid and the aggregate)
        // from a file nested 8 deep.
        int n = ShapeDepth.MAX - 4;
        Oracle.Result r = survives("a chain of " + n + " Complements through labels, at the depth limit",
                scene("@c0", labelChain(n, "raja.shape.Complement (@#) { texturedForm = ", " }",
                        "raja.shape.Union (@c" + n + ") { texturedForms = [ " + sphere(null) + " ] }")));
        assertEquals(Oracle.Verdict.RENDERED, r.verdict(), r::describe);
    }

    @Test
    void aLabelChainOneLevelBeyondTheDepthLimitIsRefusedAtTheObjectThatExceedsIt() {
        String text = scene("@c0", complementChain(ShapeDepth.MAX));
        Oracle.Result r = survives("a chain of " + ShapeDepth.MAX + " Complements through labels", text);
        assertSceneError(r, "invalid raja.shape.Complement: Complement would nest " + (ShapeDepth.MAX + 1)
                + " levels of textured forms and solids, more than the limit of " + ShapeDepth.MAX);
        SceneException e = (SceneException) r.error();
        assertEquals(1, e.getLine());
        assertEquals(text.indexOf("raja.shape.Complement (@c0)") + 1, e.getColumn());
    }

    @Test
    void longLabelChainsAreRefusedWhereBindingStopsFollowingThem() {
        // The issue's crashes: a chain binding follows down (it refers to labels defined later)
        // is refused where the nesting of objects passes the graph's limit and a margin, before
        // anything deep is built; the render threads never see it.
        String complements = scene("@c0", complementChain(100_000));
        Oracle.Result c = survives("a chain of 100,000 Complements through labels", complements);
        assertSceneError(c, "objects nested more than " + (ShapeDepth.MAX + 64) + " deep through labels");
        int at = ((SceneException) c.error()).getColumn() - 1;
        assertTrue(complements.startsWith("raja.shape.Complement (@c" + (ShapeDepth.MAX + 64 - 4) + ")", at),
                () -> complements.substring(at, at + 40));
        String unions = scene("@c0", labelChain(400_000, "raja.shape.Union (@#) { texturedForms = [ ", " ] }",
                sphere("c400000")));
        assertSceneError(survives("a chain of 400,000 one-member Unions through labels", unions),
                "deep through labels");
        String aggregates = scene("SOLID", labelChain(300_000, "raja.shape.Aggregate (@#) { priorities = [[ ]] "
                + "solids = [ ", " ] }", "raja.shape.BasicSolid (@c300000) { texturedForm = " + sphere(null) + " }"))
                .replace("raja.shape.BasicSolid { texturedForm = SOLID }", "@c0");
        assertSceneError(survives("a chain of 300,000 one-member Aggregates through labels", aggregates),
                "deep through labels");
    }

    @Test
    void aMillionOpeningBrackets() {
        assertSceneError(survives("10^6 '['", "[".repeat(1_000_000)), "in graph");
        assertSceneError(survives("10^6 '[ '", "[ ".repeat(1_000_000)), "nesting deeper than 4096");
        assertSceneError(survives("10^6 '[ ' after a field", "raja.renderer.Scene { world = " + "[ ".repeat(1_000_000)),
                "nesting deeper than 4096");
        survives("10^6 ']'", "]".repeat(1_000_000));
        survives("10^6 '{'", "{".repeat(1_000_000));
        survives("10^6 '('", "(".repeat(1_000_000));
        survives("10^6 '@'", "@".repeat(1_000_000));
        survives("10^6 '-'", "-".repeat(1_000_000));
        survives("10^6 '//'", "//".repeat(1_000_000));
        survives("10^6 newlines", "\n".repeat(1_000_000));
        assertSceneError(survives("10^5 unclosed Complements",
                "raja.shape.Complement { texturedForm = ".repeat(100_000)), "nesting deeper than 4096");
        assertSceneError(survives("10^5 unclosed one-element Unions",
                "raja.shape.Union { texturedForms = [ ".repeat(100_000)), "nesting deeper than 4096");
    }

    // ------------------------------------------------------------------ random bytes

    @Test
    void tenMegabytesOfRandomBytes(@TempDir Path dir) throws IOException {
        byte[] bytes = new byte[10 << 20];
        new Random(4004).nextBytes(bytes);
        Path file = dir.resolve("random.raj");
        Files.write(file, bytes);
        SceneException e = assertTimeoutPreemptively(Duration.ofMillis(TIMEOUT_MILLIS),
                () -> assertThrows(SceneException.class, () -> SceneReader.standard().read(file)));
        System.out.println("HOSTILE 10 MB of random bytes, as a file: " + e.getMessage());
        assertTrue(e.getMessage().startsWith(file + ":"), e.getMessage());
        assertTrue(e.getLine() >= 1, e.getMessage());
        // The same bytes as text (each byte one char), and as printable ASCII.
        survives("10 MB of random bytes as Latin-1 text", new String(bytes, StandardCharsets.ISO_8859_1));
        byte[] ascii = bytes.clone();
        for (int i = 0; i < ascii.length; i++) {
            int v = ascii[i] & 0x7f;
            ascii[i] = (byte) (v < 0x20 ? (v % 3 == 0 ? '\n' : ' ') : v == 0x7f ? ' ' : v);
        }
        survives("10 MB of random printable ASCII", new String(ascii, StandardCharsets.US_ASCII));
    }

    @Test
    void tenMegabytesOfRandomTokens() {
        Random random = new Random(4004);
        List<String> words = new java.util.ArrayList<>(Mutation.TOKENS);
        words.addAll(Mutation.NUMBERS);
        StringBuilder b = new StringBuilder(10 << 20);
        while (b.length() < 10 << 20) {
            b.append(words.get(random.nextInt(words.size()))).append(' ');
        }
        survives("10 MB of random tokens", b.toString());
        // Token soup that starts well: inside an object, after a field name.
        survives("10 MB of random tokens in a field", "raja.renderer.Scene { world = " + b);
    }

    // ------------------------------------------------------------------ huge numbers

    @Test
    @Conformance
    void csgWith1e308InEveryCoordinateIsRefusedAtRead() {
        String csg = FuzzSeeds.original("csg.raj");
        for (String v : new String[] {"1e308", "-1e308", "1.7976931348623157e308"}) {
            assertSceneError(survives("csg.raj with " + v + " in every coordinate", coordinates(csg, k -> v)),
                    "out of range");
            assertSceneError(survives("csg.raj with ±" + v + " in every coordinate",
                    coordinates(csg, k -> k % 2 == 0 ? v : "-" + v.replace("-", ""))), "out of range");
        }
    }

    @Test
    @Conformance
    void csgWithCoordinatesAtTheLimitLoadsAndRendersOrReportsTheOverlap() {
        String csg = FuzzSeeds.original("csg.raj");
        for (String v : new String[] {"1e100", "-1e100", "1e99", "1e50", "1e-300"}) {
            Oracle.Result r = survives("csg.raj with " + v + " in every coordinate", coordinates(csg, k -> v));
            assertTrue(r.verdict() == Oracle.Verdict.RENDERED || r.verdict() == Oracle.Verdict.UNKNOWN_PRIORITY,
                    r::describe);
            survives("csg.raj with ±" + v + " in every coordinate",
                    coordinates(csg, k -> k % 2 == 0 ? v : v.startsWith("-") ? v.substring(1) : "-" + v));
        }
        // Every number of the file, not only coordinates (the cone's angle is then out of range).
        for (String v : new String[] {"1e308", "1e100", "1e-300", "-1e-300", "0"}) {
            survives("csg.raj with every decimal number " + v, csg.replaceAll("(?<![\\w.])-?\\d+\\.\\d+", v));
        }
    }

    @Test
    @Conformance
    void csgScaledBy1e90() {
        // The geometry of csg.raj with every point and length times 1e90 (the camera's too): lengths of
        // 1e91, squares of 1e182, within the double range; the picture should be that of csg.raj.
        String csg = FuzzSeeds.original("csg.raj");
        List<SceneText.Token> ts = SceneText.tokens(csg);
        StringBuilder b = new StringBuilder();
        int done = 0;
        boolean inPoint = false;
        for (int i = 0; i < ts.size(); i++) {
            SceneText.Token t = ts.get(i);
            String x = t.in(csg);
            if (x.equals("raja.Point3D")) {
                inPoint = true;
            } else if (x.equals("}")) {
                inPoint = false;
            }
            boolean length = i >= 2 && ts.get(i - 1).in(csg).equals("=") && List.of("radius", "step", "focal",
                    "screenWidth", "screenHeight").contains(ts.get(i - 2).in(csg));
            if (t.kind() == SceneText.Kind.NUMBER && (inPoint || length)) {
                b.append(csg, done, t.start()).append(Double.parseDouble(x) * 1e90);
                done = t.end();
            }
        }
        survives("csg.raj scaled by 1e90", b.append(csg, done, csg.length()).toString());
    }

    // ------------------------------------------------------------------ shared sub-forms

    /** Shared sub-forms in large numbers hang the reader today: see {@link FuzzRegressionTest}. */
    @Test
    void aSmallDagOfSharedUnionsLoads() {
        // @u0 a sphere, @u1 = Union [ @u0, @u0 ], ..., @u12: 4,096 leaves as a tree, 13 objects in the file.
        survives("a DAG of 12 shared Unions", scene("@u12", dag("raja.shape.Union", 12)));
    }

    /** [ sphere (@u0), C (@u1) { texturedForms = [ @u0, @u0 ] }, ..., C (@uN) { ... } ], for a hidden field. */
    static String dag(String composite, int n) {
        StringBuilder h = new StringBuilder("[ ").append(sphere("u0"));
        for (int i = 1; i <= n; i++) {
            h.append(", ").append(composite).append(" (@u").append(i).append(") { texturedForms = [ @u").append(i - 1)
                    .append(", @u").append(i - 1).append(" ] }");
        }
        return h.append(" ]").toString();
    }
}
