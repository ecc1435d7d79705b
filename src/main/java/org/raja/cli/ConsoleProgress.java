package org.raja.cli;

import java.util.concurrent.atomic.AtomicLong;
import me.tongfei.progressbar.ProgressBar;
import me.tongfei.progressbar.ProgressBarBuilder;
import me.tongfei.progressbar.ProgressBarStyle;
import org.raja.renderer.RenderListener;
import org.raja.renderer.RenderProgress;

/**
 * A progress bar on standard error (me.tongfei:progressbar) that appears only for renders
 * that last more than about a second, and only when the process has a terminal.
 */
final class ConsoleProgress implements RenderListener, AutoCloseable {
    private static final long DELAY_MS = 1000;

    private final boolean enabled;
    private final String task;
    private final AtomicLong done = new AtomicLong();
    private final AtomicLong total = new AtomicLong(1);
    private final long start = System.currentTimeMillis();
    private ProgressBar bar;
    private volatile boolean closed;
    private Thread ticker;

    private ConsoleProgress(boolean enabled, String task) {
        this.enabled = enabled;
        this.task = task;
    }

    static ConsoleProgress start(boolean wanted, String task) {
        boolean terminal = System.console() != null && !"dumb".equals(System.getenv("TERM"));
        ConsoleProgress p = new ConsoleProgress(wanted && terminal, task);
        if (p.enabled) {
            p.ticker = new Thread(p::tick, "raja-progress");
            p.ticker.setDaemon(true);
            p.ticker.start();
        }
        return p;
    }

    @Override
    public void progress(RenderProgress p) {
        done.set(p.getPixelsDone());
        total.set(p.getPixelsTotal());
    }

    private void tick() {
        try {
            Thread.sleep(DELAY_MS);
            synchronized (this) {
                if (closed) {
                    return;
                }
                bar = new ProgressBarBuilder().setTaskName(task).setInitialMax(total.get())
                        .setStyle(ProgressBarStyle.ASCII).setUpdateIntervalMillis(200)
                        .startsFrom(0, java.time.Duration.ofMillis(System.currentTimeMillis() - start))
                        .setUnit(" px", 1).showSpeed().build();
            }
            while (!closed) {
                synchronized (this) {
                    if (bar != null) {
                        bar.maxHint(total.get());
                        bar.stepTo(done.get());
                    }
                }
                Thread.sleep(100);
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    @Override
    public synchronized void close() {
        closed = true;
        if (bar != null) {
            bar.stepTo(done.get());
            bar.close();
        }
    }
}
