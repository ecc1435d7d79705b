package org.raja.intersection;

import static org.junit.jupiter.api.Assertions.assertEquals;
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
    void isolatedMembersAreThoseWhoseBoxMeetsNoOther() {
        MemberIndex index = new MemberIndex(new Bounds[] {Bounds.ofBall(0, 0, 0, 1), Bounds.ofBall(1.5, 0, 0, 1),
            Bounds.ofBall(10, 0, 0, 1), Bounds.INFINITE});
        assertTrue(!index.isIsolated(0));
        assertTrue(!index.isIsolated(1));
        assertTrue(index.isIsolated(2));
    }
}
