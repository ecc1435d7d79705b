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

    /**
     * A builder under the scene format's name ({@code PlainTexture { localTexture = ... }});
     * its one field is required, as in a file.
     *
     * @return a new builder
     */
    public static Builder builder() {
        return new Builder();
    }

    /**
     * Builds a {@link PlainTexture}: {@code PlainTexture.builder().localTexture(t).build()}
     * is {@code new PlainTexture(t)}. Not thread-safe.
     */
    public static final class Builder {
        private LocalTexture localTexture;

        private Builder() {
        }

        /**
         * @param localTexture the local texture of every point of the surface; required
         * @return this builder
         */
        public Builder localTexture(LocalTexture localTexture) {
            this.localTexture = localTexture;
            return this;
        }

        /**
         * @return the texture
         * @throws IllegalStateException when {@code localTexture} was not set
         */
        public PlainTexture build() {
            if (localTexture == null) {
                throw new IllegalStateException("PlainTexture is missing required field 'localTexture'");
            }
            return new PlainTexture(localTexture);
        }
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
