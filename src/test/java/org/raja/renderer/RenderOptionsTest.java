package org.raja.renderer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;

import org.junit.jupiter.api.Test;

class RenderOptionsTest {
    @Test
    void theRecommendedOptionsAreTheOriginalsWithAdaptiveTwoAndDepthEight() {
        RenderOptions o = RenderOptions.recommended();
        RenderOptions d = RenderOptions.defaults();
        assertEquals(8, o.getDepth());
        assertEquals(RenderOptions.RECOMMENDED_DEPTH, o.getDepth());
        assertEquals("adaptive 2 threshold 0.1", o.getSampler().toString());
        assertEquals(d.getWidth(), o.getWidth());
        assertEquals(d.getHeight(), o.getHeight());
        assertEquals(d.getAccuracy(), o.getAccuracy());
        assertEquals(d.getThreads(), o.getThreads());
        assertEquals(5, d.getDepth());
        assertSame(BasicSampler.INSTANCE, d.getSampler());
    }
}
