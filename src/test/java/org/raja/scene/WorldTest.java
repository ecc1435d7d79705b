package org.raja.scene;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.form.Sphere;
import org.raja.light.LightSource;
import org.raja.light.PointLightSource;
import org.raja.solid.BasicSolid;
import org.raja.solid.Solid;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;
import org.raja.texturedform.BasicTexturedForm;

/** The checks of {@link World}'s constructor. */
class WorldTest {
    private static final Solid BALL = new BasicSolid(new BasicTexturedForm(new Sphere(Point3D.ORIGIN, 1),
            new PlainTexture(new LocalTexture(RGB.WHITE, RGB.BLACK, RGB.BLACK, 0, 0))));
    private static final LightSource LIGHT = new PointLightSource(new Point3D(0, 0, 5), RGB.WHITE);

    /** Before: a NullPointerException without a message, from List.copyOf. */
    @Test
    void aNullLightIsAnIllegalArgumentNamingItsIndex() {
        for (List<LightSource> lights : List.<List<LightSource>>of(new ArrayList<>(Arrays.asList(LIGHT, null, LIGHT)),
                new LinkedList<>(Arrays.asList(LIGHT, null, LIGHT)))) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> new World(BALL, lights));
            assertEquals("lights[1] is null (of 3 lights): a world's lights must all be light sources", e.getMessage());
        }
        List<LightSource> first = Arrays.asList(null, LIGHT);
        assertEquals("lights[0] is null (of 2 lights): a world's lights must all be light sources",
                assertThrows(IllegalArgumentException.class, () -> new World(BALL, first)).getMessage());
    }

    @Test
    void nullArgumentsAreNamed() {
        assertEquals("lights", assertThrows(NullPointerException.class, () -> new World(BALL, null)).getMessage());
        assertEquals("solid", assertThrows(NullPointerException.class, () -> new World(null, List.of())).getMessage());
    }

    @Test
    void theLightsAreKeptInTheirOrder() {
        LightSource other = new PointLightSource(new Point3D(1, 0, 5), RGB.grey(0.5));
        assertEquals(List.of(LIGHT, other), new World(BALL, new LinkedList<>(List.of(LIGHT, other))).getLights());
    }
}
