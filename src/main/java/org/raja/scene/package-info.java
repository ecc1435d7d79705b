/**
 * The scene model: a {@link org.raja.scene.Scene} is a {@link org.raja.scene.World} (the
 * top solid, the light sources, the background and ambient lights, the ambient volume)
 * seen through a {@link org.raja.scene.Camera}, such as the original's
 * {@link org.raja.scene.HorizontalCamera} or its side-by-side stereo pair
 * {@link org.raja.scene.StereoCamera}, or a camera that moves, the keyframed
 * {@link org.raja.scene.CameraPath} (each of whose frames is a {@code HorizontalCamera}).
 * Immutable and thread-safe; what the scene reader builds and the renderer draws.
 */
package org.raja.scene;
