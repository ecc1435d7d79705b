package org.raja.archfixture.b;

import org.raja.archfixture.a.Alpha;

/** Half of a deliberate package cycle, for the test that the cycle rule catches one. */
public final class Beta {
    private Beta() {
    }

    /** @return a class of the other package, which refers back to this one */
    public static Class<?> partner() {
        return Alpha.class;
    }
}
