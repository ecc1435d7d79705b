package org.raja.spark;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.InputStream;
import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.UUID;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.apache.hadoop.conf.Configuration;
import org.apache.hadoop.fs.FSDataOutputStream;
import org.apache.hadoop.fs.FileStatus;
import org.apache.hadoop.fs.FileSystem;
import org.apache.hadoop.fs.Path;
import org.apache.spark.SimpleFutureAction;
import org.apache.spark.SparkException;
import org.apache.spark.SparkConf;
import org.apache.spark.api.java.JavaRDD;
import org.apache.spark.api.java.JavaSparkContext;
import org.apache.spark.broadcast.Broadcast;
import org.raja.image.ImageEncoder;
import org.raja.io.SceneException;
import org.raja.renderer.AdaptiveSampler;
import org.raja.renderer.RenderArguments;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.renderer.SamplerSettingException;
import org.raja.renderer.Samplers;
import org.raja.scene.CameraPath;
import org.raja.scene.Scene;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import scala.collection.JavaConverters;
import scala.runtime.AbstractFunction0;
import scala.runtime.AbstractFunction2;
import scala.runtime.BoxedUnit;

/**
 * The Spark job: {@code spark-submit --class org.raja.spark.SparkRender raja-spark-job.jar SCENE
 * -o OUT [options]} renders a scene file, with the options of {@code raja render} that decide
 * the pixels ({@code -r}, {@code -d}, {@code -a}, {@code -D}, {@code --sampler},
 * {@code --threshold}, {@code -e}, {@code --accuracy}), split into one task per horizontal band
 * ({@code --tiles}) of each frame, and writes one 8-bit PNG per image, byte for byte the file
 * of {@code raja render} with the same options. The scene and the outputs are Hadoop paths
 * ({@code file:}, {@code hdfs:}, {@code s3a:}...); a relative path or one without a scheme is
 * on the default file system ({@code fs.defaultFS}).
 *
 * <p>On the driver, before any task: the scene is read and checked (a bad scene fails with its
 * {@code FILE:LINE:COL: message}, exit 2), and so are the options and the outputs' directories.
 * Each task returns its band's pixels to the driver, which writes an image as soon as its
 * bands are in, to a temporary file beside it renamed into place: a failed or retried task
 * leaves nothing, and a failed job no partial image. Exit codes: 0, 2 (usage or scene), 1 (a
 * failure while rendering or writing, naming the task, tile and frame, and the cause).
 */
@Command(name = "raja-spark", mixinStandardHelpOptions = true, version = "raja-spark (Raja on Apache Spark)",
        description = {"Renders a Raja scene file on Apache Spark: one task per band of each image."})
public final class SparkRender implements java.util.concurrent.Callable<Integer> {
    /** Exit code of success. */
    public static final int OK = 0;
    /** Exit code of a failure while rendering or writing. */
    public static final int FAILED = 1;
    /** Exit code of a usage error or a bad scene. */
    public static final int USAGE = 2;

    @Parameters(index = "0", paramLabel = "SCENE", description = "the scene file (a Hadoop path)")
    private String scenePath;

    @Option(names = {"-o", "--output"}, required = true, paramLabel = "FILE",
            description = "the PNG to write (a Hadoop path); with --frames, a pattern with one %%d conversion, "
                    + "e.g. frame-%%04d.png")
    private String output;

    @Option(names = {"-r", "--resolution"}, paramLabel = "WxH", defaultValue = "256x192",
            description = "image size in pixels (default: ${DEFAULT-VALUE})")
    private String resolution;

    @Option(names = {"-d", "--depth"}, paramLabel = "DEPTH", defaultValue = "" + RenderOptions.RECOMMENDED_DEPTH,
            description = "maximum depth of the ray tree (default: ${DEFAULT-VALUE})")
    private int depth;

    @Option(names = {"-a", "--antialias"}, paramLabel = "LEVEL",
            description = "supersampling level, as raja render's -a (without -a or --sampler: --sampler adaptive -a "
                    + Samplers.DEFAULT_ADAPTIVE_LEVEL + ")")
    private Integer level;

    @Option(names = {"-D", "--diadic"}, description = "diadic sampler")
    private boolean diadic;

    @Option(names = "--sampler", paramLabel = "basic|grid|diadic|adaptive|sobol", description = "as raja render's")
    private String samplerName;

    @Option(names = "--threshold", paramLabel = "T", description = "adaptive sampler's threshold, as raja render's")
    private Double threshold;

    @Option(names = {"-e", "--exact"}, description = "exact mode: no cut level (accuracy 0)")
    private boolean exact;

    @Option(names = "--accuracy", paramLabel = "X", defaultValue = "1", description = "cut-level factor (default: 1)")
    private double accuracy;

    @Option(names = "--tiles", paramLabel = "N",
            description = "horizontal bands per image, one task each (default: 4 per core of the cluster, shared "
                    + "among the frames, at least 1)")
    private Integer tiles;

    @Option(names = "--threads", paramLabel = "N",
            description = "render threads of each task (default: spark.task.cpus, 1 unless set)")
    private Integer threads;

    @Option(names = "--frames", paramLabel = "A..B",
            description = "render frames A to B (or frame A) of the scene's camera path (a CameraPath), as raja "
                    + "render --frames: -o is then a pattern with one %%d conversion")
    private String frameRange;

    // a test hook, not for users: the first attempt of this task fails (RealEngineTest)
    @Option(names = "--fail-first-attempt-of", hidden = true, defaultValue = "-1")
    private int failFirstAttemptOf;

    private JavaSparkContext jsc;
    private PrintStream err = System.err;

    /**
     * Runs the job on a Spark context (which it does not stop).
     *
     * @param jsc the context
     * @param err where messages go
     * @param args the arguments, as on the command line
     * @return the exit code: {@link #OK}, {@link #USAGE} or {@link #FAILED}
     */
    public static int run(JavaSparkContext jsc, PrintStream err, String... args) {
        SparkRender job = new SparkRender();
        job.jsc = jsc;
        job.err = err;
        CommandLine cl = new CommandLine(job);
        cl.setErr(new java.io.PrintWriter(err, true));
        cl.setExecutionExceptionHandler((e, line, parsed) -> {
            if (e instanceof UsageException || e instanceof SceneException) {
                err.println("raja-spark: " + e.getMessage());
                return USAGE;
            }
            err.println("raja-spark: " + e.getMessage());
            return FAILED;
        });
        return cl.execute(args);
    }

    /**
     * The entry point of {@code spark-submit}: runs the job on a context made from the
     * submission's configuration, and exits with the job's code.
     *
     * @param args the arguments
     */
    public static void main(String[] args) {
        int code;
        try (JavaSparkContext jsc = new JavaSparkContext(new SparkConf().setAppName("raja-spark"))) {
            code = run(jsc, System.err, args);
        }
        System.exit(code);
    }

    @Override
    public Integer call() {
        int[] size = usage(() -> RenderArguments.resolution(resolution));
        String sampler = usage(() -> RenderArguments.samplerName(samplerName, diadic, level, threshold != null));
        Configuration hadoop = jsc.hadoopConfiguration();
        Path scene = new Path(scenePath);
        byte[] bytes = readAll(scene, hadoop);
        // the scene is read here, on the driver, before any task: a bad one fails with FILE:LINE:COL
        Scene parsed = RenderSpec.readScene(scenePath, bytes, SparkRender.class.getClassLoader());
        int[] frames = null;
        int frameCount = 1;
        if (frameRange != null) {
            if (!(parsed.getCamera() instanceof CameraPath)) {
                throw new UsageException("--frames needs a scene whose camera is a CameraPath; the camera of " + scenePath
                        + " is a " + parsed.getCamera().getClass().getSimpleName());
            }
            int[] range = usage(() -> RenderArguments.frames(frameRange));
            frameCount = range[1] - range[0] + 1;
            frames = new int[frameCount];
            for (int i = 0; i < frameCount; i++) {
                frames[i] = range[0] + i;
            }
        }
        int parallelism = jsc.defaultParallelism();
        int bands = tiles != null ? tiles
                : Math.max(1, Math.min(size[1], (4 * parallelism + frameCount - 1) / frameCount));
        int taskThreads = threads != null ? threads : jsc.getConf().getInt("spark.task.cpus", 1);
        RenderSpec spec;
        try {
            spec = new RenderSpec(scenePath, bytes, size[0], size[1], depth, exact ? 0 : accuracy, sampler, level(),
                    threshold != null ? threshold : AdaptiveSampler.DEFAULT_THRESHOLD, taskThreads, bands, frames,
                    failFirstAttemptOf);
        } catch (SamplerSettingException e) {
            throw new UsageException(RenderArguments.message(e));
        } catch (IllegalArgumentException e) {
            throw new UsageException(e.getMessage());
        }
        List<Path> outputs = outputs(spec, hadoop, scene);
        render(spec, outputs, hadoop);
        return OK;
    }

    /**
     * Renders the job's tasks and writes each image once all its bands are in. The frames go in
     * batches, one Spark job each, so that no job's results exceed half of
     * {@code spark.driver.maxResultSize} even if the pixels did not compress at all (3 bytes a
     * pixel); with {@code spark.driver.maxResultSize=0} (no limit) all frames are one job.
     */
    private void render(RenderSpec spec, List<Path> outputs, Configuration hadoop) {
        Broadcast<RenderSpec> b = jsc.broadcast(spec);
        int n = spec.getTaskCount();
        List<Integer> ids = new ArrayList<>(n);
        for (int i = 0; i < n; i++) {
            ids.add(i);
        }
        // one task per partition, in frame-major order: frames complete one after the other
        JavaRDD<Integer> tasks = jsc.parallelize(ids, n);
        int width = spec.options().getWidth();
        int height = spec.options().getHeight();
        int[] frames = spec.getFrames();
        long frameBytes = 3L * width * height;
        long maxResult = jsc.sc().conf().getSizeAsBytes("spark.driver.maxResultSize", "1g");
        int batch = maxResult <= 0 ? frames.length
                : (int) Math.max(1, Math.min(frames.length, maxResult / 2 / frameBytes));
        if (batch == 1 && frameBytes > maxResult) {
            err.println("raja-spark: warning: an image of " + width + "x" + height + " may exceed "
                    + "spark.driver.maxResultSize (" + (maxResult >> 20) + " MB) if its pixels compress badly; "
                    + "raise it (e.g. --conf spark.driver.maxResultSize=0)");
        }
        long t0 = System.nanoTime();
        int[] done = {0};
        try {
            for (int first = 0; first < frames.length; first += batch) {
                int last = Math.min(frames.length, first + batch);
                renderBatch(spec, tasks, b, first * spec.getTiles(), last * spec.getTiles(), outputs, hadoop, t0, done);
            }
        } finally {
            b.destroy();
        }
        if (frames.length > 1) {
            err.printf(Locale.ROOT, "raja-spark: %d frames in %.1f s%n", frames.length, (System.nanoTime() - t0) / 1e9);
        }
    }

    /** One Spark job: tasks [from, to), whole frames, each image written as soon as its bands are in. */
    private void renderBatch(RenderSpec spec, JavaRDD<Integer> tasks, Broadcast<RenderSpec> b, int from, int to,
            List<Path> outputs, Configuration hadoop, long t0, int[] done) {
        LinkedBlockingQueue<TileResult> results = new LinkedBlockingQueue<>();
        List<Object> partitions = new ArrayList<>(to - from);
        for (int i = from; i < to; i++) {
            partitions.add(i);
        }
        SimpleFutureAction<BoxedUnit> job = jsc.sc().submitJob(tasks.rdd(), new RenderTile(b),
                JavaConverters.asScalaBuffer(partitions).toSeq(), new Collect(results), new Done());
        String options = spec.optionsFingerprint();
        String version = RenderSpec.libraryVersion();
        int width = spec.options().getWidth();
        int height = spec.options().getHeight();
        int n = spec.getTaskCount();
        Map<Integer, int[]> open = new HashMap<>();
        Map<Integer, Integer> received = new HashMap<>();
        boolean[] seen = new boolean[to - from];
        int got = 0;
        try {
            while (got < to - from) {
                TileResult r = results.poll(200, TimeUnit.MILLISECONDS);
                if (r == null) {
                    if (job.isCompleted()) {
                        job.get(); // throws the job's failure
                        if (results.isEmpty()) {
                            throw new IllegalStateException("the job ended with " + (to - from - got) + " of "
                                    + (to - from) + " tiles missing");
                        }
                    }
                    continue;
                }
                if (r.getTask() < from || r.getTask() >= to || seen[r.getTask() - from]) {
                    continue;
                }
                check(spec, r, options, version);
                seen[r.getTask() - from] = true;
                got++;
                done[0]++;
                int fi = spec.frameIndexOf(r.getTask());
                int[] image = open.computeIfAbsent(fi, k -> new int[width * height]);
                r.copyInto(image, width);
                if (received.merge(fi, 1, Integer::sum) == spec.getTiles()) {
                    open.remove(fi);
                    received.remove(fi);
                    write(image, width, height, outputs.get(fi), hadoop);
                    err.printf(Locale.ROOT, "raja-spark: %s (%d of %d tasks, %.1f s)%n", outputs.get(fi), done[0], n,
                            (System.nanoTime() - t0) / 1e9);
                }
            }
            job.get();
        } catch (InterruptedException e) {
            job.cancel();
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted", e);
        } catch (SparkException e) {
            throw new RenderFailedException(describeFailure(spec, e), e);
        } catch (RuntimeException e) {
            if (!job.isCompleted()) {
                job.cancel();
            }
            throw e;
        }
    }

    /** Checks a tile's fingerprint against the driver's: same scene bytes, options and library version. */
    private static void check(RenderSpec spec, TileResult r, String options, String version) {
        String what = RenderTile.describe(spec, r.getTask());
        if (!r.getSceneSha256().equals(spec.getSceneSha256())) {
            throw new IllegalStateException(what + " was rendered from other scene bytes (sha256:"
                    + r.getSceneSha256() + ", not sha256:" + spec.getSceneSha256() + ")");
        }
        if (!r.getOptions().equals(options)) {
            throw new IllegalStateException(what + " was rendered with other options (" + r.getOptions() + ", not "
                    + options + ")");
        }
        if (!r.getVersion().equals(version)) {
            throw new IllegalStateException(what + " was rendered by Raja " + r.getVersion() + ", the driver has Raja "
                    + version + ": ship one raja jar to the whole job");
        }
        if (r.getFrame() != spec.getFrames()[spec.frameIndexOf(r.getTask())]) {
            throw new IllegalStateException(what + " came back as frame " + r.getFrame());
        }
        if (!r.getWindow().equals(spec.band(r.getTile()))) {
            throw new IllegalStateException(what + " came back as window " + r.getWindow());
        }
    }

    private static final Pattern LOST_TASK = Pattern.compile("Task (\\d+) in stage \\S+ failed (\\d+) times");

    /** @return which task failed, how often, and why, from a job's failure */
    static String describeFailure(RenderSpec spec, Throwable failure) {
        // the scheduler's "Task N in stage S failed K times" is a cause of awaitResult's exception
        String m = String.valueOf(failure.getMessage());
        Matcher lost = null;
        for (Throwable t = failure; t != null; t = t.getCause()) {
            Matcher x = LOST_TASK.matcher(String.valueOf(t.getMessage()));
            if (x.find()) {
                m = t.getMessage();
                lost = x;
                break;
            }
        }
        String cause = null;
        for (Throwable t = failure; t != null && cause == null; t = t.getCause()) {
            if (t instanceof TileFailedException) {
                cause = t.getMessage();
            }
        }
        if (cause == null) {
            int k = m.indexOf(TileFailedException.class.getName() + ": ");
            if (k >= 0) {
                cause = m.substring(k + TileFailedException.class.getName().length() + 2).lines().findFirst().orElse("");
            }
        }
        StringBuilder s = new StringBuilder("the render failed: ");
        if (lost != null) {
            int task = Integer.parseInt(lost.group(1));
            String what = task < spec.getTaskCount() ? RenderTile.describe(spec, task) : "task " + task;
            s.append(what).append(" failed ").append(lost.group(2)).append("1".equals(lost.group(2)) ? " time" : " times");
            if (cause != null && cause.startsWith(what + " failed: ")) {
                cause = cause.substring(what.length() + " failed: ".length());
            }
            s.append(", the last with: ");
        }
        s.append(cause != null ? cause : m.lines().findFirst().orElse(m));
        s.append("; no image of its frame was written");
        return s.toString();
    }

    /** Encodes and writes an image: to a temporary file beside the output, renamed into place. */
    static void write(int[] rgb, int width, int height, Path out, Configuration hadoop) {
        // an image of TYPE_INT_RGB over the pixels themselves: no copy of a large image
        java.awt.image.DirectColorModel cm = new java.awt.image.DirectColorModel(24, 0xff0000, 0xff00, 0xff);
        java.awt.image.WritableRaster raster = java.awt.image.Raster.createPackedRaster(
                new java.awt.image.DataBufferInt(rgb, rgb.length), width, height, width, cm.getMasks(), null);
        BufferedImage image = new BufferedImage(cm, raster, false, null);
        if (image.getType() != BufferedImage.TYPE_INT_RGB) {
            throw new IllegalStateException("not an RGB image: " + image.getType());
        }
        // raja render's encoding of the same pixels (an 8-bit PNG without text entries)
        byte[] png = ImageEncoder.encodePng(image, Map.of());
        writeAtomically(png, out, hadoop);
    }

    /**
     * Writes bytes to a Hadoop path through a temporary file in the same directory, renamed
     * over the target (which is deleted first where rename does not replace, as on HDFS).
     * Checksum side files ({@code .crc}) of the local file system are not written.
     *
     * @param bytes the content
     * @param target the target
     * @param hadoop the configuration
     * @throws UncheckedIOException {@code cannot write OUT: REASON}, leaving no temporary file
     */
    public static void writeAtomically(byte[] bytes, Path target, Configuration hadoop) {
        try (FileSystem fs = FileSystem.newInstance(target.toUri(), hadoop)) {
            Path out = fs.makeQualified(target); // a relative name has a parent once qualified
            Path tmp = new Path(out.getParent(), "." + out.getName() + ".raja-" + UUID.randomUUID() + ".tmp");
            fs.setWriteChecksum(false);
            try {
                try (FSDataOutputStream s = fs.create(tmp, false)) {
                    s.write(bytes);
                }
                if (fs.exists(out)) {
                    if (fs.getFileStatus(out).isDirectory()) {
                        throw new IOException("is a directory");
                    }
                    fs.delete(out, false);
                }
                if (!fs.rename(tmp, out)) {
                    throw new IOException("cannot rename " + tmp + " to it");
                }
            } catch (IOException | RuntimeException e) {
                try {
                    fs.delete(tmp, false);
                } catch (IOException ignored) {
                    // the first failure is the one to tell
                }
                throw e;
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write " + target + ": " + e.getMessage(), e);
        }
    }

    /** The outputs, one per frame, each checked: its directory exists, it is not a directory nor the scene. */
    private List<Path> outputs(RenderSpec spec, Configuration hadoop, Path scene) {
        List<Path> outs = new ArrayList<>();
        java.util.Set<String> names = new java.util.HashSet<>();
        for (int f : spec.getFrames()) {
            String name = spec.isAnimation() ? usage(() -> RenderArguments.frameName(output, f)) : output;
            if (!names.add(name)) {
                throw new UsageException("-o " + output + " names frame " + f + " as another frame: give a pattern with "
                        + "one %d conversion, e.g. frame-%04d.png");
            }
            outs.add(new Path(name));
        }
        try (FileSystem fs = FileSystem.newInstance(outs.get(0).toUri(), hadoop)) {
            Path sceneQualified = fs.makeQualified(scene);
            java.util.Set<Path> dirs = new java.util.HashSet<>();
            for (Path p : outs) {
                Path q = fs.makeQualified(p);
                if (q.equals(sceneQualified)) {
                    throw new UsageException("refusing to write the image over the scene file " + scenePath);
                }
                if (fs.exists(q) && fs.getFileStatus(q).isDirectory()) {
                    throw new UsageException("cannot write " + p + ": is a directory");
                }
                Path dir = q.getParent();
                if (dir != null && dirs.add(dir)) {
                    FileStatus st;
                    try {
                        st = fs.getFileStatus(dir);
                    } catch (java.io.FileNotFoundException e) {
                        throw new UsageException("cannot write " + p + ": no such directory " + dir);
                    }
                    if (!st.isDirectory()) {
                        throw new UsageException("cannot write " + p + ": " + dir + " is not a directory");
                    }
                }
            }
        } catch (IOException e) {
            throw new UsageException("cannot write " + output + ": " + e.getMessage());
        }
        return outs;
    }

    private static byte[] readAll(Path p, Configuration hadoop) {
        try (FileSystem fs = FileSystem.newInstance(p.toUri(), hadoop); InputStream in = fs.open(p)) {
            return in.readAllBytes();
        } catch (java.io.FileNotFoundException e) {
            throw new UsageException("cannot read " + p + ": no such file");
        } catch (IOException e) {
            throw new UsageException("cannot read " + p + ": " + e.getMessage());
        }
    }

    private int level() {
        return level == null ? 0 : level;
    }

    /** The value of a parse of {@link RenderArguments}, its refusal a usage error. */
    private static <T> T usage(java.util.function.Supplier<T> parse) {
        try {
            return parse.get();
        } catch (org.raja.InvalidArgumentException e) {
            throw new UsageException(e.getMessage());
        }
    }

    /** A usage error: exit 2 with its message. */
    static final class UsageException extends IllegalArgumentException {
        private static final long serialVersionUID = 1L;

        UsageException(String message) {
            super(message);
        }
    }

    /** Hands each finished task's tile to the driver's loop (runs on Spark's scheduler thread). */
    private static final class Collect extends AbstractFunction2<Object, TileResult, BoxedUnit> {
        private final LinkedBlockingQueue<TileResult> results;

        Collect(LinkedBlockingQueue<TileResult> results) {
            this.results = results;
        }

        @Override
        public BoxedUnit apply(Object partition, TileResult r) {
            results.add(r);
            return BoxedUnit.UNIT;
        }
    }

    /** The job's value once every task is done: nothing. */
    private static final class Done extends AbstractFunction0<BoxedUnit> {
        @Override
        public BoxedUnit apply() {
            return BoxedUnit.UNIT;
        }
    }

    static {
        // Renderer is used on executors; named here so that the driver's class path is checked at once
        Renderer.class.getName();
    }
}
