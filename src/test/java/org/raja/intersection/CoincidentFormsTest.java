package org.raja.intersection;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.form.Sphere;

/** A set of coincident forms answers for each of its forms, by identity, and can be reused. */
class CoincidentFormsTest {
    @Test
    void holdsItsFormsByIdentityAndEmptiesForReuse() {
        Sphere a = new Sphere(new Point3D(0, 0, 0), 1);
        Sphere twin = new Sphere(new Point3D(0, 0, 0), 1); // equal geometry, another object
        CoincidentForms set = new CoincidentForms();
        for (int i = 0; i < 9; i++) { // past the initial capacity
            set.add(new Sphere(new Point3D(i, 0, 0), 1));
        }
        set.add(a);
        assertTrue(set.includes(a));
        assertFalse(set.includes(twin));
        set.clear();
        assertFalse(set.includes(a));
    }

    @Test
    void aPointOnEveryFormOfTheSetIsInEachAndInTheInteriorOfNone() {
        Sphere a = new Sphere(new Point3D(0, 0, 0), 1);
        Sphere b = new Sphere(new Point3D(2, 0, 0), 1);
        CoincidentForms set = new CoincidentForms();
        set.add(a);
        set.add(b);
        // (1, 0, 0) lies on both; rounding aside, identity decides
        assertTrue(a.contains(1, 0, 0, set));
        assertTrue(b.contains(1, 0, 0, set));
        assertFalse(a.strictlyContains(1, 0, 0, set));
        assertFalse(b.strictlyContains(1, 0, 0, set));
        // a form not in the set is asked its arithmetic
        Sphere c = new Sphere(new Point3D(1, 0, 0), 0.5);
        assertTrue(c.strictlyContains(1, 0, 0, set));
    }
}
