package org.raja.tradeoff;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.raja.tradeoff.report.TradeoffReport;
import org.junit.jupiter.api.io.TempDir;
import org.raja.image.ImageComparison;
import org.raja.renderer.RenderStatistics;

/** The study's settings and files; its runs are tested through {@code raja tradeoff}. */
class TradeoffStudyTest {
    @TempDir
    Path dir;

    @Test
    void settingsParseWithTheRecommendedDefaults() {
        assertEquals("adaptive 2 t0.1 d5 acc 1", Setting.parse("adaptive").label());
        assertEquals("grid 2 d5 acc 1", Setting.parse("grid").label());
        assertEquals("basic d3 acc 0", Setting.parse("basic:d3:a0").label());
        assertEquals("adaptive 8 t0.05 d8 acc 4", Setting.parse("adaptive:8:t0.05:d8:a4").label());
        assertEquals("grid 4x4", Setting.parse("grid:4").toSampler().toString());
    }

    @Test
    void invalidSettingsAreIllegalArgumentsThatSayWhatIsExpected() {
        for (String bad : new String[] {"nope:2", "grid:x", "adaptive:t2", "grid:-1", ":::", "", "basic:", "basic::d3",
            "basic:d0", "basic:d1001", "basic:dx", "basic:a-1", "basic:aNaN", "adaptive:tx"}) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                    () -> Setting.parse(bad));
            assertTrue(e.getMessage().startsWith("invalid setting '" + bad + "': "), e.getMessage());
            assertTrue(e.getMessage().endsWith("(expected SAMPLER[:LEVEL][:tTHRESHOLD][:dDEPTH][:aACCURACY])"),
                    e.getMessage());
        }
    }

    /** Every part of a setting is checked when it is parsed, with the message a render would give. */
    @Test
    void aSettingSaysWhichPartIsWrong() {
        String[][] cases = {
            {":::", "no sampler name"},
            {"basic:", "field 2 is empty"},
            {"grid:4::d3", "field 3 is empty"},
            {"basic:d0", "depth must lie in 1..1000, was 0"},
            {"basic:d1001", "depth must lie in 1..1000, was 1001"},
            {"basic:dx", "bad depth 'dx' (an integer)"},
            {"grid:x", "bad level 'x' (an integer)"},
            {"basic:a-1", "accuracy must be finite and non-negative, was -1.0"},
            {"adaptive:t", "bad threshold 't' (a number after 't')"},
        };
        for (String[] c : cases) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                    () -> Setting.parse(c[0]));
            assertEquals("invalid setting '" + c[0] + "': " + c[1]
                    + " (expected SAMPLER[:LEVEL][:tTHRESHOLD][:dDEPTH][:aACCURACY])", e.getMessage());
        }
        assertThrows(IllegalArgumentException.class, () -> new Setting("x", "basic", 1, 0, 0, 1),
                "the constructor checks the depth too");
        assertEquals("basic d1000 acc 0", Setting.parse(" basic : d1000 : a0 ").label(), "the bounds pass");
    }

    @Test
    void theCsvReadsBack() throws Exception {
        Result r = new Result("csg", Setting.parse("sobol:2"), 0.5, 0.4, ImageComparison.of(31.25, 7, 0.125),
                new RenderStatistics(), 100, true);
        Path csv = dir.resolve("tradeoff.csv");
        TradeoffReport.writeCsv(csv, List.of(r));
        List<Result> back = TradeoffReport.readCsv(csv);
        assertEquals(1, back.size());
        Result b = back.get(0);
        assertEquals("csg", b.scene());
        assertEquals(r.setting().label(), b.setting().label());
        assertEquals(0.5, b.medianSeconds());
        assertEquals(31.25, b.comparison().getFilteredPsnr());
        assertTrue(b.pareto());
        Files.writeString(csv, "not,a,study\n");
        assertThrows(IllegalArgumentException.class, () -> TradeoffReport.readCsv(csv));
    }
}
