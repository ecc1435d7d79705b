package org.raja.intersection;

import java.util.Arrays;
import org.raja.form.BasicForm;
import org.raja.form.FormSet;

/**
 * A set of basic forms a point is known to lie on at once: several leaves of a
 * constructive shape crossed by a ray at exactly the same distance (two equal spheres, a
 * cap through the rim of a cylinder). Passed as the {@code on} argument of containment, it
 * makes every one of them contain the point and none contain it strictly, as for a single
 * form's own hit point. A per-thread scratch object of the intersection routines, not a
 * form: it has no geometry of its own.
 */
public final class CoincidentForms implements FormSet {
    private BasicForm[] forms = new BasicForm[4];
    private int size;

    /** Creates an empty set. */
    public CoincidentForms() {
        // filled by the intersection routines
    }

    /** Empties the set. */
    public void clear() {
        Arrays.fill(forms, 0, size, null);
        size = 0;
    }

    /** @param f a form the point lies on */
    public void add(BasicForm f) {
        if (size == forms.length) {
            forms = Arrays.copyOf(forms, 2 * size);
        }
        forms[size++] = f;
    }

    /**
     * @param f a form
     * @return whether the point lies on it
     */
    @Override
    public boolean includes(BasicForm f) {
        for (int i = 0; i < size; i++) {
            if (forms[i] == f) {
                return true;
            }
        }
        return false;
    }
}
