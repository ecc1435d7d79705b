package org.raja.io;

import java.util.List;
import org.raja.scene.CameraPath;
import org.raja.scene.HorizontalCamera;

/**
 * The scene-file types of a moving camera ({@link CameraPath}): {@code raja.renderer.CameraPath}
 * with its {@code keys}, a list of {@code raja.renderer.CameraKey} (a {@code time}, a frame
 * number, and a {@code camera}, a {@code HorizontalCamera}). Registered in the standard
 * registry beside {@link StandardTypes}, through {@link ObjectType}'s public builder.
 */
final class CameraPathTypes {
    private CameraPathTypes() {
    }

    static List<ObjectType<?>> all() {
        return List.of(
                ObjectType.builder("raja.renderer.CameraPath", CameraPath.class)
                        .fields("keys")
                        .reader(r -> r.build(() -> new CameraPath(r.list("keys", CameraPath.Key.class))))
                        .writer((p, w) -> w.list("keys", p.getKeys()))
                        .build(),
                ObjectType.builder("raja.renderer.CameraKey", CameraPath.Key.class)
                        .fields("time", "camera")
                        .reader(r -> r.build(() -> new CameraPath.Key(r.number("time"),
                                r.object("camera", HorizontalCamera.class))))
                        .writer((k, w) -> w.number("time", k.getTime()).object("camera", k.getCamera()))
                        .build());
    }
}
