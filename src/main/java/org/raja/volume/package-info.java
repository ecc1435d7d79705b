/**
 * Volumes: the refractive index at a point. {@link org.raja.volume.IsotropicVolume} has
 * one index everywhere; solids are volumes too (see {@link org.raja.solid}).
 */
package org.raja.volume;
