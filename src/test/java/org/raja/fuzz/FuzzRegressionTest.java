package org.raja.fuzz;

import static org.junit.jupiter.api.Assertions.assertFalse;

import java.util.List;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/**
 * Pinned regressions: one plain test per distinct failure found by the fuzz test or the hostile
 * inputs, with its minimal input, asserting the documented behaviour (the {@link Oracle}: read or
 * a positioned SceneException; render or a documented refusal; within 10 s). A test that fails
 * today is {@code} until the fix; see docs/reliability.md.
 *
 * <p>The failures below come from sub-forms shared through labels (a DAG read as a tree), found
 * by the targeted inputs and then by the fuzz test with its {@link Mutation.Share} operator, and
 * from the quadratic sort of intersection candidates, which sharing exposed and which needs no
 * labels.
 */
@Tag("slow")
class FuzzRegressionTest {

    static void assertDocumentedBehaviour(String text) {
        Oracle.Result r = Oracle.check(text, true, 10_000, 0);
        assertFalse(r.failed(), () -> r.describe() + "\ninput: " + SceneText.literal(text, 2000));
    }

    /**
     * {@code Union (@uN) { texturedForms = [ Union (@uN-1) { ... }, @uN-1 ] }}: each level defines the
     * one below and refers to it again, so N levels nest N deep (far below the limit of 4096) but
     * stand for a tree of 2^N spheres.
     */
    static String sharedDag(String composite, int n) {
        String form = HostileInputTest.sphere("u0");
        for (int i = 1; i <= n; i++) {
            form = composite + " (@u" + i + ") { texturedForms = [ " + form + ", @u" + (i - 1) + " ] }";
        }
        return "raja.renderer.Scene { world = raja.renderer.World { solid = raja.shape.Aggregate { solids = [ "
                + "raja.shape.BasicSolid { texturedForm = " + form + " } ] } } camera = raja.renderer.HorizontalCamera { "
                + "origin = raja.Point3D { -5 ; 0 ; 0 } direction = raja.Vector3D { 1 ; 0 ; 0 } focal = 1 "
                + "screenWidth = 1 screenHeight = 1 } }";
    }

    /** The case of the fuzz test (seed 4004, with Share levels up to 12): csg-showcase.raj, mutated. */
    static String showcaseDieShared(int levels) {
        // texturedForm #1 of csg-showcase.raj is the die (a sphere, six planes and 21 Complement pips);
        // style 1: Intersections.
        return new FuzzCase(seedIndex("scenes/csg-showcase.raj"), List.of(new Mutation.Share(1, levels, 1))).text();
    }

    @Test
    void theDieOfCsgShowcaseSharedOverSixLevelsRenders() {
        assertDocumentedBehaviour(showcaseDieShared(6));
    }

    @Test
    void theDieOfCsgShowcaseSharedOverTwelveLevelsRendersWithinTenSeconds() {
        assertDocumentedBehaviour(showcaseDieShared(12));
    }

    /** The case of the fuzz test (seed 3 of the 100,000-case run): telescope-k12.raj with three nested Shares. */
    static String telescopeShared() {
        return new FuzzCase(seedIndex("scenes/numerics/telescope-k12.raj"), List.of(new Mutation.Share(138, 5, 2200),
                new Mutation.Share(136, 5, 296), new Mutation.Share(1, 6, 1), new Mutation.Graft(65535, 2, 0))).text();
    }

    @Test
    void theTelescopeWithNestedSharesRendersWithinTenSeconds() {
        assertDocumentedBehaviour(telescopeShared());
    }

    /**
     * An Intersection of n planes x = 5 - i/10000 (normal +x) listed far to near: the candidates of a
     * ray come in decreasing distance, the worst case of an insertion sort. No labels.
     */
    static String planesFarToNear(int n) {
        StringBuilder b = new StringBuilder("raja.shape.Intersection { texturedForms = [ ");
        for (int i = 0; i < n; i++) {
            b.append(i == 0 ? "" : ", ").append("raja.shape.BasicTexturedForm { form = raja.shape.Plane { origin = "
                    + "raja.Point3D { ").append(5 - i * 1e-4).append(" ; 0 ; 0 } normal = raja.Vector3D { 1 ; 0 ; 0 } }"
                    + " texture = @t }");
        }
        return HostileInputTest.scene(b.append(" ] }").toString(), null);
    }

    @Test
    void anIntersectionOfAThousandPlanesFarToNearRenders() {
        assertDocumentedBehaviour(planesFarToNear(1000));
    }

    @Test
    void anIntersectionOfSixteenThousandPlanesFarToNearRendersWithinTenSeconds() {
        assertDocumentedBehaviour(planesFarToNear(16_000));
    }

    static int seedIndex(String name) {
        List<FuzzSeeds.Seed> seeds = FuzzSeeds.all();
        for (int i = 0; i < seeds.size(); i++) {
            if (seeds.get(i).name().equals(name)) {
                return i;
            }
        }
        throw new IllegalStateException(name + " not found among the seeds");
    }

    @Test
    void aSharedDagOfTenUnionsIsFine() {
        // The same construction, small: 1,024 spheres as a tree, read and rendered at once.
        assertDocumentedBehaviour(sharedDag("raja.shape.Union", 10).replace("texture = @t",
                "texture = " + HostileInputTest.TEXTURE));
    }

    @Test
    void aSharedDagOfFortyUnionsIsReadOrRefusedWithinTenSeconds() {
        assertDocumentedBehaviour(sharedDag("raja.shape.Union", 40).replace("texture = @t",
                "texture = " + HostileInputTest.TEXTURE));
    }

    @Test
    void aSharedDagOfFortyIntersectionsIsReadOrRefusedWithinTenSeconds() {
        assertDocumentedBehaviour(sharedDag("raja.shape.Intersection", 40).replace("texture = @t",
                "texture = " + HostileInputTest.TEXTURE));
    }
}
