package org.raja.scene;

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

    /** @return the world */
    public World getWorld() {
        return world;
    }

    /** @return the camera */
    public Camera getCamera() {
        return camera;
    }
}
