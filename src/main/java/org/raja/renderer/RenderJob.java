package org.raja.renderer;

import java.util.concurrent.CancellationException;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import org.raja.image.FloatRaster;

/**
 * A render running on its own threads, started by {@link Renderer#start}. Its result is a
 * {@link CompletableFuture}; {@link #cancel()} (or cancelling the future) stops it
 * cooperatively: the render threads check between tiles and between pixels, and stop
 * within a pixel's time. Thread-safe.
 *
 * <pre>{@code
 * RenderJob<FloatRaster> job = renderer.start(scene, p -> System.err.println(p));
 * FloatRaster raster = job.getResult().join();
 * }</pre>
 *
 * @param <T> the type of the result (a {@link FloatRaster} or a {@link java.awt.image.BufferedImage})
 */
public final class RenderJob<T> {
    private final CompletableFuture<T> result = new CompletableFuture<>();
    private final AtomicBoolean cancelled = new AtomicBoolean();
    private final CountDownLatch stopped = new CountDownLatch(1);
    private final RenderStatistics statistics = new RenderStatistics();
    private volatile RenderProgress progress = new RenderProgress(0, 0, 0, 0, 0);

    RenderJob() {
        result.whenComplete((v, e) -> {
            if (result.isCancelled()) {
                cancelled.set(true);
            }
        });
    }

    /**
     * @return the result, completed when the render ends: normally with the image,
     *     exceptionally with the render's failure, or cancelled; cancelling it cancels the
     *     render
     */
    public CompletableFuture<T> getResult() {
        return result;
    }

    /**
     * Waits for the result.
     *
     * @return the image
     * @throws CancellationException when the render was cancelled
     * @throws java.util.concurrent.CompletionException wrapping the failure of the render
     */
    public T join() {
        return result.join();
    }

    /** Asks the render to stop; the result is then cancelled. Has no effect once it is done. */
    public void cancel() {
        cancelled.set(true);
    }

    /** @return whether cancellation was asked for */
    public boolean isCancelRequested() {
        return cancelled.get();
    }

    /** @return whether the result is complete (normally, exceptionally or cancelled) */
    public boolean isDone() {
        return result.isDone();
    }

    /** @return the latest progress */
    public RenderProgress getProgress() {
        return progress;
    }

    /**
     * @return the figures of the render, filled when it ends (times, rays, peak memory)
     */
    public RenderStatistics getStatistics() {
        return statistics;
    }

    /**
     * Waits until every render thread of the job has stopped.
     *
     * @param timeout the longest wait
     * @param unit its unit
     * @return whether the threads stopped in time
     * @throws InterruptedException when the waiting thread is interrupted
     */
    public boolean awaitTermination(long timeout, TimeUnit unit) throws InterruptedException {
        return stopped.await(timeout, unit);
    }

    AtomicBoolean cancelFlag() {
        return cancelled;
    }

    void setProgress(RenderProgress p) {
        progress = p;
    }

    void finish(T value, Throwable failure) {
        try {
            if (failure != null) {
                if (failure instanceof CancellationException) {
                    result.cancel(false);
                } else {
                    result.completeExceptionally(failure);
                }
            } else {
                result.complete(value);
            }
        } finally {
            stopped.countDown();
        }
    }
}
