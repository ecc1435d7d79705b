package org.raja.intersection;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.Random;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.raja.TestGeometry;
import org.raja.Vector3D;
import org.raja.shape.Bounds;

class BvhTest {

    private static Bounds[] randomBoxes(Random rnd, int n) {
        Bounds[] b = new Bounds[n];
        for (int i = 0; i < n; i++) {
            double x = 20 * rnd.nextDouble() - 10;
            double y = 20 * rnd.nextDouble() - 10;
            double z = 20 * rnd.nextDouble() - 10;
            double s = rnd.nextInt(10) == 0 ? 0 : 0.05 + 2 * rnd.nextDouble(); // some flat boxes
            b[i] = new Bounds(x, y, z, x + s * rnd.nextDouble(), y + s, z + s * rnd.nextDouble());
        }
        return b;
    }

    /** Slab test by division: the parameter interval of the ray inside the box, or null. */
    private static double[] slab(Bounds b, double[] o, double[] d) {
        double[] lo = {b.getMinX(), b.getMinY(), b.getMinZ()};
        double[] hi = {b.getMaxX(), b.getMaxY(), b.getMaxZ()};
        double tn = 0;
        double tf = Double.POSITIVE_INFINITY;
        for (int k = 0; k < 3; k++) {
            if (d[k] == 0) {
                if (o[k] < lo[k] || o[k] > hi[k]) {
                    return null;
                }
                continue;
            }
            double t0 = (lo[k] - o[k]) / d[k];
            double t1 = (hi[k] - o[k]) / d[k];
            tn = Math.max(tn, Math.min(t0, t1));
            tf = Math.min(tf, Math.max(t0, t1));
        }
        return tn <= tf ? new double[] {tn, tf} : null;
    }

    @Test
    void traversalReturnsEveryBoxTheRayMeetsOnce() {
        Random rnd = new Random(14001);
        for (int trial = 0; trial < 300; trial++) {
            int n = trial % 50 == 0 ? 0 : 1 + rnd.nextInt(trial % 3 == 0 ? 300 : 20);
            Bounds[] boxes = randomBoxes(rnd, n);
            Bvh bvh = new Bvh(boxes);
            assertEquals(n, bvh.size());
            int[] cursor = new int[bvh.cursorSize()];
            for (int r = 0; r < 30; r++) {
                double[] o = {30 * rnd.nextDouble() - 15, 30 * rnd.nextDouble() - 15, 30 * rnd.nextDouble() - 15};
                Vector3D u = TestGeometry.randomUnit(rnd);
                double[] d = {u.getX(), u.getY(), u.getZ()};
                if (r % 5 == 0) {
                    d[rnd.nextInt(3)] = 0; // axis-parallel rays: infinite inverses
                }
                double tMax = r % 2 == 0 ? Double.POSITIVE_INFINITY : 30 * rnd.nextDouble();
                bvh.open(cursor);
                Set<Integer> seen = new HashSet<>();
                for (int item; (item = bvh.next(cursor, o[0], o[1], o[2], 1 / d[0], 1 / d[1], 1 / d[2], tMax)) >= 0;) {
                    assertTrue(seen.add(item), "an item returned twice");
                    assertTrue(item >= 0 && item < n);
                }
                for (int i = 0; i < n; i++) {
                    double[] s = slab(boxes[i], o, d);
                    if (s != null && s[0] < tMax && s[1] - s[0] > 1e-9) {
                        Bounds missed = boxes[i];
                        assertTrue(seen.contains(i), () -> "box " + missed + " met at " + s[0] + " was missed");
                    }
                }
            }
        }
    }

    @Test
    void traversalReturnsNoItemWhoseOwnBoxTheRayMisses() {
        // A leaf holds up to four items: the ray meeting the leaf's box is not enough.
        Random rnd = new Random(14003);
        int returned = 0;
        for (int trial = 0; trial < 200; trial++) {
            Bounds[] boxes = randomBoxes(rnd, 5 + rnd.nextInt(200));
            Bvh bvh = new Bvh(boxes);
            int[] cursor = new int[bvh.cursorSize()];
            for (int r = 0; r < 60; r++) {
                double[] o = {30 * rnd.nextDouble() - 15, 30 * rnd.nextDouble() - 15, 30 * rnd.nextDouble() - 15};
                Vector3D u = TestGeometry.randomUnit(rnd);
                double[] d = {u.getX(), u.getY(), u.getZ()};
                double tMax = r % 2 == 0 ? Double.POSITIVE_INFINITY : 30 * rnd.nextDouble();
                bvh.open(cursor);
                for (int item; (item = bvh.next(cursor, o[0], o[1], o[2], 1 / d[0], 1 / d[1], 1 / d[2], tMax)) >= 0;) {
                    double[] s = slab(boxes[item], o, d);
                    Bounds b = boxes[item];
                    // met, or missed by no more than the test's rounding allowance
                    assertTrue(s != null ? s[0] <= tMax * (1 + 1e-12) : nearlyMet(b, o, d),
                            () -> "box " + b + " returned though the ray misses it");
                    returned++;
                }
            }
        }
        assertTrue(returned > 200, "too few items returned to tell: " + returned);
    }

    /** Whether the ray meets the box grown by a relative 1e-9 (the slab test widens by rounding). */
    private static boolean nearlyMet(Bounds b, double[] o, double[] d) {
        double g = 1e-9 * (1 + Math.abs(b.getMaxX()) + Math.abs(b.getMaxY()) + Math.abs(b.getMaxZ())
                + Math.abs(b.getMinX()) + Math.abs(b.getMinY()) + Math.abs(b.getMinZ()));
        Bounds grown = new Bounds(b.getMinX() - g, b.getMinY() - g, b.getMinZ() - g, b.getMaxX() + g, b.getMaxY() + g,
                b.getMaxZ() + g);
        return slab(grown, o, d) != null;
    }

    @Test
    void shrinkingTheBoundNeverHidesANearerBox() {
        Random rnd = new Random(14002);
        for (int trial = 0; trial < 200; trial++) {
            Bounds[] boxes = randomBoxes(rnd, 1 + rnd.nextInt(200));
            Bvh bvh = new Bvh(boxes);
            int[] cursor = new int[bvh.cursorSize()];
            double[] o = {30 * rnd.nextDouble() - 15, 30 * rnd.nextDouble() - 15, 30 * rnd.nextDouble() - 15};
            Vector3D u = TestGeometry.randomUnit(rnd);
            double[] d = {u.getX(), u.getY(), u.getZ()};
            // as the Aggregate does: lower the bound to the nearest entry found so far
            double limit = Double.POSITIVE_INFINITY;
            bvh.open(cursor);
            for (int item; (item = bvh.next(cursor, o[0], o[1], o[2], 1 / d[0], 1 / d[1], 1 / d[2], limit)) >= 0;) {
                double[] s = slab(boxes[item], o, d);
                if (s != null && s[0] < limit) {
                    limit = s[0];
                }
            }
            double nearest = Double.POSITIVE_INFINITY;
            for (Bounds b : boxes) {
                double[] s = slab(b, o, d);
                if (s != null) {
                    nearest = Math.min(nearest, s[0]);
                }
            }
            assertEquals(nearest, limit, 1e-9 * Math.max(1, Math.abs(nearest)));
        }
    }

    @Test
    void itemsAtReturnsEveryBoxHoldingThePoint() {
        Random rnd = new Random(14003);
        for (int trial = 0; trial < 200; trial++) {
            int n = 1 + rnd.nextInt(trial % 2 == 0 ? 300 : 10);
            Bounds[] boxes = randomBoxes(rnd, n);
            Bvh bvh = new Bvh(boxes);
            for (int k = 0; k < 50; k++) {
                double x;
                double y;
                double z;
                if (k % 3 == 0) {
                    Bounds b = boxes[rnd.nextInt(n)]; // a corner: the box is closed
                    x = b.getMaxX();
                    y = b.getMinY();
                    z = b.getMaxZ();
                } else {
                    x = 24 * rnd.nextDouble() - 12;
                    y = 24 * rnd.nextDouble() - 12;
                    z = 24 * rnd.nextDouble() - 12;
                }
                int found = 0;
                Set<Integer> got = new HashSet<>();
                for (int p = bvh.firstAt(x, y, z); p >= 0; p = bvh.nextAt(p, x, y, z)) {
                    got.add(bvh.itemAt(p));
                    found++;
                }
                assertEquals(found, got.size(), "no duplicates");
                for (int i = 0; i < n; i++) {
                    if (boxes[i].contains(x, y, z)) {
                        assertTrue(got.contains(i), "a box holding the point was missed");
                    }
                }
            }
        }
    }

    @Test
    void rejectsUnboundedItems() {
        assertThrows(IllegalArgumentException.class, () -> new Bvh(new Bounds[] {Bounds.INFINITE}));
        assertThrows(IllegalArgumentException.class,
                () -> new Bvh(new Bounds[] {Bounds.ofBall(0, 0, 0, 1), new Bounds(0, 0, 0, 1, 1, Double.POSITIVE_INFINITY)}));
    }

    @Test
    void manyCoincidentBoxes() {
        // all centroids equal: the builder must still split and find them all
        Bounds[] boxes = new Bounds[100];
        for (int i = 0; i < boxes.length; i++) {
            boxes[i] = Bounds.ofBall(1, 2, 3, 0.5);
        }
        Bvh bvh = new Bvh(boxes);
        int[] cursor = new int[bvh.cursorSize()];
        bvh.open(cursor);
        Set<Integer> seen = new HashSet<>();
        for (int item; (item = bvh.next(cursor, -5, 2, 3, 1, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY,
                Double.POSITIVE_INFINITY)) >= 0;) {
            seen.add(item);
        }
        assertEquals(100, seen.size());
        assertEquals(100, countAt(bvh, 1, 2, 3));
        assertEquals(0, countAt(bvh, 5, 2, 3));
    }

    /** Whether two closed boxes meet, by their coordinates. */
    private static boolean meet(Bounds a, Bounds b) {
        return a.getMinX() <= b.getMaxX() && b.getMinX() <= a.getMaxX() && a.getMinY() <= b.getMaxY()
                && b.getMinY() <= a.getMaxY() && a.getMinZ() <= b.getMaxZ() && b.getMinZ() <= a.getMaxZ();
    }

    @Test
    void overlappingTellsWhetherAnotherBoxMeetsEachBoxAsTheBruteForceDoes() {
        Random rnd = new Random(16004);
        int overlapping = 0;
        int isolated = 0;
        for (int trial = 0; trial < 200; trial++) {
            int n = trial % 40 == 0 ? 0 : 1 + rnd.nextInt(trial % 3 == 0 ? 400 : 30);
            Bounds[] boxes = randomBoxes(rnd, n);
            if (trial % 5 == 0 && n > 1) {
                boxes[n - 1] = boxes[0]; // an exact copy, as of a form shared by two solids
            }
            boolean[] got = new Bvh(boxes).overlapping();
            assertEquals(n, got.length);
            for (int i = 0; i < n; i++) {
                boolean expected = false;
                for (int j = 0; j < n && !expected; j++) {
                    expected = j != i && meet(boxes[i], boxes[j]);
                }
                assertEquals(expected, got[i], "trial " + trial + ", box " + i + " " + boxes[i]);
                if (expected) {
                    overlapping++;
                } else {
                    isolated++;
                }
            }
        }
        assertTrue(overlapping > 1000 && isolated > 1000, overlapping + " overlapping, " + isolated + " isolated");
    }

    @Test
    void overlappingOfBoxesThatAllCoincideVisitsFewNodesPerBox() {
        // 50,000 solids sharing one form: every box meets every other. Counting every overlap
        // visited ~n^2/4 nodes; stopping at the first overlap visits about one descent per box.
        int n = 50_000;
        Bounds[] boxes = new Bounds[n];
        for (int i = 0; i < n; i++) {
            boxes[i] = Bounds.ofBall(1, 2, 3, 0.5);
        }
        Bvh bvh = new Bvh(boxes);
        long[] visits = new long[1];
        boolean[] got = bvh.overlapping(visits);
        for (boolean b : got) {
            assertTrue(b);
        }
        assertTrue(visits[0] <= 64L * n, visits[0] + " node visits for " + n + " boxes");
    }

    private static int countAt(Bvh bvh, double x, double y, double z) {
        int n = 0;
        for (int p = bvh.firstAt(x, y, z); p >= 0; p = bvh.nextAt(p, x, y, z)) {
            n++;
        }
        return n;
    }
}
