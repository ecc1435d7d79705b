package org.raja.tradeoff.report;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Line2D;
import java.awt.geom.Point2D;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import java.math.BigDecimal;
import java.util.ArrayList;
import java.util.List;
import org.knowm.xchart.BitmapEncoder;
import org.knowm.xchart.XYChart;
import org.knowm.xchart.XYChartBuilder;
import org.knowm.xchart.XYSeries;
import org.knowm.xchart.style.Styler;
import org.knowm.xchart.style.markers.SeriesMarkers;
import org.raja.Numbers;
import org.raja.tradeoff.Result;
import org.raja.tradeoff.Setting;

/**
 * The chart of a study: filtered PSNR against median time, one series per family, the Pareto
 * front as a line with its settings labelled. xchart draws the axes, the series and the legend
 * (below the plot); this class draws over them what xchart cannot:
 *
 * <ul>
 *   <li>the tick labels of a logarithmic time axis at 1-2-5 steps ({@link #logTicks}; xchart
 *       labels only the decades, and a study's 0.1 to 2 s showed the single label "1"), and
 *   <li>the labels of the front, each placed where it overlaps no other label, no marker and no
 *       leader line, tried around its point at growing distances, away from the front's line
 *       where it can be, with a leader line when it lies off its point ({@link #placeLabels}).
 * </ul>
 */
final class TradeoffChart {
    /** Width of the chart, pixels. */
    static final int WIDTH = 960;
    /** Height of the chart, pixels. */
    static final int HEIGHT = 640;
    private static final int MARKER = 9;
    private static final double[] STEPS = {1, 2, 5};

    /** A tick label of the time axis: its value, its text, and where its text was drawn. */
    record Tick(double value, String text, Rectangle2D box) {
    }

    /** A label of the front: its text, its point, and where its text was drawn (in pixels). */
    record Label(String text, Point2D point, Rectangle2D box) {
    }

    /** What was drawn: the image, the plot area, the tick labels, the markers and the front's labels. */
    record Drawing(BufferedImage image, Rectangle2D plot, List<Tick> ticks, List<Rectangle2D> markers,
            List<Label> labels) {
    }

    private TradeoffChart() {
    }

    /**
     * @param lo the smallest value, above 0
     * @param hi the largest, at least lo
     * @return the values 1, 2 and 5 times a power of ten in [lo, hi], ascending; with fewer than
     *     three of them, every integer 1 to 9 times a power of ten instead
     */
    static List<Double> logTicks(double lo, double hi) {
        List<Double> ticks = ticks(lo, hi, STEPS);
        return ticks.size() >= 3 ? ticks : ticks(lo, hi, new double[] {1, 2, 3, 4, 5, 6, 7, 8, 9});
    }

    private static List<Double> ticks(double lo, double hi, double[] steps) {
        List<Double> out = new ArrayList<>();
        for (int e = (int) Math.floor(Math.log10(lo)) - 1; e <= (int) Math.ceil(Math.log10(hi)); e++) {
            for (double s : steps) {
                double v = new BigDecimal(s).scaleByPowerOfTen(e).doubleValue(); // 0.2, not 0.20000000000000004
                if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) {
                    out.add(v);
                }
            }
        }
        return out;
    }

    /**
     * @param v a tick value
     * @return it as written: "0.05", "0.2", "1", "20"
     */
    static String tickText(double v) {
        return BigDecimal.valueOf(v).stripTrailingZeros().toPlainString();
    }

    /**
     * Draws the chart of one scene's results.
     *
     * @param results the results
     * @param title the chart's title
     * @return the drawing
     */
    static Drawing draw(List<Result> results, String title) {
        XYChart chart = new XYChartBuilder().width(WIDTH).height(HEIGHT).title(title).xAxisTitle("median render time (s)")
                .yAxisTitle("filtered PSNR against the reference (dB)").build();
        chart.getStyler().setMarkerSize(MARKER);
        chart.getStyler().setLegendPosition(Styler.LegendPosition.OutsideS);
        chart.getStyler().setLegendLayout(Styler.LegendLayout.Horizontal);
        chart.getStyler().setLegendFont(chart.getStyler().getLegendFont().deriveFont(12f));
        double lo = results.stream().mapToDouble(r -> r.medianSeconds()).min().orElse(1);
        double hi = results.stream().mapToDouble(r -> r.medianSeconds()).max().orElse(1);
        double ylo = results.stream().mapToDouble(Result::plottedPsnr).min().orElse(0);
        double yhi = results.stream().mapToDouble(Result::plottedPsnr).max().orElse(1);
        boolean log = lo > 0 && hi / lo >= 3;
        if (log) {
            double pad = Math.pow(hi / lo, 0.04);
            chart.getStyler().setXAxisLogarithmic(true);
            chart.getStyler().setXAxisLogarithmicDecadeOnly(false); // grid lines at 1..9 of each decade
            chart.getStyler().setXAxisMin(lo / pad);
            chart.getStyler().setXAxisMax(hi * pad);
            chart.getStyler().setXAxisTickLabelsColor(new Color(0, 0, 0, 0)); // drawn here, at 1-2-5 only
        } else {
            double xspan = hi > lo ? hi - lo : Math.max(Math.abs(hi), 1e-3);
            chart.getStyler().setXAxisMin(Math.max(0, lo - 0.04 * xspan));
            chart.getStyler().setXAxisMax(hi + 0.04 * xspan);
        }
        double span = Math.max(yhi - ylo, 1);
        chart.getStyler().setYAxisMin(ylo - 0.04 * span);
        chart.getStyler().setYAxisMax(yhi + 0.08 * span); // room for the labels of the top points
        for (String family : new String[] {"basic", "depth", "accuracy", "grid", "adaptive", "sobol", "default"}) {
            List<Double> x = new ArrayList<>();
            List<Double> y = new ArrayList<>();
            for (Result r : results) {
                if (r.setting().family().equals(family)) {
                    x.add(r.medianSeconds());
                    y.add(r.plottedPsnr());
                }
            }
            if (!x.isEmpty()) {
                XYSeries s = chart.addSeries(family.equals("depth") ? "basic by depth"
                        : family.equals("accuracy") ? "basic by accuracy"
                        : family.equals("default") ? "adaptive 4 by depth, accuracy" : family, x, y);
                s.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.Scatter);
            }
        }
        List<Result> front = new ArrayList<>();
        for (Result r : results) {
            if (r.pareto()) {
                front.add(r);
            }
        }
        front.sort((a, b) -> Double.compare(a.medianSeconds(), b.medianSeconds()));
        if (!front.isEmpty()) {
            XYSeries s = chart.addSeries("Pareto front", front.stream().mapToDouble(r -> r.medianSeconds()).toArray(),
                    front.stream().mapToDouble(Result::plottedPsnr).toArray());
            s.setXYSeriesRenderStyle(XYSeries.XYSeriesRenderStyle.Line);
            s.setMarker(SeriesMarkers.NONE);
        }
        BufferedImage image = BitmapEncoder.getBufferedImage(chart); // paints: the mapping to pixels is known after
        Rectangle2D plot = plotArea(chart);
        Graphics2D g = image.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        List<Tick> ticks = new ArrayList<>();
        if (log) {
            g.setFont(chart.getStyler().getAxisTickLabelsFont());
            g.setColor(chart.getStyler().getYAxisTickLabelsColor());
            FontMetrics fm = g.getFontMetrics();
            double top = plot.getMaxY() + chart.getStyler().getAxisTickMarkLength() + chart.getStyler().getAxisTickPadding();
            for (double v : logTicks(lo / Math.pow(hi / lo, 0.04), hi * Math.pow(hi / lo, 0.04))) {
                String text = tickText(v);
                double x = chart.getScreenXFromChart(v) - fm.stringWidth(text) / 2.0;
                g.drawString(text, (float) x, (float) (top + fm.getAscent()));
                ticks.add(new Tick(v, text, new Rectangle2D.Double(x, top, fm.stringWidth(text), fm.getHeight())));
            }
        }
        List<Rectangle2D> markers = new ArrayList<>();
        for (Result r : results) {
            Point2D p = screen(chart, r);
            markers.add(new Rectangle2D.Double(p.getX() - MARKER / 2.0 - 1, p.getY() - MARKER / 2.0 - 1, MARKER + 2,
                    MARKER + 2));
        }
        List<Point2D> line = new ArrayList<>();
        List<String> texts = new ArrayList<>();
        for (Result r : front) {
            line.add(screen(chart, r));
            texts.add(label(r.setting()));
        }
        Font font = chart.getStyler().getAnnotationTextFont();
        g.setFont(font);
        FontMetrics fm = g.getFontMetrics();
        List<Rectangle2D> sizes = new ArrayList<>();
        for (String t : texts) {
            sizes.add(new Rectangle2D.Double(0, 0, fm.stringWidth(t) + 4, fm.getHeight()));
        }
        List<Rectangle2D> boxes = placeLabels(line, sizes, markers, plot);
        List<Label> labels = new ArrayList<>();
        for (int i = 0; i < line.size(); i++) {
            Point2D p = line.get(i);
            Rectangle2D b = boxes.get(i);
            Point2D near = nearest(b, p);
            if (p.distance(near) > MARKER) {
                g.setColor(new Color(120, 120, 120));
                g.setStroke(new BasicStroke(0.8f));
                Point2D from = toward(p, near, MARKER / 2.0 + 1);
                g.draw(new Line2D.Double(from, near));
            }
            g.setColor(new Color(255, 255, 255, 200));
            g.fill(b);
            g.setColor(chart.getStyler().getAnnotationTextFontColor());
            g.drawString(texts.get(i), (float) (b.getX() + 2), (float) (b.getY() + fm.getAscent()));
            labels.add(new Label(texts.get(i), p, b));
        }
        g.dispose();
        return new Drawing(image, plot, ticks, markers, labels);
    }

    /**
     * @param s a setting
     * @return its label on the chart: {@link Setting#label()} without the sweep's
     *     defaults, depth 5 and accuracy 1 ("adaptive 4 t0.1", "basic d8", "basic acc 16")
     */
    static String label(Setting s) {
        StringBuilder b = new StringBuilder(s.sampler());
        if (!s.sampler().equals("basic")) {
            b.append(' ').append(s.level());
        }
        if (s.sampler().equals("adaptive")) {
            b.append(" t").append(Numbers.brief(s.threshold()));
        }
        if (s.depth() != 5) {
            b.append(" d").append(s.depth());
        }
        if (s.accuracy() != 1) {
            b.append(" acc ").append(Numbers.brief(s.accuracy()));
        }
        return b.toString();
    }

    /** The plot area in pixels, from xchart's mapping of the axes' ends and its content margin. */
    private static Rectangle2D plotArea(XYChart chart) {
        double c = chart.getStyler().getPlotContentSize();
        double x0 = chart.getScreenXFromChart(chart.getStyler().getXAxisMin());
        double x1 = chart.getScreenXFromChart(chart.getStyler().getXAxisMax());
        double y0 = chart.getScreenYFromChart(chart.getStyler().getYAxisMin());
        double y1 = chart.getScreenYFromChart(chart.getStyler().getYAxisMax());
        double w = (x1 - x0) / c;
        double h = (y0 - y1) / c;
        return new Rectangle2D.Double(x0 - w * (1 - c) / 2, y1 - h * (1 - c) / 2, w, h);
    }

    private static Point2D screen(XYChart chart, Result r) {
        return new Point2D.Double(chart.getScreenXFromChart(r.medianSeconds()), chart.getScreenYFromChart(r.plottedPsnr()));
    }

    /**
     * Places a label beside each point of a line so that no two labels overlap, and no label
     * covers a marker, crosses another's leader line or leaves the plot. Each point is tried at
     * 24 directions and growing distances (4 to 190 pixels); the nearest free place wins, one
     * off the line first; the points are placed in the line's order and in reverse, and the
     * placing with fewer conflicts wins. A point with no free place within reach gets the least
     * crowded one.
     *
     * @param points the points of the line, in pixels, in order
     * @param sizes the size of each label (only its width and height count)
     * @param markers the boxes of every marker of the chart, which labels must leave visible
     * @param plot the plot area, which the labels must stay in
     * @return the box of each label
     */
    static List<Rectangle2D> placeLabels(List<Point2D> points, List<Rectangle2D> sizes, List<Rectangle2D> markers,
            Rectangle2D plot) {
        // greedy in the order of the line, then in reverse (the last points of a front are often
        // the crowded ones): the placing that costs less wins
        List<Integer> forward = new ArrayList<>();
        for (int i = 0; i < points.size(); i++) {
            forward.add(i);
        }
        List<Integer> backward = new ArrayList<>(forward);
        java.util.Collections.reverse(backward);
        Rectangle2D[] a = new Rectangle2D[points.size()];
        Rectangle2D[] b = new Rectangle2D[points.size()];
        double ca = place(points, sizes, markers, plot, forward, a);
        double cb = place(points, sizes, markers, plot, backward, b);
        return List.of(cb < ca ? b : a);
    }

    /**
     * Places the labels greedily in an order, into boxes, then moves each label that a better
     * place awaits, knowing all the others, for a few rounds.
     *
     * @return the total cost
     */
    private static double place(List<Point2D> points, List<Rectangle2D> sizes, List<Rectangle2D> markers,
            Rectangle2D plot, List<Integer> order, Rectangle2D[] boxes) {
        int n = points.size();
        List<Line2D> line = new ArrayList<>();
        for (int i = 1; i < n; i++) {
            line.add(new Line2D.Double(points.get(i - 1), points.get(i)));
        }
        Line2D[] leaders = new Line2D[n];
        double[] costs = new double[n];
        for (int i : order) {
            costs[i] = best(i, points, sizes, markers, plot, line, boxes, leaders);
        }
        for (int round = 0; round < 5; round++) {
            boolean moved = false;
            for (int i : order) {
                Rectangle2D box = boxes[i];
                Line2D leader = leaders[i];
                double base = costs[i] - conflicts(i, box, leader, points, markers, plot, line, boxes, leaders);
                double now = base + conflicts(i, box, leader, points, markers, plot, line, boxes, leaders);
                boxes[i] = null;
                leaders[i] = null;
                double c = best(i, points, sizes, markers, plot, line, boxes, leaders);
                if (c < now - 1e-9) {
                    costs[i] = c;
                    moved = true;
                } else {
                    boxes[i] = box;
                    leaders[i] = leader;
                }
            }
            if (!moved) {
                break;
            }
        }
        double total = 0;
        for (int i = 0; i < n; i++) {
            total += conflicts(i, boxes[i], leaders[i], points, markers, plot, line, boxes, leaders);
        }
        return total;
    }

    /**
     * Puts label i at its cheapest place among 24 directions and 11 distances, given the labels
     * placed so far (non-null boxes), into boxes and leaders.
     *
     * @return its cost: its distance r, plus r²/200 (a far label is hard to read back to its
     *     point), plus its conflicts
     */
    private static double best(int i, List<Point2D> points, List<Rectangle2D> sizes, List<Rectangle2D> markers,
            Rectangle2D plot, List<Line2D> line, Rectangle2D[] boxes, Line2D[] leaders) {
        Point2D p = points.get(i);
        double w = sizes.get(i).getWidth();
        double h = sizes.get(i).getHeight();
        double bestCost = Double.POSITIVE_INFINITY;
        for (double r : new double[] {4, 10, 18, 28, 40, 55, 75, 95, 120, 150, 190}) {
            for (int k = 0; k < 24; k++) {
                double a = -Math.PI / 2 + k * Math.PI / 12; // from straight up, clockwise
                Rectangle2D box = boxAt(p, r, Math.cos(a), Math.sin(a), w, h);
                Point2D near = nearest(box, p);
                Line2D leader = p.distance(near) > MARKER ? new Line2D.Double(p, near) : null;
                double cost = r + r * r / 200 + k * 0.01
                        + conflicts(i, box, leader, points, markers, plot, line, boxes, leaders);
                if (cost < bestCost) {
                    bestCost = cost;
                    boxes[i] = box;
                    leaders[i] = leader;
                }
            }
        }
        return bestCost;
    }

    /**
     * The conflicts of label i at a box with a leader (or none), against the other labels
     * placed: outside the plot 10^6, over another label 10^5, over a marker 10^4; its leader
     * over another label 400, over a marker or another leader 200; the label or its leader over
     * a segment of the front's line 60.
     */
    private static double conflicts(int i, Rectangle2D box, Line2D leader, List<Point2D> points,
            List<Rectangle2D> markers, Rectangle2D plot, List<Line2D> line, Rectangle2D[] boxes, Line2D[] leaders) {
        double cost = 0;
        if (!plot.contains(box)) {
            cost += 1e6;
        }
        Point2D p = points.get(i);
        for (int j = 0; j < boxes.length; j++) {
            if (j == i || boxes[j] == null) {
                continue;
            }
            if (boxes[j].intersects(grow(box, 2))) {
                cost += 1e5;
            }
            if (leader != null && leader.intersects(boxes[j])) {
                cost += 400;
            }
            if (leaders[j] != null && leaders[j].intersects(box)) {
                cost += 400;
            }
            if (leaders[j] != null && leader != null && leaders[j].intersectsLine(leader)) {
                cost += 200;
            }
        }
        for (Rectangle2D m : markers) {
            if (m.intersects(box)) {
                cost += 1e4;
            }
            if (leader != null && !m.contains(p) && leader.intersects(m)) {
                cost += 200;
            }
        }
        for (Line2D l : line) {
            if (l.intersects(box)) {
                cost += 60;
            }
            if (leader != null && !l.getP1().equals(p) && !l.getP2().equals(p) && l.intersectsLine(leader)) {
                cost += 60;
            }
        }
        return cost;
    }

    /** A w×h box whose side or corner facing a point lies r pixels from it along (dx, dy). */
    private static Rectangle2D boxAt(Point2D p, double r, double dx, double dy, double w, double h) {
        double ax = p.getX() + r * dx + (MARKER / 2.0) * Math.signum(Math.round(dx * 3));
        double ay = p.getY() + r * dy + (MARKER / 2.0) * Math.signum(Math.round(dy * 3));
        double x = dx > 0.3 ? ax : dx < -0.3 ? ax - w : ax - w / 2;
        double y = dy > 0.3 ? ay : dy < -0.3 ? ay - h : ay - h / 2;
        return new Rectangle2D.Double(x, y, w, h);
    }

    private static Rectangle2D grow(Rectangle2D r, double by) {
        return new Rectangle2D.Double(r.getX() - by, r.getY() - by, r.getWidth() + 2 * by, r.getHeight() + 2 * by);
    }

    /** The point of a box nearest to p. */
    private static Point2D nearest(Rectangle2D b, Point2D p) {
        return new Point2D.Double(Math.max(b.getMinX(), Math.min(p.getX(), b.getMaxX())),
                Math.max(b.getMinY(), Math.min(p.getY(), b.getMaxY())));
    }

    /** The point d pixels from a toward b. */
    private static Point2D toward(Point2D a, Point2D b, double d) {
        double len = a.distance(b);
        return len == 0 ? a : new Point2D.Double(a.getX() + (b.getX() - a.getX()) * d / len,
                a.getY() + (b.getY() - a.getY()) * d / len);
    }
}
