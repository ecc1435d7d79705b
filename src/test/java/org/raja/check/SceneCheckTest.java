package org.raja.check;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.io.SceneReader;
import org.raja.scene.Scene;
import org.raja.solid.Solid;

/** What {@link SceneCheck} tells of a scene without rendering it. */
class SceneCheckTest {
    private static final String OPAQUE = "PlainTexture { localTexture = LocalTexture { kd = 0.5 } }";
    private static final String GLASS = "PlainTexture { localTexture = LocalTexture { kd = 0.1 ktg = 0.8 } }";
    private static final String CAMERA = "camera = HorizontalCamera { origin = Point3D { -5 ; 0 ; 0 }"
            + " direction = Vector3D { 1 ; 0 ; 0 } focal = 2 screenWidth = 2 screenHeight = 1.5 }";

    private static String sphere(double x, double r) {
        return "Sphere { center = Point3D { " + x + " ; 0 ; 0 } radius = " + r + " }";
    }

    private static String solid(String label, String texturedForm, double index) {
        return "BasicSolid" + (label == null ? "" : " (@" + label + ")") + " { texturedForm = " + texturedForm
                + " volume = IsotropicVolume { " + index + " } }";
    }

    private static String leaf(String form, String texture) {
        return "BasicTexturedForm { form = " + form + " texture = " + texture + " }";
    }

    private static SceneCheck analyse(String solids, String priorities) {
        Scene s = SceneReader.standard().read("Scene { world = World { solid = Aggregate { solids = [ " + solids
                + " ] priorities = [[ " + priorities + " ]] } } " + CAMERA + " }", "a.raj");
        return SceneCheck.of(s);
    }

    @Test
    void copiesOfAConeShowAcneCopiesOfASphereArePlanesOneSurface() {
        // A Cone knows only itself as its surface: copies written out separately coincide, and
        // a ray leaving one meets the other at once. Spheres, planes and cylinders know their
        // copies as one surface (BasicForm.isSameSurface): no acne, nothing to warn of.
        String cone = "Cone { origin = Point3D { 0 ; 0 ; 0 } direction = Vector3D { 0 ; 0 ; 1 } angle = 0.5 }";
        String cones = "Union { texturedForms = [ " + leaf(cone, OPAQUE) + ", " + leaf(cone, OPAQUE) + " ] }";
        SceneCheck a = analyse(solid(null, cones, 1), "");
        assertEquals(1, a.getCopies().size(), a.getCopies()::toString);
        assertTrue(a.getCopies().get(0).form().startsWith("Cone"), a.getCopies()::toString);
        String shared = "Union { texturedForms = [ " + leaf("Cone (@c) { origin = Point3D { 0 ; 0 ; 0 } direction ="
                + " Vector3D { 0 ; 0 ; 1 } angle = 0.5 }", OPAQUE) + ", " + leaf("@c", OPAQUE) + " ] }";
        assertEquals(List.of(), analyse(solid(null, shared, 1), "").getCopies());
        String spheres = "Union { texturedForms = [ " + leaf(sphere(0, 1), OPAQUE) + ", " + leaf(sphere(0, 1), OPAQUE)
                + " ] }";
        assertEquals(List.of(), analyse(solid(null, spheres, 1), "").getCopies());
    }

    @Test
    void solidsThatShareASurfaceWhereTheirBoxesMeetAreContacts() {
        // The same plane in two bounded solids far apart: no contact; a solid of that one plane
        // (a floor) is all of its boundary, so it touches both.
        String plane = "Plane { origin = Point3D { 0 ; 0 ; 0 } normal = Vector3D { 0 ; 0 ; -1 } }";
        String apart = solid("l", "Intersection { texturedForms = [ " + leaf(sphere(0, 1), OPAQUE) + ", "
                + leaf(plane, OPAQUE) + " ] }", 1) + ", " + solid("r", "Intersection { texturedForms = [ "
                + leaf(sphere(9, 1), OPAQUE) + ", " + leaf(plane, OPAQUE) + " ] }", 1);
        assertEquals(List.of(), analyse(apart, "").getContacts());
        String floor = solid("floor", leaf("Plane { origin = Point3D { 5 ; 1 ; 0 } normal = Vector3D { 0 ; 0 ; 2 } }",
                OPAQUE), 1);
        List<Contact> c = analyse(apart + ", " + floor, "").getContacts();
        assertEquals(List.of("@l", "@r"), c.stream().map(Contact::first).sorted().toList(),
                c::toString);
        assertTrue(c.stream().allMatch(x -> x.second().equals("@floor")), c::toString);
        assertEquals(List.of(), analyse(apart + ", " + floor, "").getCopies(), "one surface: no acne");
    }

    @Test
    void overlapsWithoutAPriorityAreFoundWhereLightMayEnter() {
        String a = solid("a", leaf(sphere(0, 1), GLASS), 1.5);
        String b = solid("b", leaf(sphere(1.5, 1), GLASS), 1.3);
        SceneCheck x = analyse(a + ", " + b, "");
        assertEquals(List.of(new Overlap("@a", "@b", null)), x.getOverlaps());
        assertEquals(List.of(), analyse(a + ", " + b, "@b >> @a").getOverlaps());
        assertEquals(List.of(), analyse(a + ", " + solid("b", leaf(sphere(2, 1), GLASS), 1.3), "").getOverlaps(),
                "touching balls do not overlap");
        String opaque = solid("c", leaf(sphere(0, 1), OPAQUE), 1) + ", " + solid("d", leaf(sphere(0.5, 1), OPAQUE), 1);
        assertEquals(List.of(), analyse(opaque, "").getOverlaps(), "no ray enters opaque solids");
        // A shape that is not one sphere or plane: a point inside both is looked for, and given.
        String lens = solid("lens", "Intersection { texturedForms = [ " + leaf(sphere(-0.5, 1), GLASS) + ", "
                + leaf(sphere(0.5, 1), GLASS) + " ] }", 1.5);
        SceneCheck y = analyse(lens + ", " + solid("e", leaf(sphere(0.8, 0.5), OPAQUE), 1), "");
        assertEquals(1, y.getOverlaps().size(), y.getOverlaps()::toString);
        Point3D at = y.getOverlaps().get(0).at();
        assertNotNull(at);
        Solid[] solids = SceneReader.standard().read("Aggregate { solids = [ " + lens + " ] }", "l.raj",
                org.raja.solid.Aggregate.class).getSolids().toArray(new Solid[0]);
        assertTrue(solids[0].strictlyContains(at) && at.distance(new Point3D(0.8, 0, 0)) < 0.5, at::toString);
        assertEquals(List.of(), analyse(lens + ", " + solid("e", leaf(sphere(3, 0.5), OPAQUE), 1), "")
                .getOverlaps());
        // Half-spaces: a glass ball half sunk in the floor, and one resting on it.
        String floor = solid("floor", leaf("Plane { origin = Point3D { 0 ; 0 ; 0 } normal = Vector3D { 0 ; 0 ; 1 } }",
                OPAQUE), 1);
        String sunk = solid("sunk", leaf("Sphere { center = Point3D { 0 ; 0 ; 0.5 } radius = 1 }", GLASS), 1.5);
        String resting = solid("resting", leaf("Sphere { center = Point3D { 5 ; 0 ; 1 } radius = 1 }", GLASS), 1.5);
        assertEquals(List.of(new Overlap("@floor", "@sunk", null)),
                analyse(floor + ", " + sunk + ", " + resting, "").getOverlaps());
    }

    @Test
    void manySolidsSharingOneFormAreListedUpToTheLimit() {
        // The issue's 50,000 glass solids sharing one form (5,000 here): every pair overlaps; the
        // listing stops at MAX_OVERLAPS and says there are more.
        StringBuilder s = new StringBuilder(solid("s0", leaf("Sphere (@f) { center = Point3D { 0 ; 0 ; 0 } radius = 1 }",
                GLASS), 1.5));
        for (int i = 1; i < 5_000; i++) {
            s.append(", ").append(solid("s" + i, leaf("@f", GLASS), 1.5));
        }
        SceneCheck a = analyse(s.toString(), "");
        assertEquals(SceneCheck.MAX_OVERLAPS, a.getOverlaps().size());
        assertTrue(a.hasMoreOverlaps());
        assertFalse(a.isSearchIncomplete());
        assertEquals(List.of(), a.getCopies(), "one form, shared: no copies");
        // Opaque, they need no priority: nothing is compared, nothing listed.
        SceneCheck o = analyse(s.toString().replace(GLASS, OPAQUE), "");
        assertEquals(List.of(), o.getOverlaps());
        assertFalse(o.hasMoreOverlaps() || o.isSearchIncomplete());
    }

    @Test
    void cyclesOfPrioritiesAreNamed() {
        String three = solid("a", leaf(sphere(0, 1), GLASS), 1.5) + ", " + solid("b", leaf(sphere(0.5, 1), GLASS), 1.4)
                + ", " + solid("c", leaf(sphere(1, 1), GLASS), 1.3) + ", " + solid("d", leaf(sphere(9, 1), GLASS), 1.2);
        SceneCheck a = analyse(three, "@a >> @b, @b >> @c, @c >> @a, @d >> @a");
        assertEquals(List.of(new Cycle(List.of("@a", "@b", "@c"))), a.getCycles());
        assertEquals(List.of(), a.getOverlaps());
        assertEquals(List.of(), analyse(three, "@a >> @b, @b >> @c, @a >> @c").getCycles());
    }

    @Test
    void theDepthIsThatOfTheWorldsSolid() {
        SceneCheck a = analyse(solid(null, "Complement { texturedForm = Complement { texturedForm = "
                + leaf(sphere(0, 1), OPAQUE) + " } }", 1), "");
        assertEquals(5, a.getDepth());
        assertEquals(org.raja.form.ShapeDepth.MAX, a.getMaxDepth());
        assertFalse(a.hasMoreOverlaps());
    }
}
