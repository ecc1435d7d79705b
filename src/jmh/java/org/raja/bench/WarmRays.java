package org.raja.bench;

import java.lang.management.ManagementFactory;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import org.raja.image.FloatRaster;
import org.raja.io.SceneReader;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.RenderStatistics;
import org.raja.renderer.Renderer;
import org.raja.renderer.Samplers;
import org.raja.scene.Scene;

/**
 * Warm rays per second of whole renders, in one JVM: each scene is rendered {@code warm}
 * times to let the JIT settle, then {@code runs} times, and the median wall time and the
 * median process CPU time per run are printed with the ray count, so that a change to the
 * tracer can be judged on a loaded machine by its CPU time. Also prints a checksum of the
 * raster, so that two builds can be seen to make the same pixels, and the median bytes
 * allocated per ray (all threads, {@code ThreadMXBean.getTotalThreadAllocatedBytes}).
 *
 * <p>Usage: {@code WarmRays WxH DEPTH SAMPLER LEVEL THREADS WARM RUNS SCENE...}, e.g.
 * {@code WarmRays 256x192 8 adaptive 4 1 3 5 scenes/nested-glass.raj}.
 */
public final class WarmRays {
    private WarmRays() {
    }

    /**
     * @param args see the class comment
     */
    public static void main(String[] args) {
        String[] wh = args[0].split("x");
        int w = Integer.parseInt(wh[0]);
        int h = Integer.parseInt(wh[1]);
        int depth = Integer.parseInt(args[1]);
        String sampler = args[2];
        int level = Integer.parseInt(args[3]);
        int threads = Integer.parseInt(args[4]);
        int warm = Integer.parseInt(args[5]);
        int runs = Integer.parseInt(args[6]);
        com.sun.management.OperatingSystemMXBean os =
                (com.sun.management.OperatingSystemMXBean) ManagementFactory.getOperatingSystemMXBean();
        com.sun.management.ThreadMXBean threadBean =
                (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        for (int a = 7; a < args.length; a++) {
            Path file = Paths.get(args[a]);
            Scene scene = SceneReader.standard().read(file);
            Renderer r = new Renderer(RenderOptions.builder().size(w, h).depth(depth)
                    .sampler(Samplers.parse(sampler, level, 0.1)).threads(threads).build());
            List<Double> wall = new ArrayList<>();
            List<Double> cpu = new ArrayList<>();
            long rays = 0;
            long sum = 0;
            List<Double> bytes = new ArrayList<>();
            for (int i = 0; i < warm + runs; i++) {
                RenderStatistics st = new RenderStatistics();
                long a0 = threadBean.getTotalThreadAllocatedBytes();
                long c0 = os.getProcessCpuTime();
                long t0 = System.nanoTime();
                FloatRaster raster = r.renderRaster(scene, st, p -> { });
                long t1 = System.nanoTime();
                long c1 = os.getProcessCpuTime();
                long a1 = threadBean.getTotalThreadAllocatedBytes();
                if (Boolean.getBoolean("raja.bench.each")) {
                    System.out.printf("  run %d: wall %.3f s cpu %.3f s%n", i, (t1 - t0) / 1e9, (c1 - c0) / 1e9);
                }
                if (i >= warm) {
                    wall.add((t1 - t0) / 1e9);
                    cpu.add((c1 - c0) / 1e9);
                    bytes.add((double) (a1 - a0) / Math.max(1, st.getTotal()));
                }
                rays = st.getTotal();
                long s = 0;
                for (float f : raster.getRgb()) {
                    s = 31 * s + Float.floatToIntBits(f);
                }
                sum = s;
            }
            Collections.sort(wall);
            Collections.sort(cpu);
            double mw = wall.get(wall.size() / 2);
            double mc = cpu.get(cpu.size() / 2);
            Collections.sort(bytes);
            double mb = bytes.get(bytes.size() / 2);
            System.out.printf("%-28s wall %.3f s  cpu %.3f s  rays %,d  %.2f M rays/cpu-s  %.0f B/ray  checksum %016x%n",
                    file.getFileName(), mw, mc, rays, rays / mc / 1e6, mb, sum);
        }
    }
}
