package org.raja.solid;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.form.Sphere;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.texturedform.Complement;
import org.raja.texturedform.Union;

/** The one walk of a scene's graph: each object once, with the solid each leaf is in. */
class SceneGraphTest {
    private static BasicTexturedForm leaf(double r) {
        return new BasicTexturedForm(new Sphere(Point3D.ORIGIN, r), new PlainTexture(LocalTexture.diffuse(RGB.WHITE)));
    }

    @Test
    void eachSharedPartIsVisitedOnceWithTheSolidItWasFirstMetIn() {
        BasicTexturedForm shared = leaf(1);
        BasicSolid a = new BasicSolid(new Union(List.of(shared, new Complement(leaf(2)))));
        BasicSolid b = new BasicSolid(shared);
        Aggregate inner = new Aggregate(List.of(b), DirectedGraph.empty());
        Aggregate top = new Aggregate(List.of(a, inner), DirectedGraph.empty());
        List<String> seen = new ArrayList<>();
        assertTrue(SceneGraph.walk(top, new SceneGraph.Visitor() {
            @Override
            public boolean aggregate(Aggregate g) {
                seen.add(g == top ? "top" : "inner");
                return true;
            }

            @Override
            public boolean basicSolid(BasicSolid s) {
                seen.add(s == a ? "a" : "b");
                return true;
            }

            @Override
            public boolean leaf(BasicTexturedForm f, BasicSolid in) {
                seen.add((f == shared ? "shared" : "r2") + " in " + (in == a ? "a" : "b"));
                return true;
            }
        }));
        // a stack: the last member first
        assertEquals(List.of("top", "inner", "b", "shared in b", "a", "r2 in a"), seen);
    }

    @Test
    void aVisitorEndsTheWalk() {
        List<BasicTexturedForm> met = new ArrayList<>();
        assertFalse(SceneGraph.walk(new Union(List.of(leaf(1), leaf(2), leaf(3))), new SceneGraph.Visitor() {
            @Override
            public boolean leaf(BasicTexturedForm f, BasicSolid in) {
                met.add(f);
                return false;
            }
        }));
        assertEquals(1, met.size());
    }
}
