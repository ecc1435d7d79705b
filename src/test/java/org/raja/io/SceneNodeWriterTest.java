package org.raja.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.raja.io.TestSupport.nestedLists;
import static org.raja.io.TestSupport.nestedObjects;
import static org.raja.io.TestSupport.onSmallStack;
import static org.raja.io.TestSupport.originalText;
import static org.raja.io.TestSupport.parse;

import java.io.IOException;
import java.io.StringWriter;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.raja.golden.Conformance;

class SceneNodeWriterTest {

    @Test
    void writesTheDocumentedLayout() {
        SceneNode node = parse("raja.shape.BasicSolid (@glass) { texturedForm = raja.shape.BasicTexturedForm {"
                + " form = raja.shape.Sphere { center = raja.Point3D { 0.0 ; 0.0 ; 0.0 } radius = 1.5 }"
                + " texture = @red } volume = raja.shape.IsotropicVolume { 1.5 }"
                + " list = [ @a, raja.shape.Sphere { }, [ ], [ 1, -.5 ] ]"
                + " g = [[ @a >> @b, @c >> @d ]] e = [[ ]] }");
        String expected = """
                raja.shape.BasicSolid (@glass) {
                  texturedForm = raja.shape.BasicTexturedForm {
                    form = raja.shape.Sphere {
                      center = raja.Point3D { 0.0 ; 0.0 ; 0.0 }
                      radius = 1.5
                    }
                    texture = @red
                  }
                  volume = raja.shape.IsotropicVolume { 1.5 }
                  list = [
                    @a,
                    raja.shape.Sphere { },
                    [ ],
                    [
                      1,
                      -.5
                    ]
                  ]
                  g = [[ @a >> @b, @c >> @d ]]
                  e = [[ ]]
                }
                """;
        assertEquals(expected, SceneNodeWriter.write(node));
    }

    @Test
    void writesTopLevelLeaves() {
        assertEquals("2.5E12\n", SceneNodeWriter.write(parse("2.5E12")));
        assertEquals("@raja.RGB_edb2fb1e\n", SceneNodeWriter.write(parse("@raja.RGB_edb2fb1e")));
        assertEquals("[ ]\n", SceneNodeWriter.write(new ListNode(List.of())));
        assertEquals("[[ ]]\n", SceneNodeWriter.write(new GraphNode(List.of())));
        assertEquals("A (@x) { }\n", SceneNodeWriter.write(new ObjectNode("A", "x", Map.of(), List.of())));
    }

    @Test
    void writesNumbersWithTheirSourceText() {
        assertEquals("P { 5. ; -.5 ; 1e-9 ; 007 }\n", SceneNodeWriter.write(parse("P{5.;-.5;1e-9;007}")));
        assertEquals("raja.RGB (@c) { 0.1 ; 1.0E-9 ; -0.0 }\n",
                SceneNodeWriter.write(ObjectNode.withNumbers("raja.RGB", "c", 0.1, 1e-9, -0.0)));
    }

    @Test
    @Conformance
    void writesTheOriginalLayoutBackExceptForCommentsAndGraphs() throws IOException {
        String csg = originalText("csg.raj");
        String expectedCsg = csg.replaceAll("(?m)^//.*\n", "").replace("[[\n      ]]", "[[ ]]");
        assertEquals(expectedCsg, SceneNodeWriter.write(parse(csg)));
        String nested = originalText("nested.raj");
        String expectedNested = nested.replaceAll("(?m)^//.*\n", "").replace(
                "[[\n        @water >> @glass,\n        @bubble >> @water,\n        @bubble >> @glass\n      ]]",
                "[[ @water >> @glass, @bubble >> @water, @bubble >> @glass ]]");
        assertEquals(expectedNested, SceneNodeWriter.write(parse(nested)));
    }

    @ParameterizedTest
    @ValueSource(strings = {"csg.raj", "nested.raj", "transparency.raj"})
    @Conformance
    void roundTripsTheOriginalScenes(String name) throws IOException {
        SceneNode original = parse(originalText(name));
        String written = SceneNodeWriter.write(original);
        SceneNode again = SceneParser.parse(written, "written.raj");
        assertEquals(original, again);
        assertEquals(original.hashCode(), again.hashCode());
        assertEquals(written, SceneNodeWriter.write(again));
        // the check is not vacuous: a changed number makes the trees differ
        assertFalse(original.equals(parse(written.replaceFirst("1\\.0", "1.00"))));
    }

    @Test
    void neverWritesDoubleBracketsForNestedLists() {
        SceneNode lists = parse("[ [ [ @a ] ], [ [[ @a >> @b ]] ] ]");
        String written = SceneNodeWriter.write(lists);
        assertEquals("[\n  [\n    [\n      @a\n    ]\n  ],\n  [\n    [[ @a >> @b ]]\n  ]\n]\n", written);
        assertEquals(lists, parse(written));
    }

    @Test
    void roundTripsBuiltTrees() {
        Map<String, SceneNode> values = new LinkedHashMap<>();
        values.put("center", ObjectNode.withNumbers("raja.Point3D", null, 1, -2.5, 1e300));
        values.put("radius", NumberNode.of(0.1));
        values.put("ns", NumberNode.of(30L));
        values.put("items", new ListNode(List.of(new ReferenceNode("x.y"), NumberNode.of(Long.MIN_VALUE))));
        values.put("graph", new GraphNode(List.of(new Edge("a", "b"))));
        ObjectNode built = ObjectNode.withFields("Sphere", "s_1", values);
        SceneNode read = parse(SceneNodeWriter.write(built));
        assertEquals(built, read);
        assertEquals(List.of("center", "radius", "ns", "items", "graph"),
                List.copyOf(((ObjectNode) read).fields().keySet()));
    }

    @Test
    void writesToAnAppendable() throws IOException {
        SceneNode node = parse("A { b = [ 1, 2 ] }");
        StringWriter out = new StringWriter();
        SceneNodeWriter.write(node, out);
        assertEquals(SceneNodeWriter.write(node), out.toString());
        Appendable failing = new Appendable() {
            @Override
            public Appendable append(CharSequence csq) throws IOException {
                throw new IOException("disk full");
            }

            @Override
            public Appendable append(CharSequence csq, int start, int end) throws IOException {
                throw new IOException("disk full");
            }

            @Override
            public Appendable append(char c) throws IOException {
                throw new IOException("disk full");
            }
        };
        IOException e = assertThrows(IOException.class, () -> SceneNodeWriter.write(node, failing));
        assertEquals("disk full", e.getMessage());
        assertThrows(NullPointerException.class, () -> SceneNodeWriter.write(null));
    }

    @Test
    void writesAndRereadsDeepTreesOnASmallStack() throws Exception {
        for (String text : List.of(nestedLists(SceneParser.DEFAULT_MAX_NESTING),
                nestedObjects(SceneParser.DEFAULT_MAX_NESTING))) {
            SceneNode deep = parse(text);
            String written = onSmallStack(() -> SceneNodeWriter.write(deep));
            assertTrue(written.endsWith("\n"));
            assertTrue(onSmallStack(() -> deep.equals(parse(written))));
        }
    }

    @Test
    void toStringIsTheWrittenTextWithoutTheLastLineBreak() {
        SceneNode node = parse("A { b = [ 1 ] }");
        assertEquals("A {\n  b = [\n    1\n  ]\n}", node.toString());
        assertEquals(SceneNodeWriter.write(node), node + "\n");
    }
}
