package org.raja.renderer;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.raja.LightRay;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.geometry.SolidLocalGeometry;
import org.raja.golden.Shared;
import org.raja.intersection.Hit;
import org.raja.intersection.IntersectionState;
import org.raja.io.SceneReader;
import org.raja.light.LightSource;
import org.raja.scene.Scene;
import org.raja.scene.World;
import org.raja.shape.Bounds;
import org.raja.solid.Aggregate;
import org.raja.solid.BasicSolid;
import org.raja.solid.DirectedGraph;
import org.raja.solid.Solid;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;
import org.raja.texturedform.BasicTexturedForm;

/**
 * The tracer's shadow shortcut: a shadow ray from a hit into the solid behind the surface,
 * towards a light {@link LightExterior} finds outside every solid, is blocked.
 */
class LightExteriorTest {
    private static final PlainTexture MATTE = new PlainTexture(new LocalTexture(new RGB(0.5, 0.5, 0.5),
            RGB.BLACK, RGB.BLACK, RGB.BLACK, RGB.BLACK, 1, 1));

    private static Solid sphere(double x, double y, double z, double r) {
        return new BasicSolid(new BasicTexturedForm(new Sphere(new Point3D(x, y, z), r), MATTE));
    }

    private static Solid floor() {
        return new BasicSolid(new BasicTexturedForm(new Plane(new Point3D(0, 0, 0), new Vector3D(0, 0, 1)), MATTE));
    }

    @Test
    void pointsBeyondABoxByTheMarginOnly() {
        Solid s = sphere(0, 0, 0, 1);
        assertTrue(LightExterior.surelyOutside(s, 2, 0, 0));
        assertTrue(LightExterior.surelyOutside(s, 0, -1.001, 0));
        assertFalse(LightExterior.surelyOutside(s, 0.9, 0.9, 0.9), "in the box, though outside the ball");
        assertFalse(LightExterior.surelyOutside(s, 1 + 1e-12, 0, 0), "within the margin of a face");
        assertFalse(LightExterior.surelyOutside(floor(), 3, 4, -1));
        assertTrue(LightExterior.surelyOutside(floor(), 3, 4, 1));
        Solid both = new Aggregate(List.of(floor(), sphere(0, 0, 2, 1)), DirectedGraph.empty());
        assertTrue(LightExterior.surelyOutside(both, 0, 0, 4));
        assertFalse(LightExterior.surelyOutside(both, 0, 0, 2.5), "inside a member's box");
        assertFalse(LightExterior.surelyOutside(both, 0, 0, -4), "inside the floor");
    }

    @Test
    void directionsThatLeaveEveryBox() {
        Solid both = new Aggregate(List.of(floor(), sphere(0, 0, 2, 1)), DirectedGraph.empty());
        assertTrue(LightExterior.surelyLeaves(both, 0.1, 0, 1));
        assertFalse(LightExterior.surelyLeaves(both, 1, 0, 0), "level with the floor: never leaves it");
        assertFalse(LightExterior.surelyLeaves(both, 0, 0, -1), "down into the floor");
        assertTrue(LightExterior.surelyLeaves(sphere(0, 0, 0, 1), 0, -1, 0));
    }

    @Test
    void aSolidOfTheUsersKeepsEveryShadowRay() {
        Solid own = new Solid() {
            @Override
            public boolean nearestHit(Ray ray, double tMax, IntersectionState state, Hit out) {
                return false;
            }

            @Override
            public Bounds bounds() {
                return Bounds.ofBall(0, 0, 0, 1);
            }

            @Override
            public boolean contains(double x, double y, double z, org.raja.form.FormSet on) {
                return false;
            }

            @Override
            public boolean strictlyContains(double x, double y, double z, org.raja.form.FormSet on) {
                return false;
            }

            @Override
            public double refractiveIndex(Point3D p) {
                return 1;
            }

            @Override
            public String getLabel() {
                return null;
            }
        };
        LightSource[] light = {new org.raja.light.PointLightSource(new Point3D(5, 0, 0), RGB.WHITE)};
        assertTrue(LightExterior.of(sphere(0, 0, 0, 1), light)[0]);
        assertFalse(LightExterior.of(own, light)[0]);
        assertFalse(LightExterior.of(new Aggregate(List.of(sphere(0, 0, 3, 1), own), DirectedGraph.empty()), light)[0]);
    }

    /** Why the test is needed: from inside a solid, towards a light inside the same solid, nothing blocks. */
    @Test
    void aLightInsideTheSolidIsNotExterior() {
        Solid room = sphere(0, 0, 0, 10);
        Point3D light = new Point3D(1, 2, 3);
        assertFalse(LightExterior.surelyOutside(room, light.getX(), light.getY(), light.getZ()));
        Ray fromInside = new Ray(new Point3D(0, 0, 0), new Vector3D(0, 1, 0));
        Hit hit = new Hit();
        IntersectionState state = new IntersectionState();
        assertTrue(room.nearestHit(fromInside, Double.POSITIVE_INFINITY, state, hit));
        SolidLocalGeometry g = hit.toSolidLocalGeometry(fromInside, 1);
        LightRay toLight = new org.raja.light.PointLightSource(light, RGB.WHITE).lightRayFrom(g);
        assertFalse(room.anyHit(toLight, toLight.getDistance(), state, new Hit()), "the inner side faces the light unblocked");
    }

    static Stream<Path> scenes() throws java.io.IOException {
        return Files.list(Shared.projectDir().resolve("scenes")).filter(p -> p.toString().endsWith(".raj")).sorted();
    }

    /**
     * Shoots rays from points inside the scene's bounded solids; at every hit met from inside
     * a solid (behind the surface, or on its outer side), each light found outside that the
     * hit faces from that side blocks: the solid's own shadow test (anyHit) says so.
     */
    @ParameterizedTest
    @MethodSource("scenes")
    void aShadowRayIntoASolidTowardsAnExteriorLightIsBlocked(Path file) {
        Scene scene = SceneReader.standard().read(file);
        World world = scene.getWorld();
        Solid solid = world.getSolid();
        LightSource[] lights = world.getLights().toArray(new LightSource[0]);
        boolean[] exterior = LightExterior.of(solid, lights);
        List<Bounds> boxes = new ArrayList<>();
        for (Solid m : solid instanceof Aggregate a ? a.getSolids() : List.of(solid)) {
            if (m.bounds().isFinite() && !m.bounds().isEmpty()) {
                boxes.add(m.bounds());
            }
        }
        if (boxes.isEmpty()) {
            return;
        }
        Random random = new Random(file.getFileName().toString().hashCode());
        IntersectionState state = new IntersectionState();
        Hit hit = new Hit();
        int checked = 0;
        int fromOutside = 0;
        for (int i = 0; i < 4000; i++) {
            Bounds b = boxes.get(random.nextInt(boxes.size()));
            Point3D o = new Point3D(b.getMinX() + random.nextDouble() * (b.getMaxX() - b.getMinX()),
                    b.getMinY() + random.nextDouble() * (b.getMaxY() - b.getMinY()),
                    b.getMinZ() + random.nextDouble() * (b.getMaxZ() - b.getMinZ()));
            Ray ray = new Ray(o, new Vector3D(random.nextGaussian(), random.nextGaussian(), random.nextGaussian()));
            if (!solid.nearestHit(ray, Double.POSITIVE_INFINITY, state, hit)) {
                continue;
            }
            boolean outerIsSolid = hit.getOuter() != null;
            SolidLocalGeometry g = hit.toSolidLocalGeometry(ray, world.getAmbiantVolume());
            Vector3D n = g.isFlipped() ? g.getFormNormal().negate() : g.getFormNormal();
            boolean inside = n.getX() * ray.getDirectionX() + n.getY() * ray.getDirectionY()
                    + n.getZ() * ray.getDirectionZ() > 0;
            if (!inside && !outerIsSolid) {
                continue; // met from outside every solid
            }
            for (int l = 0; l < lights.length; l++) {
                LightRay toLight = lights[l].lightRayFrom(g);
                if (!exterior[l] || toLight == null) {
                    continue;
                }
                double cos = n.getX() * toLight.getDirectionX() + n.getY() * toLight.getDirectionY()
                        + n.getZ() * toLight.getDirectionZ();
                if (inside) {
                    cos = -cos;
                }
                if (cos > 0) {
                    checked++;
                    fromOutside += inside ? 0 : 1;
                    assertTrue(solid.anyHit(toLight, toLight.getDistance(), state, new Hit()),
                            () -> file.getFileName() + ": the shadow ray " + toLight + " is not blocked");
                }
            }
        }
        boolean anyExterior = false;
        for (boolean e : exterior) {
            anyExterior |= e;
        }
        assertTrue(!anyExterior || checked > 0, file.getFileName() + ": no shadow ray checked");
        if (file.getFileName().toString().equals("nested-glass.raj")) {
            assertTrue(fromOutside > 0, "nested solids: some hits met from a solid's outer side");
        }
    }
}
