package org.raja.form;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Random;
import org.raja.Point3D;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.golden.ImageMetrics;
import org.raja.io.ObjectType;
import org.raja.io.SceneReader;
import org.raja.io.SceneRegistry;
import org.raja.math.QuarticSolver;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.scene.Scene;
import org.raja.shape.Bounds;

/**
 * The figures of the solver comparison in {@code docs/extending.md} (not a test, nor JMH:
 * run it by hand, from the project directory):
 *
 * <pre>
 * scripts/jmh.sh --main org.raja.form.TorusSolverBenchmark [W H RUNS]
 * </pre>
 *
 * <ul>
 * <li>speed: {@code scenes/torus.raj} rendered at W x H (default 400 x 300) with each solver
 *     (every torus overridden), in one JVM, after two warm-up renders each; the median of
 *     RUNS (default 5) alternated runs; and the time of one {@code roots} call on lines
 *     that hit the torus, median of 5 batches;</li>
 * <li>accuracy: max |t - t_ref| over random lines against the 100-digit reference, in units
 *     of R and relative to t; the PSNR of each render against the other and against a
 *     reference render whose tori take their crossings from the 100-digit reference
 *     ({@link ReferenceTorus}).</li>
 * </ul>
 */
public final class TorusSolverBenchmark {
    private TorusSolverBenchmark() {
    }

    /**
     * A torus whose crossings come from {@link TorusReference} (Laguerre, then 100-digit
     * Newton); from its own surface it drops the exact root nearest 0. Slow: reference only.
     */
    static final class ReferenceTorus extends BasicForm {
        final Torus torus;

        ReferenceTorus(Torus torus) {
            this.torus = torus;
        }

        @Override
        public int maxRoots() {
            return 4;
        }

        @Override
        public Bounds bounds() {
            return torus.bounds();
        }

        private static int all(TorusReference.Roots r, double[] out) {
            double[] t = new double[r.simple.length + 2 * r.touching.length];
            System.arraycopy(r.simple, 0, t, 0, r.simple.length);
            for (int i = 0; i < r.touching.length; i++) {
                t[r.simple.length + 2 * i] = r.touching[i];
                t[r.simple.length + 2 * i + 1] = r.touching[i];
            }
            Arrays.sort(t);
            int n = Math.min(4, t.length);
            System.arraycopy(t, 0, out, 0, n);
            return n;
        }

        @Override
        public int roots(double ox, double oy, double oz, double dx, double dy, double dz, double[] out) {
            double[] quick = new double[4];
            if (torus.roots(ox, oy, oz, dx, dy, dz, quick) == 0 && missesWidely(ox, oy, oz, dx, dy, dz)) {
                return 0;
            }
            return all(TorusReference.crossings(torus, new Point3D(ox, oy, oz), new Vector3D(dx, dy, dz)), out);
        }

        /** The line passes more than 1% of R outside the bounding sphere: no crossing. */
        private boolean missesWidely(double ox, double oy, double oz, double dx, double dy, double dz) {
            Point3D c = torus.getCenter();
            double fx = ox - c.getX();
            double fy = oy - c.getY();
            double fz = oz - c.getZ();
            double b = fx * dx + fy * dy + fz * dz;
            double px = fx - b * dx;
            double py = fy - b * dy;
            double pz = fz - b * dz;
            double reach = 1.01 * (torus.getMajorRadius() + torus.getMinorRadius());
            return px * px + py * py + pz * pz > reach * reach;
        }

        @Override
        protected int rootsFromOwnSurface(Ray ray, double[] out) {
            Point3D o = ray.getOrigin();
            double[] t = new double[4];
            int n = all(TorusReference.crossings(torus, o, ray.getDirection()), t);
            int start = -1;
            for (int i = 0; i < n; i++) {
                if (start < 0 || Math.abs(t[i]) < Math.abs(t[start])) {
                    start = i;
                }
            }
            int k = 0;
            for (int i = 0; i < n; i++) {
                if (i != start) {
                    out[k++] = t[i];
                }
            }
            return k;
        }

        @Override
        public Vector3D normal(double x, double y, double z) {
            return torus.normal(x, y, z);
        }

        @Override
        protected boolean closedContains(double x, double y, double z) {
            return torus.closedContains(x, y, z);
        }

        @Override
        protected boolean openContains(double x, double y, double z) {
            return torus.openContains(x, y, z);
        }
    }

    private static final ObjectType<ReferenceTorus> REFERENCE = ObjectType.builder("bench.ReferenceTorus",
            ReferenceTorus.class).fields("center", "axis", "majorRadius", "minorRadius", "solver")
            .reader(r -> new ReferenceTorus(new Torus(r.point("center"), r.vector("axis"), r.number("majorRadius"),
                    r.number("minorRadius"))))
            .build();

    private static double median(List<Double> v) {
        List<Double> s = new ArrayList<>(v);
        s.sort(null);
        return s.get(s.size() / 2);
    }

    /**
     * @param args optional width, height and number of timed runs
     * @throws Exception when the scene cannot be read or an image written
     */
    public static void main(String[] args) throws Exception {
        int w = args.length > 0 ? Integer.parseInt(args[0]) : 400;
        int h = args.length > 1 ? Integer.parseInt(args[1]) : 300;
        int runs = args.length > 2 ? Integer.parseInt(args[2]) : 5;
        Path file = Path.of("scenes", "torus.raj");
        Renderer renderer = new Renderer(RenderOptions.builder().size(w, h).build());
        QuarticSolver[] solvers = QuarticSolver.values();
        Scene[] scenes = new Scene[solvers.length];
        BufferedImage[] images = new BufferedImage[solvers.length];
        List<List<Double>> times = new ArrayList<>();
        for (int i = 0; i < solvers.length; i++) {
            scenes[i] = new SceneReader(SceneRegistry.standard().withTorusSolver(solvers[i])).read(file);
            times.add(new ArrayList<>());
            for (int k = 0; k < 2; k++) {
                images[i] = renderer.render(scenes[i]); // warm-up
            }
        }
        for (int run = 0; run < runs; run++) {
            for (int i = 0; i < solvers.length; i++) {
                long t0 = System.nanoTime();
                images[i] = renderer.render(scenes[i]);
                times.get(i).add((System.nanoTime() - t0) / 1e9);
            }
        }
        System.out.printf(Locale.ROOT, "scenes/torus.raj %dx%d, %d threads, median of %d runs:%n", w, h,
                renderer.getOptions().getThreads(), runs);
        for (int i = 0; i < solvers.length; i++) {
            System.out.printf(Locale.ROOT, "  %-6s %.3f s   (runs: %s)%n", solvers[i].id(), median(times.get(i)),
                    times.get(i));
        }
        microbenchmark();
        accuracy();
        System.out.printf(Locale.ROOT, "PSNR fast vs robust: %s%n", db(ImageMetrics.filteredPsnr(images[0], images[1])));
        System.out.printf(Locale.ROOT, "max channel difference fast vs robust: %d/255%n",
                ImageMetrics.maxDifference(images[0], images[1]));
        long t0 = System.nanoTime();
        String text = Files.readString(file).replace("form = Torus {", "form = bench.ReferenceTorus {");
        Scene ref = new SceneReader(SceneRegistry.standard().with(REFERENCE)).read(text, "reference.raj");
        BufferedImage reference = renderer.render(ref);
        System.out.printf(Locale.ROOT, "reference render (100-digit crossings): %.1f s%n", (System.nanoTime() - t0) / 1e9);
        for (int i = 0; i < solvers.length; i++) {
            System.out.printf(Locale.ROOT, "  %-6s vs reference: PSNR %s, neighbourhood mismatch %.4f%%, max diff %d/255%n",
                    solvers[i].id(), db(ImageMetrics.filteredPsnr(reference, images[i])),
                    100 * ImageMetrics.neighbourhoodMismatch(reference, images[i], ImageMetrics.NEIGHBOURHOOD_TOLERANCE),
                    ImageMetrics.maxDifference(reference, images[i]));
        }
    }

    private static String db(double p) {
        return Double.isInfinite(p) ? "identical (inf dB)" : String.format(Locale.ROOT, "%.1f dB", p);
    }

    /** Lines that meet a torus (R = 1, r = 0.35), ns per roots() call, median of 5 batches. */
    private static void microbenchmark() {
        Random rnd = new Random(1);
        int n = 20_000;
        double[][] lines = new double[n][];
        Torus probe = new Torus(Point3D.ORIGIN, new Vector3D(0.3, 0.2, 1), 1, 0.35);
        int k = 0;
        double[] out = new double[4];
        while (k < n) {
            Vector3D u = new Vector3D(rnd.nextGaussian(), rnd.nextGaussian(), rnd.nextGaussian()).normalize();
            Point3D o = Point3D.ORIGIN.add(4, u);
            Vector3D v = new Vector3D(rnd.nextGaussian(), rnd.nextGaussian(), rnd.nextGaussian()).normalize();
            Vector3D d = Point3D.ORIGIN.add(1.3 * rnd.nextDouble(), v).subtract(o).normalize();
            if (probe.roots(o.getX(), o.getY(), o.getZ(), d.getX(), d.getY(), d.getZ(), out) > 0) {
                lines[k++] = new double[] {o.getX(), o.getY(), o.getZ(), d.getX(), d.getY(), d.getZ()};
            }
        }
        System.out.println("one roots() call on a line that meets the torus, median of 5 batches of " + n + ":");
        for (QuarticSolver s : QuarticSolver.values()) {
            Torus t = probe.withSolver(s);
            List<Double> ns = new ArrayList<>();
            long sink = 0;
            for (int batch = 0; batch < 15; batch++) {
                long t0 = System.nanoTime();
                for (double[] l : lines) {
                    sink += t.roots(l[0], l[1], l[2], l[3], l[4], l[5], out);
                }
                if (batch >= 10) {
                    ns.add((System.nanoTime() - t0) / (double) n);
                }
            }
            System.out.printf(Locale.ROOT, "  %-6s %.0f ns   (%d)%n", s.id(), median(ns), sink);
        }
    }

    /** Max |t - t_ref| over random lines (the set of TorusTest) and over grazing ones. */
    private static void accuracy() {
        for (QuarticSolver s : QuarticSolver.values()) {
            Random rnd = new Random(11);
            double perR = 0;
            double perT = 0;
            int count = 0;
            for (int i = 0; i < 3000; i++) {
                double scale = Math.pow(10, rnd.nextInt(9) - 4);
                Point3D c = new Point3D(scale * rnd.nextGaussian(), scale * rnd.nextGaussian(), scale * rnd.nextGaussian());
                double bigR = scale * (0.5 + rnd.nextDouble());
                double r = bigR * (0.02 + 0.95 * rnd.nextDouble());
                Torus t = new Torus(c, new Vector3D(rnd.nextGaussian(), rnd.nextGaussian(), rnd.nextGaussian()), bigR, r,
                        s);
                Point3D o = c.add(3 * (bigR + r), new Vector3D(rnd.nextGaussian(), rnd.nextGaussian(),
                        rnd.nextGaussian()).normalize());
                Vector3D d = c.add((bigR + r) * rnd.nextDouble(), new Vector3D(rnd.nextGaussian(), rnd.nextGaussian(),
                        rnd.nextGaussian()).normalize()).subtract(o).normalize();
                TorusReference.Roots ref = TorusReference.crossings(t, o, d);
                if (ref.touching.length > 0 || ref.separation() < 1e-6 * bigR) {
                    continue;
                }
                double[] out = new double[4];
                int n = t.roots(o.getX(), o.getY(), o.getZ(), d.getX(), d.getY(), d.getZ(), out);
                if (n != ref.simple.length) {
                    System.out.println("  count mismatch " + s + ": " + n + " vs " + ref.simple.length);
                    continue;
                }
                for (int k = 0; k < n; k++) {
                    double e = Math.abs(out[k] - ref.simple[k]);
                    perR = Math.max(perR, e / bigR);
                    perT = Math.max(perT, e / Math.abs(ref.simple[k]));
                    count++;
                }
            }
            // Grazing: a line over the top of the tube, 1e-k below its top, k = 2..10.
            double graze = 0;
            Torus g = new Torus(Point3D.ORIGIN, new Vector3D(0, 0, 1), 2, 0.5, s);
            for (int k = 2; k <= 10; k++) {
                Point3D o = new Point3D(-10, 0, 0.5 * (1 - Math.pow(10, -k)));
                Vector3D d = new Vector3D(1, 1e-3, 0).normalize();
                TorusReference.Roots ref = TorusReference.crossings(g, o, d);
                double[] out = new double[4];
                int n = g.roots(o.getX(), o.getY(), o.getZ(), d.getX(), d.getY(), d.getZ(), out);
                for (int i = 0; i < Math.min(n, ref.simple.length); i++) {
                    graze = Math.max(graze, Math.abs(out[i] - ref.simple[i]) / 2);
                }
            }
            System.out.printf(Locale.ROOT,
                    "accuracy %-6s %d crossings: max |t - t_ref|/R %.2e, max |t - t_ref|/|t| %.2e; grazing (1e-2..1e-10"
                            + " below the top) max |t - t_ref|/R %.2e%n", s.id(), count, perR, perT, graze);
        }
    }
}
