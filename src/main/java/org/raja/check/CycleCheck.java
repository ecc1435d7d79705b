package org.raja.check;

import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import org.raja.solid.Aggregate;
import org.raja.solid.Solid;

/**
 * Cycles of priorities ({@code a >> b}, {@code b >> c}, {@code c >> a}), accepted as the
 * original accepted them: a point all the solids of the cycle contain has no main solid.
 */
final class CycleCheck {
    private CycleCheck() {
    }

    /** The cycles of an aggregate's priorities ({@link org.raja.solid.DirectedGraph#cycles}), named. */
    static List<Cycle> of(Aggregate g) {
        List<Solid> members = g.getSolids();
        Map<Solid, Integer> place = new IdentityHashMap<>();
        for (int i = 0; i < members.size(); i++) {
            place.put(members.get(i), i);
        }
        List<Cycle> out = new ArrayList<>();
        for (List<Solid> cycle : g.getPriorities().cycles(members)) {
            List<String> names = new ArrayList<>();
            for (Solid m : cycle) {
                names.add(Members.name(g, members, place.get(m)));
            }
            out.add(new Cycle(names));
        }
        return out;
    }
}
