package org.raja.fuzz;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.raja.golden.Conformance;
import org.raja.io.SceneException;

/** Tests of the fuzz machinery itself: the oracle's checks, the tokenizer, the mutations. */
class FuzzMachineryTest {

    @Test
    @Conformance
    void theSeedsAreEveryShippedScene() {
        List<FuzzSeeds.Seed> seeds = FuzzSeeds.all();
        assertTrue(seeds.stream().anyMatch(s -> s.name().equals("shared/scenes/original/csg.raj")), seeds::toString);
        assertTrue(seeds.stream().anyMatch(s -> s.name().equals("scenes/many-spheres.raj")), seeds::toString);
        for (FuzzSeeds.Seed s : seeds) {
            Oracle.Result r = Oracle.check(s.text(), true);
            assertTrue(r.verdict() == Oracle.Verdict.RENDERED, () -> s.name() + ": " + r.describe());
        }
    }

    @Test
    void theSeedsIncludeEveryProjectScene() throws IOException {
        List<String> names = FuzzSeeds.all().stream().map(FuzzSeeds.Seed::name).toList();
        Path scenes = FuzzSeeds.projectScenes();
        try (Stream<Path> files = Files.walk(scenes)) {
            List<String> expected = files.filter(p -> p.toString().endsWith(".raj"))
                    .map(p -> "scenes/" + scenes.relativize(p).toString().replace('\\', '/')).sorted().toList();
            assertTrue(expected.contains("scenes/many-spheres.raj"), expected::toString);
            assertTrue(names.containsAll(expected), () -> "seeds " + names + " lack some of " + expected);
        }
        for (FuzzSeeds.Seed s : FuzzSeeds.all()) {
            Oracle.Result r = Oracle.check(s.text(), true);
            assertTrue(r.verdict() == Oracle.Verdict.RENDERED, () -> s.name() + ": " + r.describe());
        }
    }

    @Test
    void theOracleChecksTheMessageAndPosition() {
        String text = "ab\ncd\r\nef\rgh";
        assertArrayEquals(new int[] {2, 2, 2, 2}, Oracle.lineLengths(text));
        assertArrayEquals(new int[] {0}, Oracle.lineLengths(""));
        assertNull(Oracle.checkMessage(new SceneException("fuzz.raj", 4, 3, "expected x"), text));
        assertNull(Oracle.checkMessage(new SceneException("fuzz.raj", 1, 1, "expected x"), text));
        assertNotNull(Oracle.checkMessage(new SceneException("fuzz.raj", 5, 1, "expected x"), text));
        assertNotNull(Oracle.checkMessage(new SceneException("fuzz.raj", 4, 4, "expected x"), text));
        assertNotNull(Oracle.checkMessage(new SceneException("fuzz.raj", 0, 0, "cannot read"), text));
        assertNotNull(Oracle.checkMessage(new SceneException("other.raj", 1, 1, "expected x"), text));
        assertNotNull(Oracle.checkMessage(new SceneException("fuzz.raj", 1, 1, " "), text));
    }

    @Test
    @Conformance
    void theOracleSortsOutcomes() {
        Oracle.Result bad = Oracle.check("raja.shape.Sphere { }", true);
        assertEquals(Oracle.Verdict.SCENE_ERROR, bad.verdict(), bad::describe);
        Oracle.Result ok = Oracle.check(FuzzSeeds.original("csg.raj"), false);
        assertEquals(Oracle.Verdict.LOADED, ok.verdict(), ok::describe);
        Oracle.Result failure = new Oracle.Result(Oracle.Verdict.FAILURE, Oracle.Phase.RENDER,
                new NullPointerException(), "the renderer threw NullPointerException", 0);
        assertTrue(failure.signature().startsWith("RENDER throws java.lang.NullPointerException at "),
                failure.signature());
    }

    @Test
    void theTokenizerFindsNamesLabelsNumbersAndValues() {
        String s = "A (@a) { x = B { 1 ; -2.5e3 } // c { d\n y = [ @a, C { } ] z = [[ @a >> @b ]] }";
        List<SceneText.Token> ts = SceneText.tokens(s);
        assertEquals(List.of("A", "x", "B", "y", "C", "z"),
                SceneText.ofKind(ts, SceneText.Kind.NAME).stream().map(t -> t.in(s)).toList());
        assertEquals(List.of("1", "-2.5e3"), SceneText.ofKind(ts, SceneText.Kind.NUMBER).stream().map(t -> t.in(s)).toList());
        assertEquals(4, SceneText.ofKind(ts, SceneText.Kind.LABEL).size());
        List<Integer> fields = SceneText.fieldNames(s, ts);
        assertEquals(3, fields.size());
        int[] end = SceneText.valueEnd(s, ts, fields.get(0) + 2);
        assertEquals("B { 1 ; -2.5e3 }", s.substring(ts.get(fields.get(0) + 2).start(), end[0]));
        end = SceneText.valueEnd(s, ts, fields.get(1) + 2);
        assertEquals("[ @a, C { } ]", s.substring(ts.get(fields.get(1) + 2).start(), end[0]));
        end = SceneText.valueEnd(s, ts, fields.get(2) + 2);
        assertEquals("[[ @a >> @b ]]", s.substring(ts.get(fields.get(2) + 2).start(), end[0]));
        assertEquals(1, SceneText.labelDefinitions(s, ts).size());
    }

    @Test
    void theMutationsDoWhatTheySay() {
        String s = "A (@a) { x = B { 1 ; 2 } y = @a }";
        assertEquals("A (@a) { x = B { 1e308 ; 2 } y = @a }", new Mutation.ReplaceNumbers(0, 1, 0).apply(s));
        assertEquals("A (@a) { x = B { NaN ; NaN } y = @a }",
                new Mutation.ReplaceNumbers(0, Integer.MAX_VALUE, 6).apply(s));
        assertEquals("A  { x = B { 1 ; 2 } y = @a }", new Mutation.RemoveLabelDefinition(0).apply(s));
        assertEquals("A (@a) { x = B { 1 ; 2 } x = B { 1 ; 2 } y = @a }", new Mutation.DuplicateField(0).apply(s));
        assertEquals("A (@a) { x = [[B { 1 ; 2 }]] y = @a }", new Mutation.Nest(0, 2, 2).apply(s));
        assertEquals("A (@a) { x", new Mutation.Truncate(10).apply(s));
        assertEquals(s, new Mutation.Truncate(s.length()).apply(s));
        assertEquals("", new Mutation.Truncate(s.length() + 1).apply(s), "positions are taken modulo length + 1");
        assertEquals("A (@a) { x = B {  ; 2 } y = @a }", new Mutation.DeleteRun(17, 1).apply(s));
        assertEquals("A (@a) { x = B { 1 ; 2 } y = @a }B {", new Mutation.InsertCopy(s.length(), 13, 3).apply(s));
        assertEquals("Aa (@a) { x = B { 1 ; 2 } y = @a }", new Mutation.Typo(0, 0, 0, 0).apply(s));
        assertEquals(s.length() + 1024, new Mutation.LongName(1, 1025).apply(s).length());
        String c = "C { texturedForm = T { } }";
        assertEquals("C { texturedForm = raja.shape.Complement { texturedForm = raja.shape.Complement { texturedForm = "
                + "T { } } } }", new Mutation.Nest(0, 2, 0).apply(c));
        assertEquals("C { texturedForm = raja.shape.Union { texturedForms = [ T { } ] } }",
                new Mutation.Nest(0, 1, 3).apply(c));
        assertEquals("C { texturedForm = raja.shape.Union (@share0_1) { texturedForms = [ raja.shape.Union (@share0_0) "
                + "{ texturedForms = [ T { } ] }, @share0_0 ] } }", new Mutation.Share(0, 1, 0).apply(c));
        String l = "A { x = [ @a ] }";
        assertEquals("A { x = [ [ [ @a ] ] ] }", new Mutation.Nest(0, 2, 1).apply(l));
        String t = "A (@a) { p = [[ ]] q = B (@b) { } r = @b }";
        assertEquals("A (@b) { p = [[ ]] q = B (@a) { } r = @b }", new Mutation.SwapLabels(0, 1).apply(t));
        assertEquals("A (@a) { p = [[ @a >> @b  ]] q = B (@b) { } r = @b }", new Mutation.AddPriority(0, 0, 1).apply(t));
    }

    @Test
    void theMutationsOfTheLimitsDoWhatTheySay() {
        String c = "S { texturedForm = T { } } B { form = F { } texture = X { } }";
        assertEquals("S { texturedForm = @chain0s0_0 } B { form = F { } textureIn = [ raja.shape.Complement"
                + " (@chain0s0_0) { texturedForm = @chain0s0_1 }, raja.shape.Complement (@chain0s0_1) { texturedForm ="
                + " T { } } ] texture = X { } }", new Mutation.LabelChain(0, 2, 0).apply(c));
        assertTrue(new Mutation.LabelChain(0, 1, 1).apply(c).contains("raja.shape.Union (@chain0s1_0) { texturedForms"
                + " = [ T { } ] }"));
        String w = "W { solid = A { } } B { texture = X { } }";
        assertEquals("W { solid = @chain0s3_0 } B { textureIn = [ raja.shape.Aggregate (@chain0s3_0) { solids = [ A { }"
                + " ] } ] texture = X { } }", new Mutation.LabelChain(0, 1, 3).apply(w));
        assertEquals(c, new Mutation.LabelChain(0, 0, 0).apply(c), "no chain of length 0");
        String agg = "A { solids = [ B { form = F { } } ] }";
        String shared = new Mutation.ShareForm(0, 2, 0).apply(agg);
        assertEquals("A { solids = [ raja.shape.BasicSolid { texturedForm = raja.shape.BasicTexturedForm { form ="
                + " @shared0 texture = raja.shape.PlainTexture { localTexture = raja.shape.LocalTexture { kd = 0.5 } } }"
                + " }, raja.shape.BasicSolid { texturedForm = raja.shape.BasicTexturedForm { form = @shared0 texture ="
                + " raja.shape.PlainTexture { localTexture = raja.shape.LocalTexture { kd = 0.5 } } } }, B { form = F"
                + " (@shared0) { } } ] }", shared);
        assertTrue(new Mutation.ShareForm(0, 1, 1).apply("A { solids = [ ] x = B { form = @f } }")
                .startsWith("A { solids = [ raja.shape.BasicSolid { texturedForm = raja.shape.BasicTexturedForm { form"
                        + " = @f texture = raja.shape.PlainTexture { localTexture = raja.shape.LocalTexture { kd = 0.1"
                        + " ktg = 0.8 } } } volume = raja.shape.IsotropicVolume { 1.5 } } ]"));
        String nested = new Mutation.NestAggregates(0, 2, 0).apply(w);
        assertTrue(nested.startsWith("W { solid = raja.shape.Aggregate (@nest0_2) { solids = [ raja.shape.Aggregate"
                + " (@nest0_1) { solids = [ raja.shape.Aggregate (@nest0_0) { solids = [ A { } ] }, raja.shape.BasicSolid"
                + " (@nestball0_1) "), nested);
        assertTrue(nested.contains("priorities = [[ @nest0_0 >> @nestball0_1 ]]"), nested);
        assertTrue(nested.endsWith("priorities = [[ @nest0_1 >> @nestball0_2 ]] } } B { texture = X { } }"), nested);
        assertFalse(new Mutation.NestAggregates(0, 1, 1).apply(w).contains("priorities"), "style odd: no priority");
        String t = "L { kd = 0.5 light = raja.RGB { 1 ; 2 ; 3 } }";
        assertEquals("L { kd = 0.5 light = raja.RGB { 1 ; 1e50 ; 3 } }", new Mutation.HugeColour(0, 8, 1).apply(t));
        assertEquals("L { kd = 0.5 light = raja.RGB { 1e7 ; 1e7 ; 1e7 } }", new Mutation.HugeColour(0, 4, 3).apply(t));
        assertEquals("L { kd = 1e6 light = raja.RGB { 1 ; 2 ; 3 } }", new Mutation.HugeColour(0, 0, 4).apply(t));
    }

    @Test
    @Conformance // the first seed is then shared/scenes/original/csg.raj, in the original notation
    void aGraftTakesTheValueOfTheSameFieldOfASeed() {
        String g = new Mutation.Graft(0, 0, 0).apply("raja.renderer.Scene { world = @w camera = @c }");
        assertTrue(g.startsWith("raja.renderer.Scene { world = raja.renderer.World {"), g);
        assertTrue(!g.contains("(@"), "grafted values lose their label definitions");
    }

    @Test
    @Conformance
    void theMinimizerKeepsWhatFails() {
        String text = FuzzSeeds.original("csg.raj");
        // "fails" when the text still holds a Cone and an unbalanced '{' before it
        String min = Minimizer.minimize(text, t -> t.contains("Cone") && t.indexOf('{') >= 0
                && t.indexOf('{') < t.indexOf("Cone"), 10_000);
        assertEquals("{Cone", min);
        assertEquals("x", Minimizer.minimize("x", t -> true, 1_000), "one character is as small as it gets");
        assertEquals("ab", Minimizer.minimize("a\n\n\nb\n", t -> t.contains("a") && t.contains("b"), 1_000));
    }

    @Test
    void aCaseIsItsSeedMutatedInOrder() {
        FuzzCase c = new FuzzCase(0, List.of(new Mutation.Truncate(5), new Mutation.InsertToken(0, 0, 2)));
        assertEquals("{{" + FuzzSeeds.all().get(0).text().substring(0, 5), c.text());
        assertTrue(c.toString().startsWith(FuzzSeeds.all().get(0).name() + " [Truncate[at=5], InsertToken["),
                c::toString);
    }
}
