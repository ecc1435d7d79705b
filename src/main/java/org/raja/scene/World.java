package org.raja.scene;

import java.util.List;
import java.util.Objects;
import org.raja.InvalidArgumentException;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.light.LightSource;
import org.raja.solid.Solid;
import org.raja.volume.IsotropicVolume;
import org.raja.volume.Volume;

/**
 * Everything a scene holds but the camera: the top solid, the lights, the colour of rays
 * that meet nothing ({@code backgroundLight}), the ambient light, and the ambient volume
 * whose index replaces every undefined index of a hit. Immutable.
 */
public final class World {
    /** The default {@code backgroundLight} of a scene file and of a {@link #builder()}: black. */
    public static final RGB DEFAULT_BACKGROUND_LIGHT = RGB.BLACK;
    /** The default {@code ambiantLight} of a scene file and of a {@link #builder()}: black. */
    public static final RGB DEFAULT_AMBIANT_LIGHT = RGB.BLACK;
    /**
     * The default {@code ambiantVolume} of a scene file and of a {@link #builder()}: the
     * vacuum, {@link IsotropicVolume#VACUUM} (index 1).
     */
    public static final Volume DEFAULT_AMBIANT_VOLUME = IsotropicVolume.VACUUM;

    private final Solid solid;
    private final List<LightSource> lights;
    private final RGB backgroundLight;
    private final RGB ambiantLight;
    private final Volume ambiantVolume;

    /**
     * @param solid the top solid
     * @param lights the light sources
     * @param backgroundLight the colour of rays that meet nothing
     * @param ambiantLight the ambient light
     * @param ambiantVolume the volume around every solid
     * @throws IllegalArgumentException on a null light ({@code lights[2] is null}), an invalid
     *         colour, or an ambient volume that carries no light ({@link Volume#mayCarryLight}: an
     *         isotropic volume of index 0 or less)
     * @throws NullPointerException when {@code solid}, {@code lights} or {@code ambiantVolume} is
     *         null (the message names it)
     */
    public World(Solid solid, List<? extends LightSource> lights, RGB backgroundLight, RGB ambiantLight,
            Volume ambiantVolume) {
        this.solid = Objects.requireNonNull(solid, "solid");
        int i = 0;
        for (LightSource l : Objects.requireNonNull(lights, "lights")) {
            if (l == null) {
                throw new IllegalArgumentException("lights[" + i + "] is null (of " + lights.size()
                        + " lights): a world's lights must all be light sources");
            }
            i++;
        }
        this.lights = List.copyOf(lights);
        this.backgroundLight = RGB.requireValid(backgroundLight, "backgroundLight");
        this.ambiantLight = RGB.requireValid(ambiantLight, "ambiantLight");
        this.ambiantVolume = Objects.requireNonNull(ambiantVolume, "ambiantVolume");
        if (!Volume.mayCarryLight(ambiantVolume)) {
            throw new InvalidArgumentException("ambiantVolume", ambiantVolume,
                    "ambiantVolume must have a positive refractive index, was "
                    + ((IsotropicVolume) ambiantVolume).getIndex());
        }
    }

    /**
     * A world with the original's defaults: black background and ambient light, vacuum.
     *
     * @param solid the top solid
     * @param lights the light sources
     */
    public World(Solid solid, List<? extends LightSource> lights) {
        this(solid, lights, DEFAULT_BACKGROUND_LIGHT, DEFAULT_AMBIANT_LIGHT, DEFAULT_AMBIANT_VOLUME);
    }

    /**
     * A world of one solid without lights, with the original's defaults (black background
     * and ambient light, vacuum): the original's one-argument constructor. The original
     * then added lights and set the colours and the volume; here the five-argument
     * constructor takes them all.
     *
     * @param solid the top solid
     */
    public World(Solid solid) {
        this(solid, List.of());
    }

    /**
     * A builder under the scene format's names and with its defaults: no lights, black
     * {@code backgroundLight} and {@code ambiantLight}, the vacuum as {@code ambiantVolume};
     * {@code solid} is required, as in a file.
     *
     * <pre>{@code
     * World world = World.builder().solid(aggregate)
     *         .light(new PointLightSource(new Point3D(-4, -4, 8), RGB.WHITE))
     *         .backgroundLight(new RGB(0.3, 0.4, 0.6)).ambiantLight(RGB.grey(0.1)).build();
     * }</pre>
     *
     * @return a new builder
     */
    public static Builder builder() {
        return new Builder();
    }

    /** @return a builder holding this world's fields, to build a variant of it */
    public Builder toBuilder() {
        return new Builder().solid(solid).lights(lights).backgroundLight(backgroundLight).ambiantLight(ambiantLight)
                .ambiantVolume(ambiantVolume);
    }

    /**
     * Builds a {@link World} field by field, under the names of the scene format
     * ({@code World { solid = ... lights = [ ... ] ... }}); a field left out keeps the
     * format's default. The values are checked by {@link #build()} with the constructor's
     * rules. Not thread-safe.
     */
    public static final class Builder {
        private Solid solid;
        private final java.util.ArrayList<LightSource> lights = new java.util.ArrayList<>();
        private RGB backgroundLight = DEFAULT_BACKGROUND_LIGHT;
        private RGB ambiantLight = DEFAULT_AMBIANT_LIGHT;
        private Volume ambiantVolume = DEFAULT_AMBIANT_VOLUME;

        private Builder() {
        }

        /**
         * @param solid the top solid, usually an {@code Aggregate} of every solid of the
         *        scene; required
         * @return this builder
         */
        public Builder solid(Solid solid) {
            this.solid = solid;
            return this;
        }

        /**
         * Replaces the lights set so far.
         *
         * @param lights the light sources (point or directional); default none
         * @return this builder
         * @throws NullPointerException when {@code lights} is null
         */
        public Builder lights(List<? extends LightSource> lights) {
            Objects.requireNonNull(lights, "lights");
            this.lights.clear();
            this.lights.addAll(lights);
            return this;
        }

        /**
         * Adds a light after those set so far.
         *
         * @param light a light source
         * @return this builder
         */
        public Builder light(LightSource light) {
            this.lights.add(light);
            return this;
        }

        /**
         * @param backgroundLight the colour of the rays that meet nothing (the sky); default
         *        black
         * @return this builder
         */
        public Builder backgroundLight(RGB backgroundLight) {
            this.backgroundLight = backgroundLight;
            return this;
        }

        /**
         * @param ambiantLight the ambient light, which every surface sends back times its
         *        diffuse colour {@code kd}, in shadow too (the original's spelling); default black
         * @return this builder
         */
        public Builder ambiantLight(RGB ambiantLight) {
            this.ambiantLight = ambiantLight;
            return this;
        }

        /**
         * @param ambiantVolume the volume around every solid, whose index (positive) the
         *        rays have outside the solids; default the vacuum
         * @return this builder
         */
        public Builder ambiantVolume(Volume ambiantVolume) {
            this.ambiantVolume = ambiantVolume;
            return this;
        }

        /**
         * @return the world
         * @throws IllegalStateException when {@code solid} was not set
         * @throws IllegalArgumentException on values the constructor refuses (a null light, an
         *         invalid colour, an ambient volume that carries no light)
         * @throws NullPointerException when a colour or the volume was set to null
         */
        public World build() {
            if (solid == null) {
                throw new IllegalStateException("World is missing required field 'solid'");
            }
            return new World(solid, lights, backgroundLight, ambiantLight, ambiantVolume);
        }
    }

    /** @return the top solid */
    public Solid getSolid() {
        return solid;
    }

    /** @return the light sources */
    public List<LightSource> getLights() {
        return lights;
    }

    /** @return the colour of rays that meet nothing */
    public RGB getBackgroundLight() {
        return backgroundLight;
    }

    /** @return the ambient light */
    public RGB getAmbiantLight() {
        return ambiantLight;
    }

    /** @return the volume around every solid */
    public Volume getAmbiantVolume() {
        return ambiantVolume;
    }

    /**
     * The refractive index of the ambient volume at a point, which replaces every undefined
     * index of a hit: the original's name.
     *
     * @param p a point
     * @return the ambient volume's index at {@code p}
     */
    public double getAmbiantRefractiveIndex(Point3D p) {
        return ambiantVolume.refractiveIndex(p);
    }
}
