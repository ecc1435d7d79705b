package org.raja.bench;

import java.nio.file.Path;
import java.util.Random;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import org.raja.Point3D;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.form.BasicForm;
import org.raja.form.Cone;
import org.raja.form.Cylinder;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.intersection.Hit;
import org.raja.io.SceneReader;
import org.raja.renderer.AdvancedRayTracer;
import org.raja.renderer.TraceContext;
import org.raja.scene.Camera;
import org.raja.scene.Scene;

/**
 * The kernels of the tracer: a ray against each basic form, a ray against an aggregate,
 * and the shading of a primary ray. Run with {@code scripts/jmh.sh} (add {@code -prof gc}
 * to see the allocation per operation).
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(1)
public class KernelBenchmark {
    private static final int RAYS = 1024;

    /** The form a ray is intersected with. */
    @Param({"plane", "sphere", "cylinder", "cone"})
    public String form;

    private BasicForm basic;
    private Ray[] rays;
    private double[] roots;
    private int next;

    private Scene transparency;
    private AdvancedRayTracer tracer;
    private TraceContext context;
    private Ray[] primary;
    private double[] acc;
    private Hit hit;

    /** Builds the forms, the rays and the scene. */
    @Setup
    public void setUp() {
        switch (form) {
            case "plane":
                basic = new Plane(new Point3D(0, 0, -1), new Vector3D(0.1, 0.2, 1));
                break;
            case "sphere":
                basic = new Sphere(new Point3D(0, 0, 0), 1);
                break;
            case "cylinder":
                basic = new Cylinder(new Point3D(0, 0, 0), new Vector3D(0.2, 0.1, 1), 1);
                break;
            default:
                basic = new Cone(new Point3D(0, 0, 1), new Vector3D(0, 0.1, 1), 0.4);
                break;
        }
        Random r = new Random(1);
        rays = new Ray[RAYS];
        for (int i = 0; i < RAYS; i++) {
            Point3D o = new Point3D(-5 + r.nextGaussian() * 0.1, r.nextGaussian(), r.nextGaussian());
            rays[i] = new Ray(o, new Vector3D(5, r.nextGaussian(), r.nextGaussian()));
        }
        roots = new double[4];
        Path shared = Path.of(System.getProperty("raja.shared", "../shared"));
        transparency = SceneReader.standard().read(shared.resolve("scenes/original/transparency.raj"));
        tracer = new AdvancedRayTracer(transparency.getWorld(), 5, 1);
        context = new TraceContext();
        Camera camera = transparency.getCamera();
        primary = new Ray[RAYS];
        for (int i = 0; i < RAYS; i++) {
            primary[i] = camera.ray(r.nextDouble(), r.nextDouble());
        }
        acc = new double[3];
        hit = new Hit();
    }

    /** @return the number of crossings of one ray with the form (acne-corrected) */
    @Benchmark
    public int rayAgainstForm() {
        Ray ray = rays[next++ & (RAYS - 1)];
        return basic.intersections(ray, Double.POSITIVE_INFINITY, roots);
    }

    /** @return whether a primary ray of transparency.raj hits its aggregate (phase one only) */
    @Benchmark
    @org.openjdk.jmh.annotations.Fork(value = 1)
    public boolean rayAgainstAggregate() {
        Ray ray = primary[next++ & (RAYS - 1)];
        return transparency.getWorld().getSolid().nearestHit(ray, Double.POSITIVE_INFINITY, context.getState(), hit);
    }

    /** @return the red channel of a primary ray of transparency.raj, fully shaded to depth 5 */
    @Benchmark
    public double shadePrimaryRay() {
        Ray ray = primary[next++ & (RAYS - 1)];
        acc[0] = 0;
        acc[1] = 0;
        acc[2] = 0;
        tracer.trace(ray, context, acc);
        return acc[0];
    }
}
