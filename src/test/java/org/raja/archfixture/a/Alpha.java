package org.raja.archfixture.a;

import org.raja.archfixture.b.Beta;

/** Half of a deliberate package cycle, for the test that the cycle rule catches one. */
public final class Alpha {
    private Alpha() {
    }

    /** @return a class of the other package, which refers back to this one */
    public static Class<?> partner() {
        return Beta.class;
    }
}
