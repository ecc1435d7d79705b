package org.raja.general;

import static org.junit.jupiter.api.Assertions.assertDoesNotThrow;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.geometry.SolidLocalGeometry;
import org.raja.light.PointLightSource;
import org.raja.renderer.AdvancedRayTracer;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.scene.HorizontalCamera;
import org.raja.scene.Scene;
import org.raja.scene.World;
import org.raja.solid.Aggregate;
import org.raja.solid.AmbiguousPriorityException;
import org.raja.solid.BasicSolid;
import org.raja.solid.DirectedGraph;
import org.raja.solid.Solid;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;
import org.raja.texture.Texture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.texturedform.Complement;
import org.raja.texturedform.Intersection;
import org.raja.texturedform.Union;
import org.raja.volume.IsotropicVolume;
import org.raja.volume.Volume;

/** The ambient index at the hit point, cycles of priorities, and empty composites. */
class AmbientAndPrioritiesTest {
    private static final Texture GLASS = new PlainTexture(new LocalTexture(RGB.BLACK, RGB.BLACK, RGB.BLACK,
            RGB.BLACK, RGB.WHITE, 1, 0));

    /** Records where it is asked, and is opaque black. */
    private static final class Recorder implements Texture {
        final List<Point3D> points = new ArrayList<>();

        @Override
        public synchronized LocalTexture getLocalTexture(Point3D p) {
            points.add(p);
            return LocalTexture.diffuse(RGB.BLACK);
        }
    }

    /** The landing x, at the slab's bottom z = h - 1, of a ray refracted at its top z = h. */
    private static double landing(double h, Volume ambient) {
        Recorder bottom = new Recorder();
        BasicTexturedForm top = new BasicTexturedForm(new Plane(new Point3D(0, 0, h), new Vector3D(0, 0, 1)), GLASS);
        BasicTexturedForm floor = new BasicTexturedForm(new Plane(new Point3D(0, 0, h - 1), new Vector3D(0, 0, -1)),
                bottom);
        Solid slab = new BasicSolid(new Intersection(List.of(top, floor)), new IsotropicVolume(1.5));
        World w = new World(slab, List.of(), RGB.BLACK, RGB.BLACK, ambient);
        new AdvancedRayTracer(w, 3, 0).trace(new Ray(new Point3D(0, 0, h + 1), new Vector3D(1, 0, -1)));
        assertEquals(1, bottom.points.size(), "one refracted ray reaches the bottom");
        Point3D p = bottom.points.get(0);
        assertEquals(h - 1, p.getZ(), 1e-12);
        return p.getX();
    }

    @Test
    void theAmbientIndexIsTheAmbientVolumesAtTheHitPoint() {
        Volume byHeight = p -> 1.2 + 0.1 * p.getZ();
        for (double h : new double[] {0, 2}) {
            double n = 1.2 + 0.1 * h; // the ambient index at the hit (1, 0, h)
            double sinT = n / 1.5 * Math.sqrt(0.5); // Snell's law at 45 degrees
            double expected = 1 + sinT / Math.sqrt(1 - sinT * sinT);
            assertEquals(expected, landing(h, byHeight), 1e-12, "at height " + h);
        }
        assertNotEquals(landing(0, byHeight) + 2, landing(2, byHeight) + 2, "the two heights differ");
    }

    @Test
    void volumesAreAskedWithTheHitsOwnGeometry() {
        List<Point3D> asked = new ArrayList<>();
        Volume v = p -> {
            asked.add(p);
            return 1.3;
        };
        Solid s = new BasicSolid(new BasicTexturedForm(new Sphere(new Point3D(0, 0, 0), 1), GLASS), v);
        org.raja.intersection.Hit hit = new org.raja.intersection.Hit();
        Ray r = new Ray(new Point3D(-3, 0, 0), new Vector3D(1, 0, 0));
        assertTrue(s.nearestHit(r, Double.POSITIVE_INFINITY, new org.raja.intersection.IntersectionState(), hit));
        SolidLocalGeometry g = hit.toSolidLocalGeometry(r, v);
        assertEquals(2, asked.size(), "the inner volume, and the ambient for the undefined outer side");
        assertTrue(asked.get(0) == g && asked.get(1) == g, "asked with the geometry itself");
        assertEquals(1.3, g.getInRefractiveIndex());
        assertEquals(1.3, g.getOutRefractiveIndex());
    }

    private static BasicSolid glass(String label, double x, double y) {
        return new BasicSolid(new BasicTexturedForm(new Sphere(new Point3D(x, y, 0), 1), new PlainTexture(
                new LocalTexture(new RGB(0.1, 0.1, 0.1), RGB.BLACK, RGB.BLACK, RGB.BLACK, new RGB(0.8, 0.8, 0.8), 1, 0))),
                new IsotropicVolume(1.2), label);
    }

    private static Scene cycle(BasicSolid a, BasicSolid b, BasicSolid c) {
        DirectedGraph<Solid> g = new DirectedGraph<>(List.of(new DirectedGraph.Edge<>(a, b),
                new DirectedGraph.Edge<>(b, c), new DirectedGraph.Edge<>(c, a)));
        World w = new World(new Aggregate(List.of(a, b, c), g), List.of(new PointLightSource(new Point3D(-5, 5, 5),
                RGB.WHITE)), new RGB(0.2, 0.2, 0.4), new RGB(0.1, 0.1, 0.1), IsotropicVolume.VACUUM);
        return new Scene(w, new HorizontalCamera(new Point3D(0.95, 0.55, -8), new Vector3D(0.0001, 0, 1), 1, 1, 0.75));
    }

    @Test
    void aCycleWhoseSolidsNeverAllOverlapRenders() {
        // Pairwise overlapping (centres 1.9 apart, radius 1) but no point in all three: the
        // circumradius 1.9/sqrt(3) exceeds 1.
        Scene s = cycle(glass("a", 0, 0), glass("b", 1.9, 0), glass("c", 0.95, 1.9 * Math.sqrt(3) / 2));
        var img = assertDoesNotThrow(() -> new Renderer(RenderOptions.builder().size(40, 30).threads(1).build())
                .render(s));
        assertEquals(40, img.getWidth());
    }

    @Test
    void aCycleWhoseSolidsAllOverlapIsAmbiguousNamingThem() {
        Scene s = cycle(glass("a", 0, 0), glass("b", 0.5, 0), glass("c", 0.25, 0.4));
        RuntimeException e = assertThrows(RuntimeException.class,
                () -> new Renderer(RenderOptions.builder().size(40, 30).threads(1).build()).render(s));
        Throwable t = e;
        while (!(t instanceof AmbiguousPriorityException) && t.getCause() != null) {
            t = t.getCause();
        }
        AmbiguousPriorityException a = assertInstanceOf(AmbiguousPriorityException.class, t, e.toString());
        assertTrue(a.getMessage().contains("@a") && a.getMessage().contains("@b") && a.getMessage().contains("@c"),
                a.getMessage());
    }

    @Test
    void emptyUnionIsNothingAndEmptyIntersectionIsAllOfSpace() {
        Union none = new Union(List.of());
        Intersection all = new Intersection(List.of());
        Point3D p = new Point3D(1, 2, 3);
        assertTrue(!none.contains(p) && !none.strictlyContains(p));
        assertTrue(all.contains(p) && all.strictlyContains(p));
        Ray r = new Ray(new Point3D(0, 0, 0), new Vector3D(1, 1, 1));
        assertEquals(null, none.intersection(r));
        assertEquals(null, all.intersection(r));
        assertEquals(null, new Complement(all).intersection(r));
        // An empty union does not change another union; an empty intersection does not change an intersection.
        BasicTexturedForm ball = new BasicTexturedForm(new Sphere(new Point3D(3, 3, 3), 1), GLASS);
        assertEquals(ball.intersection(r).getX(), new Union(List.of(none, ball)).intersection(r).getX());
        assertEquals(ball.intersection(r).getX(), new Intersection(List.of(all, ball)).intersection(r).getX());
    }
}
