package org.raja.tradeoff;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.raja.renderer.AdaptiveSampler;
import org.raja.renderer.Samplers;

/** The sweeps of {@code raja tradeoff}: the full one and a quick one. */
public final class Sweeps {
    private Sweeps() {
    }

    /** @return the full sweep: depth, accuracy, then samplers and levels, then around the recommended settings */
    public static List<Setting> fullSweep() {
        List<Setting> l = new ArrayList<>();
        for (int d : new int[] {1, 2, 3, 5, 8}) {
            l.add(new Setting("depth", "basic", 1, 0, d, 1));
        }
        for (double a : new double[] {0, 4, 16}) {
            l.add(new Setting("accuracy", "basic", 1, 0, 5, a));
        }
        for (int lv : new int[] {2, 3, 4}) {
            l.add(new Setting("grid", "grid", lv, 0, 5, 1));
        }
        for (int lv : new int[] {2, 3, 4}) {
            for (double t : new double[] {0.05, 0.1, 0.2}) {
                l.add(new Setting("adaptive", "adaptive", lv, t, 5, 1));
            }
        }
        l.add(new Setting("adaptive", "adaptive", 8, 0.1, 5, 1));
        for (int lv : new int[] {2, 4}) {
            l.add(new Setting("sobol", "sobol", lv, 0, 5, 1));
        }
        // depth and cut level around the recommended sampler (adaptive 2, t 0.1)
        for (int d : new int[] {3, 8}) {
            l.add(new Setting("default", "adaptive", Samplers.DEFAULT_ADAPTIVE_LEVEL,
                    AdaptiveSampler.DEFAULT_THRESHOLD, d, 1));
        }
        for (double a : new double[] {0, 4}) {
            l.add(new Setting("default", "adaptive", Samplers.DEFAULT_ADAPTIVE_LEVEL,
                    AdaptiveSampler.DEFAULT_THRESHOLD, 5, a));
        }
        return l;
    }

    /** @return a sweep of a few cheap settings, for tests and quick looks */
    public static List<Setting> quickSweep() {
        return Arrays.asList(new Setting("depth", "basic", 1, 0, 1, 1), new Setting("depth", "basic", 1, 0, 5, 1),
                new Setting("grid", "grid", 2, 0, 5, 1), new Setting("adaptive", "adaptive", 2, 0.1, 5, 1),
                new Setting("sobol", "sobol", 2, 0, 5, 1));
    }
}
