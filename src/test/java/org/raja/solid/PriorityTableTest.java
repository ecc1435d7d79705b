package org.raja.solid;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.Random;
import java.util.Set;
import org.junit.jupiter.api.Test;

/** The priority table answers as the set of its edges, dense or sparse. */
class PriorityTableTest {

    @Test
    void noEdgesAnswersNothing() {
        PriorityTable t = new PriorityTable(3, new int[0], new int[0]);
        assertTrue(t.isEmpty());
        assertFalse(t.over(0, 1));
    }

    @Test
    void denseAndSparseAnswerAsTheEdgeSet() {
        for (int n : new int[] {2, 11, 64, PriorityTable.DENSE_MAX, PriorityTable.DENSE_MAX + 1, 5000}) {
            Random r = new Random(n);
            int e = 3 * n;
            int[] a = new int[e];
            int[] b = new int[e];
            Set<Long> edges = new HashSet<>();
            for (int i = 0; i < e; i++) {
                a[i] = r.nextInt(n);
                b[i] = r.nextInt(n);
                edges.add((long) a[i] * n + b[i]);
            }
            PriorityTable t = new PriorityTable(n, a, b);
            assertFalse(t.isEmpty());
            int checked = 0;
            for (int i = 0; i < 20_000; i++) {
                int x = r.nextInt(n);
                int y = r.nextInt(n);
                assertEquals(edges.contains((long) x * n + y), t.over(x, y), n + ": " + x + " >> " + y);
                checked++;
            }
            for (int i = 0; i < e; i++) {
                assertTrue(t.over(a[i], b[i]));
            }
            assertEquals(20_000, checked);
        }
    }
}
