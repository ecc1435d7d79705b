package org.raja.renderer;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.ArrayList;
import java.util.List;
import java.util.function.UnaryOperator;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Vector3D;
import org.raja.form.ShapeDepth;
import org.raja.form.Sphere;
import org.raja.image.FloatRaster;
import org.raja.light.PointLightSource;
import org.raja.scene.HorizontalCamera;
import org.raja.scene.Scene;
import org.raja.scene.World;
import org.raja.solid.Aggregate;
import org.raja.solid.BasicSolid;
import org.raja.solid.DirectedGraph;
import org.raja.solid.Solid;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.texturedform.TexturedForm;
import org.raja.texturedform.Union;

/**
 * Scenes as deep as {@link ShapeDepth#MAX}, of the constructs that take the most stack per level
 * (measured in docs/reliability.md: aggregates with a priority at every level, unions of eight
 * members), render on the render threads: the camera sits inside a mirror ball at the bottom of
 * the chain, so that every ray and every shadow ray goes through all the levels.
 */
@Tag("slow")
class DeepSceneRenderTest {
    private static final PlainTexture MIRROR = new PlainTexture(new LocalTexture(RGB.grey(0.1), RGB.grey(0.5),
            RGB.grey(0.9), RGB.BLACK, RGB.BLACK, 10, 0));

    private static BasicTexturedForm ball(double x, double r) {
        return new BasicTexturedForm(new Sphere(new Point3D(x, 0, 0), r), MIRROR);
    }

    private static <T> T chain(T start, int n, UnaryOperator<T> level) {
        T t = start;
        for (int i = 0; i < n; i++) {
            t = level.apply(t);
        }
        return t;
    }

    private static void rendersAtTheLimit(Solid solid) {
        assertEquals(ShapeDepth.MAX, solid.depth());
        Scene scene = new Scene(new World(solid, List.of(new PointLightSource(new Point3D(0.1, 0.2, 0.3), RGB.WHITE))),
                new HorizontalCamera(new Point3D(-0.5, 0.01, 0.02), new Vector3D(1, 0.1, 0.05), 0.2, 0.2, 0.2));
        FloatRaster r = new Renderer(RenderOptions.builder().size(2, 2).depth(4).threads(2).build()).renderRaster(scene);
        for (float v : r.getRgb()) {
            assertEquals(true, v > 0 && v < 10, "value " + v);
        }
    }

    @Test
    void nestedAggregatesWithAPriorityAtEveryLevel() {
        int[] k = {0};
        Solid s = chain((Solid) new BasicSolid(ball(0, 1)), ShapeDepth.MAX - 2, inner -> {
            Solid big = new BasicSolid(ball(0, 2 + 1e-7 * k[0]++));
            return new Aggregate(List.of(inner, big), DirectedGraph.<Solid>builder().addEdge(inner, big).build());
        });
        rendersAtTheLimit(s);
    }

    @Test
    void unionsOfEightMembers() {
        int[] k = {0};
        TexturedForm u = chain((TexturedForm) ball(0, 1), ShapeDepth.MAX - 2, inner -> {
            List<TexturedForm> members = new ArrayList<>(List.of(inner));
            for (int i = 0; i < 7; i++) {
                members.add(ball(100 + 2 * (k[0]++ % 1000), 0.5));
            }
            return new Union(members);
        });
        rendersAtTheLimit(new BasicSolid(u));
    }
}
