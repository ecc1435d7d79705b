package org.raja.texture;

import org.raja.Point3D;

/** A texture: the local texture of every point of a surface. */
public interface Texture {
    /**
     * @param p a surface point
     * @return the local texture there
     */
    LocalTexture getLocalTexture(Point3D p);
}
