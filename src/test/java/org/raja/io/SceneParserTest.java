package org.raja.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.raja.io.TestSupport.assertError;
import static org.raja.io.TestSupport.nestedLists;
import static org.raja.io.TestSupport.nestedObjects;
import static org.raja.io.TestSupport.onSmallStack;
import static org.raja.io.TestSupport.original;
import static org.raja.io.TestSupport.originalText;
import static org.raja.io.TestSupport.parse;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;
import org.raja.golden.Conformance;

class SceneParserTest {

    private static ObjectNode object(SceneNode node) {
        return assertInstanceOf(ObjectNode.class, node);
    }

    private static ObjectNode object(SceneNode node, String... path) {
        ObjectNode o = object(node);
        for (String field : path) {
            SceneNode v = o.value(field);
            assertNotNull(v, "no field " + field + " in " + o.className());
            o = object(v);
        }
        return o;
    }

    private static ListNode list(SceneNode node) {
        return assertInstanceOf(ListNode.class, node);
    }

    private static NumberNode number(SceneNode node) {
        return assertInstanceOf(NumberNode.class, node);
    }

    // ------------------------------------------------------------ the original scenes

    @Test
    @Conformance
    void parsesNestedRajWithItsPriorityGraph() {
        Path path = original("nested.raj");
        ObjectNode scene = object(SceneParser.parse(path));
        assertEquals("raja.renderer.Scene", scene.className());
        assertEquals(new Position(path.toString(), 3, 1), scene.position());
        assertEquals(new Position(path.toString(), 3, 21), scene.bodyPosition());
        assertEquals(List.of("world", "camera"), List.copyOf(scene.fields().keySet()));

        ObjectNode aggregate = object(scene, "world", "solid");
        assertEquals("raja.shape.Aggregate", aggregate.className());
        ListNode solids = list(aggregate.value("solids"));
        assertEquals(4, solids.items().size());
        List<String> labels = new ArrayList<>();
        for (SceneNode solid : solids.items()) {
            labels.add(object(solid).label());
        }
        assertEquals(java.util.Arrays.asList(null, "glass", "water", "bubble"), labels);
        assertEquals(new Position(path.toString(), 47, 32), object(solids.items().get(2)).labelPosition());

        GraphNode priorities = assertInstanceOf(GraphNode.class, aggregate.value("priorities"));
        assertEquals(new Position(path.toString(), 88, 20), priorities.position());
        assertEquals(List.of(new Edge("water", "glass"), new Edge("bubble", "water"), new Edge("bubble", "glass")),
                priorities.edges());
        Edge first = priorities.edges().get(0);
        assertEquals(new Position(path.toString(), 89, 9), first.major().position());
        assertEquals(new Position(path.toString(), 89, 19), first.minor().position());
        assertEquals(new Position(path.toString(), 90, 9), priorities.edges().get(1).position());

        ObjectNode volume = object(solids.items().get(1), "volume");
        assertEquals("raja.shape.IsotropicVolume", volume.className());
        assertEquals(1, volume.numbers().size());
        assertEquals(1.5, volume.numbers().get(0).value());
        ObjectNode local = object(solids.items().get(2), "texturedForm", "texture", "localTexture");
        assertEquals("raja.RGB", object(local.value("ktg")).className());
        NumberNode ns = number(local.value("ns"));
        assertEquals("40", ns.text());
        assertTrue(ns.isIntegerLiteral());
        assertEquals(new Position(path.toString(), 60, 22), ns.position());
    }

    @Test
    @Conformance
    void parsesTransparencyRajWithDottedLabels() {
        Path path = original("transparency.raj");
        ObjectNode scene = object(SceneParser.parse(path));
        assertEquals(new Position(path.toString(), 1, 1), scene.position());
        ObjectNode aggregate = object(scene, "world", "solid");
        ListNode solids = list(aggregate.value("solids"));
        assertEquals(21, solids.items().size());
        ObjectNode damier = object(solids.items().get(0), "texturedForm", "texture");
        assertEquals("raja.test.DamierTexture", damier.className());
        ObjectNode kdUn = object(damier.value("kdUn"));
        assertEquals("raja.RGB", kdUn.className());
        assertEquals("raja.RGB_edb2fb1e", kdUn.label());
        assertEquals(new Position(path.toString(), 12, 74), kdUn.labelPosition());
        assertEquals(List.of(NumberNode.of(1.0), NumberNode.of(1.0), NumberNode.of(1.0)), kdUn.numbers());
        assertEquals(new ReferenceNode("raja.RGB_1b22fb1e"), damier.value("kr"));
        assertEquals(new Position(path.toString(), 14, 62), damier.value("kr").position());

        ObjectNode light = object(list(object(scene, "world").value("lights")).items().get(0));
        assertEquals(new ReferenceNode("raja.RGB_edb2fb1e"), light.value("light"));
        assertEquals(new Position(path.toString(), 432, 41), light.value("light").position());

        GraphNode priorities = assertInstanceOf(GraphNode.class, aggregate.value("priorities"));
        assertTrue(priorities.edges().isEmpty());
        ObjectNode kd = object(solids.items().get(2), "texturedForm", "texture", "localTexture", "kd");
        assertEquals("0.6666666666666666", kd.numbers().get(0).text());
        assertEquals(2.0 / 3.0, kd.numbers().get(0).value());
        assertEquals("6.5", number(object(scene, "camera").value("focal")).text());
    }

    @Test
    @Conformance
    void parsesCsgRajWithEmptyGraphSpanningLines() {
        Path path = original("csg.raj");
        ObjectNode scene = object(SceneParser.parse(path));
        assertEquals(new Position(path.toString(), 3, 1), scene.position());
        ObjectNode aggregate = object(scene, "world", "solid");
        ListNode solids = list(aggregate.value("solids"));
        assertEquals(5, solids.items().size());
        GraphNode priorities = assertInstanceOf(GraphNode.class, aggregate.value("priorities"));
        assertEquals(List.of(), priorities.edges());
        assertEquals(new Position(path.toString(), 181, 20), priorities.position());

        ObjectNode union = object(solids.items().get(1), "texturedForm");
        assertEquals("raja.shape.Union", union.className());
        ListNode members = list(union.value("texturedForms"));
        assertEquals(2, members.items().size());
        assertEquals(new ReferenceNode("red"), object(members.items().get(1)).value("texture"));
        ObjectNode intersection = object(solids.items().get(2), "texturedForm");
        ObjectNode complement = object(list(intersection.value("texturedForms")).items().get(1));
        assertEquals("raja.shape.Complement", complement.className());
        assertEquals("blue",
                object(list(intersection.value("texturedForms")).items().get(0), "textureOut").label());
        ObjectNode cone = object(list(object(solids.items().get(4), "texturedForm").value("texturedForms"))
                .items().get(0), "form");
        assertEquals("raja.shape.Cone", cone.className());
        assertEquals(0.35, number(cone.value("angle")).value());
        ObjectNode direction = object(cone, "direction");
        assertEquals(List.of("0.0", "0.0", "1.0"), direction.numbers().stream().map(NumberNode::text).toList());
    }

    @Test
    @Conformance
    void readsTheOriginalFilesAsTheirText() throws IOException {
        for (String name : List.of("csg.raj", "nested.raj", "transparency.raj")) {
            assertEquals(SceneParser.parse(original(name)), SceneParser.parse(originalText(name), name), name);
        }
    }

    // ------------------------------------------------------------ values

    @ParameterizedTest
    @CsvSource({
        "1, 1.0", "30, 30.0", "-4, -4.0", "1.5, 1.5", ".5, 0.5", "5., 5.0", "-.5, -0.5", "-5., -5.0",
        "0.33333333333333337, 0.33333333333333337", "1e-9, 1.0E-9", "2.5E12, 2.5E12", "1E+3, 1000.0",
        "-1.5e-3, -0.0015", ".5e1, 5.0", "5.e2, 500.0", "007, 7.0", "1e-999, 0.0", "1.7976931348623157E308, 1.7976931348623157E308"
    })
    void readsNumbers(String text, double value) {
        NumberNode n = number(parse(text));
        assertEquals(value, n.value());
        assertEquals(text, n.text());
        assertEquals(new Position("t.raj", 1, 1), n.position());
    }

    @Test
    void keepsTheSignOfNegativeZero() {
        NumberNode n = number(parse("-0"));
        assertEquals(Double.doubleToRawLongBits(-0.0), Double.doubleToRawLongBits(n.value()));
        assertEquals("-0", n.text());
    }

    @Test
    void readsPositionalNumbers() {
        ObjectNode p = object(parse("raja.Point3D { 1 ; -2.5 ; .5e1 }"));
        assertEquals(List.of("1", "-2.5", ".5e1"), p.numbers().stream().map(NumberNode::text).toList());
        assertEquals(List.of(1.0, -2.5, 5.0), p.numbers().stream().map(NumberNode::value).toList());
        assertTrue(p.fields().isEmpty());
        assertTrue(p.isPositional());
        assertEquals(new Position("t.raj", 1, 20), p.numbers().get(1).position());
        ObjectNode v = object(parse("raja.shape.IsotropicVolume{1.5}"));
        assertEquals(List.of(1.5), v.numbers().stream().map(NumberNode::value).toList());
        assertEquals(new Position("t.raj", 1, 27), v.bodyPosition());
    }

    @Test
    void readsEmptyBodiesListsAndGraphs() {
        ObjectNode sphere = object(parse("raja.shape.Sphere { }"));
        assertTrue(sphere.fields().isEmpty());
        assertFalse(sphere.isPositional());
        assertEquals(new ListNode(List.of()), parse("[ ]"));
        assertEquals(new ListNode(List.of()), parse("[]"));
        assertEquals(new GraphNode(List.of()), parse("[[]]"));
        assertEquals(new GraphNode(List.of()), parse("[[\n\n   // nothing\n  ]]"));
        assertEquals(new ObjectNode("A", null, java.util.Map.of(), List.of()), parse("A{}"));
    }

    @Test
    void readsShortClassNamesAndLabels() {
        ObjectNode s = object(parse("Sphere (@a_1.b) { radius = 2 }"));
        assertEquals("Sphere", s.className());
        assertEquals("a_1.b", s.label());
        assertEquals(new Position("t.raj", 1, 9), s.labelPosition());
        assertEquals(new Position("t.raj", 1, 17), s.bodyPosition());
        assertEquals(new ReferenceNode("0x.9_"), parse("@0x.9_"));
        ObjectNode u = object(parse("_Under._score { }"));
        assertEquals("_Under._score", u.className());
    }

    @Test
    void keepsFieldsInOrderWithPositions() {
        ObjectNode o = object(parse("A {\n  b = 1\n  a = @x\n  c = [ ]\n}"));
        assertEquals(List.of("b", "a", "c"), List.copyOf(o.fields().keySet()));
        Field a = o.field("a");
        assertEquals("a", a.name());
        assertEquals(new Position("t.raj", 3, 3), a.position());
        assertEquals(new Position("t.raj", 3, 7), a.value().position());
        assertNull(o.field("d"));
        assertNull(o.value("d"));
    }

    @Test
    void repeatedFieldKeepsItsLastValue() {
        ObjectNode o = object(parse("A { r = 1 s = 2 r = B { } }"));
        assertEquals(2, o.fields().size());
        assertEquals("B", object(o.value("r")).className());
        assertEquals(new Position("t.raj", 1, 17), o.field("r").position());
        assertEquals(List.of("s", "r"), List.copyOf(o.fields().keySet()));
    }

    @Test
    void doubleBracketAlwaysStartsAGraph() {
        assertInstanceOf(GraphNode.class, parse("[[ @a >> @b ]]"));
        ListNode outer = list(parse("[ [ @a ], [ ] ]"));
        assertEquals(List.of(new ListNode(List.of(new ReferenceNode("a"))), new ListNode(List.of())), outer.items());
        // "]]" may close two lists
        assertEquals(list(parse("[ [ @a ] ]")), parse("[ [ @a ]]"));
        assertEquals(list(parse("[ [ [ ] ] ]")), parse("[ [ []]]"));
        // a graph inside a list, closed by "]]" then "]"
        ListNode withGraph = list(parse("[ [[ @a >> @b ]]]"));
        assertEquals(List.of(new GraphNode(List.of(new Edge("a", "b")))), withGraph.items());
        assertError("[[ [ @a ] ]]", "t.raj:1:4: expected '@label' or ']]' in graph opened at 1:1, found '['");
    }

    @Test
    void listsHoldAnyValueInTheSyntaxLayer() {
        ListNode l = list(parse("[ 1, @a, A { }, [ 2 ], [[ ]] ]"));
        assertEquals(5, l.items().size());
        assertInstanceOf(NumberNode.class, l.items().get(0));
        assertInstanceOf(ReferenceNode.class, l.items().get(1));
        assertInstanceOf(ObjectNode.class, l.items().get(2));
        assertInstanceOf(ListNode.class, l.items().get(3));
        assertInstanceOf(GraphNode.class, l.items().get(4));
        assertEquals(new Position("t.raj", 1, 24), l.items().get(4).position());
    }

    @Test
    void graphEdgesMayBeWrittenTightly() {
        GraphNode g = assertInstanceOf(GraphNode.class, parse("[[@a>>@b,@b>>@c]]"));
        assertEquals(List.of(new Edge("a", "b"), new Edge("b", "c")), g.edges());
        assertEquals(new Position("t.raj", 1, 10), g.edges().get(1).major().position());
    }

    // ------------------------------------------------------------ layout

    @Test
    void countsLinesAcrossCrLfAndLoneCr() {
        for (String nl : List.of("\n", "\r\n", "\r")) {
            ObjectNode o = object(parse("// c" + nl + "A {" + nl + "  b = 1" + nl + "}"));
            assertEquals(new Position("t.raj", 2, 1), o.position(), "line break " + nl.length());
            assertEquals(new Position("t.raj", 3, 3), o.field("b").position());
            assertEquals(new Position("t.raj", 3, 7), o.value("b").position());
        }
        assertError("A {\r\n\r\n  b {", "t.raj:3:5: expected '=' after field name 'b', found '{'");
    }

    @Test
    void countsATabAsOneColumn() {
        ObjectNode o = object(parse("A {\n\tb =\t1 }"));
        assertEquals(new Position("t.raj", 2, 2), o.field("b").position());
        assertEquals(new Position("t.raj", 2, 6), o.value("b").position());
    }

    @Test
    void skipsAByteOrderMarkAtTheStart() {
        ObjectNode o = object(parse("\uFEFFA { b = 1 }"));
        assertEquals(new Position("t.raj", 1, 1), o.position());
        assertEquals(new Position("t.raj", 1, 5), o.field("b").position());
        assertError("[ \uFEFF ]", "t.raj:1:3: unexpected character U+FEFF");
    }

    @Test
    void ignoresComments() {
        SceneNode n = parse("// head\nA { // after brace\n  b = 1 // after value\n  // alone\n} // tail");
        assertEquals(ObjectNode.withFields("A", null, java.util.Map.of("b", NumberNode.of(1L))), n);
        assertEquals(NumberNode.of(2L), parse("// é ü 😀 \u0007 ok in comments\n2"));
    }

    @Test
    void ignoresTrailingTextByDefault() {
        assertEquals(object(parse("A { }")), parse("A { } garbage é { ] 1e999"));
        assertEquals(NumberNode.of(1L), parse("1 2 3"));
    }

    @Test
    void strictOptionRejectsTrailingText() {
        SceneParser.Options strict = SceneParser.Options.builder().strictTrailingText(true).build();
        SceneException e = assertThrows(SceneException.class, () -> SceneParser.parse("A { } junk", "s.raj", strict));
        assertEquals("s.raj:1:7: expected end of file after the top-level value, found 'junk'", e.getMessage());
        e = assertThrows(SceneException.class, () -> SceneParser.parse("A { }\n}", "s.raj", strict));
        assertEquals("s.raj:2:1: expected end of file after the top-level value, found '}'", e.getMessage());
        e = assertThrows(SceneException.class, () -> SceneParser.parse("1 é", "s.raj", strict));
        assertEquals("s.raj:1:3: unexpected character U+00E9 'é'", e.getMessage());
        assertEquals(NumberNode.of(1L), SceneParser.parse("1 // comment\n\n", "s.raj", strict));
    }

    @Test
    void usesADefaultFileNameForNull() {
        SceneException e = assertThrows(SceneException.class, () -> SceneParser.parse("", null));
        assertEquals("<input>:1:1: expected a value (number, object, @label, list or graph), found end of file",
                e.getMessage());
        assertEquals(SceneParser.DEFAULT_FILE_NAME, e.getFile());
    }

    @Test
    void rejectsNullArguments() {
        assertThrows(NullPointerException.class, () -> SceneParser.parse((String) null, "x"));
        assertThrows(NullPointerException.class, () -> SceneParser.parse("1", "x", null));
        assertThrows(NullPointerException.class, () -> SceneParser.parse((Path) null));
    }

    // ------------------------------------------------------------ errors

    @Test
    void reportsAMissingEquals() {
        SceneException e = assertError("raja.shape.Sphere {\n  radius {\n}",
                "t.raj:2:10: expected '=' after field name 'radius', found '{'");
        assertEquals("t.raj", e.getFile());
        assertEquals(2, e.getLine());
        assertEquals(10, e.getColumn());
        assertEquals("expected '=' after field name 'radius', found '{'", e.getDetail());
        assertError("A { a = 1 b }", "t.raj:1:13: expected '=' after field name 'b', found '}'");
    }

    @Test
    void reportsAMissingValue() {
        String what = "expected a value (number, object, @label, list or graph), found ";
        assertError("", "t.raj:1:1: " + what + "end of file");
        assertError("   \n// only a comment\n", "t.raj:3:1: " + what + "end of file");
        assertError("A { a = }", "t.raj:1:9: " + what + "'}'");
        assertError("[ 1, ]", "t.raj:1:6: " + what + "']'");
        assertError("[ 1, , 2 ]", "t.raj:1:6: " + what + "','");
        assertError("A { a = = 1 }", "t.raj:1:9: " + what + "'='");
        assertError(">>", "t.raj:1:1: " + what + "'>>'");
        assertError("]]", "t.raj:1:1: " + what + "']]'");
    }

    @Test
    void reportsUnterminatedContainersAtTheEndOfFile() {
        assertError("raja.renderer.Scene {\n  world = raja.shape.Sphere {\n    radius = 1\n",
                "t.raj:4:1: unterminated object raja.shape.Sphere opened at 2:11");
        assertError("A { a =", "t.raj:1:8: unterminated object A opened at 1:1");
        assertError("A {", "t.raj:1:4: unterminated object A opened at 1:1");
        assertError("A { // c", "t.raj:1:9: unterminated object A opened at 1:1");
        assertError("raja.Point3D { 1 ; 2", "t.raj:1:21: unterminated object raja.Point3D opened at 1:1");
        assertError("raja.Point3D { 1 ;", "t.raj:1:19: unterminated object raja.Point3D opened at 1:1");
        assertError("[ 1,\n 2", "t.raj:2:3: unterminated list opened at 1:1");
        assertError("A { l = [\n", "t.raj:2:1: unterminated list opened at 1:9");
        assertError("[ A { b = [[ @a >> @b,\n", "t.raj:2:1: unterminated graph opened at 1:11");
        assertError("[[ @a", "t.raj:1:6: unterminated graph opened at 1:1");
        assertError("[[", "t.raj:1:3: unterminated graph opened at 1:1");
        // not yet opened: the label parentheses of a top-level object
        assertError("A (", "t.raj:1:4: expected '@label' after '(' in A, found end of file");
        assertError("A", "t.raj:1:2: expected '{' or '(' after class name 'A', found end of file");
        assertError("[ A (", "t.raj:1:6: unterminated list opened at 1:1");
    }

    @Test
    void reportsBadBodies() {
        assertError("A { a = 1 ; }", "t.raj:1:11: expected a field name or '}' in object A opened at 1:1, found ';'");
        assertError("A { ; }", "t.raj:1:5: expected a field name, a number or '}' in object A opened at 1:1, found ';'");
        assertError("A { b.c = 1 }",
                "t.raj:1:5: expected a field name, a number or '}' in object A opened at 1:1, found 'b.c'");
        assertError("A { a = 1 raja.B { } }",
                "t.raj:1:11: expected a field name or '}' in object A opened at 1:1, found 'raja.B'");
        assertError("P { 1 ; 2 ; }", "t.raj:1:13: expected a number after ';' in object P opened at 1:1, found '}'");
        assertError("P { 1 2 }", "t.raj:1:7: expected ';' or '}' after a number in object P opened at 1:1, found '2'");
        assertError("P { 1 ; a = 2 }", "t.raj:1:9: expected a number after ';' in object P opened at 1:1, found 'a'");
        assertError("P { 1 ; 2 x = 3 }",
                "t.raj:1:11: expected ';' or '}' after a number in object P opened at 1:1, found 'x'");
        assertError("P { 1, 2 }", "t.raj:1:6: expected ';' or '}' after a number in object P opened at 1:1, found ','");
    }

    @Test
    void reportsBadLabelsOnObjects() {
        assertError("raja.RGB (black) { 1 }", "t.raj:1:11: expected '@label' after '(' in raja.RGB, found 'black'");
        assertError("raja.RGB (@black { 1 }", "t.raj:1:18: expected ')' after '@black', found '{'");
        assertError("raja.RGB (@black) [ ]", "t.raj:1:19: expected '{' after (@black) in raja.RGB, found '['");
        assertError("raja.RGB 1", "t.raj:1:10: expected '{' or '(' after class name 'raja.RGB', found '1'");
        assertError("A { a = b }", "t.raj:1:11: expected '{' or '(' after class name 'b', found '}'");
    }

    @Test
    void reportsBadGraphs() {
        assertError("[[ @a @b ]]", "t.raj:1:7: expected '>>' after '@a' in graph opened at 1:1, found '@b'");
        assertError("[[ a >> @b ]]", "t.raj:1:4: expected '@label' or ']]' in graph opened at 1:1, found 'a'");
        assertError("[[ @a >> b ]]", "t.raj:1:10: expected '@label' after '>>' in graph opened at 1:1, found 'b'");
        assertError("[[ @a >> @b ] ]", "t.raj:1:13: expected ',' or ']]' in graph opened at 1:1, found ']'");
        assertError("[[ @a >> @b, ]]", "t.raj:1:14: expected '@label' after ',' in graph opened at 1:1, found ']]'");
        assertError("[[ @a > @b ]]", "t.raj:1:7: unexpected character '>' (expected '>>')");
        assertError("[[ ] ]", "t.raj:1:4: expected '@label' or ']]' in graph opened at 1:1, found ']'");
    }

    @Test
    void reportsBadLists() {
        assertError("[ A { }, B { } C { } ]", "t.raj:1:16: expected ',' or ']' in list opened at 1:1, found 'C'");
        assertError("[ 1 ; 2 ]", "t.raj:1:5: expected ',' or ']' in list opened at 1:1, found ';'");
        assertError("A { l = [ 1 } ", "t.raj:1:13: expected ',' or ']' in list opened at 1:9, found '}'");
    }

    @Test
    void reportsBadReferences() {
        assertError("@ x", "t.raj:1:1: expected a label after '@', found whitespace");
        assertError("@", "t.raj:1:1: expected a label after '@', found end of file");
        assertError("A { a = @\n}", "t.raj:1:9: expected a label after '@', found end of line");
        assertError("@é", "t.raj:1:1: expected a label after '@', found U+00E9 'é'");
        assertError("[ @-x ]", "t.raj:1:3: expected a label after '@', found '-'");
    }

    @Test
    void reportsBadClassNames() {
        assertError("raja..X { }", "t.raj:1:1: bad class name 'raja..X'");
        assertError("raja. { }", "t.raj:1:1: bad class name 'raja.'");
        assertError("A { s = raja.3d.X { } }", "t.raj:1:9: bad class name 'raja.3d.X'");
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
        "raja.shape.IsotropicVolume { 1e999 }|1:30|1e999",
        "-|1:1|-",
        "[ 1, - ]|1:6|-",
        "-.|1:1|-.",
        ".|1:1|.",
        "1.2.3|1:1|1.2.3",
        "1e|1:1|1e",
        "1e+|1:1|1e+",
        "2.5E|1:1|2.5E",
        "4abc|1:1|4abc",
        "1_000|1:1|1_000",
        "-e5|1:1|-e5",
        "0x10|1:1|0x10",
        "1.5f|1:1|1.5f",
        "1d|1:1|1d",
        "-1e400|1:1|-1e400",
        "A { r = NaN }|1:9|NaN",
        "A { r = Infinity }|1:9|Infinity",
        "A { r = -Infinity }|1:9|-Infinity",
        "P { 1 ; -NaN }|1:9|-NaN",
    })
    void reportsBadNumbers(String text, String at, String number) {
        assertError(text, "t.raj:" + at + ": bad number '" + number + "'");
    }

    @Test
    void aNumberEndsAtASignThatIsNotInAnExponent() {
        assertError("P { 1-2 }", "t.raj:1:6: expected ';' or '}' after a number in object P opened at 1:1, found '-2'");
    }

    @Test
    void reportsUnexpectedCharacters() {
        assertError("raja.RGB { 1 ; 2 ; é }", "t.raj:1:20: unexpected character U+00E9 'é'");
        assertError("+1", "t.raj:1:1: unexpected character '+'");
        assertError("A { a = 1 # }", "t.raj:1:11: unexpected character '#'");
        assertError("/ x", "t.raj:1:1: unexpected character '/'");
        assertError("A { a = \"s\" }", "t.raj:1:9: unexpected character '\"'");
        assertError("\u0007", "t.raj:1:1: unexpected character U+0007");
        assertError("\0", "t.raj:1:1: unexpected character U+0000");
        assertError("\u000B1", "t.raj:1:1: unexpected character U+000B");
        assertError("\u00A01", "t.raj:1:1: unexpected character U+00A0");
        assertError("[ \uD83D\uDE00 ]", "t.raj:1:3: unexpected character U+1F600 '\uD83D\uDE00'");
        assertError("[ \uD800 ]", "t.raj:1:3: unexpected character U+D800");
        assertError("A { \u00E9t\u00E9 = 1 }", "t.raj:1:5: unexpected character U+00E9 'é'");
        assertError("\u0394 { }", "t.raj:1:1: unexpected character U+0394 '\u0394'");
    }

    @Test
    void limitsTheLengthOfNamesLabelsAndNumbers() {
        String name = "a".repeat(1024);
        assertEquals(name, object(parse(name + " { }")).className());
        assertEquals(new ReferenceNode(name), parse("@" + name));
        assertEquals("0." + "1".repeat(1022), number(parse("0." + "1".repeat(1022))).text());
        assertError("a".repeat(1025) + " { }", "t.raj:1:1: name too long (more than 1024 characters)");
        assertError("A { x = @" + "b".repeat(5000) + " }", "t.raj:1:9: label too long (more than 1024 characters)");
        assertError("[ " + "9".repeat(1025) + " ]", "t.raj:1:3: number too long (more than 1024 characters)");
        SceneParser.Options shortNames = SceneParser.Options.builder().maxNameLength(3).build();
        assertEquals("abc", object(SceneParser.parse("abc { }", "o.raj", shortNames)).className());
        SceneException e = assertThrows(SceneException.class, () -> SceneParser.parse("abcd { }", "o.raj", shortNames));
        assertEquals("o.raj:1:1: name too long (more than 3 characters)", e.getMessage());
    }

    @Test
    void quotesOnlyTheStartOfALongToken() {
        String name = "x".repeat(100);
        assertError("A { a = 1 raja." + name + " }", "t.raj:1:11: expected a field name or '}' in object A opened at 1:1, found 'raja."
                + "x".repeat(35) + "...'");
    }

    // ------------------------------------------------------------ nesting

    @Test
    void acceptsTheDefaultNestingLimitOnASmallStack() throws Exception {
        int n = SceneParser.DEFAULT_MAX_NESTING;
        SceneNode lists = onSmallStack(() -> parse(nestedLists(n)));
        int depth = 0;
        for (SceneNode node = lists; node instanceof ListNode l; node = l.items().isEmpty() ? null : l.items().get(0)) {
            depth++;
        }
        assertEquals(n, depth);
        SceneNode objects = onSmallStack(() -> parse(nestedObjects(n)));
        depth = 0;
        SceneNode node = objects;
        while (node instanceof ObjectNode o) {
            depth++;
            node = o.value("a");
        }
        assertEquals(n, depth);
        assertEquals(NumberNode.of(1L), node);
        // the tree can be compared, hashed and printed on a small stack too
        assertTrue(onSmallStack(() -> objects.equals(parse(nestedObjects(n)))));
        assertFalse(onSmallStack(() -> objects.equals(parse(nestedObjects(n).replace("1 }", "2 }")))));
        assertEquals(objects.hashCode(), (int) onSmallStack(() -> parse(nestedObjects(n)).hashCode()));
        assertTrue(onSmallStack(() -> lists.toString()).startsWith("[\n  [\n    [\n"));
    }

    @Test
    void rejectsOneLevelMoreThanTheLimit() {
        int n = SceneParser.DEFAULT_MAX_NESTING;
        assertError(nestedLists(n + 1), "t.raj:1:" + (2 * n + 1) + ": nesting deeper than 4096");
        assertError(nestedObjects(n + 1), "t.raj:1:" + (8 * n + 1) + ": nesting deeper than 4096");
        // a positional body, an empty list and a graph are levels too
        String deep = nestedLists(n - 1).replace("[  ]", "[ P { 1 } ]");
        assertEquals(ListNode.class, parse(deep).getClass());
        assertError(nestedLists(n).replace("[  ]", "[ P { 1 } ]"), "t.raj:1:" + (2 * n + 1) + ": nesting deeper than 4096");
        assertError(nestedLists(n).replace("[  ]", "[ [ ] ]"), "t.raj:1:" + (2 * n + 1) + ": nesting deeper than 4096");
        assertError(nestedLists(n).replace("[  ]", "[ [[ ]] ]"), "t.raj:1:" + (2 * n + 1) + ": nesting deeper than 4096");
    }

    @Test
    void rejectsHugeNestingOnASmallStack() throws Exception {
        for (String text : List.of(nestedLists(100_000), nestedObjects(100_000),
                "[ ".repeat(100_000), "A { a = ".repeat(100_000), "[ A { a = ".repeat(100_000))) {
            SceneException e = onSmallStack(() -> assertThrows(SceneException.class, () -> parse(text)));
            assertEquals("nesting deeper than 4096", e.getDetail());
        }
    }

    @Test
    void nestingLimitIsConfigurable() {
        SceneParser.Options three = SceneParser.Options.builder().maxNesting(3).build();
        assertEquals(3, three.maxNesting());
        assertInstanceOf(ListNode.class, SceneParser.parse("[ A { b = [ 1 ] } ]", "n.raj", three));
        SceneException e = assertThrows(SceneException.class,
                () -> SceneParser.parse("[ A { b = [ P { 1 } ] } ]", "n.raj", three));
        assertEquals("n.raj:1:13: nesting deeper than 3", e.getMessage());
        SceneParser.Options one = SceneParser.Options.builder().maxNesting(1).build();
        assertEquals(NumberNode.of(1L), SceneParser.parse("1", "n.raj", one));
        assertInstanceOf(ObjectNode.class, SceneParser.parse("A { a = 1 b = @c }", "n.raj", one));
        e = assertThrows(SceneException.class, () -> SceneParser.parse("[ [ ] ]", "n.raj", one));
        assertEquals("n.raj:1:3: nesting deeper than 1", e.getMessage());
        SceneParser.Options big = SceneParser.Options.builder().maxNesting(200_000).build();
        assertInstanceOf(ListNode.class, SceneParser.parse(nestedLists(100_000), "n.raj", big));
    }

    // ------------------------------------------------------------ options

    @Test
    void optionsHaveDefaultsAndCheckTheirLimits() {
        SceneParser.Options d = SceneParser.Options.DEFAULTS;
        assertFalse(d.strictTrailingText());
        assertEquals(4096, d.maxNesting());
        assertEquals(1024, d.maxNameLength());
        assertEquals(d, SceneParser.Options.builder().build());
        SceneParser.Options s = d.toBuilder().strictTrailingText(true).maxNesting(7).maxNameLength(9).build();
        assertEquals(new SceneParser.Options(true, 7, 9), s);
        assertEquals(s, s.toBuilder().build());
        assertThrows(IllegalArgumentException.class, () -> SceneParser.Options.builder().maxNesting(0).build());
        assertThrows(IllegalArgumentException.class, () -> SceneParser.Options.builder().maxNameLength(-1).build());
    }

    // ------------------------------------------------------------ files

    @Test
    void readsFilesInUtf8(@TempDir Path dir) throws IOException {
        Path f = dir.resolve("u.raj");
        Files.write(f, "\uFEFF// caf\u00E9 \u00FC\r\nA { b = 1 }".getBytes(StandardCharsets.UTF_8));
        ObjectNode o = object(SceneParser.parse(f));
        assertEquals(new Position(f.toString(), 2, 1), o.position());
        assertEquals(new Position(f.toString(), 2, 5), o.field("b").position());
    }

    @Test
    void reportsInvalidUtf8AtItsPosition(@TempDir Path dir) throws IOException {
        Path f = dir.resolve("latin1.raj");
        Files.write(f, "A {\n  // caf\u00E9\n}".getBytes(StandardCharsets.ISO_8859_1));
        SceneException e = assertThrows(SceneException.class, () -> SceneParser.parse(f));
        assertEquals(f + ":2:9: invalid UTF-8 byte sequence 0xE9", e.getMessage());
        Path g = dir.resolve("bad.raj");
        Files.write(g, new byte[] {'[', ' ', (byte) 0xFF, ']'});
        e = assertThrows(SceneException.class, () -> SceneParser.parse(g));
        assertEquals(g + ":1:3: invalid UTF-8 byte sequence 0xFF", e.getMessage());
    }

    @Test
    void reportsUnreadableFilesWithoutPosition(@TempDir Path dir) {
        Path missing = dir.resolve("missing.raj");
        SceneException e = assertThrows(SceneException.class, () -> SceneParser.parse(missing));
        assertEquals(missing + ": cannot read file: no such file", e.getMessage());
        assertEquals(0, e.getLine());
        assertEquals(0, e.getColumn());
        assertInstanceOf(IOException.class, e.getCause());
        e = assertThrows(SceneException.class, () -> SceneParser.parse(dir));
        assertTrue(e.getMessage().startsWith(dir + ": cannot read file: "), e.getMessage());
    }

    @Test
    void appliesOptionsToFiles(@TempDir Path dir) throws IOException {
        Path f = dir.resolve("t.raj");
        Files.writeString(f, "1 2");
        assertEquals(NumberNode.of(1L), SceneParser.parse(f));
        SceneParser.Options strict = SceneParser.Options.builder().strictTrailingText(true).build();
        SceneException e = assertThrows(SceneException.class, () -> SceneParser.parse(f, strict));
        assertEquals(f + ":1:3: expected end of file after the top-level value, found '2'", e.getMessage());
    }

    // ------------------------------------------------------------ hostile input

    private static final SceneParser.Options STRICT = SceneParser.Options.builder().strictTrailingText(true).build();
    private static final Pattern MESSAGE = Pattern.compile("t\\.raj:[1-9][0-9]*:[1-9][0-9]*: \\S.*", Pattern.DOTALL);
    private static final String[] INSERTS = {
        "{", "}", "[", "]", "[[", "]]", "(", ")", "@", ">>", ">", "=", ";", ",", ".", "-", "e", "1e999", "//",
        "\n", "\r", " ", "é", "\uFEFF", "\uD800", "0", "x", "raja.", "NaN", "(@a)", "@a >> @b",
    };

    @Test
    @Conformance
    void mutatedFilesGiveOnlySceneExceptions() throws IOException {
        Random random = new Random(20240531L);
        int parsed = 0;
        int failed = 0;
        for (String name : List.of("csg.raj", "nested.raj", "transparency.raj")) {
            String text = originalText(name);
            for (int i = 0; i < 700; i++) {
                StringBuilder sb = new StringBuilder(text);
                int mutations = 1 + random.nextInt(4);
                for (int m = 0; m < mutations; m++) {
                    int at = random.nextInt(sb.length() + 1);
                    switch (random.nextInt(4)) {
                        case 0 -> sb.insert(at, INSERTS[random.nextInt(INSERTS.length)]);
                        case 1 -> sb.delete(at, Math.min(sb.length(), at + 1 + random.nextInt(20)));
                        case 2 -> sb.setLength(at);
                        default -> {
                            int from = random.nextInt(sb.length() + 1);
                            int to = Math.min(sb.length(), from + random.nextInt(200));
                            sb.insert(at, sb.substring(from, to));
                        }
                    }
                }
                String mutated = sb.toString();
                SceneNode node;
                try {
                    node = parse(mutated);
                } catch (SceneException e) {
                    assertTrue(MESSAGE.matcher(e.getMessage()).matches(), e.getMessage());
                    failed++;
                    continue;
                } catch (RuntimeException | StackOverflowError e) {
                    throw new AssertionError("not a SceneException for mutated " + name + ": " + mutated, e);
                }
                parsed++;
                assertEquals(node, parse(SceneNodeWriter.write(node)), "round trip of mutated " + name);
                try {
                    assertEquals(node, SceneParser.parse(mutated, "t.raj", STRICT));
                } catch (SceneException e) {
                    assertTrue(e.getDetail().startsWith("expected end of file after the top-level value, found ")
                            || e.getDetail().startsWith("unexpected character ")
                            || e.getDetail().startsWith("bad number ")
                            || e.getDetail().startsWith("expected a label after '@'"), e.getMessage());
                }
            }
        }
        assertTrue(parsed > 50, "parsed " + parsed);
        assertTrue(failed > 500, "failed " + failed);
    }

    @ParameterizedTest
    @ValueSource(strings = {"{", "}", "[", "]", "[[", "]]", "(", ")", "@", "=", ";", ",", ">>", "-", ".", "e", "é"})
    void truncatedOrPaddedTokensGiveSceneExceptions(String token) {
        for (String text : List.of(token, "A { a = " + token, "[ " + token, "[[ " + token, "A " + token,
                "P { 1 ; " + token, "A (" + token)) {
            try {
                parse(text);
            } catch (SceneException e) {
                assertTrue(MESSAGE.matcher(e.getMessage()).matches(), e.getMessage());
            }
        }
        assertThrows(SceneException.class, () -> parse("[ A { a = " + token));
    }

    @Test
    void blanksBetweenTokensDoNotMatter() {
        assertEquals(parse("A { b = [ 1, @c ] }"), parse("A{b=[1,@c]}"));
    }
}
