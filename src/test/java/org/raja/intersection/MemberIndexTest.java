package org.raja.intersection;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Random;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.raja.shape.Bounds;

class MemberIndexTest {

    /** Random boxes, some unbounded and some empty. */
    private static Bounds[] randomBounds(Random rnd, int n) {
        Bounds[] b = new Bounds[n];
        for (int i = 0; i < n; i++) {
            int kind = rnd.nextInt(12);
            if (kind == 0) {
                b[i] = Bounds.INFINITE;
            } else if (kind == 1) {
                b[i] = Bounds.EMPTY;
            } else {
                double x = 20 * rnd.nextDouble() - 10;
                double y = 20 * rnd.nextDouble() - 10;
                double z = 20 * rnd.nextDouble() - 10;
                double s = 0.05 + 4 * rnd.nextDouble();
                b[i] = new Bounds(x, y, z, x + s * rnd.nextDouble(), y + s, z + s * rnd.nextDouble());
            }
        }
        return b;
    }

    private static List<Integer> at(MemberIndex index, double x, double y, double z, boolean boundedToo) {
        List<Integer> got = new ArrayList<>();
        for (int p = index.firstAt(x, y, z, boundedToo); p >= 0; p = index.nextAt(p, x, y, z, boundedToo)) {
            got.add(index.memberAt(p));
        }
        return got;
    }

    @Test
    void pointQueryReturnsTheUnboundedMembersFirstThenEveryBoxHoldingThePoint() {
        Random rnd = new Random(15001);
        for (int trial = 0; trial < 200; trial++) {
            int n = 1 + rnd.nextInt(trial % 2 == 0 ? 200 : 10);
            Bounds[] bounds = randomBounds(rnd, n);
            MemberIndex index = new MemberIndex(bounds);
            List<Integer> unbounded = new ArrayList<>();
            for (int i = 0; i < n; i++) {
                if (!bounds[i].isEmpty() && !bounds[i].isFinite()) {
                    unbounded.add(i);
                }
            }
            for (int k = 0; k < 40; k++) {
                double x = 24 * rnd.nextDouble() - 12;
                double y = 24 * rnd.nextDouble() - 12;
                double z = 24 * rnd.nextDouble() - 12;
                if (k % 4 == 0) {
                    Bounds b = bounds[rnd.nextInt(n)]; // a corner: boxes are closed
                    if (b.isFinite() && !b.isEmpty()) {
                        x = b.getMinX();
                        y = b.getMaxY();
                        z = b.getMinZ();
                    }
                }
                List<Integer> got = at(index, x, y, z, true);
                assertEquals(unbounded, got.subList(0, Math.min(unbounded.size(), got.size())),
                        "the unbounded members come first, in order");
                assertEquals(got.size(), new HashSet<>(got).size(), "no member twice");
                for (int i = 0; i < n; i++) {
                    if (bounds[i].isEmpty()) {
                        assertTrue(!got.contains(i), "a member with empty bounds is never returned");
                    } else if (bounds[i].contains(x, y, z)) {
                        assertTrue(got.contains(i), "member " + i + " holding the point was missed");
                    }
                }
                assertEquals(unbounded, at(index, x, y, z, false), "only the unbounded ones");
            }
        }
    }

    /** Whether the ray meets the box before {@code tMax}, by the box test of every traversal. */
    private static boolean meets(Bounds b, double ox, double oy, double oz, double dx, double dy, double dz,
            double tMax) {
        double[] box = {b.getMinX(), b.getMinY(), b.getMinZ(), b.getMaxX(), b.getMaxY(), b.getMaxZ()};
        return Bvh.entry(box, 0, ox, oy, oz, 1 / dx, 1 / dy, 1 / dz, tMax) >= 0;
    }

    /** The entry and exit distances of a ray through a finite box, or null when it misses. */
    private static double[] span(Bounds b, double ox, double oy, double oz, double dx, double dy, double dz) {
        if (!b.isFinite()) {
            return null;
        }
        double tn = 0;
        double tf = Double.POSITIVE_INFINITY;
        double[] lo = {b.getMinX(), b.getMinY(), b.getMinZ()};
        double[] hi = {b.getMaxX(), b.getMaxY(), b.getMaxZ()};
        double[] o = {ox, oy, oz};
        double[] d = {dx, dy, dz};
        for (int k = 0; k < 3; k++) {
            double t0 = (lo[k] - o[k]) / d[k];
            double t1 = (hi[k] - o[k]) / d[k];
            tn = Math.max(tn, Math.min(t0, t1));
            tf = Math.min(tf, Math.max(t0, t1));
        }
        return tn <= tf && Double.isFinite(tf) ? new double[] {tn, tf} : null;
    }

    /**
     * A ray traversal, with a bound lowered as members are met (as a nearest-hit search
     * lowers it), for a few members (visited by entry distance) and many (the hierarchy):
     * each member at most once, only while its box meets the ray before the bound, and every
     * member whose box meets the ray before the last bound.
     */
    @Test
    void traversalGivesEveryBoxTheRayMeetsBeforeTheBoundOnce() {
        Random rnd = new Random(7);
        IntersectionState state = new IntersectionState();
        for (int trial = 0; trial < 400; trial++) {
            int n = 1 + rnd.nextInt(trial % 2 == 0 ? 16 : 60);
            Bounds[] bounds = randomBounds(rnd, n);
            for (int i = 0; i < n; i++) {
                if (bounds[i].isFinite() && rnd.nextBoolean()) { // crowd the middle: rays meet several
                    double x = 4 * rnd.nextDouble() - 2;
                    double y = 4 * rnd.nextDouble() - 2;
                    double z = 4 * rnd.nextDouble() - 2;
                    bounds[i] = new Bounds(x, y, z, x + 3 * rnd.nextDouble(), y + 3 * rnd.nextDouble(), z + 3 * rnd.nextDouble());
                }
            }
            MemberIndex index = new MemberIndex(bounds);
            for (int r = 0; r < 50; r++) {
                double ox = 30 * rnd.nextDouble() - 15;
                double oy = 30 * rnd.nextDouble() - 15;
                double oz = 30 * rnd.nextDouble() - 15;
                // towards the middle, give or take
                double dx = rnd.nextGaussian() - ox / 8;
                double dy = rnd.nextGaussian() - oy / 8;
                double dz = r % 10 == 0 ? 0 : rnd.nextGaussian() - oz / 8;
                double limit = Double.POSITIVE_INFINITY;
                Set<Integer> seen = new HashSet<>();
                try (MemberIndex.Traversal t = index.open(state, ox, oy, oz, 1 / dx, 1 / dy, 1 / dz)) {
                    for (int m; (m = t.next(limit)) >= 0;) {
                        assertTrue(seen.add(m), "member " + m + " given twice");
                        assertTrue(bounds[m].isFinite() ? meets(bounds[m], ox, oy, oz, dx, dy, dz, limit)
                                : !bounds[m].isEmpty(), "member " + m + " given though its box is not met before " + limit);
                        if (rnd.nextBoolean()) {
                            // a hit inside the member's box, as a nearest-hit search finds one
                            double[] span = span(bounds[m], ox, oy, oz, dx, dy, dz);
                            if (span != null) {
                                limit = Math.min(limit, span[0] + rnd.nextDouble() * (span[1] - span[0]));
                            }
                        }
                    }
                }
                for (int m = 0; m < n; m++) {
                    boolean due = bounds[m].isEmpty() ? false
                            : !bounds[m].isFinite() || meets(bounds[m], ox, oy, oz, dx, dy, dz, limit);
                    if (due) {
                        assertTrue(seen.contains(m), "member " + m + " met before " + limit + " was not given (n=" + n + ")");
                    }
                }
            }
        }
    }

    @Test
    void pointQueryOutsideEveryBoxIsTheUnboundedMembers() {
        Random rnd = new Random(15002);
        Bounds[] bounds = randomBounds(rnd, 300);
        MemberIndex index = new MemberIndex(bounds);
        List<Integer> unbounded = new ArrayList<>();
        for (int i = 0; i < bounds.length; i++) {
            if (!bounds[i].isEmpty() && !bounds[i].isFinite()) {
                unbounded.add(i);
            }
        }
        for (int k = 0; k < 200; k++) {
            double x = 30 + 10 * rnd.nextDouble();
            double y = 20 * rnd.nextDouble() - 10;
            double z = 20 * rnd.nextDouble() - 10;
            assertEquals(unbounded, at(index, x, y, z, true));
            assertEquals(unbounded, at(index, -x, y, z, true));
        }
        MemberIndex none = new MemberIndex(new Bounds[] {Bounds.EMPTY});
        assertEquals(List.of(), at(none, 0, 0, 0, true));
    }

    @Test
    void traversalVisitsTheUnboundedMembersThenTheHierarchyAndIsClosedOnce() {
        MemberIndex index = new MemberIndex(new Bounds[] {Bounds.ofBall(0, 0, 0, 1), Bounds.INFINITE,
            Bounds.ofBall(5, 0, 0, 1), Bounds.EMPTY});
        IntersectionState state = new IntersectionState();
        List<Integer> seen = new ArrayList<>();
        MemberIndex.Traversal kept;
        try (MemberIndex.Traversal t = index.open(state, -10, 0, 0, 1, Double.POSITIVE_INFINITY,
                Double.POSITIVE_INFINITY)) {
            assertEquals(1, state.openTraversals());
            for (int m; (m = t.next(Double.POSITIVE_INFINITY)) >= 0;) {
                seen.add(m);
            }
            assertEquals(-1, t.next(Double.POSITIVE_INFINITY), "the end stays the end");
            kept = t;
        }
        assertEquals(List.of(1, 0, 2), seen, "unbounded first, then the nearest box first");
        assertEquals(0, state.openTraversals());
        assertThrows(IllegalStateException.class, kept::close, "closed twice");
        assertThrows(IllegalStateException.class, () -> kept.next(1), "used after closing");
        assertEquals(0, state.openTraversals());
    }

    @Test
    void nestedTraversalsAreIndependentAndClosedInOrder() {
        MemberIndex outer = new MemberIndex(new Bounds[] {Bounds.ofBall(0, 0, 0, 1), Bounds.ofBall(3, 0, 0, 1)});
        MemberIndex inner = new MemberIndex(new Bounds[] {Bounds.INFINITE, Bounds.ofBall(1, 0, 0, 1)});
        IntersectionState state = new IntersectionState();
        List<String> seen = new ArrayList<>();
        double inf = Double.POSITIVE_INFINITY;
        try (MemberIndex.Traversal a = outer.open(state, -10, 0, 0, 1, inf, inf)) {
            for (int m; (m = a.next(inf)) >= 0;) {
                try (MemberIndex.Traversal b = inner.open(state, -10, 0, 0, 1, inf, inf)) {
                    assertEquals(2, state.openTraversals());
                    for (int k; (k = b.next(inf)) >= 0;) {
                        seen.add(m + "." + k);
                    }
                }
            }
            MemberIndex.Traversal leaked = inner.open(state, -10, 0, 0, 1, inf, inf);
            assertThrows(IllegalStateException.class, a::close, "closing before an inner traversal");
            leaked.close();
        }
        assertEquals(List.of("0.0", "0.1", "1.0", "1.1"), seen);
        assertEquals(0, state.openTraversals());
    }

    @Test
    void isolatedMembersAreThoseWhoseBoxMeetsNoOther() {
        MemberIndex index = new MemberIndex(new Bounds[] {Bounds.ofBall(0, 0, 0, 1), Bounds.ofBall(1.5, 0, 0, 1),
            Bounds.ofBall(10, 0, 0, 1), Bounds.INFINITE});
        assertTrue(!index.isIsolated(0));
        assertTrue(!index.isIsolated(1));
        assertTrue(index.isIsolated(2));
    }
}
