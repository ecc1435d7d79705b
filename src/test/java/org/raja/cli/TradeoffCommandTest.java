package org.raja.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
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
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code raja tradeoff} on a tiny image with the quick sweep. */
class TradeoffCommandTest {
    @TempDir
    Path dir;

    @Test
    void quickSweepWritesCsvMarkdownAndChart() throws Exception {
        Path out = dir.resolve("study");
        MainTest.Run r = run("tradeoff", original("csg.raj").toString(), original("nested.raj").toString(),
                "-r", "32x24", "--out", out.toString(), "--repeats", "1", "--sweep", "quick", "--reference-level", "4",
                "--reference-depth", "8", "--threads", "2");
        assertEquals(0, r.code(), r::toString);
        List<String> csv = Files.readAllLines(out.resolve("tradeoff.csv"), StandardCharsets.UTF_8);
        assertEquals(TradeoffStudy.CSV_HEADER, csv.get(0));
        int n = TradeoffStudy.quickSweep().size();
        assertEquals(1 + 2 * n, csv.size());
        int columns = TradeoffStudy.CSV_HEADER.split(",").length;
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

    @Test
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
}
