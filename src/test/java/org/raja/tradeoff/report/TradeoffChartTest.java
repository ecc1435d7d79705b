package org.raja.tradeoff.report;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.geom.Line2D;
import java.awt.geom.Point2D;
import java.awt.geom.Rectangle2D;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.raja.tradeoff.Result;
import org.raja.tradeoff.Setting;

/**
 * The study's chart (issue 30): the time axis had the single tick label "1" and the labels of
 * the front were printed over each other. Checked on the CSVs of docs/tradeoff/, which the
 * charts there are drawn from.
 */
class TradeoffChartTest {
    private static final Path DOCS = Path.of("docs", "tradeoff");

    @Test
    void logTicksAreAtOneTwoFive() {
        assertEquals(List.of(0.2, 0.5, 1.0, 2.0), TradeoffChart.logTicks(0.105, 2.1));
        assertEquals(List.of(0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0), TradeoffChart.logTicks(0.0055, 1.05));
        assertEquals(List.of(1.0, 2.0, 5.0, 10.0), TradeoffChart.logTicks(1, 10), "the ends count");
        // a range with fewer than three of them gets every integer step
        assertEquals(List.of(0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9), TradeoffChart.logTicks(0.3, 0.9));
        assertEquals("0.2", TradeoffChart.tickText(0.2));
        assertEquals("0.05", TradeoffChart.tickText(0.05));
        assertEquals("1", TradeoffChart.tickText(1.0));
        assertEquals("20", TradeoffChart.tickText(20.0));
    }

    @Test
    void labelsDropTheSweepsDefaultsOnly() {
        assertEquals("adaptive 4 t0.1", TradeoffChart.label(Setting.parse("adaptive:4:t0.1")));
        assertEquals("basic d8", TradeoffChart.label(Setting.parse("basic:d8")));
        // "basic d5 acc 16" became "basic6" when " d5 acc 1" was cut out of it
        assertEquals("basic acc 16", TradeoffChart.label(Setting.parse("basic:a16")));
        assertEquals("sobol 4 d3 acc 0", TradeoffChart.label(Setting.parse("sobol:4:d3:a0")));
    }

    @Test
    void theGoalChartHasReadableTicksAndLabelsApart() {
        TradeoffChart.Drawing d = draw("goal-csg-640x480.csv", "csg");
        List<Double> values = d.ticks().stream().map(TradeoffChart.Tick::value).toList();
        assertEquals(List.of(0.2, 0.5, 1.0, 2.0), values, "0.113 to 2.02 s");
        assertEquals(List.of("0.2", "0.5", "1", "2"), d.ticks().stream().map(TradeoffChart.Tick::text).toList());
        assertEquals(List.of("basic", "adaptive 3 t0.1", "adaptive 4 t0.2", "adaptive 4 t0.1", "adaptive 4 t0.05",
                "adaptive 8 t0.1"), d.labels().stream().map(TradeoffChart.Label::text).toList());
        assertApart(d, true);
    }

    @Test
    void theCrowdedChartsOfTheStudyToo() {
        for (String[] c : new String[][] {{"study/tradeoff.csv", "csg"}, {"study/tradeoff.csv", "transparency"},
            {"nested/tradeoff.csv", "nested"}, {"depth/nested.csv", "nested"}, {"depth/transparency.csv", "transparency"}}) {
            TradeoffChart.Drawing d = draw(c[0], c[1]);
            assertTrue(d.ticks().size() >= 3, c[0] + ": " + d.ticks());
            for (TradeoffChart.Tick t : d.ticks()) {
                double m = t.value() / Math.pow(10, Math.floor(Math.log10(t.value()) + 1e-9));
                assertTrue(Math.abs(m - 1) < 1e-9 || Math.abs(m - 2) < 1e-9 || Math.abs(m - 5) < 1e-9
                        || d.ticks().size() < 4, c[0] + ": " + t);
            }
            assertApart(d, false); // crowded: a leader line may cross a label there
        }
    }

    /**
     * Tick labels in order and apart; one label per front point, none over another, a marker or
     * the plot's edge; with {@code leaders}, no leader line over another label either.
     */
    private static void assertApart(TradeoffChart.Drawing d, boolean leaders) {
        for (int i = 1; i < d.ticks().size(); i++) {
            assertTrue(d.ticks().get(i - 1).box().getMaxX() < d.ticks().get(i).box().getMinX(), d.ticks()::toString);
        }
        List<TradeoffChart.Label> labels = d.labels();
        for (int i = 0; i < labels.size(); i++) {
            Rectangle2D a = labels.get(i).box();
            assertTrue(d.plot().contains(a), labels.get(i) + " in " + d.plot());
            for (int j = i + 1; j < labels.size(); j++) {
                assertFalse(a.intersects(labels.get(j).box()), labels.get(i) + " over " + labels.get(j));
            }
            for (Rectangle2D m : d.markers()) {
                assertFalse(a.intersects(m), labels.get(i) + " over the marker " + m);
            }
            // a label off its point has a leader line to it, which crosses no other label
            Point2D p = labels.get(i).point();
            Point2D near = new Point2D.Double(Math.max(a.getMinX(), Math.min(p.getX(), a.getMaxX())),
                    Math.max(a.getMinY(), Math.min(p.getY(), a.getMaxY())));
            for (int j = 0; j < labels.size() && leaders; j++) {
                assertFalse(j != i && new Line2D.Double(p, near).intersects(labels.get(j).box()),
                        "the leader of " + labels.get(i) + " crosses " + labels.get(j));
            }
        }
    }

    private static TradeoffChart.Drawing draw(String csv, String scene) {
        List<Result> results = new ArrayList<>();
        for (Result r : TradeoffReport.readCsv(DOCS.resolve(csv))) {
            if (r.scene().equals(scene)) {
                results.add(r);
            }
        }
        assertFalse(results.isEmpty(), csv + " " + scene);
        TradeoffChart.Drawing d = TradeoffChart.draw(results, scene);
        assertEquals(results.stream().filter(Result::pareto).count(), d.labels().size(), "every front point labelled");
        assertEquals(TradeoffChart.WIDTH, d.image().getWidth());
        return d;
    }

    @Test
    void placedLabelsOfACrowdKeepApart() {
        // ten points 6 pixels apart along a line: their labels cannot all sit beside them
        List<Point2D> points = new ArrayList<>();
        List<Rectangle2D> sizes = new ArrayList<>();
        List<Rectangle2D> markers = new ArrayList<>();
        for (int i = 0; i < 10; i++) {
            Point2D p = new Point2D.Double(300 + 6 * i, 300 - 4 * i);
            points.add(p);
            sizes.add(new Rectangle2D.Double(0, 0, 90, 14));
            markers.add(new Rectangle2D.Double(p.getX() - 5.5, p.getY() - 5.5, 11, 11));
        }
        List<Rectangle2D> boxes = TradeoffChart.placeLabels(points, sizes, markers,
                new Rectangle2D.Double(0, 0, 900, 600));
        for (int i = 0; i < boxes.size(); i++) {
            for (int j = i + 1; j < boxes.size(); j++) {
                assertFalse(boxes.get(i).intersects(boxes.get(j)), i + " and " + j + ": " + boxes);
            }
            for (Rectangle2D m : markers) {
                assertFalse(boxes.get(i).intersects(m), i + ": " + boxes.get(i));
            }
        }
    }
}
