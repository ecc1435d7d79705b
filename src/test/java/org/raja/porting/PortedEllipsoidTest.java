package org.raja.porting;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Paths;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.form.BasicFormContract;
import org.raja.geometry.LocalGeometry;

/** The worked port of docs/porting.md: it keeps the contract, and the guide shows its code. */
class PortedEllipsoidTest {
    private static final PortedEllipsoid EGG = new PortedEllipsoid(new Point3D(1, 2, 3), 2, 1, 0.5);

    @Test
    void keepsTheBasicFormContract() {
        BasicFormContract.verify(EGG, new Point3D(1, 2, 3), 2);
        BasicFormContract.verify(new PortedEllipsoid(new Point3D(-50, 0, 10), 0.1, 3, 1), new Point3D(-50, 0, 10), 3);
    }

    @Test
    void meetsTheAxesWhereTheSemiAxesSay() {
        LocalGeometry g = EGG.intersection(new Ray(new Point3D(-5, 2, 3), new Point3D(1, 2, 3)));
        assertEquals(-1, g.getX(), 1e-15);
        assertEquals(new Vector3D(-1, 0, 0), g.getNormal());
        LocalGeometry top = EGG.intersection(new Ray(new Point3D(1, 2, 10), new Vector3D(0, 0, -1)));
        assertEquals(3.5, top.getZ(), 1e-15);
        assertNull(EGG.intersection(new Ray(new Point3D(1, 4, 10), new Vector3D(0, 0, -1))));
        assertTrue(EGG.contains(new Point3D(2.9, 2, 3)));
        assertFalse(EGG.contains(new Point3D(1, 3.1, 3)));
        assertTrue(EGG.contains(top) && !EGG.strictlyContains(top), "its own hit point: on the boundary");
    }

    @Test
    void theGuideShowsThisCode() throws IOException {
        String guide = Files.readString(Paths.get("docs/porting.md"), StandardCharsets.UTF_8);
        String source = Files.readString(Paths.get("src/test/java/org/raja/porting/PortedEllipsoid.java"),
                StandardCharsets.UTF_8);
        String begin = "<!-- PORTED-ELLIPSOID-BEGIN -->\n```java\n";
        String end = "```\n<!-- PORTED-ELLIPSOID-END -->";
        int from = guide.indexOf(begin);
        int to = guide.indexOf(end);
        assertTrue(from >= 0 && to > from, "docs/porting.md must hold the ported ellipsoid between its markers");
        assertEquals(source, guide.substring(from + begin.length(), to),
                "docs/porting.md must show src/test/java/org/raja/porting/PortedEllipsoid.java verbatim");
    }
}
