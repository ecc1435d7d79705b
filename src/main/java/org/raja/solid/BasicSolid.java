package org.raja.solid;

import java.util.Objects;
import org.raja.Point3D;
import org.raja.Ray;
import org.raja.form.FormSet;
import org.raja.intersection.Hit;
import org.raja.intersection.IntersectionState;
import org.raja.shape.Bounds;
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

    /**
     * @param texturedForm the shape
     * @param volume the matter inside
     * @param label the label of the scene file, or null
     */
    public BasicSolid(TexturedForm texturedForm, Volume volume, String label) {
        this.texturedForm = Objects.requireNonNull(texturedForm, "texturedForm");
        this.volume = Objects.requireNonNull(volume, "volume");
        this.label = label;
    }

    /**
     * @param texturedForm the shape
     * @param volume the matter inside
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

    @Override
    public boolean nearestHit(Ray ray, double tMax, IntersectionState state, Hit out) {
        if (!texturedForm.nearestHit(ray, tMax, state, out)) {
            return false;
        }
        out.setVolumes(volume, null);
        return true;
    }

    @Override
    public boolean contains(double x, double y, double z, FormSet on) {
        return texturedForm.contains(x, y, z, on);
    }

    @Override
    public boolean strictlyContains(double x, double y, double z, FormSet on) {
        return texturedForm.strictlyContains(x, y, z, on);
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
