package org.raja.solid;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.function.UnaryOperator;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.form.ShapeDepth;
import org.raja.form.Sphere;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.texturedform.Complement;
import org.raja.texturedform.Intersection;
import org.raja.texturedform.TexturedForm;
import org.raja.texturedform.Union;

/**
 * The depth of the scene graph ({@link ShapeDepth}), as the constructors of the library's textured
 * forms and solids measure and limit it: for scenes built in Java, on the caller's own thread.
 */
class ShapeDepthTest {
    private static final PlainTexture GREY = new PlainTexture(LocalTexture.diffuse(RGB.grey(0.5)));

    private static BasicTexturedForm sphere(double x) {
        return new BasicTexturedForm(new Sphere(new Point3D(x, 0, 0), 1), GREY);
    }

    /** Applies {@code level} {@code n} times to {@code start}, on this thread. */
    private static <T> T chain(T start, int n, UnaryOperator<T> level) {
        T t = start;
        for (int i = 0; i < n; i++) {
            t = level.apply(t);
        }
        return t;
    }

    @Test
    void eachKindCountsOneLevelAboveItsDeepestPart() {
        BasicTexturedForm leaf = sphere(0);
        assertEquals(1, leaf.depth());
        assertEquals(2, new Complement(leaf).depth());
        Union u = new Union(List.of(leaf, new Complement(new Complement(sphere(3)))));
        assertEquals(4, u.depth());
        assertEquals(1, new Union(List.of()).depth());
        assertEquals(1, new Intersection(List.of()).depth());
        BasicSolid s = new BasicSolid(u);
        assertEquals(5, s.depth());
        Aggregate a = new Aggregate(List.of(s, new BasicSolid(sphere(9))), DirectedGraph.empty());
        assertEquals(6, a.depth());
        assertEquals(1, new Aggregate(List.of(), DirectedGraph.empty()).depth());
    }

    @Test
    void aSharedPartCountsOncePerPathAndIsMeasuredInOneStepPerObject() {
        // Each level uses the one below twice: 2^n leaves, n + 1 levels. Measuring the depth by
        // walking the uses would take 2^10,000 steps.
        TexturedForm dag = chain((TexturedForm) sphere(0), 10_000, f -> new Union(List.of(f, f)));
        assertEquals(10_001, dag.depth());
        assertEquals(Long.MAX_VALUE, dag.leafCount());
    }

    @Test
    void chainsUpToTheLimitAreBuiltOnASmallStackAndOneMoreLevelIsRefused() throws Throwable {
        // Nothing recurses down a chain while it is built: 256 KB of stack are enough.
        Throwable[] failure = new Throwable[1];
        Thread t = new Thread(null, () -> {
            try {
                buildChainsToTheLimit();
            } catch (Throwable e) {
                failure[0] = e;
            }
        }, "small-stack", 256 << 10);
        t.start();
        t.join();
        if (failure[0] != null) {
            throw failure[0];
        }
    }

    private static void buildChainsToTheLimit() {
        int max = ShapeDepth.MAX;
        // Complements, unions, intersections (their bounds are computed as they are built, so
        // that nothing recurses down the chain when a solid or an aggregate asks for them).
        TexturedForm c = chain((TexturedForm) sphere(0), max - 1, Complement::new);
        assertEquals(max, c.depth());
        assertRefused(() -> new Complement(c), "Complement");
        TexturedForm u = chain((TexturedForm) sphere(0), max - 3, f -> new Union(List.of(f, sphere(5))));
        Solid us = new Aggregate(List.of(new BasicSolid(u)), DirectedGraph.empty());
        assertEquals(max, us.depth());
        assertRefused(() -> new Aggregate(List.of(us), DirectedGraph.empty()), "Aggregate");
        TexturedForm i = chain((TexturedForm) sphere(0), max - 1, f -> new Intersection(List.of(f)));
        assertRefused(() -> new Union(List.of(sphere(4), i)), "Union");
        assertRefused(() -> new BasicSolid(i), "BasicSolid");
        Solid a = chain((Solid) new BasicSolid(sphere(0)), max - 3, s -> new Aggregate(List.of(s),
                DirectedGraph.empty()));
        assertEquals(max - 1, a.depth());
        assertEquals(max, new Aggregate(List.of(a), DirectedGraph.empty()).depth());
    }

    private static void assertRefused(org.junit.jupiter.api.function.Executable build, String kind) {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, build);
        assertTrue(e.getMessage().startsWith(kind + " would nest " + (ShapeDepth.MAX + 1) + " levels"),
                e.getMessage());
        assertTrue(e.getMessage().contains("limit of " + ShapeDepth.MAX), e.getMessage());
    }
}
