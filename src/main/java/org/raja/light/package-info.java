/**
 * Light sources: {@link org.raja.light.PointLightSource} (no fall-off with distance, as in
 * the original) and {@link org.raja.light.DirectionalLightSource}. A light gives the
 * {@link org.raja.LightRay} from a lit point towards itself, which shadow tests use.
 */
package org.raja.light;

