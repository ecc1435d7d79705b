/**
 * What is rendered: a {@link org.raja.scene.Scene} is a {@link org.raja.scene.World} (the top solid,
 * lights, background) seen through a {@link org.raja.scene.Camera}, such as the original's
 * {@link org.raja.scene.HorizontalCamera}.
 */
package org.raja.scene;
