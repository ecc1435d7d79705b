package org.raja.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import org.junit.jupiter.api.Test;

/**
 * The line of the progress bar (issue 30): rates with an SI prefix, not {@code 138240.0 px/s};
 * the ETA unknown ({@code --}) until a pixel is done. The bar itself appears only on a
 * terminal after a second, which a test cannot have: its line is tested as a function.
 */
class ConsoleProgressTest {

    @Test
    void ratesHaveThreeSignificantFiguresAndAnSiPrefix() {
        assertEquals("138 k ", ConsoleProgress.rate(138240.0));
        assertEquals("1.38 M ", ConsoleProgress.rate(1382400));
        assertEquals("13.8 k ", ConsoleProgress.rate(13824));
        assertEquals("100 k ", ConsoleProgress.rate(100000));
        assertEquals("1.00 k ", ConsoleProgress.rate(999.7), "rounded up into the next prefix");
        assertEquals("999 ", ConsoleProgress.rate(999.4));
        assertEquals("45.2 ", ConsoleProgress.rate(45.23));
        assertEquals("0.5 ", ConsoleProgress.rate(0.5));
        assertEquals("2.50 G ", ConsoleProgress.rate(2.5e9));
        assertEquals("0 ", ConsoleProgress.rate(0));
        assertEquals("-- ", ConsoleProgress.rate(Double.NaN));
    }

    @Test
    void theLineShowsTheRateThePixelsAndTheEta() {
        // 62208 of 138240 pixels in 0.45 s: 138 k px/s, 0.55 s to go
        String l = ConsoleProgress.line("rendering torus.raj", 62208, 138240, Duration.ofMillis(450), 100);
        assertTrue(l.startsWith("rendering torus.raj  45% ["), l);
        assertTrue(l.endsWith("] 62208/138240 px (0:00:00, ETA 0:00:00) 138 k px/s"), l);
        assertFalse(l.contains("138240.0"), l);
        assertEquals(100, l.length(), l);
        String later = ConsoleProgress.line("rendering s.raj", 1000, 4000, Duration.ofSeconds(30), 100);
        assertTrue(later.endsWith(" 1000/4000 px (0:00:30, ETA 0:01:30) 33.3 px/s"), later);
        int bar = later.indexOf(']') - later.indexOf('[') - 1;
        String inside = later.substring(later.indexOf('[') + 1, later.indexOf(']'));
        assertEquals(bar / 4, inside.indexOf('>'), "a quarter done: " + later);
    }

    @Test
    void theEtaIsUnknownUntilAPixelIsDone() {
        String start = ConsoleProgress.line("rendering s.raj", 0, 4000, Duration.ofSeconds(1), 100);
        assertTrue(start.endsWith(" 0/4000 px (0:00:01, ETA --) 0 px/s"), start);
        String none = ConsoleProgress.line("rendering s.raj", 0, 4000, Duration.ZERO, 100);
        assertTrue(none.endsWith("(0:00:00, ETA --) -- px/s"), none);
        String done = ConsoleProgress.line("rendering s.raj", 4000, 4000, Duration.ofSeconds(2), 100);
        assertTrue(done.contains(" 100% [" + "=".repeat(10)), done);
        assertTrue(done.endsWith("(0:00:02, ETA 0:00:00) 2.00 k px/s"), done);
    }

    @Test
    void aNarrowTerminalDropsThePixelCountsThenTheBar() {
        String l80 = ConsoleProgress.line("rendering torus.raj", 62208, 138240, Duration.ofMillis(450), 80);
        assertEquals(80, l80.length(), l80);
        assertTrue(l80.startsWith("rendering torus.raj  45% [========>          ]"), l80);
        assertTrue(l80.endsWith("] (0:00:00, ETA 0:00:00) 138 k px/s"), l80);
        String l40 = ConsoleProgress.line("rendering torus.raj", 62208, 138240, Duration.ofMillis(450), 40);
        assertEquals("rendering torus.raj  45% 62208/138240 px (0:00:00, ETA 0:00:00) 138 k px/s", l40);
        assertEquals(80, ConsoleProgress.line("t", 1, 2, Duration.ofSeconds(1), 0).length(), "80 columns when unknown");
    }
}
