package org.raja.renderer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.raja.io.SceneReader;
import org.raja.scene.Scene;

/** The cost guard: its ray counts against real renders, its verdicts and its words. */
class CostGuardTest {
    private static final Scene GLASS = SceneReader.standard().read(Path.of("scenes", "nested-glass.raj"));

    @Test
    void aFinishedProbeCountsTheRaysOfTheRenderClosely() {
        RenderOptions o = RenderOptions.builder().size(48, 36).depth(6).threads(1).build();
        CostGuard.Estimate e = CostGuard.estimate(GLASS, o, 600);
        RenderStatistics st = new RenderStatistics();
        new Renderer(o).renderRaster(GLASS, st, RenderListener.NONE);
        double ratio = e.getRays() / st.getTotal();
        assertTrue(ratio > 0.5 && ratio < 2, "estimated " + e.getRays() + " rays, traced " + st.getTotal());
        assertFalse(e.isExtrapolated());
        assertTrue(e.fits());
    }

    @Test
    void theSamplerIsProbedForItsSamplesPerPixel() {
        RenderOptions basic = RenderOptions.builder().size(40, 30).depth(3).build();
        RenderOptions grid = basic.toBuilder().sampler(new GridSampler(3)).build();
        RenderOptions adaptive = basic.toBuilder().sampler(new AdaptiveSampler(4, 0.1)).build();
        CostGuard.Estimate b = CostGuard.estimate(GLASS, basic, 600);
        CostGuard.Estimate g = CostGuard.estimate(GLASS, grid, 600);
        CostGuard.Estimate a = CostGuard.estimate(GLASS, adaptive, 600);
        assertEquals(1, b.getSamplesPerPixel());
        assertEquals(9, g.getSamplesPerPixel());
        assertTrue(a.getSamplesPerPixel() > 1, "adaptive " + a.getSamplesPerPixel());
        double ratio = g.getRays() / b.getRays();
        assertTrue(ratio > 6 && ratio < 12, "nine samples a pixel, about nine times the rays: " + ratio);
    }

    @Test
    void anUnboundedAccuracyIsExtrapolatedAndRefusedWithTheSettingsThatFit() {
        RenderOptions o = RenderOptions.builder().size(2, 2).depth(1000).accuracy(Double.MIN_VALUE).build();
        CostGuard.Estimate e = CostGuard.estimate(GLASS, o, 600);
        assertTrue(e.isExtrapolated());
        assertFalse(e.fits());
        assertTrue(e.getSeconds() > 1e9, e.describe());
        int d = e.getFittingDepth();
        assertTrue(d >= 1 && d < 1000, "fitting depth " + d);
        assertEquals(1, e.getFittingAccuracy(), "the default accuracy prunes this scene's rays");
        assertTrue(e.advice().contains("depth " + d + " fits the budget"), e.advice()::toString);
    }

    @Test
    void theBudgetIsOptInAndRefusesBeforeAnyPixel() {
        RenderOptions cheap = RenderOptions.builder().size(4, 3).depth(1000).exact().build();
        RenderOptions guarded = cheap.toBuilder().budget(600).build();
        assertEquals(0, cheap.getBudget());
        assertEquals(600, guarded.getBudget());
        int[] calls = new int[1];
        CostGuard.OverBudgetException x = assertThrows(CostGuard.OverBudgetException.class,
                () -> new Renderer(guarded).renderRaster(GLASS, new RenderStatistics(), p -> calls[0]++));
        assertEquals(0, calls[0], "refused before the first progress report");
        assertTrue(x.getMessage().startsWith("this render would trace about "), x.getMessage());
        assertTrue(x.getMessage().contains("over the budget of 600 s; depth "), x.getMessage());
        assertFalse(x.getEstimate().fits());
        RenderJob<?> job = new Renderer(guarded).start(GLASS);
        Throwable t = assertThrows(java.util.concurrent.CompletionException.class, job::join).getCause();
        assertTrue(t instanceof CostGuard.OverBudgetException, t::toString);
        RenderOptions fine = RenderOptions.builder().size(4, 3).depth(3).budget(600).build();
        assertEquals(12, new Renderer(fine).renderRaster(GLASS).getAlpha().length);
        assertThrows(IllegalArgumentException.class, () -> RenderOptions.builder().budget(-1).build());
        assertThrows(IllegalArgumentException.class, () -> RenderOptions.builder().budget(Double.NaN).build());
    }

    @Test
    void aRenderOfSecondsIsNotTakenForOneOfHours() {
        // the README's render (seconds): the probes of a cold JVM run interpreted, tens of times
        // slower than the render; the timing probes that follow must bring the estimate back
        RenderOptions readme = RenderOptions.builder().size(640, 480).depth(8).sampler(new AdaptiveSampler(3, 0.1))
                .build();
        CostGuard.Estimate e = CostGuard.estimate(GLASS, readme, 600);
        assertTrue(e.fits(), e::describe);
    }

    @Test
    void theProbesRaysAreDeterministic() {
        RenderOptions o = RenderOptions.builder().size(64, 48).depth(12).exact().build();
        assertEquals(CostGuard.estimate(GLASS, o, 1e-9).getRays(), CostGuard.estimate(GLASS, o, 1e-9).getRays());
    }

    @Test
    void durationsAndCountsReadWell() {
        assertEquals("0.50 s", CostGuard.duration(0.5));
        assertEquals("41 s", CostGuard.duration(41));
        assertEquals("7 min", CostGuard.duration(420));
        assertEquals("3.2 h", CostGuard.duration(3.2 * 3600));
        assertEquals("3.0", CostGuard.count(3));
        assertEquals("51", CostGuard.count(51.2));
        assertEquals("1.3e3", CostGuard.count(1318.7));
        assertEquals("1.0e4", CostGuard.count(9999));
        assertEquals("12 days", CostGuard.duration(12 * 86400));
        assertEquals("3.1e8 years", CostGuard.duration(3.1e8 * 365.25 * 86400));
        assertEquals("1e300 or more", CostGuard.count(Double.POSITIVE_INFINITY));
        assertEquals("1e300 or more years", CostGuard.duration(1e308));
    }
}
