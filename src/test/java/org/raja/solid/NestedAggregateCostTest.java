package org.raja.solid;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.form.FormSet;
import org.raja.form.Sphere;
import org.raja.intersection.Hit;
import org.raja.intersection.IntersectionState;
import org.raja.shape.Bounds;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.volume.IsotropicVolume;
import org.junit.jupiter.api.Test;

/**
 * Nested aggregates cost what a ray meets, not 2^depth: each level
 * {@code [inner aggregate, ball in front]} with {@code inner >> ball} asks its inner
 * aggregate once per ray (step 1), and the priority walk reuses that answer.
 */
class NestedAggregateCostTest {

    /** A solid that counts the rays asked of it, and otherwise is the one it wraps. */
    private static final class Counting implements Solid {
        private final Solid inner;
        int asked;

        Counting(Solid inner) {
            this.inner = inner;
        }

        @Override
        public boolean nearestHit(Ray ray, double tMax, IntersectionState state, Hit out) {
            asked++;
            return inner.nearestHit(ray, tMax, state, out);
        }

        @Override
        public Bounds bounds() {
            return inner.bounds();
        }

        @Override
        public String getLabel() {
            return inner.getLabel();
        }

        @Override
        public boolean contains(double x, double y, double z, FormSet on) {
            return inner.contains(x, y, z, on);
        }

        @Override
        public boolean strictlyContains(double x, double y, double z, FormSet on) {
            return inner.strictlyContains(x, y, z, on);
        }

        @Override
        public double refractiveIndex(Point3D p) {
            return inner.refractiveIndex(p);
        }
    }

    private static BasicSolid ball(Point3D c, double r, String label) {
        return new BasicSolid(new BasicTexturedForm(new Sphere(c, r),
                new PlainTexture(LocalTexture.diffuse(RGB.grey(0.5)))), new IsotropicVolume(1.0), label);
    }

    @Test
    void eachLevelAsksItsInnerAggregateOncePerRay() {
        int levels = 30;
        Counting core = new Counting(ball(new Point3D(0, 0, 0), 100, "a0"));
        Solid s = core;
        for (int k = 1; k <= levels; k++) {
            BasicSolid b = ball(new Point3D(5, 0, 0), 1, "b" + k);
            s = new Aggregate(List.of(s, b), DirectedGraph.<Solid>builder().addEdge(s, b).build(), "a" + k);
        }
        Ray ray = new Ray(new Point3D(-1, 0, 0), new Vector3D(1, 0, 0));
        Hit hit = new Hit();
        IntersectionState state = new IntersectionState();
        assertTrue(s.nearestHit(ray, Double.POSITIVE_INFINITY, state, hit));
        assertEquals(101.0, hit.getT(), 1e-9, "the big ball, which has priority over every small one");
        assertTrue(core.asked <= 2, "the core was asked " + core.asked + " times for one ray (2^30 before)");
        core.asked = 0;
        assertTrue(s.anyHit(ray, Double.POSITIVE_INFINITY, state, hit));
        assertTrue(core.asked <= 2, "shadow ray: the core was asked " + core.asked + " times");
        assertEquals(0, state.memoMark(), "the memo is empty between rays");
        assertEquals(0, state.hitTop(), "the hit stack is empty between rays");
    }
}
