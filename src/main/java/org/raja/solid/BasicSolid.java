package org.raja.solid;

import java.util.Objects;
import org.raja.InvalidArgumentException;
import org.raja.Point3D;
import org.raja.Ray;
import org.raja.form.FormSet;
import org.raja.form.ShapeDepth;
import org.raja.intersection.Hit;
import org.raja.intersection.IntersectionState;
import org.raja.shape.Bounds;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.texturedform.CompositeForm;
import org.raja.texturedform.TexturedForm;
import org.raja.volume.IsotropicVolume;
import org.raja.volume.Volume;

/**
 * A textured form filled with a volume. Its hits carry its own volume on the inner side;
 * the outer side is undefined (an aggregate or the world decides it).
 */
public final class BasicSolid implements Solid {
    private final TexturedForm texturedForm;
    private final Volume volume;
    private final String label;
    private final int depth;

    /**
     * @param texturedForm the shape
     * @param volume the matter inside
     * @param label the label of the scene file, or null
     * @throws IllegalArgumentException when the shape may let light through and the volume
     *         carries none ({@link Volume#mayCarryLight}: an isotropic volume of index 0 or
     *         less), or when the graph would be deeper than {@link ShapeDepth#MAX}
     */
    public BasicSolid(TexturedForm texturedForm, Volume volume, String label) {
        this.texturedForm = Objects.requireNonNull(texturedForm, "texturedForm");
        this.volume = Objects.requireNonNull(volume, "volume");
        if (!Volume.mayCarryLight(volume) && Transparency.mayTransmit(texturedForm)) {
            throw new InvalidArgumentException("volume", volume,
                    "volume " + volume + ": the refractive index must be positive for a"
                    + " solid that transmits light (the original's opaque solids may keep 0)");
        }
        this.label = label;
        this.depth = ShapeDepth.above(texturedForm.depth(), "BasicSolid");
    }

    /**
     * @param texturedForm the shape
     * @param volume the matter inside
     * @throws IllegalArgumentException as {@link #BasicSolid(TexturedForm, Volume, String)}
     */
    public BasicSolid(TexturedForm texturedForm, Volume volume) {
        this(texturedForm, volume, null);
    }

    /** @param texturedForm the shape, filled with vacuum (index 1) */
    public BasicSolid(TexturedForm texturedForm) {
        this(texturedForm, IsotropicVolume.VACUUM, null);
    }

    /** @return the shape */
    public TexturedForm getTexturedForm() {
        return texturedForm;
    }

    /** @return the matter inside */
    public Volume getVolume() {
        return volume;
    }

    @Override
    public int depth() {
        return depth;
    }

    @Override
    public long leafCount() {
        return texturedForm.leafCount();
    }

    @Override
    public Bounds bounds() {
        return texturedForm.bounds();
    }

    @Override
    public String getLabel() {
        return label;
    }

    // The shape's calls go to the built-in classes by a type test, not through the interface:
    // one call site for every kind of shape would be megamorphic (an itable stub per call,
    // and nothing inlined), the same methods called either way.

    @Override
    public boolean nearestHit(Ray ray, double tMax, IntersectionState state, Hit out) {
        TexturedForm f = texturedForm;
        boolean found = f instanceof CompositeForm ? ((CompositeForm) f).nearestHit(ray, tMax, state, out)
                : f instanceof BasicTexturedForm ? ((BasicTexturedForm) f).nearestHit(ray, tMax, state, out)
                : f.nearestHit(ray, tMax, state, out);
        if (!found) {
            return false;
        }
        out.setVolumes(volume, null);
        return true;
    }

    @Override
    public boolean contains(double x, double y, double z, FormSet on) {
        TexturedForm f = texturedForm;
        return f instanceof CompositeForm ? ((CompositeForm) f).contains(x, y, z, on)
                : f instanceof BasicTexturedForm ? ((BasicTexturedForm) f).contains(x, y, z, on)
                : f.contains(x, y, z, on);
    }

    @Override
    public boolean strictlyContains(double x, double y, double z, FormSet on) {
        TexturedForm f = texturedForm;
        return f instanceof CompositeForm ? ((CompositeForm) f).strictlyContains(x, y, z, on)
                : f instanceof BasicTexturedForm ? ((BasicTexturedForm) f).strictlyContains(x, y, z, on)
                : f.strictlyContains(x, y, z, on);
    }

    @Override
    public double refractiveIndex(Point3D p) {
        return volume.refractiveIndex(p);
    }

    @Override
    public String toString() {
        return label != null ? "@" + label : "BasicSolid[" + texturedForm + "]";
    }
}
