package org.raja.renderer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.raja.LightRay;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.geometry.LocalGeometry;
import org.raja.io.SceneReader;
import org.raja.light.DirectionalLightSource;
import org.raja.light.LightSource;
import org.raja.light.PointLightSource;
import org.raja.scene.Scene;
import org.raja.scene.World;

/**
 * The tracer computes a built-in light's direction itself and makes its shadow ray only when
 * it is cast: the same scene lit by lights of the user's that make the same rays (the general
 * path) traces the same colours, to the last bit.
 */
class BuiltInLightRaysTest {
    /** A light of the user's that makes the rays of a built-in one. */
    private record Delegate(LightSource light) implements LightSource {
        @Override
        public LightRay getLightRay(Point3D p) {
            return light.getLightRay(p);
        }

        @Override
        public LightRay lightRayFrom(LocalGeometry from) {
            return light.lightRayFrom(from);
        }

        @Override
        public RGB getMax() {
            return light.getMax();
        }
    }

    static Stream<Path> shippedScenes() throws IOException {
        try (Stream<Path> s = Files.list(Path.of("scenes"))) {
            return s.filter(p -> p.toString().endsWith(".raj")).sorted().toList().stream();
        }
    }

    @ParameterizedTest
    @MethodSource("shippedScenes")
    void aShippedSceneRendersAsWithTheGeneralPath(Path file) {
        Scene scene = SceneReader.standard().read(file);
        assertSameAsDelegated(scene, 48, 36);
    }

    /** A point light at the scene limit's distance, a near one, and a directional one. */
    @Test
    void extremeAndDirectionalLightsRenderAsWithTheGeneralPath() throws IOException {
        Scene scene = SceneReader.standard().read(Path.of("scenes", "nested-glass.raj"));
        World w = scene.getWorld();
        List<LightSource> lights = List.of(new PointLightSource(new Point3D(1e99, -2e99, 3e99), RGB.grey(0.4)),
                new PointLightSource(new Point3D(-4, 3, 8), RGB.grey(0.3)),
                new DirectionalLightSource(new Vector3D(0.3, -1, -2), RGB.grey(0.5)));
        Scene lit = new Scene(w.toBuilder().lights(lights).build(), scene.getCamera());
        assertSameAsDelegated(lit, 48, 36);
    }

    /** Traces a grid of the camera's rays exactly (accuracy 0, depth 8) with both: the same doubles. */
    private static void assertSameAsDelegated(Scene scene, int w, int h) {
        List<LightSource> delegated = new ArrayList<>();
        for (LightSource l : scene.getWorld().getLights()) {
            delegated.add(new Delegate(l));
        }
        World general = scene.getWorld().toBuilder().lights(delegated).build();
        AdvancedRayTracer fast = new AdvancedRayTracer(scene.getWorld(), 8, 0);
        AdvancedRayTracer slow = new AdvancedRayTracer(general, 8, 0);
        TraceContext cf = new TraceContext();
        TraceContext cs = new TraceContext();
        int lit = 0;
        for (int j = 0; j < h; j++) {
            for (int i = 0; i < w; i++) {
                Ray r = scene.getCamera().ray((i + 0.5) / w, (j + 0.5) / h);
                double[] a = new double[3];
                double[] b = new double[3];
                fast.trace(r, cf, a);
                slow.trace(r, cs, b);
                for (int c = 0; c < 3; c++) {
                    assertEquals(Double.doubleToLongBits(b[c]), Double.doubleToLongBits(a[c]),
                            () -> "pixel " + r + ": " + java.util.Arrays.toString(a) + " against " + java.util.Arrays.toString(b));
                }
                lit += a[0] + a[1] + a[2] > 0 ? 1 : 0;
            }
        }
        assertTrue(lit > 0, "some pixel is lit");
        assertEquals(cs.getStatistics().getShadow(), cf.getStatistics().getShadow(), "shadow rays counted alike");
    }
}
