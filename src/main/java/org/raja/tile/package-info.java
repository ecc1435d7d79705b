/**
 * The tiles of a split render: read back from their PNGs ({@link org.raja.tile.TileReader}), with
 * their windows and fingerprints ({@link org.raja.tile.Tile}), and merged ({@link org.raja.tile.TileMerge}).
 */
package org.raja.tile;
