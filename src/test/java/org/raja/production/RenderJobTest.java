package org.raja.production;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.List;
import java.util.concurrent.CancellationException;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.raja.golden.Conformance;
import org.raja.golden.CsgScene;
import org.raja.golden.Shared;
import org.raja.image.FloatRaster;
import org.raja.io.SceneReader;
import org.raja.renderer.DiadicSampler;
import org.raja.renderer.GridSampler;
import org.raja.renderer.RenderJob;
import org.raja.renderer.RenderListener;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.RenderProgress;
import org.raja.renderer.Renderer;
import org.raja.scene.Scene;

/** Render jobs: concurrency, progress, cancellation, rendering into a caller's image. */
class RenderJobTest {

    static int[] pixels(BufferedImage im) {
        return im.getRGB(0, 0, im.getWidth(), im.getHeight(), null, 0, im.getWidth());
    }

    @Test
    @Conformance
    void twoConcurrentJobsGiveTheirSequentialResults() {
        Scene csg = CsgScene.build();
        Scene nested = SceneReader.standard().read(Shared.originalScene("nested.raj"));
        Renderer a = new Renderer(RenderOptions.builder().size(160, 120).sampler(new GridSampler(2)).threads(3).build());
        Renderer b = new Renderer(RenderOptions.builder().size(150, 110).depth(10).threads(3).build());
        int[] seqA = pixels(a.render(csg));
        int[] seqB = pixels(b.render(nested));
        for (int round = 0; round < 3; round++) {
            RenderJob<FloatRaster> ja = a.start(csg);
            RenderJob<FloatRaster> jb = b.start(nested);
            assertArrayEquals(seqB, pixels(jb.join().toImage()));
            assertArrayEquals(seqA, pixels(ja.join().toImage()));
            assertTrue(ja.getStatistics().getPrimary() == 160L * 120 * 4);
        }
    }

    @Test
    void progressCountsTilesAndEstimatesTheTimeLeft() {
        List<RenderProgress> seen = new CopyOnWriteArrayList<>();
        Renderer r = new Renderer(RenderOptions.builder().size(200, 100).threads(2).build());
        RenderJob<FloatRaster> job = r.start(CsgScene.build(), seen::add);
        job.join();
        RenderProgress last = job.getProgress();
        assertEquals(7 * 4, last.getTilesTotal()); // ceil(200/32) x ceil(100/32)
        assertEquals(last.getTilesTotal(), last.getTilesDone());
        assertEquals(1.0, last.getFraction());
        assertEquals(0, last.getEtaNanos());
        assertEquals(last.getTilesTotal() + 1, seen.size()); // a first report at 0, then one per tile
        assertTrue(seen.stream().anyMatch(p -> p.getTilesDone() > 0 && p.getEtaNanos() >= 0));
    }

    @Test
    void renderingIntoACallersImageGivesTheRenderPixels() {
        for (var s : new org.raja.renderer.Sampler[] {DiadicSampler.INSTANCE, new GridSampler(2)}) {
            Renderer r = new Renderer(RenderOptions.builder().size(97, 65).sampler(s).threads(3).region(3, 5, 90, 57).build());
            BufferedImage target = new BufferedImage(90, 57, BufferedImage.TYPE_INT_ARGB);
            RenderJob<BufferedImage> job = r.startInto(CsgScene.build(), target, RenderListener.NONE);
            BufferedImage out = job.join();
            assertTrue(out == target);
            int[] expected = pixels(r.render(CsgScene.build()));
            int[] got = pixels(target);
            for (int p = 0; p < got.length; p++) {
                assertEquals(expected[p] | 0xff000000, got[p]);
            }
        }
        Renderer r = new Renderer(RenderOptions.builder().size(10, 10).build());
        assertThrows(IllegalArgumentException.class, () -> r.startInto(CsgScene.build(),
                new BufferedImage(9, 10, BufferedImage.TYPE_INT_RGB), RenderListener.NONE));
    }

    /** Measures the time from cancel() until the result is cancelled and every render thread has stopped. */
    static long cancellationLatencyNanos(boolean viaFuture) throws InterruptedException {
        // a long render (seconds): 1600x1200, 16 rays per pixel
        Renderer r = new Renderer(RenderOptions.builder().size(1600, 1200).sampler(new GridSampler(4)).build());
        CountDownLatch started = new CountDownLatch(1);
        RenderJob<FloatRaster> job = r.start(CsgScene.build(), p -> {
            if (p.getTilesDone() >= 2) {
                started.countDown();
            }
        });
        assertTrue(started.await(60, TimeUnit.SECONDS));
        long t0 = System.nanoTime();
        if (viaFuture) {
            job.getResult().cancel(true);
        } else {
            job.cancel();
        }
        assertTrue(job.awaitTermination(10, TimeUnit.SECONDS));
        long t1 = System.nanoTime();
        assertTrue(job.getResult().isCancelled());
        assertThrows(CancellationException.class, job::join);
        assertTrue(job.getProgress().getTilesDone() < job.getProgress().getTilesTotal(), "stopped early");
        return t1 - t0;
    }

    @Test
    void cancellationIsPrompt() throws InterruptedException {
        long worst = 0;
        for (int k = 0; k < 4; k++) {
            long ns = cancellationLatencyNanos(k % 2 == 1);
            worst = Math.max(worst, ns);
            System.out.printf("cancellation latency (%s): %.2f ms%n", k % 2 == 1 ? "future.cancel" : "job.cancel", ns / 1e6);
        }
        assertTrue(worst < 1_000_000_000L, "cancellation took " + worst / 1e6 + " ms");
    }
}
