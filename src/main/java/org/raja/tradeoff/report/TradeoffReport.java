package org.raja.tradeoff.report;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.raja.Numbers;
import org.raja.file.FileErrors;
import org.raja.file.TargetFile;
import org.raja.image.ImageComparison;
import org.raja.image.ImageEncoder;
import org.raja.renderer.RenderStatistics;
import org.raja.tradeoff.Result;
import org.raja.tradeoff.Setting;

/**
 * The reports of a trade-off study: {@code tradeoff.csv} (written and read back), the markdown
 * tables and the charts ({@link TradeoffChart}), each written by the rules of {@link TargetFile}.
 */
public final class TradeoffReport {
    private TradeoffReport() {
    }

    /** The first line of {@code tradeoff.csv}: the names of its columns. */
    public static final String CSV_HEADER = "scene,setting,family,sampler,level,threshold,depth,accuracy,median_s,min_s,"
            + "filtered_psnr_db,max_error,share_off_2,rays_total,rays_primary,rays_per_pixel,pareto";

    /**
     * Writes the results as CSV, with {@link #CSV_HEADER} first.
     *
     * @param file the target
     * @param results the results
     * @throws UncheckedIOException when the file cannot be written
     */
    public static void writeCsv(Path file, List<Result> results) {
        StringBuilder b = new StringBuilder(CSV_HEADER).append('\n');
        for (Result r : results) {
            Setting s = r.setting();
            b.append(String.join(",", r.scene(), s.label(), s.family(), s.sampler(), Integer.toString(s.level()),
                    s.sampler().equals("adaptive") ? Numbers.brief(s.threshold()) : "", Integer.toString(s.depth()), Numbers.brief(s.accuracy()),
                    String.format(Locale.ROOT, "%.4f", r.medianSeconds()), String.format(Locale.ROOT, "%.4f", r.minSeconds()),
                    psnr(r.comparison().getFilteredPsnr()), Integer.toString(r.comparison().getMaxDifference()),
                    String.format(Locale.ROOT, "%.5f", r.comparison().getShareOff()),
                    Long.toString(r.rays().getTotal()), Long.toString(r.rays().getPrimary()),
                    String.format(Locale.ROOT, "%.2f", (double) r.rays().getTotal() / r.pixels()),
                    Boolean.toString(r.pareto()))).append('\n');
        }
        write(file, b.toString());
    }

    /**
     * Reads back the results of {@link #writeCsv} (for redrawing the charts).
     *
     * @param file the CSV
     * @return the results, without ray counts
     * @throws IllegalArgumentException when the file is not a CSV of this version, or a row is
     *     malformed: {@code FILE:LINE: what is wrong}
     * @throws UncheckedIOException {@code cannot read FILE: REASON} when the file cannot be read
     */
    public static List<Result> readCsv(Path file) {
        List<String> lines;
        try {
            lines = Files.readAllLines(file, StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + file + ": " + FileErrors.reason(e), e);
        }
        if (lines.isEmpty() || !lines.get(0).equals(CSV_HEADER)) {
            throw new IllegalArgumentException(file + " is not a tradeoff.csv of this version");
        }
        String[] columns = CSV_HEADER.split(",");
        List<Result> out = new ArrayList<>();
        for (int n = 1; n < lines.size(); n++) {
            String where = file + ":" + (n + 1) + ": ";
            String[] f = lines.get(n).split(",", -1);
            if (f.length != columns.length) {
                throw new IllegalArgumentException(where + "expected " + columns.length + " comma-separated fields ("
                        + CSV_HEADER + "), found " + f.length);
            }
            try {
                Setting s = new Setting(f[2], f[3], (int) field(f, 4, where, true),
                        f[5].isEmpty() ? 0 : field(f, 5, where, false), (int) field(f, 6, where, true),
                        field(f, 7, where, false));
                RenderStatistics rays = new RenderStatistics();
                out.add(new Result(f[0], s, field(f, 8, where, false), field(f, 9, where, false),
                        ImageComparison.of(f[10].equals("inf") ? Double.POSITIVE_INFINITY : field(f, 10, where, false),
                                (int) field(f, 11, where, true), field(f, 12, where, false)), rays, 1,
                        Boolean.parseBoolean(f[16])));
            } catch (IllegalArgumentException e) {
                throw e.getMessage() != null && e.getMessage().startsWith(where) ? e
                        : new IllegalArgumentException(where + e.getMessage());
            }
        }
        return out;
    }

    /** Field k of a CSV row as a number, or an error naming its line and column. */
    private static double field(String[] f, int k, String where, boolean integer) {
        try {
            return integer ? Integer.parseInt(f[k]) : Double.parseDouble(f[k]);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(where + "bad " + (integer ? "integer" : "number") + " in column " + (k + 1)
                    + " (" + CSV_HEADER.split(",")[k] + "): '" + f[k] + "'");
        }
    }

    /**
     * Writes the results as markdown tables, one per scene.
     *
     * @param file the target
     * @param results the results
     * @param header the text before the tables
     * @throws UncheckedIOException when the file cannot be written
     */
    public static void writeMarkdown(Path file, List<Result> results, String header) {
        StringBuilder b = new StringBuilder(header);
        String scene = null;
        for (Result r : results) {
            if (!r.scene().equals(scene)) {
                scene = r.scene();
                b.append("\n## ").append(scene).append("\n\n")
                        .append("| setting | median time (s) | filtered PSNR (dB) | max error | pixels off > 2/255 "
                                + "| rays per pixel | Pareto |\n")
                        .append("|---|---:|---:|---:|---:|---:|:---:|\n");
            }
            b.append(String.format(Locale.ROOT, "| %s | %.3f | %s | %d | %.2f%% | %.1f | %s |%n", r.setting().label(),
                    r.medianSeconds(), psnr(r.comparison().getFilteredPsnr()), r.comparison().getMaxDifference(),
                    100 * r.comparison().getShareOff(), (double) r.rays().getTotal() / r.pixels(), r.pareto() ? "**yes**" : ""));
        }
        write(file, b.toString());
    }

    /**
     * Draws filtered PSNR against time (logarithmic, ticks at 1-2-5) for one scene, the Pareto
     * front as a line with its settings labelled, as a PNG ({@link TradeoffChart}).
     *
     * @param file the target
     * @param results the results of the scene
     * @param title the chart's title
     * @throws UncheckedIOException when the file cannot be written
     */
    public static void writeChart(Path file, List<Result> results, String title) {
        BufferedImage image = TradeoffChart.draw(results, title).image();
        // by the rules of every output of Raja (TargetFile), not BitmapEncoder.saveBitmap's own write
        TargetFile.writeStream(file, out -> out.write(ImageEncoder.encodePng(image, Map.of())));
    }

    private static void write(Path file, String text) {
        TargetFile.writeStream(file, out -> out.write(text.getBytes(StandardCharsets.UTF_8)));
    }

    private static String psnr(double v) {
        return Double.isInfinite(v) ? "inf" : String.format(Locale.ROOT, "%.2f", v);
    }
}
