package org.raja.tradeoff;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

/** The words of the cost guard's log lines; its decisions are tested through {@code raja tradeoff}. */
class ReferenceGuardTest {
    @Test
    void durationsAndCountsReadWell() {
        assertEquals("0.50 s", ReferenceGuard.duration(0.5));
        assertEquals("41 s", ReferenceGuard.duration(41));
        assertEquals("7 min", ReferenceGuard.duration(420));
        assertEquals("3.2 h", ReferenceGuard.duration(3.2 * 3600));
        assertEquals("3.0", ReferenceGuard.count(3));
        assertEquals("51", ReferenceGuard.count(51.2));
        assertEquals("1.3e3", ReferenceGuard.count(1318.7));
        assertEquals("1.0e4", ReferenceGuard.count(9999));
        // the estimates of an exact render that would never end (ExactModeGuard)
        assertEquals("12 days", ReferenceGuard.duration(12 * 86400));
        assertEquals("3.1e8 years", ReferenceGuard.duration(3.1e8 * 365.25 * 86400));
        assertEquals("1e300 or more", ReferenceGuard.count(Double.POSITIVE_INFINITY));
        assertEquals("1e300 or more years", ReferenceGuard.duration(1e308));
    }
}
