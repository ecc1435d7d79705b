package org.raja.scene;

import java.util.List;
import java.util.Objects;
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
            throw new IllegalArgumentException("ambiantVolume must have a positive refractive index, was "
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
        this(solid, lights, RGB.BLACK, RGB.BLACK, IsotropicVolume.VACUUM);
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
