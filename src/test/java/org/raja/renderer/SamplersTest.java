package org.raja.renderer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

class SamplersTest {
    @Test
    void namesLevelsAndDefaults() {
        assertSame(BasicSampler.INSTANCE, Samplers.parse("basic", 0, 0.1));
        assertSame(BasicSampler.INSTANCE, Samplers.parse(" Basic ", 1, 0.1));
        assertSame(BasicSampler.INSTANCE, Samplers.parse("grid", 1, 0.1));
        assertEquals("grid 3x3", Samplers.parse("GRID", 3, 0.1).toString());
        assertSame(DiadicSampler.INSTANCE, Samplers.parse("diadic", 7, 0.1));
        assertEquals("adaptive 2 threshold 0.1", Samplers.parse("adaptive", 0, 0.1).toString());
        assertEquals("adaptive 4 threshold 0.1", Samplers.parse("adaptive", 4, 0.1).toString());
        assertEquals("adaptive 2 threshold 0.3", Samplers.parse("adaptive", 2, 0.3).toString());
        assertEquals(new SobolSampler(Samplers.DEFAULT_SOBOL_LEVEL).toString(), Samplers.parse("sobol", 0, 0.1).toString());
        assertEquals(Samplers.recommended().toString(), Samplers.parse("adaptive", 0, AdaptiveSampler.DEFAULT_THRESHOLD)
                .toString());
    }

    private static void rejects(SamplerSettingException.Setting setting, String message, String name, int level,
            double threshold) {
        SamplerSettingException e = assertThrows(SamplerSettingException.class,
                () -> Samplers.parse(name, level, threshold));
        assertEquals(setting, e.getSetting());
        assertEquals(message, e.getMessage());
    }

    @Test
    void invalidSettingsSayWhichAndWhy() {
        rejects(SamplerSettingException.Setting.NAME, "expected basic, grid, diadic, adaptive or sobol, found 'Nope'",
                "Nope", 2, 0.1);
        rejects(SamplerSettingException.Setting.LEVEL, "the supersampling level must be 0 or more, was -1", "grid", -1,
                0.1);
        rejects(SamplerSettingException.Setting.LEVEL, "the supersampling level must be at most 64, was 65", "grid", 65,
                0.1);
        rejects(SamplerSettingException.Setting.LEVEL, "basic traces one ray per pixel: the level must be 0 or 1, was 2",
                "basic", 2, 0.1);
        rejects(SamplerSettingException.Setting.THRESHOLD, "must lie in 0..1, was 1.5", "adaptive", 4, 1.5);
        rejects(SamplerSettingException.Setting.THRESHOLD, "must lie in 0..1, was NaN", "adaptive", 4, Double.NaN);
    }
}
