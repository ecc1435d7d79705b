package org.raja.fuzz;

import java.util.Arrays;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.concurrent.atomic.AtomicReference;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.raja.image.FloatRaster;
import org.raja.io.SceneException;
import org.raja.io.SceneReader;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.scene.Scene;
import org.raja.solid.UnknownPriorityException;

/**
 * The oracle of the fuzz tests. {@code SceneReader.standard().read(text, "fuzz.raj")} must either
 * return a scene or throw a {@link SceneException} whose message is {@code fuzz.raj:LINE:COL:
 * detail}, the position lying inside the text. A loaded scene, rendered tiny (6x4, depth 3, one
 * thread), must either give its image, every float of its raster finite and non-negative, or
 * throw an {@link UnknownPriorityException} (overlapping solids without a priority, documented)
 * or an {@link IllegalArgumentException} with a message.
 * Anything else is a failure: another throwable (including errors such as {@link
 * StackOverflowError} and {@link OutOfMemoryError}), a {@code null} scene, a malformed message, or
 * a case that does not finish within the timeout. Cases run on a daemon worker thread (the JVM's
 * default stack size unless told otherwise), replaced when a case times out.
 */
final class Oracle {

    /** The file name given to the reader. */
    static final String FILE = "fuzz.raj";

    /** The default time allowed to one case (read and render). */
    static final long DEFAULT_TIMEOUT_MILLIS = 10_000;

    private static final Pattern MESSAGE = Pattern.compile("fuzz\\.raj:(\\d+):(\\d+): (\\S.*)", Pattern.DOTALL);

    private static final Renderer RENDERER = new Renderer(
            RenderOptions.builder().size(6, 4).depth(3).threads(1).build());

    /** What became of a case. */
    enum Verdict {
        /** Read, and not rendered (render skipped). */
        LOADED,
        /** Read and rendered. */
        RENDERED,
        /** Rejected by the reader with a well-formed SceneException. */
        SCENE_ERROR,
        /** Read; the render met overlapping solids without a priority. */
        UNKNOWN_PRIORITY,
        /** Read; the render refused it with an IllegalArgumentException. */
        RENDER_REJECTED,
        /** Anything else. */
        FAILURE
    }

    /** The phase in which a case ended. */
    enum Phase { READ, RENDER }

    /**
     * The result of a case.
     *
     * @param verdict what became of it
     * @param phase   where it ended
     * @param error   the throwable, or null
     * @param problem for a failure, what is wrong; otherwise null
     * @param nanos   the time taken
     */
    record Result(Verdict verdict, Phase phase, Throwable error, String problem, long nanos) {

        boolean failed() {
            return verdict == Verdict.FAILURE;
        }

        /** @return what identifies a failure: the phase, the problem kind, the throwable's class and the first Raja frame */
        String signature() {
            if (!failed()) {
                return verdict.toString();
            }
            String kind = problem.startsWith("timeout") ? "timeout" : problem.startsWith("malformed") ? "malformed message"
                    : problem.startsWith("position") ? "position outside the text" : "throws";
            String cls = error == null ? "-" : error instanceof Timeout ? "hang" : error.getClass().getName();
            return phase + " " + kind + " " + cls + " at " + firstRajaFrame(error);
        }

        /** @return a description for a failure message: problem, throwable, top frames */
        String describe() {
            StringBuilder b = new StringBuilder();
            b.append(phase).append(": ").append(problem);
            if (error != null) {
                String m = String.valueOf(error.getMessage());
                b.append("\n  ").append(error.getClass().getName()).append(": ").append(SceneText.shorten(m, 400));
                StackTraceElement[] st = error.getStackTrace();
                for (int i = 0; i < Math.min(12, st.length); i++) {
                    b.append("\n    at ").append(st[i]);
                }
                if (st.length > 12) {
                    b.append("\n    ... ").append(st.length - 12).append(" more");
                }
                if (error.getCause() != null) {
                    b.append("\n  caused by ").append(error.getCause());
                }
            }
            return b.toString();
        }
    }

    /** Stands for a case still running at its timeout; its stack is that of the stuck thread. */
    static final class Timeout extends Throwable {
        private static final long serialVersionUID = 1L;

        /** Threads of earlier timeouts, perhaps still running: not blamed again. */
        private static final java.util.Set<Thread> ABANDONED = java.util.concurrent.ConcurrentHashMap.newKeySet();

        Timeout(String message, StackTraceElement[] stack) {
            super(message, null, false, true);
            setStackTrace(stack);
        }

        /**
         * The timeout of a case run by {@code worker}. The reader binds and the renderer traces on
         * threads of their own ("raja-scene-reader", "raja-render-N"): the stack given is that of
         * such a thread when one is running (where the time goes), else the worker's.
         */
        static Timeout of(Thread worker, long millis) {
            StackTraceElement[] stack = worker.getStackTrace();
            StringBuilder others = new StringBuilder();
            for (java.util.Map.Entry<Thread, StackTraceElement[]> e : Thread.getAllStackTraces().entrySet()) {
                Thread t = e.getKey();
                if (t != worker && t.getName().startsWith("raja-") && !t.getName().startsWith("raja-fuzz")
                        && ABANDONED.add(t)) {
                    others.append(others.length() == 0 ? "" : ", ").append(t.getName());
                    stack = e.getValue();
                }
            }
            ABANDONED.add(worker);
            return new Timeout("still running after " + millis + " ms"
                    + (others.length() > 0 ? " (stack of thread " + others + ")" : ""), stack);
        }
    }

    private Oracle() {
    }

    /** @return the first frame of the main code of Raja (not of this package), else the top frame */
    static String firstRajaFrame(Throwable e) {
        if (e == null) {
            return "-";
        }
        StackTraceElement[] st = e.getStackTrace();
        for (StackTraceElement f : st) {
            if (f.getClassName().startsWith("org.raja.") && !f.getClassName().startsWith("org.raja.fuzz.")) {
                return f.getClassName() + "." + f.getMethodName();
            }
        }
        return st.length > 0 ? st[0].getClassName() + "." + st[0].getMethodName() : "-";
    }

    /**
     * Checks a case with the default timeout and stack.
     *
     * @param text   the scene text
     * @param render whether to render a loaded scene
     * @return the result
     */
    static Result check(String text, boolean render) {
        return check(text, render, DEFAULT_TIMEOUT_MILLIS, 0);
    }

    /**
     * Checks a case on a new daemon thread.
     *
     * @param text          the scene text
     * @param render        whether to render a loaded scene
     * @param timeoutMillis the time allowed
     * @param stackSize     the stack size of the thread (0: the JVM's default, {@code -Xss})
     * @return the result
     */
    static Result check(String text, boolean render, long timeoutMillis, long stackSize) {
        AtomicReference<Phase> phase = new AtomicReference<>(Phase.READ);
        long t0 = System.nanoTime();
        Worker w = Worker.get(stackSize);
        Future<Result> f = w.executor.submit(() -> evaluate(text, render, phase, System.nanoTime()));
        try {
            return f.get(timeoutMillis, TimeUnit.MILLISECONDS);
        } catch (TimeoutException e) {
            Timeout timeout = Timeout.of(w.thread, timeoutMillis);
            Worker.abandon(w);
            return new Result(Verdict.FAILURE, phase.get(), timeout, "timeout: not finished after " + timeoutMillis
                    + " ms", System.nanoTime() - t0);
        } catch (ExecutionException e) {
            // evaluate() catches every Throwable: only a failure to start the task lands here
            return new Result(Verdict.FAILURE, phase.get(), e.getCause(), "the case could not run",
                    System.nanoTime() - t0);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted", e);
        }
    }

    /**
     * The daemon thread that runs the cases, one at a time, reused from case to case (creating a
     * thread per case costs more than most cases). A thread still running at a timeout is
     * abandoned (interrupted, left to finish or hang) and replaced.
     */
    private static final class Worker {
        private static Worker current;

        final long stackSize;
        final ExecutorService executor;
        volatile Thread thread;

        private Worker(long stackSize) {
            this.stackSize = stackSize;
            this.executor = Executors.newSingleThreadExecutor(r -> {
                Thread t = new Thread(null, r, "raja-fuzz-case", stackSize);
                t.setDaemon(true);
                thread = t;
                return t;
            });
        }

        static synchronized Worker get(long stackSize) {
            if (current == null || current.stackSize != stackSize) {
                if (current != null) {
                    current.executor.shutdown();
                }
                current = new Worker(stackSize);
            }
            return current;
        }

        static synchronized void abandon(Worker w) {
            w.executor.shutdownNow();
            if (current == w) {
                current = null;
            }
        }
    }

    private static Result evaluate(String text, boolean render, AtomicReference<Phase> phase, long t0) {
        Scene scene;
        try {
            scene = SceneReader.standard().read(text, FILE);
        } catch (SceneException e) {
            String problem = checkMessage(e, text);
            return new Result(problem == null ? Verdict.SCENE_ERROR : Verdict.FAILURE, Phase.READ, e, problem,
                    System.nanoTime() - t0);
        } catch (Throwable e) {
            return new Result(Verdict.FAILURE, Phase.READ, e, "the reader threw " + e.getClass().getSimpleName()
                    + " (only SceneException is allowed)", System.nanoTime() - t0);
        }
        if (scene == null) {
            return new Result(Verdict.FAILURE, Phase.READ, null, "the reader returned null", System.nanoTime() - t0);
        }
        if (!render) {
            return new Result(Verdict.LOADED, Phase.READ, null, null, System.nanoTime() - t0);
        }
        phase.set(Phase.RENDER);
        try {
            FloatRaster raster = RENDERER.renderRaster(scene);
            if (raster == null || raster.getWidth() != 6 || raster.getHeight() != 4) {
                return new Result(Verdict.FAILURE, Phase.RENDER, null, "the render returned " + raster,
                        System.nanoTime() - t0);
            }
            for (float v : raster.getRgb()) {
                if (!(v >= 0 && v <= Float.MAX_VALUE)) {
                    return new Result(Verdict.FAILURE, Phase.RENDER, null, "the render wrote " + v
                            + " in the float raster (only finite, non-negative values are allowed)",
                            System.nanoTime() - t0);
                }
            }
            return new Result(Verdict.RENDERED, Phase.RENDER, null, null, System.nanoTime() - t0);
        } catch (UnknownPriorityException e) {
            boolean ok = e.getMessage() != null && !e.getMessage().isBlank();
            return new Result(ok ? Verdict.UNKNOWN_PRIORITY : Verdict.FAILURE, Phase.RENDER, e,
                    ok ? null : "UnknownPriorityException without a message", System.nanoTime() - t0);
        } catch (IllegalArgumentException e) {
            boolean ok = e.getMessage() != null && !e.getMessage().isBlank();
            return new Result(ok ? Verdict.RENDER_REJECTED : Verdict.FAILURE, Phase.RENDER, e,
                    ok ? null : "IllegalArgumentException without a message", System.nanoTime() - t0);
        } catch (Throwable e) {
            return new Result(Verdict.FAILURE, Phase.RENDER, e, "the renderer threw " + e.getClass().getSimpleName(),
                    System.nanoTime() - t0);
        }
    }

    /** @return null if the message is {@code fuzz.raj:LINE:COL: detail} with the position in the text, else the problem */
    static String checkMessage(SceneException e, String text) {
        String m = e.getMessage();
        if (m == null) {
            return "malformed message: null";
        }
        Matcher x = MESSAGE.matcher(m);
        if (!x.matches()) {
            return "malformed message: " + SceneText.literal(m, 200) + " (expected fuzz.raj:LINE:COL: detail)";
        }
        long line;
        long column;
        try {
            line = Long.parseLong(x.group(1));
            column = Long.parseLong(x.group(2));
        } catch (NumberFormatException nfe) {
            return "malformed message: " + SceneText.literal(m, 200);
        }
        int[] lines = lineLengths(text);
        if (line < 1 || line > lines.length || column < 1 || column > lines[(int) line - 1] + 1L) {
            return "position " + line + ":" + column + " outside the text (" + lines.length + " lines) in "
                    + SceneText.literal(m, 200);
        }
        return null;
    }

    /** @return the length of each line, lines ending at \n, \r\n or \r, as the reader counts them */
    static int[] lineLengths(String text) {
        int[] lengths = new int[16];
        int count = 0;
        int length = 0;
        int n = text.length();
        for (int i = 0; i < n; i++) {
            char c = text.charAt(i);
            if (c == '\n' || c == '\r') {
                if (c == '\r' && i + 1 < n && text.charAt(i + 1) == '\n') {
                    i++;
                }
                if (count == lengths.length) {
                    lengths = Arrays.copyOf(lengths, count * 2);
                }
                lengths[count++] = length;
                length = 0;
            } else {
                length++;
            }
        }
        if (count == lengths.length) {
            lengths = Arrays.copyOf(lengths, count + 1);
        }
        lengths[count++] = length;
        return Arrays.copyOf(lengths, count);
    }
}
