package org.raja.texture;

import java.util.Objects;
import org.raja.Point3D;

/** A texture that is the same local texture everywhere. */
public final class PlainTexture implements Texture {
    private final LocalTexture localTexture;

    /** @param localTexture the local texture of every point */
    public PlainTexture(LocalTexture localTexture) {
        this.localTexture = Objects.requireNonNull(localTexture, "localTexture");
    }

    /** @return the local texture of every point */
    public LocalTexture getLocalTexture() {
        return localTexture;
    }

    @Override
    public LocalTexture getLocalTexture(Point3D p) {
        return localTexture;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof PlainTexture && ((PlainTexture) o).localTexture.equals(localTexture);
    }

    @Override
    public int hashCode() {
        return localTexture.hashCode();
    }
}
