package org.raja.general;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.raja.LightRay;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.form.Form;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.geometry.SolidLocalGeometry;
import org.raja.intersection.Hit;
import org.raja.intersection.IntersectionState;
import org.raja.light.PointLightSource;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.scene.HorizontalCamera;
import org.raja.scene.Scene;
import org.raja.scene.World;
import org.raja.solid.Aggregate;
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

/** A form that is not a basic form, in a textured form, a solid, an aggregate and a render. */
class GeneralFormTest {
    private static final Texture MIRROR = new PlainTexture(new LocalTexture(new RGB(0.3, 0.1, 0.1),
            new RGB(0.5, 0.5, 0.5), new RGB(0.5, 0.5, 0.5), RGB.BLACK, RGB.BLACK, 20, 0));
    private static final Texture GLASS = new PlainTexture(new LocalTexture(new RGB(0.05, 0.05, 0.05),
            new RGB(0.5, 0.5, 0.5), new RGB(0.1, 0.1, 0.1), RGB.BLACK, new RGB(0.8, 0.8, 0.8), 30, 0));
    private static final Texture FLOOR = new PlainTexture(LocalTexture.diffuse(new RGB(0.2, 0.6, 0.3)));

    /** A floor, a mirror ball and a glass ball (of {@code ball} forms), in an aggregate. */
    private static Scene scene(Form mirror, Form glass) {
        BasicSolid floor = new BasicSolid(new BasicTexturedForm(new Plane(new Point3D(0, 0, -1), new Vector3D(0, 0, 1)),
                FLOOR), IsotropicVolume.VACUUM, "floor");
        BasicSolid m = new BasicSolid(new BasicTexturedForm(mirror, MIRROR), IsotropicVolume.VACUUM, "mirror");
        BasicSolid g = new BasicSolid(new BasicTexturedForm(glass, GLASS), new IsotropicVolume(1.5), "glass");
        Aggregate a = new Aggregate(List.of(floor, m, g), DirectedGraph.empty(), "all");
        World w = new World(a, List.of(new PointLightSource(new Point3D(-4, 3, 6), RGB.WHITE)), new RGB(0.1, 0.1, 0.3),
                new RGB(0.2, 0.2, 0.2), IsotropicVolume.VACUUM);
        return new Scene(w, new HorizontalCamera(new Point3D(-8, -1, 1), new Vector3D(1, 0.1, -0.15), 1, 1, 0.75));
    }

    private static BufferedImage render(Scene s) {
        return new Renderer(RenderOptions.builder().size(80, 60).depth(5).threads(1).build()).render(s);
    }

    @Test
    void aSceneOfGeneralFormsRendersAsTheSameSceneOfSpheres() {
        BufferedImage general = render(scene(new Ball(new Point3D(0, -1.2, 0), 1), new Ball(new Point3D(0, 1.2, 0), 1)));
        BufferedImage basic = render(scene(new Sphere(new Point3D(0, -1.2, 0), 1), new Sphere(new Point3D(0, 1.2, 0), 1)));
        int differ = 0;
        int lit = 0;
        for (int y = 0; y < 60; y++) {
            for (int x = 0; x < 80; x++) {
                int p = general.getRGB(x, y);
                int q = basic.getRGB(x, y);
                for (int shift = 0; shift <= 16; shift += 8) {
                    if (Math.abs(((p >> shift) & 255) - ((q >> shift) & 255)) > 2) {
                        differ++;
                        break;
                    }
                }
                lit += (p & 0xffffff) != (general.getRGB(0, 0) & 0xffffff) ? 1 : 0;
            }
        }
        // Only rounding separates the two: the ball's own arithmetic against the sphere's. Shadows,
        // reflections and refractions of the balls (acne included) are those of the spheres.
        assertTrue(differ <= 48, differ + " of 4800 pixels differ");
        assertTrue(lit > 1000, "the balls and the floor are in the picture");
    }

    @Test
    void aRayLeavingAGeneralFormDoesNotHitItsOwnStartAndItsHitsCastShadows() {
        Ball ball = new Ball(new Point3D(0, 0, 0), 1);
        Solid s = new BasicSolid(new BasicTexturedForm(ball, MIRROR));
        Ray in = new Ray(new Point3D(-5, 0.3, 0.2), new Vector3D(1, 0, 0));
        SolidLocalGeometry g = s.intersection(in);
        assertNotNull(g);
        assertSame(ball, g.getSurface());
        assertEquals(1, g.distance(new Point3D(0, 0, 0)), 1e-12);
        Vector3D n = g.getNormal();
        Vector3D d = in.getDirection();
        Vector3D mirror = d.add(-2 * n.dot(d), n);
        assertEquals(null, s.intersection(g.spawnRay(mirror)), "the reflected ray does not find its start again");
        // A ray going in from the hit finds the far side, not its start.
        SolidLocalGeometry far = s.intersection(g.spawnRay(d));
        assertNotNull(far);
        assertTrue(far.distance(g) > 1, "the far side, " + far);
        // Shadows: from the far side towards a light on the near side, the ball is in the way; towards
        // a light straight out of the far side, it is not.
        LightRay back = far.spawnLightRay(d.negate(), RGB.WHITE, 100);
        assertTrue(s.anyHit(back, 100, new IntersectionState(), new Hit()));
        LightRay out = far.spawnLightRay(far.getNormal(), RGB.WHITE, 100);
        assertFalse(s.anyHit(out, 100, new IntersectionState(), new Hit()));
        // An aggregate sees the same.
        Solid a = new Aggregate(List.of(s), DirectedGraph.empty());
        assertFalse(a.anyHit(out, 100, new IntersectionState(), new Hit()));
        assertEquals(null, a.intersection(g.spawnRay(mirror)));
    }

    @Test
    void containmentOfAGeneralFormIsItsOwnAndExactForItsHits() {
        Ball ball = new Ball(new Point3D(0, 0, 0), 1);
        BasicTexturedForm f = new BasicTexturedForm(ball, MIRROR);
        assertFalse(f.isBasic());
        assertSame(ball, f.getForm());
        assertTrue(f.contains(new Point3D(0.5, 0, 0)) && f.strictlyContains(new Point3D(0.5, 0, 0)));
        assertFalse(f.contains(new Point3D(1.5, 0, 0)));
        SolidLocalGeometry g = new BasicSolid(f).intersection(new Ray(new Point3D(-3, 0.1, 0.2), new Vector3D(1, 0, 0)));
        assertTrue(f.contains(g) && !f.strictlyContains(g), "its own hit point is on it, not inside");
        Complement c = new Complement(f);
        assertTrue(c.strictlyContains(new Point3D(2, 0, 0)) && !c.contains(new Point3D(0.2, 0, 0)));
        SolidLocalGeometry h = new BasicSolid(c).intersection(new Ray(new Point3D(-3, 0.1, 0.2), new Vector3D(1, 0, 0)));
        assertTrue(h.getNormal().dot(g.getNormal()) < 0, "the complement reverses the normal");
    }

    @Test
    void unionAndIntersectionRefuseAGeneralFormClearly() {
        BasicTexturedForm f = new BasicTexturedForm(new Ball(new Point3D(0, 0, 0), 1), MIRROR);
        BasicTexturedForm s = new BasicTexturedForm(new Sphere(new Point3D(0, 0, 0), 1), MIRROR);
        IllegalArgumentException u = assertThrows(IllegalArgumentException.class, () -> new Union(List.of(s, f)));
        assertTrue(u.getMessage().contains("Union cannot hold") && u.getMessage().contains("not a basic form"),
                u.getMessage());
        IllegalArgumentException i = assertThrows(IllegalArgumentException.class,
                () -> new Intersection(List.of(new Complement(f), s)));
        assertTrue(i.getMessage().contains("Intersection cannot hold"), i.getMessage());
    }
}
