package org.raja.scene;

import org.raja.RequiredFields;
import java.util.Objects;

/** What to render: a world seen through a camera. Immutable. */
public final class Scene {
    private final World world;
    private final Camera camera;

    /**
     * @param world the world
     * @param camera the camera
     */
    public Scene(World world, Camera camera) {
        this.world = Objects.requireNonNull(world, "world");
        this.camera = Objects.requireNonNull(camera, "camera");
    }

    /**
     * A builder under the scene format's names; both fields are required, as in a file.
     *
     * @return a new builder
     */
    public static Builder builder() {
        return new Builder();
    }

    /**
     * Builds a {@link Scene}: {@code Scene.builder().world(w).camera(c).build()}. Not
     * thread-safe.
     */
    public static final class Builder {
        private World world;
        private Camera camera;

        private Builder() {
        }

        /**
         * @param world the world (solids, lights, background, ambient light and volume);
         *        required
         * @return this builder
         */
        public Builder world(World world) {
            this.world = world;
            return this;
        }

        /**
         * @param camera the camera, a {@link HorizontalCamera} or a {@link StereoCamera};
         *        required
         * @return this builder
         */
        public Builder camera(Camera camera) {
            this.camera = camera;
            return this;
        }

        /**
         * @return the scene
         * @throws IllegalStateException when {@code world} or {@code camera} was not set (the
         *         message names both when both are missing)
         */
        public Scene build() {
            RequiredFields.check("Scene", "world", world, "camera", camera);
            return new Scene(world, camera);
        }
    }

    /** @return the world */
    public World getWorld() {
        return world;
    }

    /** @return the camera */
    public Camera getCamera() {
        return camera;
    }
}
