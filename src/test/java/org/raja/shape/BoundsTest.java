package org.raja.shape;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;

class BoundsTest {

    @Test
    void constantsAndValidation() {
        assertTrue(Bounds.EMPTY.isEmpty());
        assertFalse(Bounds.INFINITE.isEmpty());
        assertFalse(Bounds.INFINITE.isFinite());
        assertTrue(Bounds.INFINITE.contains(1e300, -1e300, 0));
        assertFalse(Bounds.EMPTY.contains(0, 0, 0));
        assertThrows(IllegalArgumentException.class, () -> new Bounds(0, 0, 0, Double.NaN, 1, 1));
        Bounds ball = Bounds.ofBall(1, 2, 3, 0.5);
        assertTrue(ball.isFinite());
        assertEquals(0.5, ball.getMinX(), 0);
        assertEquals(3.5, ball.getMaxZ(), 0);
        assertTrue(ball.contains(1.5, 2.5, 3.5), "closed");
        assertFalse(ball.contains(1.5, 2.5, Math.nextUp(3.5)));
    }

    @Test
    void unionAndIntersectionAreTheSetOperationsOnBoxes() {
        Random rnd = new Random(15001);
        for (int i = 0; i < 2000; i++) {
            Bounds a = box(rnd);
            Bounds b = box(rnd);
            Bounds u = a.union(b);
            Bounds x = a.intersection(b);
            for (int k = 0; k < 20; k++) {
                double px = 12 * rnd.nextDouble() - 6;
                double py = 12 * rnd.nextDouble() - 6;
                double pz = 12 * rnd.nextDouble() - 6;
                boolean ia = a.contains(px, py, pz);
                boolean ib = b.contains(px, py, pz);
                if (ia || ib) {
                    assertTrue(u.contains(px, py, pz));
                }
                assertEquals(ia && ib, x.contains(px, py, pz));
            }
            assertSame(a, a.union(Bounds.EMPTY));
            assertSame(b, Bounds.EMPTY.union(b));
            assertTrue(a.intersection(Bounds.EMPTY).isEmpty());
        }
        Bounds apart = new Bounds(0, 0, 0, 1, 1, 1).intersection(new Bounds(2, 0, 0, 3, 1, 1));
        assertTrue(apart.isEmpty());
        assertSame(Bounds.EMPTY, apart);
    }

    private static Bounds box(Random rnd) {
        double x = 10 * rnd.nextDouble() - 5;
        double y = 10 * rnd.nextDouble() - 5;
        double z = 10 * rnd.nextDouble() - 5;
        return new Bounds(x, y, z, x + 3 * rnd.nextDouble(), y + 3 * rnd.nextDouble(),
                rnd.nextInt(5) == 0 ? Double.POSITIVE_INFINITY : z + 3 * rnd.nextDouble());
    }
}
