package org.raja.tradeoff;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.raja.image.ImageComparison;
import org.raja.renderer.RenderStatistics;

/** The study's settings and files; its runs are tested through {@code raja tradeoff}. */
class TradeoffStudyTest {
    @TempDir
    Path dir;

    @Test
    void settingsParseWithTheRecommendedDefaults() {
        assertEquals("adaptive 2 t0.1 d5 acc 1", TradeoffStudy.Setting.parse("adaptive").label());
        assertEquals("grid 2 d5 acc 1", TradeoffStudy.Setting.parse("grid").label());
        assertEquals("basic d3 acc 0", TradeoffStudy.Setting.parse("basic:d3:a0").label());
        assertEquals("adaptive 8 t0.05 d8 acc 4", TradeoffStudy.Setting.parse("adaptive:8:t0.05:d8:a4").label());
        assertEquals("grid 4x4", TradeoffStudy.Setting.parse("grid:4").toSampler().toString());
    }

    @Test
    void invalidSettingsAreIllegalArgumentsThatSayWhatIsExpected() {
        for (String bad : new String[] {"nope:2", "grid:x", "adaptive:t2", "grid:-1"}) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                    () -> TradeoffStudy.Setting.parse(bad));
            assertTrue(e.getMessage().startsWith("invalid setting '" + bad + "': "), e.getMessage());
            assertTrue(e.getMessage().endsWith("(expected SAMPLER[:LEVEL][:tTHRESHOLD][:dDEPTH][:aACCURACY])"),
                    e.getMessage());
        }
    }

    @Test
    void theCsvReadsBack() throws Exception {
        TradeoffStudy.Result r = new TradeoffStudy.Result("csg", TradeoffStudy.Setting.parse("sobol:2"), 0.5, 0.4,
                ImageComparison.of(31.25, 7, 0.125), new RenderStatistics(), 100);
        r.pareto = true;
        Path csv = dir.resolve("tradeoff.csv");
        TradeoffStudy.writeCsv(csv, List.of(r));
        List<TradeoffStudy.Result> back = TradeoffStudy.readCsv(csv);
        assertEquals(1, back.size());
        TradeoffStudy.Result b = back.get(0);
        assertEquals("csg", b.getScene());
        assertEquals(r.setting.label(), b.setting.label());
        assertEquals(0.5, b.medianSeconds);
        assertEquals(31.25, b.comparison.getFilteredPsnr());
        assertTrue(b.pareto);
        Files.writeString(csv, "not,a,study\n");
        assertThrows(IllegalArgumentException.class, () -> TradeoffStudy.readCsv(csv));
    }
}
