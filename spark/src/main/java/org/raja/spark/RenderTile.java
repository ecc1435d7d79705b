package org.raja.spark;

import java.awt.image.BufferedImage;
import java.io.Serializable;
import org.apache.spark.TaskContext;
import org.apache.spark.broadcast.Broadcast;
import org.raja.image.Region;
import org.raja.renderer.Renderer;
import org.raja.scene.Scene;
import scala.collection.Iterator;
import scala.runtime.AbstractFunction1;

/**
 * What a task runs on its executor: renders its band of its frame with the library, from the
 * broadcast {@link RenderSpec}, and returns it as a {@link TileResult}. No side effects: a
 * task that fails, or is retried or run twice (speculation), writes nothing anywhere.
 */
final class RenderTile extends AbstractFunction1<Iterator<Integer>, TileResult> implements Serializable {
    private static final long serialVersionUID = 1L;

    private final Broadcast<RenderSpec> spec;

    RenderTile(Broadcast<RenderSpec> spec) {
        this.spec = spec;
    }

    @Override
    public TileResult apply(Iterator<Integer> tasks) {
        RenderSpec s = spec.value();
        int task = tasks.next();
        int frame = s.getFrames()[s.frameIndexOf(task)];
        int tile = s.tileOf(task);
        Region band = s.band(tile);
        TaskContext tc = TaskContext.get();
        try {
            if (task == s.getFailFirstAttemptOf() && tc != null && tc.attemptNumber() == 0) {
                throw new IllegalStateException("test hook: attempt 0 of task " + task + " fails");
            }
            Scene scene = s.sceneAt(frame);
            Renderer renderer = new Renderer(s.options().toBuilder().region(band).build());
            BufferedImage image = renderer.render(scene);
            int[] rgb = image.getRGB(0, 0, band.getWidth(), band.getHeight(), null, 0, band.getWidth());
            for (int i = 0; i < rgb.length; i++) {
                rgb[i] &= 0xffffff;
            }
            return new TileResult(task, frame, tile, band, RenderSpec.sha256Checked(s), s.optionsFingerprint(),
                    RenderSpec.libraryVersion(), rgb);
        } catch (RuntimeException | StackOverflowError | OutOfMemoryError e) {
            throw new TileFailedException(describe(s, task) + " failed: " + e, e);
        }
    }

    /**
     * @param s the job
     * @param task a task
     * @return "tile I/N (rows A-B) of frame F" (without the frame for a still image)
     */
    static String describe(RenderSpec s, int task) {
        Region band = s.band(s.tileOf(task));
        return "task " + task + ": tile " + s.tileOf(task) + "/" + s.getTiles() + " (rows " + band.getY() + "-"
                + (band.getY() + band.getHeight() - 1) + ")"
                + (s.isAnimation() ? " of frame " + s.getFrames()[s.frameIndexOf(task)] : "");
    }
}
