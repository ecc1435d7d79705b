package org.raja.scene;

import org.raja.Ray;

/** Maps image coordinates to primary rays. Immutable and thread-safe. */
public interface Camera {
    /**
     * @param x horizontal image coordinate in [0, 1], to the right
     * @param y vertical image coordinate in [0, 1], downwards
     * @return the primary ray through that point of the screen
     */
    Ray ray(double x, double y);
}
