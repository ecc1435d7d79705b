package org.raja.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.raja.cli.MainTest.original;
import static org.raja.cli.MainTest.run;

import java.awt.image.BufferedImage;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.raja.golden.Conformance;
import org.raja.tradeoff.Sweeps;
import org.raja.tradeoff.report.TradeoffReport;

/** {@code raja tradeoff} on a tiny image with the quick sweep. */
@Tag("slow")
class TradeoffCommandTest {
    @TempDir
    Path dir;

    @Test
    @Conformance
    void quickSweepWritesCsvMarkdownAndChart() throws Exception {
        Path out = dir.resolve("study");
        MainTest.Run r = run("tradeoff", original("csg.raj").toString(), original("nested.raj").toString(),
                "-r", "32x24", "--out", out.toString(), "--repeats", "1", "--sweep", "quick", "--reference-level", "4",
                "--reference-depth", "8", "--threads", "2");
        assertEquals(0, r.code(), r::toString);
        List<String> csv = Files.readAllLines(out.resolve("tradeoff.csv"), StandardCharsets.UTF_8);
        assertEquals(TradeoffReport.CSV_HEADER, csv.get(0));
        int n = Sweeps.quickSweep().size();
        assertEquals(1 + 2 * n, csv.size());
        int columns = TradeoffReport.CSV_HEADER.split(",").length;
        List<String> scenes = new ArrayList<>();
        boolean anyPareto = false;
        for (String line : csv.subList(1, csv.size())) {
            String[] f = line.split(",", -1);
            assertEquals(columns, f.length, line);
            scenes.add(f[0]);
            assertTrue(Double.parseDouble(f[8]) > 0, line); // median time
            String psnr = f[10];
            assertTrue(psnr.equals("inf") || Double.parseDouble(psnr) > 0, line);
            int max = Integer.parseInt(f[11]);
            assertTrue(max >= 0 && max <= 255, line);
            double off = Double.parseDouble(f[12]);
            assertTrue(off >= 0 && off <= 1, line);
            assertTrue(Long.parseLong(f[13]) >= Long.parseLong(f[14]) && Long.parseLong(f[14]) > 0, line);
            anyPareto |= Boolean.parseBoolean(f[16]);
        }
        assertTrue(anyPareto);
        assertTrue(scenes.containsAll(Arrays.asList("csg", "nested")));
        String md = Files.readString(out.resolve("tradeoff.md"));
        assertTrue(md.contains("## csg") && md.contains("## nested"), md);
        assertEquals(2 * n, md.lines().filter(l -> l.startsWith("| ") && !l.startsWith("| setting")).count(), md);
        for (String png : new String[] {"tradeoff.png", "tradeoff-csg.png", "tradeoff-nested.png"}) {
            BufferedImage img = ImageIO.read(out.resolve(png).toFile());
            assertNotNull(img, png);
            assertTrue(img.getWidth() > 100 && img.getHeight() > 100, png);
        }
        // the charts can be redrawn from the CSV alone
        Files.delete(out.resolve("tradeoff-csg.png"));
        MainTest.Run redraw = run("tradeoff", "--redraw", "--out", out.toString());
        assertEquals(0, redraw.code(), redraw::toString);
        assertNotNull(ImageIO.read(out.resolve("tradeoff-csg.png").toFile()));
        // the reference is kept, and read back on request
        assertTrue(Files.isRegularFile(out.resolve("reference-csg-32x24-a4-d8.png")));
        MainTest.Run again = run("tradeoff", original("csg.raj").toString(), "-r", "32x24", "--out", out.toString(),
                "--repeats", "1", "--setting", "adaptive:2:t0.05", "--setting", "grid:2:d3:a0",
                "--reference-level", "4", "--reference-depth", "8", "--reuse-reference");
        assertEquals(0, again.code(), again::toString);
        assertTrue(again.err().contains("reference read from"), again::toString);
        assertEquals(3, Files.readAllLines(out.resolve("tradeoff.csv")).size());
    }

    /** The arguments of a one-setting study of nested.raj at 8x6 against a 2x2, depth-6 reference. */
    private List<String> nested(Path out, String... more) {
        List<String> args = new ArrayList<>(Arrays.asList("tradeoff", original("nested.raj").toString(), "-r", "8x6",
                "--out", out.toString(), "--repeats", "1", "--setting", "basic:d3", "--reference-level", "2",
                "--reference-depth", "6", "--threads", "1"));
        args.addAll(Arrays.asList(more));
        return args;
    }

    private static String header(Path out) throws Exception {
        return Files.readAllLines(out.resolve("tradeoff.md"), StandardCharsets.UTF_8).get(2);
    }

    @Test
    @Conformance
    void absurdBudgetLowersTheDepthAndSaysSo() throws Exception {
        Path out = dir.resolve("tiny");
        MainTest.Run r = run(nested(out, "--reference-budget", "0.000000001").toArray(new String[0]));
        assertEquals(0, r.code(), r::toString);
        // no reference renders in a nanosecond: the guard goes down to depth 1 and says so
        assertTrue(r.err().contains("nested: reference at depth 6, exact would take about"), r::toString);
        assertTrue(r.err().contains("using depth 1 (about"), r::toString);
        assertTrue(r.err().contains("Choose with --reference-depth, --reference-accuracy, --reference-budget."),
                r::toString);
        assertTrue(r.err().contains("nested: reference (grid 2, depth 1, exact) in"), r::toString);
        String header = header(out);
        assertTrue(header.contains("reference: 2x2 grid, depth 1 (lowered from 6 by the cost guard"), header);
        assertTrue(header.contains("--reference-budget 0.000000001 s), exact."), header);
        assertTrue(Files.isRegularFile(out.resolve("reference-nested-8x6-a2-d1.png")));
        assertFalse(Files.exists(out.resolve("reference-nested-8x6-a2-d6.png")));
        // reused: the requested depth has no cache, so the guard runs again and its depth's cache is read
        MainTest.Run again = run(nested(out, "--reference-budget", "0.000000001", "--reuse-reference")
                .toArray(new String[0]));
        assertEquals(0, again.code(), again::toString);
        assertTrue(again.err().contains("using depth 1"), again::toString);
        assertTrue(again.err().contains("reference-nested-8x6-a2-d1.png (grid 2, depth 1, exact)"), again::toString);
        assertFalse(again.err().contains("depth 1, exact) in"), again::toString);
    }

    @Test
    @Conformance
    void aDeeperCachedReferenceIsReadRatherThanRenderedAgain() throws Exception {
        Path out = dir.resolve("deeper");
        List<String> depth3 = nested(out, "--reference-budget", "0");
        depth3.set(depth3.indexOf("--reference-depth") + 1, "3");
        assertEquals(0, run(depth3.toArray(new String[0])).code());
        assertTrue(Files.isRegularFile(out.resolve("reference-nested-8x6-a2-d3.png")));
        // depth 6 asked for, the guard settles on 1: the cache at depth 3 lies between and wins
        MainTest.Run r = run(nested(out, "--reference-budget", "0.000000001", "--reuse-reference")
                .toArray(new String[0]));
        assertEquals(0, r.code(), r::toString);
        assertTrue(r.err().contains("using depth 1"), r::toString);
        assertTrue(r.err().contains("reference-nested-8x6-a2-d3.png (grid 2, depth 3, exact)"), r::toString);
        assertFalse(r.err().contains("exact) in"), "nothing rendered: " + r);
        assertFalse(Files.exists(out.resolve("reference-nested-8x6-a2-d1.png")));
        String header = header(out);
        assertTrue(header.contains("depth 3"), header);
    }

    @Test
    @Conformance
    void withoutTheGuardAShallowerCacheIsNotRead() throws Exception {
        Path out = dir.resolve("shallower");
        List<String> depth5 = nested(out, "--reference-budget", "0");
        depth5.set(depth5.indexOf("--reference-depth") + 1, "5");
        assertEquals(0, run(depth5.toArray(new String[0])).code());
        // depth 6 asked for, guard off: the depth-5 cache is not the reference asked for
        MainTest.Run r = run(nested(out, "--reference-budget", "0", "--reuse-reference").toArray(new String[0]));
        assertEquals(0, r.code(), r::toString);
        assertFalse(r.err().contains("reference read from"), r::toString);
        assertTrue(r.err().contains("nested: reference (grid 2, depth 6, exact) in"), r::toString);
        assertTrue(header(out).contains("reference: 2x2 grid, depth 6, exact."), header(out));
    }

    @Test
    @Conformance
    void depthOneOverBudgetIsSaidToBeOver() throws Exception {
        List<String> args = nested(dir.resolve("over"), "--reference-budget", "0.000000001");
        args.set(args.indexOf("--reference-depth") + 1, "1");
        MainTest.Run r = run(args.toArray(new String[0]));
        assertEquals(0, r.code(), r::toString);
        assertTrue(r.err().contains("over --reference-budget 0.000000001 s, and no lower depth is cheaper"),
                r::toString);
        assertFalse(r.err().contains("within"), r::toString);
    }

    @Test
    @Conformance
    void aSceneWhoseProbesTraceNoRayGetsNoNaN() throws Exception {
        // at this cut level even a primary ray weighs too little to be traced
        MainTest.Run r = run(nested(dir.resolve("none"), "--reference-accuracy", "1e9").toArray(new String[0]));
        assertEquals(0, r.code(), r::toString);
        assertFalse(r.err().contains("NaN"), r::toString);
        assertTrue(r.err().contains("nested: reference at depth 6, accuracy"), r::toString);
        assertTrue(r.err().contains("within --reference-budget 600 s"), r::toString);
    }

    @Test
    @Conformance
    void budgetZeroDisablesTheGuard() throws Exception {
        Path out = dir.resolve("off");
        MainTest.Run r = run(nested(out, "--reference-budget", "0").toArray(new String[0]));
        assertEquals(0, r.code(), r::toString);
        assertFalse(r.err().contains("reference at depth"), r::toString); // no probe, no estimate
        assertTrue(r.err().contains("nested: reference (grid 2, depth 6, exact) in"), r::toString);
        String header = header(out);
        assertTrue(header.contains("reference: 2x2 grid, depth 6, exact."), header);
        assertTrue(Files.isRegularFile(out.resolve("reference-nested-8x6-a2-d6.png")));
        // a cache at the requested depth is read without a probe, whatever the budget
        MainTest.Run again = run(nested(out, "--reference-budget", "0.000000001", "--reuse-reference")
                .toArray(new String[0]));
        assertEquals(0, again.code(), again::toString);
        assertFalse(again.err().contains("reference at depth"), again::toString);
        assertTrue(again.err().contains("reference-nested-8x6-a2-d6.png (grid 2, depth 6, exact)"), again::toString);
        String reused = header(out);
        assertTrue(reused.contains("reference: 2x2 grid, depth 6, exact."), reused);
    }

    @Test
    @Conformance
    void referenceAccuracyIsInTheHeaderAndTheFileName() throws Exception {
        Path out = dir.resolve("acc");
        MainTest.Run r = run(nested(out, "--reference-accuracy", "1").toArray(new String[0]));
        assertEquals(0, r.code(), r::toString);
        // the default budget of 600 s is ample at 8x6: the guard keeps the depth and says so
        assertTrue(r.err().contains("nested: reference at depth 6, accuracy 1: about"), r::toString);
        assertTrue(r.err().contains("within --reference-budget 600 s"), r::toString);
        assertTrue(r.err().contains("nested: reference (grid 2, depth 6, accuracy 1) in"), r::toString);
        String header = header(out);
        assertTrue(header.contains("reference: 2x2 grid, depth 6, accuracy 1."), header);
        assertTrue(Files.isRegularFile(out.resolve("reference-nested-8x6-a2-d6-acc1.png")));
        assertFalse(Files.exists(out.resolve("reference-nested-8x6-a2-d6.png")));
    }

    @Test
    void badReferenceOptionsAreUsageErrors() {
        for (String[] bad : new String[][] {{"--reference-budget", "-1"}, {"--reference-budget", "NaN"},
            {"--reference-budget", "Infinity"}, {"--reference-accuracy", "-0.5"}, {"--reference-accuracy", "NaN"}}) {
            MainTest.Run r = run(nested(dir.resolve("bad"), bad).toArray(new String[0]));
            assertEquals(2, r.code(), r::toString);
            r.assertNoStackTrace();
            assertTrue(r.err().contains("invalid value for " + bad[0]), r::toString);
        }
    }

    @Test
    void helpDescribesTheGuard() {
        MainTest.Run r = run("tradeoff", "--help");
        assertEquals(0, r.code(), r::toString);
        assertTrue(r.out().contains("--reference-accuracy=X"), r::toString);
        assertTrue(r.out().contains("--reference-budget=SECONDS"), r::toString);
        assertTrue(r.out().replaceAll("\\s+", " ").contains("0 disables the guard"), r::toString);
    }

    @Test
    @Conformance
    void badSettingsExitTwo() {
        for (String[] bad : new String[][] {{"--setting", "nope:2"}, {"--setting", "grid:x"}, {"--sweep", "huge"},
            {"--repeats", "0"}}) {
            List<String> args = new ArrayList<>(Arrays.asList("tradeoff", original("csg.raj").toString(), "-r", "8x6",
                    "--out", dir.resolve("bad").toString()));
            args.addAll(Arrays.asList(bad));
            MainTest.Run r = run(args.toArray(new String[0]));
            assertEquals(2, r.code(), r::toString);
            r.assertNoStackTrace();
        }
    }

    @Test
    void redrawOfAMalformedCsvSaysTheLineAndColumn() throws Exception {
        Path out = Files.createDirectories(dir.resolve("study"));
        Path csv = out.resolve("tradeoff.csv");
        String row = "csg,grid 2 d5 acc 1,grid,grid,2,,5,1,0.1000,0.0900,30.00,12,0.01000,100,50,2.00,true";
        Files.writeString(csv, TradeoffReport.CSV_HEADER + "\n" + row + "\ncsg,grid 2,grid\n");
        MainTest.Run r = run("tradeoff", "--redraw", "--out", out.toString());
        assertEquals(2, r.code(), r::toString);
        assertEquals("raja: " + csv + ":3: expected 17 comma-separated fields (" + TradeoffReport.CSV_HEADER
                + "), found 3", r.err().strip(), r::toString);
        r.assertNoStackTrace();
        Files.writeString(csv, TradeoffReport.CSV_HEADER + "\n" + row.replace(",0.1000,", ",fast,") + "\n");
        MainTest.Run n = run("tradeoff", "--redraw", "--out", out.toString());
        assertEquals(2, n.code(), n::toString);
        assertEquals("raja: " + csv + ":2: bad number in column 9 (median_s): 'fast'", n.err().strip(), n::toString);
        Files.delete(csv);
        MainTest.Run none = run("tradeoff", "--redraw", "--out", out.toString());
        assertEquals(2, none.code(), none::toString);
        assertEquals("raja: no " + csv + ": --redraw draws the charts of a study that wrote it", none.err().strip());
    }

    /**
     * Every --setting is checked before the reference is rendered: a bad one is a usage error
     * naming it, at once, and nothing is rendered or written (the --out directory is not even
     * created). Before, ':::' was "render failed: Index 0 out of bounds" (exit 1) and
     * 'basic:d0' failed with exit 1 after the reference render.
     */
    @Test
    void aBadSettingIsAUsageErrorBeforeAnyRender() {
        Path out = dir.resolve("study");
        String[][] cases = {
            {":::", "no sampler name"},
            {"basic:d0", "depth must lie in 1..1000, was 0"},
            {"adaptive:a-2", "accuracy must be finite and non-negative, was -2.0"},
        };
        for (String[] c : cases) {
            MainTest.Run r = run("tradeoff", "scenes/nested-glass.raj", "-r", "16x12", "--setting", "basic",
                    "--setting", c[0], "--out", out.toString());
            assertEquals(Main.USAGE, r.code(), r::toString);
            assertEquals("raja: invalid setting '" + c[0] + "': " + c[1]
                    + " (expected SAMPLER[:LEVEL][:tTHRESHOLD][:dDEPTH][:aACCURACY])", r.err().strip(), r::toString);
            r.assertNoStackTrace();
            assertFalse(Files.exists(out), "nothing rendered, nothing written");
        }
        MainTest.Run t = run("tradeoff", "scenes/nested-glass.raj", "-r", "16x12", "--setting", "basic", "--threads",
                "0", "--out", out.toString());
        assertEquals(Main.USAGE, t.code(), t::toString);
        assertEquals("raja: threads must be at least 1, was 0", t.err().strip(), t::toString);
        assertFalse(Files.exists(out));
    }

    @Test
    void anOutThatIsAFileIsAUsageError() throws Exception {
        Path file = Files.writeString(dir.resolve("afile"), "mine");
        for (List<String> args : List.of(List.of("tradeoff", "--redraw", "--out", file.toString()),
                List.of("tradeoff", "scenes/nested-glass.raj", "--out", file.toString()))) {
            MainTest.Run r = run(args.toArray(new String[0]));
            assertEquals(2, r.code(), r::toString);
            assertEquals("raja: invalid value for --out: " + file + " is not a directory (it holds the study's "
                    + "tradeoff.csv, tradeoff.md and charts)", r.err().strip(), r::toString);
            r.assertNoStackTrace();
        }
        assertEquals("mine", Files.readString(file));
    }

    @Test
    void redrawOfTheGoalCsvDrawsItsChartTitledWithTheSizeOfMinusR() throws Exception {
        // how docs/tradeoff/goal-csg-640x480.png is made again without the study's renders (docs/tradeoff.md)
        Path out = Files.createDirectories(dir.resolve("goal"));
        Files.copy(Path.of("docs", "tradeoff", "goal-csg-640x480.csv"), out.resolve("tradeoff.csv"));
        MainTest.Run r = run("tradeoff", "--redraw", "--out", out.toString(), "-r", "640x480");
        assertEquals(0, r.code(), r::toString);
        assertEquals("", r.err(), r::toString);
        for (String png : new String[] {"tradeoff.png", "tradeoff-csg.png"}) {
            byte[] b = Files.readAllBytes(out.resolve(png));
            assertEquals("89504e47", String.format("%02x%02x%02x%02x", b[0], b[1], b[2], b[3]), png);
            BufferedImage img = ImageIO.read(out.resolve(png).toFile());
            assertEquals(960, img.getWidth(), png);
            assertEquals(640, img.getHeight(), png);
        }
        try (var files = Files.list(out)) {
            assertEquals(2, files.filter(p -> p.toString().endsWith(".png")).count());
        }
        MainTest.Run bad = run("tradeoff", "--redraw", "--out", out.toString(), "-r", "640");
        assertEquals(2, bad.code(), bad::toString);
        assertTrue(bad.err().startsWith("raja: invalid value for -r: expected WxH"), bad::toString);
        bad.assertNoStackTrace();
    }

    @Test
    void aSettingThatWouldNeverEndIsRefusedBeforeTheReference() throws Exception {
        Path out = dir.resolve("never");
        Path scene = Path.of("scenes", "nested-glass.raj").toAbsolutePath();
        MainTest.Run r = run("tradeoff", scene.toString(), "-r", "16x12", "--setting", "basic:d1000:a0", "--repeats",
                "1", "--reference-depth", "2", "--reference-level", "1", "--out", out.toString());
        assertEquals(2, r.code(), r::toString);
        assertTrue(r.err().startsWith("raja: setting basic d1000 acc 0 on nested-glass.raj: this render would trace "
                + "about "), r::toString);
        assertTrue(r.err().matches("(?s).*Ways on: depth d\\d+ fits the budget; accuracy a1 fits the budget; "
                + "--budget 0 renders anyway.*"), r::toString);
        assertFalse(Files.exists(out), "refused before anything is written");
        r.assertNoStackTrace();
        MainTest.Run bad = run("tradeoff", scene.toString(), "--budget", "-1", "--out", out.toString());
        assertEquals(2, bad.code(), bad::toString);
        assertTrue(bad.err().contains("invalid value for --budget"), bad::toString);
    }
}
