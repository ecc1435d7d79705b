/**
 * Raja on Apache Spark: {@link org.raja.spark.SparkRender} renders a scene file as a Spark job,
 * the tiles of one image (horizontal bands) or the frames of a camera path (frames × bands),
 * each task on an executor with the library, and writes one PNG per image through Hadoop's
 * {@code FileSystem}, byte for byte the file of {@code raja render} with the same options.
 * The scene's bytes travel with the job (a broadcast {@link org.raja.spark.RenderSpec}) with
 * their SHA-256, checked where each tile is rendered; tasks have no side effects (their tiles
 * come back to the driver), so a retried or speculative task leaves nothing behind.
 */
package org.raja.spark;
