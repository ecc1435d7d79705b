package org.raja.solid;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.form.Sphere;
import org.raja.io.SceneException;
import org.raja.io.SceneReader;
import org.raja.scene.World;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.texturedform.Complement;
import org.raja.texturedform.TexturedForm;
import org.raja.texturedform.Union;
import org.raja.volume.IsotropicVolume;
import org.raja.volume.Volume;

/**
 * The rules on refractive indices, as the Java API applies them (the scene reader builds through
 * the same constructors): the world's ambient volume carries light, and so does the volume of a
 * solid that may let light through; the original's opaque solids keep their index 0.
 */
class VolumeRulesTest {
    private static final PlainTexture OPAQUE = new PlainTexture(LocalTexture.diffuse(RGB.grey(0.5)));
    private static final PlainTexture GLASS = new PlainTexture(new LocalTexture(RGB.grey(0.1), RGB.BLACK,
            RGB.grey(0.1), RGB.BLACK, RGB.grey(0.8), 10, 0));

    private static BasicTexturedForm ball(PlainTexture t) {
        return new BasicTexturedForm(new Sphere(Point3D.ORIGIN, 1), t);
    }

    @Test
    void anAmbientVolumeOfIndexZeroOrLessIsRefused() {
        Solid s = new BasicSolid(ball(OPAQUE));
        for (double n : new double[] {0, -0.0, -1}) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                    () -> new World(s, List.of(), RGB.BLACK, RGB.BLACK, new IsotropicVolume(n)));
            assertEquals("ambiantVolume must have a positive refractive index, was " + n, e.getMessage());
        }
        assertEquals(1.33, new World(s, List.of(), RGB.BLACK, RGB.BLACK, new IsotropicVolume(1.33))
                .getAmbiantRefractiveIndex(Point3D.ORIGIN));
    }

    @Test
    void aSolidThatMayTransmitLightNeedsAPositiveIndexAnOpaqueOneMayKeepZero() {
        for (double n : new double[] {0, -1}) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                    () -> new BasicSolid(ball(GLASS), new IsotropicVolume(n)));
            assertTrue(e.getMessage().startsWith("volume IsotropicVolume[" + n + "]: the refractive index must be"
                    + " positive for a solid that transmits light"), e.getMessage());
            // Transmission anywhere in the shape counts, under complements and in composites.
            assertThrows(IllegalArgumentException.class, () -> new BasicSolid(new Union(List.of(ball(OPAQUE),
                    new Complement(ball(GLASS)))), new IsotropicVolume(n)));
            assertEquals(n, new BasicSolid(new Union(List.of(ball(OPAQUE), new Complement(ball(OPAQUE)))),
                    new IsotropicVolume(n)).refractiveIndex(Point3D.ORIGIN));
        }
        assertTrue(Volume.mayCarryLight(p -> 0), "a volume of another kind is not judged by its values");
    }

    @Test
    void anOpaqueSharedGraphIsWalkedOncePerObject() {
        // 2^40 uses of one leaf: the transparency check visits each object once.
        TexturedForm f = ball(OPAQUE);
        for (int i = 0; i < 40; i++) {
            f = new Union(List.of(f, f));
        }
        assertEquals(0.0, new BasicSolid(f, new IsotropicVolume(0)).refractiveIndex(Point3D.ORIGIN));
    }

    @Test
    void theReaderGivesTheConstructorsMessagesAtTheField() {
        String glass = "raja.shape.BasicSolid { texturedForm = raja.shape.BasicTexturedForm { form = raja.shape.Sphere"
                + " { center = raja.Point3D { 0 ; 0 ; 0 } radius = 1 } texture = raja.shape.PlainTexture { localTexture"
                + " = raja.shape.LocalTexture { ktg = 0.8 } } }\n  volume = raja.shape.IsotropicVolume { -1 } }";
        SceneException e = assertThrows(SceneException.class,
                () -> SceneReader.standard().read(glass, "v.raj", Solid.class));
        assertEquals("v.raj:2:12: invalid raja.shape.BasicSolid: volume IsotropicVolume[-1.0]: the refractive index"
                + " must be positive for a solid that transmits light (the original's opaque solids may keep 0)",
                e.getMessage());
        String world = "raja.renderer.World { solid = " + glass.replace("-1", "1.5")
                + "\n  ambiantVolume = raja.shape.IsotropicVolume { 0 } }";
        e = assertThrows(SceneException.class, () -> SceneReader.standard().read(world, "w.raj", World.class));
        assertEquals("w.raj:3:19: invalid raja.renderer.World: ambiantVolume must have a positive refractive index,"
                + " was 0.0", e.getMessage());
    }
}
