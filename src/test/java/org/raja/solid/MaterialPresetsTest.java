package org.raja.solid;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashMap;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.form.Sphere;
import org.raja.golden.Shared;
import org.raja.io.SceneReader;
import org.raja.scene.Scene;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.volume.IsotropicVolume;

/**
 * The material presets: what each is made of, and that {@code scenes/materials.raj}, the
 * gallery's picture of them, holds exactly the presets.
 */
class MaterialPresetsTest {
    private static final RGB GOLD = new RGB(1, 0.78, 0.34);

    @Test
    void matteIsDiffuseAlone() {
        RGB c = new RGB(0.8, 0.25, 0.15);
        LocalTexture t = LocalTexture.matte(c);
        assertEquals(LocalTexture.diffuse(c), t);
        assertEquals(c, t.getKd());
        assertTrue(t.getKrl().isBlack() && t.getKrg().isBlack() && t.getKtl().isBlack() && t.getKtg().isBlack());
    }

    @Test
    void mirrorAndGlassHaveNoDiffuseColour() {
        LocalTexture mirror = LocalTexture.mirror();
        assertTrue(mirror.getKd().isBlack() && mirror.getKtg().isBlack());
        assertTrue(mirror.getKrg().getRed() > 0.5, "a mirror reflects most of the light: " + mirror);
        LocalTexture glass = LocalTexture.glass();
        assertTrue(glass.getKd().isBlack() && glass.getKrg().isBlack(), "Fresnel alone reflects: " + glass);
        assertEquals(RGB.WHITE, glass.getKtg());
    }

    @Test
    void metalIsTintedByItsColour() {
        LocalTexture m = LocalTexture.metal(GOLD);
        assertEquals(GOLD, m.getKrl());
        // the mirror and diffuse parts are the colour scaled: same hue
        assertEquals(GOLD.getGreen() / GOLD.getRed(), m.getKrg().getGreen() / m.getKrg().getRed(), 1e-15);
        assertEquals(GOLD.getBlue() / GOLD.getRed(), m.getKd().getBlue() / m.getKd().getRed(), 1e-15);
        assertTrue(m.getKtg().isBlack());
        assertThrows(NullPointerException.class, () -> LocalTexture.metal(null));
    }

    @Test
    void glassCarriesItsIndexInItsVolume() {
        Material water = Material.glass(1.33);
        assertEquals(1.33, ((IsotropicVolume) water.getVolume()).getIndex());
        assertEquals(new PlainTexture(LocalTexture.glass()), water.getTexture());
        BasicSolid ball = water.solid(new Sphere(new Point3D(0, 0, 0), 1), "water");
        assertEquals("water", ball.getLabel());
        assertSame(water.getVolume(), ball.getVolume());
        assertSame(water.getTexture(), ((BasicTexturedForm) ball.getTexturedForm()).getTextureOut());
        assertSame(water.getTexture(), ((BasicTexturedForm) ball.getTexturedForm()).getTextureIn());
        for (double bad : new double[] {0, -1.5, Double.NaN, Double.POSITIVE_INFINITY}) {
            assertThrows(IllegalArgumentException.class, () -> Material.glass(bad), "index " + bad);
        }
        assertSame(IsotropicVolume.VACUUM, Material.mirror().getVolume());
        assertSame(IsotropicVolume.VACUUM, Material.metal(GOLD).getVolume());
        assertSame(IsotropicVolume.VACUUM, Material.matte(GOLD).getVolume());
    }

    @Test
    void theGallerySceneHoldsThePresets() {
        Scene scene = SceneReader.standard().read(Shared.projectDir().resolve("scenes/materials.raj"));
        Map<String, BasicSolid> byLabel = new HashMap<>();
        for (Solid s : ((Aggregate) scene.getWorld().getSolid()).getSolids()) {
            BasicSolid b = (BasicSolid) s;
            if (b.getLabel() != null) {
                byLabel.put(b.getLabel(), b);
            }
        }
        Map<String, Material> presets = Map.of("matte", Material.matte(new RGB(0.8, 0.25, 0.15)),
                "mirror", Material.mirror(), "glass", Material.glass(1.5), "metal", Material.metal(GOLD));
        assertEquals(presets.keySet(), byLabel.keySet());
        presets.forEach((label, preset) -> {
            BasicSolid s = byLabel.get(label);
            BasicTexturedForm f = (BasicTexturedForm) s.getTexturedForm();
            assertEquals(preset.getTexture(), f.getTextureOut(), label);
            assertEquals(preset.getVolume(), s.getVolume(), label);
        });
    }
}
