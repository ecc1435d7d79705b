package org.raja.cli;

import java.math.BigDecimal;
import java.math.MathContext;
import java.math.RoundingMode;
import java.time.Duration;
import java.util.Locale;
import java.util.concurrent.atomic.AtomicLong;
import me.tongfei.progressbar.ProgressBar;
import me.tongfei.progressbar.ProgressBarBuilder;
import me.tongfei.progressbar.ProgressState;
import org.raja.renderer.RenderListener;
import org.raja.renderer.RenderProgress;

/**
 * A progress bar on standard error (me.tongfei:progressbar) that appears only for renders
 * that last more than about a second, and only when the process has a terminal. Its line is
 * {@link #line}'s: {@code rendering torus.raj  45% [=====>     ] 62208/138240 px (0:00:03, ETA 0:00:04)
 * 138 k px/s}, the rate with an SI prefix ({@link #rate}), the ETA {@code --} until pixels are done.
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
                        .setUpdateIntervalMillis(200)
                        .startsFrom(0, java.time.Duration.ofMillis(System.currentTimeMillis() - start))
                        .setRenderer(ConsoleProgress::render).build();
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

    /** The line of the bar's state, as wide as the terminal allows. */
    private static String render(ProgressState state, int width) {
        return line(state.getTaskName(), state.getCurrent(), state.getMax(), state.getTotalElapsed(), width);
    }

    /**
     * The progress line: task, percentage, bar, pixels, elapsed time and ETA, rate. When the
     * width leaves the bar under 10 columns, the pixel counts are left out, then the bar. The rate and the ETA are those of
     * every pixel done since the render began; the ETA is {@code --} until a pixel is done.
     *
     * @param task what is done: "rendering torus.raj"
     * @param done pixels done
     * @param total pixels in all
     * @param elapsed time since the render began
     * @param width the columns of the terminal (80 when it does not say: 0 or less)
     * @return the line, at most {@code width} characters when the task leaves room
     */
    static String line(String task, long done, long total, Duration elapsed, int width) {
        int columns = width > 0 ? width : 80;
        long d = Math.max(0, Math.min(done, total));
        double seconds = elapsed.toNanos() / 1e9;
        String eta = d > 0 && seconds > 0
                ? clock(Duration.ofNanos(Math.round((total - d) * (elapsed.toNanos() / (double) d)))) : "--";
        String speed = seconds > 0 ? rate(d / seconds) + "px/s" : "-- px/s";
        String head = task + " " + String.format(Locale.ROOT, "%3d%%", total > 0 ? d * 100 / total : 0);
        String times = " (" + clock(elapsed) + ", ETA " + eta + ") " + speed;
        String tail = " " + d + "/" + total + " px" + times;
        int bar = columns - head.length() - tail.length() - 3;
        if (bar < 10) { // the pixel counts go first (the percentage stays), then the bar
            tail = times;
            bar = columns - head.length() - tail.length() - 3;
            if (bar < 10) {
                return head + " " + d + "/" + total + " px" + times;
            }
        }
        int full = total > 0 ? (int) (bar * d / total) : 0;
        StringBuilder b = new StringBuilder(columns).append(head).append(" [");
        b.append("=".repeat(full));
        if (full < bar) {
            b.append('>').append(" ".repeat(bar - full - 1));
        }
        return b.append(']').append(tail).toString();
    }

    /**
     * A rate with an SI prefix and three significant figures, then a space: "138 k ",
     * "1.38 M ", "13.8 k ", "999 ", "0.5 ".
     *
     * @param perSecond a rate, at least 0
     * @return it, rounded, with its prefix and a space
     */
    static String rate(double perSecond) {
        if (!(perSecond > 0) || Double.isInfinite(perSecond)) {
            return perSecond == 0 ? "0 " : "-- ";
        }
        BigDecimal v = new BigDecimal(perSecond).round(new MathContext(3, RoundingMode.HALF_EVEN));
        String[] prefixes = {"", "k", "M", "G", "T"};
        int p = 0;
        while (p < prefixes.length - 1 && v.compareTo(BigDecimal.valueOf(1000)) >= 0) {
            v = v.scaleByPowerOfTen(-3); // keeps the three digits (movePointLeft may add zeros)
            p++;
        }
        String digits = v.scale() < 0 ? v.setScale(0).toPlainString() : v.toPlainString();
        return digits + " " + (p > 0 ? prefixes[p] + " " : "");
    }

    /** H:MM:SS, as the progress bar's own elapsed time. */
    private static String clock(Duration d) {
        long s = d.getSeconds();
        return String.format(Locale.ROOT, "%d:%02d:%02d", s / 3600, s / 60 % 60, s % 60);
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
