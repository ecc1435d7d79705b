package org.raja.renderer;

import java.util.List;
import java.util.Locale;

/**
 * Samplers by name, as the command line and the trade-off study name them, and the
 * recommended sampler. Names: {@code basic} (one ray per pixel, the original's default),
 * {@code grid} (level × level rays, the original's supersampling), {@code diadic} (basic,
 * coarse to fine), {@code adaptive} (one jittered ray per pixel, up to level × level Sobol
 * rays where neighbouring samples differ by more than the threshold) and {@code sobol}
 * (level × level quasi-random rays, rotated per pixel).
 */
public final class Samplers {
    /** The names {@link #parse} accepts, in the order of its messages. */
    public static final List<String> NAMES = List.of("basic", "grid", "diadic", "adaptive", "sobol");

    /**
     * The level of the recommended sampler, adaptive: up to 4 rays per pixel. Level 4 is the
     * knee of the speed-for-accuracy front measured in docs/tradeoff.md (the last setting before
     * the decibels gained per doubling of time fall by half), but on the README's first render
     * (nested-glass.raj, 256x192, depth 8) it traces 14.4 M rays for 38.2 dB where level 2
     * traces 3.87 M (27%) for 35.5 dB: a first render of a few seconds rather than 12 or more,
     * with more quality per ray (docs/performance.md, "A first render"). Level 0 of
     * {@link #parse} means this for {@code adaptive}.
     */
    public static final int DEFAULT_ADAPTIVE_LEVEL = 2;

    /** The level that level 0 of {@link #parse} means for {@code sobol}. */
    public static final int DEFAULT_SOBOL_LEVEL = 2;

    private Samplers() {
    }

    /**
     * @return the recommended sampler: adaptive, level {@value #DEFAULT_ADAPTIVE_LEVEL},
     *     threshold {@value AdaptiveSampler#DEFAULT_THRESHOLD}
     */
    public static Sampler recommended() {
        return new AdaptiveSampler(DEFAULT_ADAPTIVE_LEVEL, AdaptiveSampler.DEFAULT_THRESHOLD);
    }

    /**
     * Checks a supersampling level: from 0 to {@link GridSampler#MAX_LEVEL}.
     *
     * @param level the level
     * @throws SamplerSettingException ({@link SamplerSettingException.Setting#LEVEL}) outside that range
     */
    public static void checkLevel(int level) {
        if (level < 0) {
            throw new SamplerSettingException(SamplerSettingException.Setting.LEVEL,
                    "the supersampling level must be 0 or more, was " + level);
        }
        if (level > GridSampler.MAX_LEVEL) {
            throw new SamplerSettingException(SamplerSettingException.Setting.LEVEL,
                    "the supersampling level must be at most " + GridSampler.MAX_LEVEL + ", was " + level);
        }
    }

    /**
     * A sampler by name. Level 0 means the sampler's default: one ray for {@code basic} and
     * {@code grid}, {@value #DEFAULT_ADAPTIVE_LEVEL} for {@code adaptive},
     * {@value #DEFAULT_SOBOL_LEVEL} for {@code sobol}; a grid of level 1 is {@code basic};
     * {@code diadic} ignores the level. The threshold is used by {@code adaptive} only.
     *
     * @param name the name, in any case, with or without surrounding blanks
     * @param level the supersampling level, from 0 to {@link GridSampler#MAX_LEVEL}
     * @param threshold the adaptive sampler's threshold, from 0 to 1
     *     ({@link AdaptiveSampler#DEFAULT_THRESHOLD} is the recommended one)
     * @return the sampler
     * @throws SamplerSettingException on an unknown name, a level out of range (or above 1
     *     for {@code basic}), or an adaptive threshold outside [0, 1]
     */
    public static Sampler parse(String name, int level, double threshold) {
        checkLevel(level);
        switch (name.trim().toLowerCase(Locale.ROOT)) {
            case "basic":
                if (level > 1) {
                    throw new SamplerSettingException(SamplerSettingException.Setting.LEVEL,
                            "basic traces one ray per pixel: the level must be 0 or 1, was " + level);
                }
                return BasicSampler.INSTANCE;
            case "diadic":
                return DiadicSampler.INSTANCE;
            case "grid":
                return level <= 1 ? BasicSampler.INSTANCE : new GridSampler(level);
            case "adaptive":
                if (!(threshold >= 0 && threshold <= 1)) {
                    throw new SamplerSettingException(SamplerSettingException.Setting.THRESHOLD,
                            "must lie in 0..1, was " + threshold);
                }
                if (level > AdaptiveSampler.MAX_LEVEL) {
                    throw new SamplerSettingException(SamplerSettingException.Setting.LEVEL,
                            "the adaptive level must be at most " + AdaptiveSampler.MAX_LEVEL + ", was " + level);
                }
                return new AdaptiveSampler(level == 0 ? DEFAULT_ADAPTIVE_LEVEL : level, threshold);
            case "sobol":
                return new SobolSampler(level == 0 ? DEFAULT_SOBOL_LEVEL : level);
            default:
                throw new SamplerSettingException(SamplerSettingException.Setting.NAME,
                        "expected basic, grid, diadic, adaptive or sobol, found '" + name + "'");
        }
    }
}
