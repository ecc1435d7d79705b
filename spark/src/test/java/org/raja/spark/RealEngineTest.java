package org.raja.spark;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.File;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import org.apache.spark.SparkConf;
import org.apache.spark.Success$;
import org.apache.spark.api.java.JavaSparkContext;
import org.apache.spark.scheduler.SparkListener;
import org.apache.spark.scheduler.SparkListenerJobStart;
import org.apache.spark.scheduler.SparkListenerTaskEnd;
import org.apache.spark.scheduler.SparkListenerTaskStart;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Nested;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInstance;
import org.junit.jupiter.api.io.TempDir;
import org.raja.image.ImageEncoder;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.renderer.Samplers;
import org.raja.scene.CameraPath;
import org.raja.scene.Scene;

/**
 * The job on the real engine: in {@code local[2,4]} (two task threads, four attempts a task)
 * and in {@code local-cluster[2,1,1024]} (a master and two workers in this JVM, whose
 * executors are JVMs of their own: tasks and tiles are serialised and classes loaded as on a
 * cluster). The images are compared byte for byte with a render of the library in this JVM
 * (and, once, with the PNG of {@code raja render} itself, the library's executable jar).
 */
class RealEngineTest {
    static final Path SCENES = Path.of(System.getProperty("raja.scenes", "../scenes"));

    /** The PNG the library writes on one machine for these options: raja render's file. */
    static byte[] oneMachine(Path scene, RenderOptions o) throws IOException {
        Scene s = RenderSpec.readScene(scene.toString(), Files.readAllBytes(scene), RealEngineTest.class.getClassLoader());
        return ImageEncoder.encodePng(new Renderer(o).render(s), Map.of());
    }

    /** The PNG of frame f of a scene with a camera path, rendered by the library here. */
    static byte[] oneMachineFrame(Path scene, RenderOptions o, int f) throws IOException {
        Scene s = RenderSpec.readScene(scene.toString(), Files.readAllBytes(scene), RealEngineTest.class.getClassLoader());
        Scene frame = new Scene(s.getWorld(), ((CameraPath) s.getCamera()).at(f));
        return ImageEncoder.encodePng(new Renderer(o).render(frame), Map.of());
    }

    static int run(JavaSparkContext jsc, ByteArrayOutputStream err, String... args) {
        PrintStream p = new PrintStream(err, true, StandardCharsets.UTF_8);
        return SparkRender.run(jsc, p, args);
    }

    /** Counts the tasks started and failed, and the jobs. */
    static final class Counts extends SparkListener {
        final AtomicInteger jobs = new AtomicInteger();
        final AtomicInteger started = new AtomicInteger();
        final AtomicInteger failed = new AtomicInteger();

        @Override
        public void onJobStart(SparkListenerJobStart e) {
            jobs.incrementAndGet();
        }

        @Override
        public void onTaskStart(SparkListenerTaskStart e) {
            started.incrementAndGet();
        }

        @Override
        public void onTaskEnd(SparkListenerTaskEnd e) {
            if (e.reason() != Success$.MODULE$) {
                failed.incrementAndGet();
            }
        }

        void reset() {
            jobs.set(0);
            started.set(0);
            failed.set(0);
        }
    }

    /** Waits until the listener bus has told the listener everything posted so far. */
    static void drain(JavaSparkContext jsc) {
        try {
            jsc.sc().listenerBus().waitUntilEmpty(TimeUnit.SECONDS.toMillis(30));
        } catch (Exception e) {
            throw new IllegalStateException(e);
        }
    }

    static List<String> leftovers(Path dir) throws IOException {
        List<String> names = new ArrayList<>();
        try (var s = Files.list(dir)) {
            s.forEach(p -> names.add(p.getFileName().toString()));
        }
        names.removeIf(n -> !n.startsWith(".") && !n.endsWith(".tmp") && !n.endsWith(".crc"));
        return names;
    }

    @Nested
    @TestInstance(TestInstance.Lifecycle.PER_CLASS)
    class Local {
        JavaSparkContext jsc;
        final Counts counts = new Counts();

        @BeforeAll
        void start() {
            jsc = new JavaSparkContext(new SparkConf().setMaster("local[2,4]").setAppName("raja-local")
                    .set("spark.ui.enabled", "false").set("spark.driver.host", "127.0.0.1"));
            jsc.sc().addSparkListener(counts);
        }

        @AfterAll
        void stop() {
            jsc.stop();
        }

        @Test
        void tilesMakeTheImageOfRajaRender(@TempDir Path dir) throws Exception {
            Path scene = SCENES.resolve("nested-glass.raj");
            Path out = dir.resolve("spark.png");
            ByteArrayOutputStream err = new ByteArrayOutputStream();
            assertEquals(0, run(jsc, err, scene.toString(), "-r", "96x72", "--tiles", "5", "-o", out.toString()), err::toString);
            RenderOptions o = RenderOptions.recommended().toBuilder().size(96, 72).build();
            assertArrayEquals(oneMachine(scene, o), Files.readAllBytes(out));
            assertEquals(List.of(), leftovers(dir));

            // and the file of raja render itself, from the library's executable jar
            Path cli = dir.resolve("cli.png");
            Process p = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(), "-jar",
                    System.getProperty("raja.cli.jar"), "render", scene.toString(), "-q", "-r", "96x72", "-o",
                    cli.toString()).redirectErrorStream(true).redirectOutput(dir.resolve("cli.log").toFile()).start();
            assertTrue(p.waitFor(120, TimeUnit.SECONDS));
            assertEquals(0, p.exitValue(), () -> read(dir.resolve("cli.log")));
            assertArrayEquals(Files.readAllBytes(cli), Files.readAllBytes(out));
        }

        @Test
        void otherSamplersAndOddBands(@TempDir Path dir) throws Exception {
            Path scene = SCENES.resolve("csg-showcase.raj");
            Path out = dir.resolve("grid.png");
            ByteArrayOutputStream err = new ByteArrayOutputStream();
            assertEquals(0, run(jsc, err, scene.toString(), "-r", "61x47", "-a", "3", "-d", "5", "--tiles", "7", "-o",
                    out.toString()), err::toString);
            RenderOptions o = RenderOptions.builder().size(61, 47).depth(5).sampler(Samplers.parse("grid", 3, 0.1)).build();
            assertArrayEquals(oneMachine(scene, o), Files.readAllBytes(out));
        }

        @Test
        void aFailedAttemptIsRetriedWithTheSameBytes(@TempDir Path dir) throws Exception {
            Path scene = SCENES.resolve("nested-glass.raj");
            Path out = dir.resolve("retried.png");
            counts.reset();
            ByteArrayOutputStream err = new ByteArrayOutputStream();
            assertEquals(0, run(jsc, err, scene.toString(), "-r", "80x60", "--tiles", "4", "--fail-first-attempt-of", "2",
                    "-o", out.toString()), err::toString);
            drain(jsc);
            assertEquals(1, counts.failed.get(), "one failed attempt");
            assertEquals(5, counts.started.get(), "4 tasks and one retry");
            assertArrayEquals(oneMachine(scene, RenderOptions.recommended().toBuilder().size(80, 60).build()),
                    Files.readAllBytes(out));
            assertEquals(List.of(), leftovers(dir));
        }

        @Test
        void aBadSceneFailsOnTheDriverBeforeAnyTask(@TempDir Path dir) throws Exception {
            Path scene = dir.resolve("bad.raj");
            Files.writeString(scene, "Scene {\n  world = World {\n    solid = Spere { }\n  }\n}\n");
            counts.reset();
            ByteArrayOutputStream err = new ByteArrayOutputStream();
            assertEquals(2, run(jsc, err, scene.toString(), "-o", dir.resolve("bad.png").toString()));
            drain(jsc);
            String m = err.toString(StandardCharsets.UTF_8);
            assertTrue(m.startsWith("raja-spark: " + scene + ":3:"), m);
            assertEquals(0, counts.jobs.get(), "no job");
            assertEquals(0, counts.started.get(), "no task");
            assertFalse(Files.exists(dir.resolve("bad.png")));
        }

        @Test
        void aFailedJobNamesTheTaskAndWritesNothing(@TempDir Path dir) throws Exception {
            // in local[N] without retries (one attempt a task), the hook fails the job
            JavaSparkContext saved = jsc;
            jsc.stop();
            try (JavaSparkContext once = new JavaSparkContext(new SparkConf().setMaster("local[2]")
                    .setAppName("raja-once").set("spark.ui.enabled", "false").set("spark.driver.host", "127.0.0.1"))) {
                Path scene = SCENES.resolve("nested-glass.raj");
                ByteArrayOutputStream err = new ByteArrayOutputStream();
                assertEquals(1, run(once, err, scene.toString(), "-r", "40x30", "--tiles", "3", "--fail-first-attempt-of",
                        "1", "-o", dir.resolve("failed.png").toString()));
                String m = err.toString(StandardCharsets.UTF_8);
                assertTrue(m.equals("raja-spark: the render failed: task 1: tile 1/3 (rows 10-19) failed 1 time, "
                        + "the last with: java.lang.IllegalStateException: test hook: attempt 0 of task 1 fails; no image "
                        + "of its frame was written\n"), m);
                assertEquals(List.of(), leftovers(dir));
                assertFalse(Files.exists(dir.resolve("failed.png")));
            } finally {
                assertTrue(saved.sc().isStopped());
                start();
            }
        }

        @Test
        void framesNeedACameraPath(@TempDir Path dir) {
            ByteArrayOutputStream err = new ByteArrayOutputStream();
            assertEquals(2, run(jsc, err, SCENES.resolve("nested-glass.raj").toString(), "--frames", "0..3", "-o",
                    dir.resolve("f-%02d.png").toString()));
            assertTrue(err.toString().contains("--frames needs a scene whose camera is a CameraPath"), err::toString);
            err.reset();
            assertEquals(2, run(jsc, err, SCENES.resolve("turn.raj").toString(), "--frames", "0..3", "-o",
                    dir.resolve("same.png").toString()));
            assertTrue(err.toString().contains("names frame 1 as another frame"), err::toString);
        }

        @Test
        void usageErrorsBeforeAnyTask(@TempDir Path dir) {
            Path scene = SCENES.resolve("nested-glass.raj");
            ByteArrayOutputStream err = new ByteArrayOutputStream();
            assertEquals(2, run(jsc, err, scene.toString(), "-r", "10x0", "-o", dir.resolve("a.png").toString()));
            assertTrue(err.toString().contains("invalid value for -r"), err::toString);
            err.reset();
            assertEquals(2, run(jsc, err, scene.toString(), "-o", dir.resolve("no/such/dir/a.png").toString()));
            assertTrue(err.toString().contains("no such directory"), err::toString);
            err.reset();
            assertEquals(2, run(jsc, err, scene.toString(), "--sampler", "basic", "-a", "3", "-o", dir.resolve("a.png")
                    .toString()));
            assertTrue(err.toString().contains("drop -a 3"), err::toString);
        }
    }

    /**
     * local-cluster mode: a standalone master and two workers in this JVM, each worker
     * launching an executor JVM (from SPARK_HOME, an empty directory here, with this test's
     * class path as the executors' extra class path).
     */
    @Nested
    @TestInstance(TestInstance.Lifecycle.PER_CLASS)
    class LocalCluster {
        JavaSparkContext jsc;
        final Counts counts = new Counts();

        @BeforeAll
        void start() throws IOException {
            String home = System.getenv("SPARK_HOME");
            Files.createDirectories(Path.of(home, "jars"));
            String cp = System.getProperty("surefire.test.class.path", System.getProperty("java.class.path"));
            jsc = new JavaSparkContext(new SparkConf().setMaster("local-cluster[2,1,1024]").setAppName("raja-cluster")
                    .set("spark.ui.enabled", "false").set("spark.driver.host", "127.0.0.1")
                    .set("spark.executor.extraClassPath", cp).set("spark.executor.memory", "512m")
                    .set("spark.executor.extraJavaOptions", "-Xss16m"));
            jsc.sc().addSparkListener(counts);
        }

        @AfterAll
        void stop() {
            if (jsc != null) {
                jsc.stop();
            }
        }

        @Test
        void executorsInTheirOwnJvmsMakeTheSameBytes(@TempDir Path dir) throws Exception {
            Path scene = SCENES.resolve("nested-glass.raj");
            Path out = dir.resolve("cluster.png");
            counts.reset();
            ByteArrayOutputStream err = new ByteArrayOutputStream();
            assertEquals(0, run(jsc, err, scene.toString(), "-r", "96x72", "--tiles", "6", "--fail-first-attempt-of", "4",
                    "-o", out.toString()), err::toString);
            drain(jsc);
            assertArrayEquals(oneMachine(scene, RenderOptions.recommended().toBuilder().size(96, 72).build()),
                    Files.readAllBytes(out));
            assertEquals(1, counts.failed.get(), "attempt 0 of task 4 failed, and was retried");
            assertEquals(List.of(), leftovers(dir));
        }

        @Test
        void framesTimesTilesMakeTheFramesOfOneMachine(@TempDir Path dir) throws Exception {
            Path scene = SCENES.resolve("turn.raj");
            ByteArrayOutputStream err = new ByteArrayOutputStream();
            assertEquals(0, run(jsc, err, scene.toString(), "-r", "48x36", "-a", "1", "-d", "4", "--frames", "9..12",
                    "--tiles", "2", "-o", dir.resolve("frame-%04d.png").toString()), err::toString);
            RenderOptions o = RenderOptions.builder().size(48, 36).depth(4).build();
            for (int f = 9; f <= 12; f++) {
                assertArrayEquals(oneMachineFrame(scene, o, f),
                        Files.readAllBytes(dir.resolve(String.format("frame-%04d.png", f))), "frame " + f);
            }
            try (var files = Files.list(dir)) {
                assertEquals(4, files.count(), "four frames and nothing else");
            }
        }
    }

    static String read(Path p) {
        try {
            return Files.readString(p);
        } catch (IOException e) {
            return e.toString();
        }
    }

    static {
        // quieter logs: Spark's log4j2 defaults print every task at INFO
        System.setProperty("log4j2.level", "WARN");
        new File("target").mkdirs();
    }
}
