package org.raja.io;

import java.util.List;

/**
 * A set of types a library or application adds to the scene notation: its own forms,
 * textures or lights. Install it explicitly with {@link SceneRegistry#with(SceneExtension)},
 * or list the implementation in {@code META-INF/services/org.raja.io.SceneExtension} so that
 * {@link SceneRegistry#withInstalledExtensions(ClassLoader)} (used by the command line)
 * finds it on the class path.
 */
public interface SceneExtension {
    /** @return the types to add */
    List<ObjectType<?>> types();
}
