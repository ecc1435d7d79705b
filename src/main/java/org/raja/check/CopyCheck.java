package org.raja.check;

import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.raja.form.BasicForm;
import org.raja.form.Form;
import org.raja.solid.Solid;

/**
 * Copies of one form: forms of one class with equal {@link BasicForm#valueKey value keys} in
 * different objects, which show acne where they coincide (a form shared through a label is one
 * object and renders clean). Fed the leaves in the order of the walk.
 */
final class CopyCheck {
    // Each form that can be compared, by key: the distinct objects, each with the solid it was
    // met in (copies in solids whose boxes are apart never coincide).
    private final Map<Object, Map<BasicForm, Solid>> byKey = new LinkedHashMap<>();

    /** Notes a leaf's form, met in a solid (null when outside any basic solid). */
    void add(Form form, Solid in) {
        if (form instanceof BasicForm f) {
            Object key = f.valueKey();
            if (key != null) {
                byKey.computeIfAbsent(key, k -> new IdentityHashMap<>()).putIfAbsent(f, in);
            }
        }
    }

    /** The forms written more than once, where copies may coincide, in the order first met. */
    List<Copies> copies() {
        List<Copies> out = new ArrayList<>();
        for (Map<BasicForm, Solid> objects : byKey.values()) {
            Iterator<BasicForm> it = objects.keySet().iterator();
            if (objects.size() > 1 && it.next().isSameSurface(it.next())) {
                continue; // copies of a form that knows them as one surface: no acne
            }
            if (objects.size() > 1 && Members.anyTwoMayCoincide(new ArrayList<>(objects.values()))) {
                out.add(new Copies(objects.keySet().iterator().next().describe(), objects.size()));
            }
        }
        return out;
    }
}
