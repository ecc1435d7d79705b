package org.raja.check;

import java.util.ArrayList;
import java.util.Collections;
import java.util.HashSet;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Set;
import org.raja.form.BasicForm;
import org.raja.solid.Aggregate;
import org.raja.solid.BasicSolid;
import org.raja.solid.SceneGraph;
import org.raja.solid.Solid;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.texturedform.TexturedForm;

/**
 * Solids that touch: a basic form of one member is the same surface as a basic form of another,
 * where they may coincide ({@link Members#anyTwoMayCoincide}). Forms of one class are compared
 * two by two, within {@link SceneCheck#MAX_PAIRS} comparisons and {@link #MAX_CONTACT_FORMS}
 * forms per aggregate; beyond, the search stops and says so.
 */
final class ContactCheck {
    /** The most forms of one aggregate's members compared for contacts. */
    static final int MAX_CONTACT_FORMS = 20_000;

    private final List<Contact> contacts = new ArrayList<>();
    private boolean incomplete;

    /** Adds the contacts between the members of an aggregate. */
    void add(Aggregate g) {
        List<Solid> members = g.getSolids();
        List<BasicForm> forms = new ArrayList<>();
        List<Integer> owner = new ArrayList<>();
        for (int i = 0; i < members.size() && forms.size() <= MAX_CONTACT_FORMS; i++) {
            if (members.get(i) instanceof BasicSolid s) {
                for (BasicForm f : basicForms(s.getTexturedForm())) {
                    forms.add(f);
                    owner.add(i);
                }
            }
        }
        if (forms.size() > MAX_CONTACT_FORMS) {
            incomplete = true;
            return;
        }
        long budget = SceneCheck.MAX_PAIRS;
        Set<Long> pairs = new HashSet<>();
        for (int i = 0; i < forms.size(); i++) {
            for (int j = i + 1; j < forms.size(); j++) {
                int a = owner.get(i);
                int b = owner.get(j);
                if (a == b || forms.get(i).getClass() != forms.get(j).getClass()) {
                    continue;
                }
                if (--budget < 0) {
                    incomplete = true;
                    return;
                }
                if (forms.get(i).isSameSurface(forms.get(j)) && !pairs.contains((long) a * members.size() + b)
                        && Members.anyTwoMayCoincide(List.of(members.get(a), members.get(b)))
                        && pairs.add((long) a * members.size() + b)) {
                    contacts.add(new Contact(Members.name(g, members, a), Members.name(g, members, b),
                            forms.get(i).describe()));
                }
            }
        }
    }

    /**
     * The distinct basic forms of a textured form, in the order of the walk ({@link SceneGraph});
     * none when it holds a textured form of another kind, whose forms are not known.
     */
    private static List<BasicForm> basicForms(TexturedForm root) {
        List<BasicForm> out = new ArrayList<>();
        Set<BasicForm> seen = Collections.newSetFromMap(new IdentityHashMap<>());
        boolean known = SceneGraph.walk(root, new SceneGraph.Visitor() {
            @Override
            public boolean leaf(BasicTexturedForm leaf, BasicSolid in) {
                if (leaf.getForm() instanceof BasicForm f && seen.add(f)) {
                    out.add(f);
                }
                return true;
            }

            @Override
            public boolean otherForm(TexturedForm form, BasicSolid in) {
                return false;
            }
        });
        return known ? out : List.of();
    }

    /** The pairs of solids that touch, in the order found. */
    List<Contact> contacts() {
        return List.copyOf(contacts);
    }

    /** Whether the search stopped early in some aggregate. */
    boolean isIncomplete() {
        return incomplete;
    }
}
