package org.raja;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Iterator;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.raja.form.Sphere;
import org.raja.geometry.SolidLocalGeometry;
import org.raja.light.DirectionalLightSource;
import org.raja.light.PointLightSource;
import org.raja.scene.World;
import org.raja.solid.Aggregate;
import org.raja.solid.BasicSolid;
import org.raja.solid.DirectedGraph;
import org.raja.solid.Solid;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.volume.IsotropicVolume;

/** The original's names (its public API, as docs/porting.md lists it) mean what they meant there, and what ours mean. */
class OriginalNamesTest {

    @Test
    void pointConstructorsAndDistances() {
        Point3D p = new Point3D(1, 2, 3);
        Point3D q = new Point3D(p);
        assertEquals(p, q);
        assertNotSame(p, q);
        assertEquals(new Point3D(2, 4, 6), new Point3D(p, new Vector3D(1, 2, 3)));
        assertEquals(p.add(new Vector3D(0.1, 0.2, 0.3)), new Point3D(p, new Vector3D(0.1, 0.2, 0.3)));
        Point3D r = new Point3D(4, 6, 3);
        assertEquals(5, Point3D.distance(p, r), 0);
        assertEquals(25, Point3D.distanceSq(p, r), 0);
        assertEquals(p.distance(r), Point3D.distance(p, r), 0);
    }

    @Test
    void vectorConstructorsAndStatics() {
        Vector3D u = new Vector3D(1, 2, 2);
        Vector3D v = new Vector3D(-2, 1, 0);
        assertEquals(u, new Vector3D(u));
        assertEquals(new Vector3D(3, 4, 0), new Vector3D(new Point3D(1, 1, 1), new Point3D(4, 5, 1)));
        assertEquals(3, u.norm(), 0);
        assertEquals(9, u.normSq(), 0);
        assertEquals(u.normalize(), Vector3D.normalization(u));
        assertEquals(u.dot(v), Vector3D.dotProduct(u, v), 0);
        assertEquals(u.scale(2.5), Vector3D.product(u, 2.5));
        assertEquals(u.cross(v), Vector3D.crossProduct(u, v));
        assertEquals(u.add(v), Vector3D.sum(u, v));
        assertEquals(u.negate(), Vector3D.opposite(u));
    }

    @Test
    void colourNamesConstructorsAndStatics() {
        assertSame(RGB.BLACK, RGB.black);
        assertSame(RGB.WHITE, RGB.white);
        assertEquals(new RGB(1, 0, 0), RGB.red);
        assertEquals(new RGB(0, 1, 0), RGB.green);
        assertEquals(new RGB(0, 0, 1), RGB.blue);
        assertEquals(new RGB(0, 1, 1), RGB.cyan);
        assertEquals(new RGB(1, 0, 1), RGB.magenta);
        assertEquals(new RGB(1, 1, 0), RGB.yellow);
        assertEquals(RGB.grey(0.3), new RGB(0.3));
        RGB c = new RGB(0.2, 0.5, 2);
        RGB d = new RGB(0.4, 0.1, 1);
        assertEquals(c.add(d), RGB.sum(c, d));
        assertEquals(c.multiply(d), RGB.product(c, d));
        assertEquals(c.scale(3), RGB.product(c, 3));
        assertEquals(c.max(d), RGB.max(c, d));
        assertTrue(d.isSmaller(new RGB(0.4, 0.1, 1)));
        assertFalse(c.isSmaller(d));
        assertFalse(new RGB(0, 0, 1.5).isSmaller(RGB.WHITE));
    }

    @Test
    void aColourIsNeverNegativeNorNaNAsAFileCannotSayIt() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> new RGB(-1, 0, 0));
        assertEquals("RGB components must be non-negative numbers, were -1.0 ; 0.0 ; 0.0", e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> new RGB(Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> RGB.grey(-0.5));
        assertThrows(IllegalArgumentException.class, () -> new RGB(0, Double.NEGATIVE_INFINITY, 0));
        assertEquals(0, new RGB(-0.0, 0, 0).getColor().getRed(), "-0 is zero");
    }

    @Test
    void awtColoursRoundAsTheImageFilesDo() {
        assertEquals(new RGB(1, 0.2, 0), new RGB(new java.awt.Color(255, 51, 0)));
        java.awt.Color c = new RGB(2, 0, 0.5).getColor();
        assertEquals(255, c.getRed());
        assertEquals(0, c.getGreen());
        assertEquals(org.raja.image.Quantization.toChannel(0.5), c.getBlue());
        for (int i = 0; i <= 255; i++) {
            assertEquals(i, new RGB(new java.awt.Color(i, i, i)).getColor().getGreen());
        }
    }

    @Test
    void raysFromOnePointTowardsAnother() {
        Point3D o = new Point3D(1, 1, 1);
        Ray r = new Ray(o, new Point3D(1, 1, 5));
        assertSame(o, r.getOrigin());
        assertEquals(new Vector3D(0, 0, 1), r.getDirection());
        assertThrows(IllegalArgumentException.class, () -> new Ray(o, new Point3D(1, 1, 1)));
        LightRay l = new LightRay(o, new Point3D(4, 5, 1), RGB.red);
        assertEquals(new Vector3D(0.6, 0.8, 0), l.getDirection());
        assertEquals(5, l.getDistance(), 0);
        assertSame(RGB.red, l.getLight());
        // the same ray as a point light at that position gives
        LightRay fromLight = new PointLightSource(new Point3D(4, 5, 1), RGB.red).getLightRay(o);
        assertEquals(fromLight.getDirection(), l.getDirection());
        assertEquals(fromLight.getDistance(), l.getDistance(), 0);
    }

    @Test
    void localGeometryNames() {
        LocalTexture in = LocalTexture.diffuse(RGB.red);
        LocalTexture out = LocalTexture.diffuse(RGB.blue);
        BasicSolid glass = new BasicSolid(new BasicTexturedForm(new Sphere(Point3D.ORIGIN, 1),
                new PlainTexture(in), new PlainTexture(out)), new IsotropicVolume(1.5));
        SolidLocalGeometry g = glass.intersection(new Ray(new Point3D(-3, 0, 0), new Vector3D(1, 0, 0)));
        assertSame(in, g.getInLocalTexture());
        assertSame(out, g.getOutLocalTexture());
        assertEquals(1.5, g.getInRefractiveIndex(), 0);
        assertFalse(g.inVolumeUndefined());
        assertTrue(g.outVolumeUndefined());
        assertTrue(Double.isNaN(g.getOutRefractiveIndex()));
    }

    @Test
    void lightSourceAndWorldGetters() {
        DirectionalLightSource sun = new DirectionalLightSource(new Vector3D(0, 0, -1), RGB.white);
        LightRay r = sun.getLightRay(Point3D.ORIGIN);
        assertEquals(1, r.getDirection().getZ(), 0);
        assertEquals(Double.POSITIVE_INFINITY, r.getDistance(), 0);
        assertSame(RGB.white, sun.getMax());
        Solid s = new BasicSolid(new BasicTexturedForm(new Sphere(Point3D.ORIGIN, 1),
                new PlainTexture(LocalTexture.diffuse(RGB.red))));
        World w = new World(s);
        assertTrue(w.getLights().isEmpty());
        assertEquals(RGB.BLACK, w.getBackgroundLight());
        assertEquals(RGB.BLACK, w.getAmbiantLight());
        assertEquals(1.0, w.getAmbiantRefractiveIndex(Point3D.ORIGIN), 0);
        World water = new World(s, List.of(sun), RGB.blue, RGB.grey(0.1), new IsotropicVolume(1.33));
        assertEquals(1.33, water.getAmbiantRefractiveIndex(new Point3D(7, 8, 9)), 0);
    }

    @Test
    void directedGraphEdgeVocabularyAndBuilder() {
        String a = "a";
        String b = "b";
        String c = "c";
        DirectedGraph<String> g = DirectedGraph.<String>builder().addEdge(a, b).addEdge(a, c).addEdge(b, c).build();
        assertTrue(g.hasEdge(a, b));
        assertFalse(g.hasEdge(b, a));
        assertTrue(g.hasEdges(a, List.of(b, c)));
        assertFalse(g.hasEdges(b, List.of(a, c)));
        assertFalse(g.hasEdges(a, List.of(a, b)));
        assertTrue(g.hasEdges(c, List.of()));
        Iterator<DirectedGraph.Edge<String>> it = g.edges();
        assertSame(b, it.next().getMinor());
        assertSame(c, it.next().getMinor());
        assertSame(b, it.next().getMajor());
        assertFalse(it.hasNext());
        assertThrows(IllegalArgumentException.class,
                () -> DirectedGraph.<String>builder().addEdge(a, b).addEdge(b, a).build());
    }

    @Test
    void anAggregateFromAListAndABuiltGraph() {
        BasicSolid glass = new BasicSolid(new BasicTexturedForm(new Sphere(Point3D.ORIGIN, 2),
                new PlainTexture(LocalTexture.diffuse(RGB.red))), new IsotropicVolume(1.5));
        BasicSolid water = new BasicSolid(new BasicTexturedForm(new Sphere(new Point3D(1, 0, 0), 2),
                new PlainTexture(LocalTexture.diffuse(RGB.blue))), new IsotropicVolume(1.33));
        Aggregate agg = new Aggregate(List.of(glass, water),
                DirectedGraph.<Solid>builder().addEdge(glass, water).build());
        assertEquals(1.5, agg.refractiveIndex(new Point3D(0.5, 0, 0)), 0);
        assertEquals(1.33, agg.refractiveIndex(new Point3D(2.5, 0, 0)), 0);
    }

    @Test
    void theFiveArgumentLocalTextureSharesReflectionAndTransmission() {
        RGB kd = new RGB(0.5, 0.2, 0.1);
        RGB kr = RGB.grey(0.3);
        RGB kt = RGB.grey(0.6);
        assertEquals(new LocalTexture(kd, kr, kr, kt, kt, 7, 2), new LocalTexture(kd, kr, kt, 7, 2));
        assertThrows(IllegalArgumentException.class, () -> new LocalTexture(kd, kr, kt, -1, 0));
    }
}
