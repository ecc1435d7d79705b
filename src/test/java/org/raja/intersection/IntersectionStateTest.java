package org.raja.intersection;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class IntersectionStateTest {
    @Test
    void theMemoKnowsAMemberHasNoHitBeforeALimitOnlyFromWhatItWasTold() {
        IntersectionState s = new IntersectionState();
        int mark = s.memoMark();
        s.memoPush(mark, 3, 2.5, 10); // nearest hit at 2.5
        s.memoPush(mark, 7, Double.POSITIVE_INFINITY, 4); // none before 4
        assertTrue(s.memoNoneBefore(mark, 3, 2.5), "a nearest hit at the limit is not before it");
        assertFalse(s.memoNoneBefore(mark, 3, Math.nextUp(2.5)), "the nearest hit is before this limit");
        assertTrue(s.memoNoneBefore(mark, 7, 4));
        assertTrue(s.memoNoneBefore(mark, 7, 1));
        assertFalse(s.memoNoneBefore(mark, 7, Math.nextUp(4.0)), "beyond the bound asked, nothing is known");
        assertFalse(s.memoNoneBefore(mark, 5, 0.1), "a member never asked is unknown");
    }

    @Test
    void oneCallKeepsAtMostTheLimitSoThatLookupsStayShort() {
        IntersectionState s = new IntersectionState();
        int mark = s.memoMark();
        for (int i = 0; i < 3 * IntersectionState.MEMO_LIMIT; i++) {
            s.memoPush(mark, i, Double.POSITIVE_INFINITY, 1);
        }
        assertEquals(mark + IntersectionState.MEMO_LIMIT, s.memoMark());
        assertTrue(s.memoNoneBefore(mark, IntersectionState.MEMO_LIMIT - 1, 1));
        assertFalse(s.memoNoneBefore(mark, IntersectionState.MEMO_LIMIT, 1), "left out: unknown, asked again");
    }

    @Test
    void nestedMemosAreStackedAndReleased() {
        IntersectionState s = new IntersectionState();
        int outer = s.memoMark();
        s.memoPush(outer, 1, 5, 10);
        int inner = s.memoMark();
        for (int i = 0; i < IntersectionState.MEMO_LIMIT; i++) {
            s.memoPush(inner, i, Double.POSITIVE_INFINITY, 1);
        }
        assertTrue(s.memoNoneBefore(inner, 1, 1), "the inner memo answers for its own member 1");
        assertFalse(s.memoNoneBefore(outer, 1, 6), "the outer memo answers first with its own entry");
        s.releaseMemo(inner);
        assertEquals(inner, s.memoMark());
        assertFalse(s.memoNoneBefore(inner, 1, 1), "released entries are gone");
        assertTrue(s.memoNoneBefore(outer, 1, 5));
        s.releaseMemo(outer);
        assertEquals(0, s.memoMark());
    }

    @Test
    void theMemoKeepsAHitsRecordAndNoneForAMissOrAnEntryWithoutOne() {
        IntersectionState s = new IntersectionState();
        int hb = s.pushHits(1);
        int mark = s.memoMark();
        Hit h = s.hit(hb);
        h.setT(2.5);
        h.setMember(9);
        s.memoPushTaking(mark, 3, hb, 10);
        s.hit(hb).setT(7); // the stack's record now is a spare: the memo keeps its own
        s.memoPush(mark, 4, Double.POSITIVE_INFINITY, 10); // a miss
        s.memoPush(mark, 5, 1.5, 10); // a distance, no record
        assertEquals(2.5, s.memoHit(mark, 3).getT());
        assertEquals(9, s.memoHit(mark, 3).getMember());
        assertTrue(s.memoNoneBefore(mark, 3, 2.5));
        assertEquals(null, s.memoHit(mark, 4), "a miss has no record");
        assertTrue(s.memoNoneBefore(mark, 4, 10));
        assertEquals(null, s.memoHit(mark, 5), "an entry pushed without a record has none");
        assertEquals(null, s.memoHit(mark, 6), "a member never asked has none");
        s.releaseMemo(mark);
        s.memoPush(mark, 7, 1.5, 10); // reuses the slot that held member 3's record
        assertEquals(null, s.memoHit(mark, 7), "a reused slot's old record is not returned");
        s.releaseMemo(mark);
        s.releaseHits(hb);
    }

    @Test
    void theMemoTakesAStackRecordAndLeavesASpareInItsPlace() {
        IntersectionState s = new IntersectionState();
        int hb = s.pushHits(1);
        Hit h = s.hit(hb);
        h.setT(3.5);
        int mark = s.memoMark();
        s.memoPushTaking(mark, 4, hb, 10);
        assertTrue(s.memoHit(mark, 4) == h, "the record itself, not a copy");
        assertTrue(s.hit(hb) != h, "a spare in its place on the stack");
        s.hit(hb).setT(1); // the spare is the stack's own: writing it leaves the memo alone
        assertEquals(3.5, s.memoHit(mark, 4).getT());
        assertTrue(s.memoNoneBefore(mark, 4, 3.5));
        s.releaseMemo(mark);
        s.releaseHits(hb);
    }
}
