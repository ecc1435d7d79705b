package org.raja.renderer;

import java.util.Objects;
import org.raja.image.Region;

/**
 * The settings of a render: image size, maximum depth, accuracy (cut-level factor; 0 is
 * exact), sampler, thread count, and an optional region (a window of the image). Immutable; build with {@link #builder()}.
 */
public final class RenderOptions {
    /** The largest number of pixels of an image (2^28): {@link org.raja.image.FloatRaster#MAX_PIXELS}. */
    public static final long MAX_PIXELS = org.raja.image.FloatRaster.MAX_PIXELS;
    /** The largest maximum depth accepted. */
    public static final int MAX_DEPTH = 1000;

    private final int width;
    private final int height;
    private final int depth;
    private final double accuracy;
    private final Sampler sampler;
    private final int threads;
    private final Region region;
    private final double budget;

    private RenderOptions(Builder b) {
        if (b.width < 1 || b.height < 1) {
            throw new IllegalArgumentException("image size must be at least 1x1, was " + b.width + "x" + b.height);
        }
        if ((long) b.width * b.height > MAX_PIXELS) {
            throw new IllegalArgumentException("image size " + b.width + "x" + b.height + " exceeds "
                    + MAX_PIXELS + " pixels");
        }
        if (b.depth < 1 || b.depth > MAX_DEPTH) {
            throw new IllegalArgumentException("depth must lie in 1.." + MAX_DEPTH + ", was " + b.depth);
        }
        if (!(b.accuracy >= 0) || b.accuracy == Double.POSITIVE_INFINITY) {
            throw new IllegalArgumentException("accuracy must be finite and non-negative, was " + b.accuracy);
        }
        if (b.threads < 1) {
            throw new IllegalArgumentException("threads must be at least 1, was " + b.threads);
        }
        this.width = b.width;
        this.height = b.height;
        this.depth = b.depth;
        this.accuracy = b.accuracy;
        this.sampler = Objects.requireNonNull(b.sampler, "sampler");
        this.threads = b.threads;
        if (b.region != null && !b.region.fitsIn(b.width, b.height)) {
            throw new IllegalArgumentException("region " + b.region + " does not lie inside the "
                    + b.width + "x" + b.height + " image");
        }
        this.region = b.region;
        if (!(b.budget >= 0)) {
            throw new IllegalArgumentException("budget must be non-negative, was " + b.budget);
        }
        this.budget = b.budget;
    }

    /**
     * The depth of the {@linkplain #recommended() recommended settings}: the knee of the front
     * once pixels are antialiased (docs/tradeoff.md; the original's default was 5, where with
     * one ray per pixel aliasing hid the missing bounces).
     */
    public static final int RECOMMENDED_DEPTH = 8;

    /** @return a builder with the original's defaults (256x192, depth 5, accuracy 1, basic sampler) */
    public static Builder builder() {
        return new Builder();
    }

    /** @return the original's defaults */
    public static RenderOptions defaults() {
        return builder().build();
    }

    /**
     * The settings {@code raja render} uses when given no option: the original's defaults
     * (256x192, accuracy 1, every processor) with the {@linkplain Samplers#recommended()
     * recommended sampler} (adaptive, level 2, threshold 0.1) and depth
     * {@value #RECOMMENDED_DEPTH}. Start from {@code recommended().toBuilder()} to change
     * the size or anything else.
     *
     * @return the recommended settings
     */
    public static RenderOptions recommended() {
        return builder().depth(RECOMMENDED_DEPTH).sampler(Samplers.recommended()).build();
    }

    /** @return a builder starting from these settings */
    public Builder toBuilder() {
        return new Builder().size(width, height).depth(depth).accuracy(accuracy).sampler(sampler).threads(threads)
                .region(region).budget(budget);
    }

    /** @return the image width */
    public int getWidth() {
        return width;
    }

    /** @return the image height */
    public int getHeight() {
        return height;
    }

    /** @return the maximum depth */
    public int getDepth() {
        return depth;
    }

    /** @return the cut-level factor, 0 for exact */
    public double getAccuracy() {
        return accuracy;
    }

    /** @return the sampler */
    public Sampler getSampler() {
        return sampler;
    }

    /** @return the number of render threads */
    public int getThreads() {
        return threads;
    }

    /**
     * @return the window of the image to render, if only part of it is rendered (the
     *     width and height stay those of the full image)
     */
    public java.util.Optional<Region> getRegion() {
        return java.util.Optional.ofNullable(region);
    }

    /**
     * @return the time budget in seconds that the {@link CostGuard} checks a render's
     *     estimate against before it starts; 0 (the default) checks nothing
     */
    public double getBudget() {
        return budget;
    }

    /** @return the window that is rendered: the region, or the full image */
    public Region getWindow() {
        return region != null ? region : new Region(0, 0, width, height);
    }

    /** Builds {@link RenderOptions}. */
    public static final class Builder {
        private int width = 256;
        private int height = 192;
        private int depth = AdvancedRayTracer.DEFAULT_DEPTH;
        private double accuracy = 1;
        private Sampler sampler = BasicSampler.INSTANCE;
        private int threads = Runtime.getRuntime().availableProcessors();
        private double budget;
        private Region region;

        private Builder() {
        }

        /**
         * @param width image width in pixels
         * @param height image height in pixels
         * @return this builder
         */
        public Builder size(int width, int height) {
            this.width = width;
            this.height = height;
            return this;
        }

        /**
         * @param depth maximum depth (1: primary rays only)
         * @return this builder
         */
        public Builder depth(int depth) {
            this.depth = depth;
            return this;
        }

        /**
         * @param accuracy cut-level factor (1 by default, 0 for exact)
         * @return this builder
         */
        public Builder accuracy(double accuracy) {
            this.accuracy = accuracy;
            return this;
        }

        /** @return this builder, in exact mode (accuracy 0) */
        public Builder exact() {
            return accuracy(0);
        }

        /**
         * @param sampler how pixels are sampled
         * @return this builder
         */
        public Builder sampler(Sampler sampler) {
            this.sampler = sampler;
            return this;
        }

        /**
         * @param threads number of render threads
         * @return this builder
         */
        public Builder threads(int threads) {
            this.threads = threads;
            return this;
        }

        /**
         * @param region the window of the full image to render (must lie inside it), or
         *     null for the full image
         * @return this builder
         */
        public Builder region(Region region) {
            this.region = region;
            return this;
        }

        /**
         * @param x first column
         * @param y first row
         * @param w columns
         * @param h rows
         * @return this builder, rendering only that window of the full image
         */
        public Builder region(int x, int y, int w, int h) {
            return region(new Region(x, y, w, h));
        }

        /**
         * Opts in to the {@link CostGuard}: before it starts, a render is estimated by probes
         * and refused with a {@link CostGuard.OverBudgetException} (the estimate and the
         * settings that would fit) when its estimated time is over the budget.
         *
         * @param seconds the budget, or 0 (the default) for no check; may be infinite
         * @return this builder
         */
        public Builder budget(double seconds) {
            this.budget = seconds;
            return this;
        }

        /**
         * @return the settings
         * @throws IllegalArgumentException on an invalid setting
         */
        public RenderOptions build() {
            return new RenderOptions(this);
        }
    }
}
