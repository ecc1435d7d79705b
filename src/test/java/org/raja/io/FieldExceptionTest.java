package org.raja.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.ByteArrayInputStream;
import java.nio.charset.StandardCharsets;
import org.junit.jupiter.api.Test;
import org.raja.InvalidArgumentException;
import org.raja.form.Sphere;

/**
 * An error the {@link ObjectReader} finds in a field is a {@link FieldException} that names the
 * field and the type, in both ways of binding (a wrong object or label, found while resolving it,
 * stays a plain {@link SceneException}).
 */
class FieldExceptionTest {

    private static FieldException both(String text) {
        FieldException tree = assertThrows(FieldException.class,
                () -> SceneReader.standard().bind(SceneParser.parse(text, "f.raj"), Sphere.class));
        FieldException pass = assertThrows(FieldException.class, () -> SceneReader.standard().read(
                new ByteArrayInputStream(text.getBytes(StandardCharsets.UTF_8)), "f.raj", Sphere.class, null));
        assertEquals(tree.getMessage(), pass.getMessage());
        assertEquals(tree.getField(), pass.getField());
        return pass;
    }

    @Test
    void namesTheFieldOfEachKindOfError() {
        String[][] cases = {
            {"Sphere { center = Point3D { 0 ; 0 ; 0 } }", "radius",
                "f.raj:1:1: raja.shape.Sphere is missing required field 'radius'"},
            {"Sphere { center = Point3D { 0 ; 0 ; 0 } radius = 1e200 }", "radius",
                "f.raj:1:50: field 'radius' of raja.shape.Sphere: 1e200 is out of range (numbers in a scene must lie"
                    + " within ±1e100)"},
            {"Sphere { center = Point3D { 0 ; 0 ; 0 } radius = Point3D { 0 ; 0 ; 0 } }", "radius", null},
            {"Sphere { center = Point3D { 0 ; 0 ; 0 } radius = -1 }", "radius", null},
        };
        for (String[] c : cases) {
            FieldException e = both(c[0]);
            assertEquals(c[1], e.getField(), c[0]);
            assertEquals("raja.shape.Sphere", e.getTypeName(), c[0]);
            if (c[2] != null) {
                assertEquals(c[2], e.getMessage(), c[0]);
            }
        }
    }

    /** A type of the test's: a number {@code w}, refused by a typed or a plain exception. */
    private static final class Gauge {
        Gauge(double w, boolean typed) {
            if (w < 0) {
                throw typed ? new InvalidArgumentException("w", w, "w must be non-negative, was " + w)
                        : new IllegalArgumentException("w must be non-negative, was " + w);
            }
        }
    }

    private static SceneReader gauges(boolean typed) {
        return new SceneReader(SceneRegistry.standard().with(ObjectType.builder("test.Gauge", Gauge.class)
                .fields("w", "v")
                .reader(r -> r.build(() -> new Gauge(r.has("w") ? r.number("w") : -1, typed)))
                .build()));
    }

    @Test
    void aTypedRefusalIsAtItsFieldAndAPlainOneAtTheObject() {
        String text = "Gauge {\n  v = 1\n  w = -2\n}";
        FieldException atField = assertThrows(FieldException.class, () -> gauges(true).read(text, "g.raj", Gauge.class));
        assertEquals("g.raj:3:7: invalid test.Gauge: w must be non-negative, was -2.0", atField.getMessage());
        assertEquals("w", atField.getField());
        // the same words from a plain exception: the message is not read for a field's name
        SceneException atObject = assertThrows(SceneException.class, () -> gauges(false).read(text, "g.raj", Gauge.class));
        assertEquals("g.raj:1:1: invalid test.Gauge: w must be non-negative, was -2.0", atObject.getMessage());
        // a typed refusal of a field the file does not write: at the object
        SceneException unwritten = assertThrows(SceneException.class,
                () -> gauges(true).read("Gauge { v = 1 }", "g.raj", Gauge.class));
        assertEquals("g.raj:1:1: invalid test.Gauge: w must be non-negative, was -1.0", unwritten.getMessage());
    }
}
