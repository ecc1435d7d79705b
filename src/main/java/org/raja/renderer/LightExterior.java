package org.raja.renderer;

import java.util.function.Predicate;
import org.raja.Point3D;
import org.raja.Vector3D;
import org.raja.light.DirectionalLightSource;
import org.raja.light.LightSource;
import org.raja.light.PointLightSource;
import org.raja.shape.Bounds;
import org.raja.solid.Aggregate;
import org.raja.solid.BasicSolid;
import org.raja.solid.Solid;

/**
 * Which lights lie outside every solid of the world, for the tracer's shadow test.
 *
 * <p>A shadow ray that leaves a hit into the solid behind the surface (the side the ray being
 * shaded came from) starts inside a solid. If the light lies outside every solid, the ray
 * leaves the solids' union before it reaches the light, and the aggregate's resolved hit is
 * there or before: the first boundary where the solid owning the ray's points changes
 * (raja-model.md §5: a hit on the main solid, or on one with priority over it, is the
 * answer). Such a shadow ray is blocked, and the tracer need not cast it.
 *
 * <p>"Outside" is decided conservatively, by boxes: the light is beyond a face of each
 * solid's {@link Solid#bounds} (or of each member's, for an aggregate) by at least 1e-9 of
 * the largest coordinate compared, so that the exit point lies well before the light and no
 * rounding of the exit's distance can reach it. A directional light is outside when a ray
 * towards it leaves every solid's box: along some axis it heads to a finite face (its
 * shadow rays have no length to reach). A light not shown outside so keeps the cast shadow
 * ray, and so does every light of a world whose solid is not built of {@link BasicSolid}s and
 * {@link Aggregate}s.
 */
final class LightExterior {
    private static final double MARGIN = 1e-9;

    private LightExterior() {
    }

    /**
     * @param solid the world's solid
     * @param lights its lights
     * @return for each light, whether it is a point light outside every solid
     */
    static boolean[] of(Solid solid, LightSource[] lights) {
        boolean[] out = new boolean[lights.length];
        if (!builtIn(solid)) {
            return out; // a solid of the user's: its hits' sides are its own affair
        }
        for (int i = 0; i < lights.length; i++) {
            if (lights[i] instanceof PointLightSource p) {
                Point3D o = p.getOrigin();
                out[i] = surelyOutside(solid, o.getX(), o.getY(), o.getZ());
            } else if (lights[i] instanceof DirectionalLightSource d) {
                Vector3D v = d.getDirection(); // light travels along v: towards it is -v
                out[i] = surelyLeaves(solid, -v.getX(), -v.getY(), -v.getZ());
            }
        }
        return out;
    }

    /**
     * @return whether the point is beyond a face of the solid's box, or of each member's box
     *     for an aggregate, by the margin
     */
    static boolean surelyOutside(Solid solid, double x, double y, double z) {
        return everyBox(solid, b -> outside(b, x, y, z));
    }

    /**
     * @return whether every ray along the direction leaves the solid's box, or each member's
     *     box for an aggregate
     */
    static boolean surelyLeaves(Solid solid, double dx, double dy, double dz) {
        return everyBox(solid, b -> leaves(b, dx, dy, dz));
    }

    /** Whether the solid is a basic solid, or an aggregate of such at any depth: hits resolved as §5 says. */
    static boolean builtIn(Solid solid) {
        if (solid instanceof BasicSolid) {
            return true;
        }
        if (solid instanceof Aggregate a) {
            for (Solid m : a.getSolids()) {
                if (!builtIn(m)) {
                    return false;
                }
            }
            return true;
        }
        return false;
    }

    /** Whether the solid's box passes the test, or each member's does (recursively) for an aggregate. */
    private static boolean everyBox(Solid solid, Predicate<Bounds> clear) {
        Bounds b = solid.bounds();
        if (b.isEmpty() || clear.test(b)) {
            return true;
        }
        if (solid instanceof Aggregate a) {
            for (Solid m : a.getSolids()) {
                if (!everyBox(m, clear)) {
                    return false;
                }
            }
            return true;
        }
        return false;
    }

    /** Whether the direction heads to a finite face of the box along some axis. */
    private static boolean leaves(Bounds b, double dx, double dy, double dz) {
        return dx > 0 && b.getMaxX() < Double.POSITIVE_INFINITY || dx < 0 && b.getMinX() > Double.NEGATIVE_INFINITY
                || dy > 0 && b.getMaxY() < Double.POSITIVE_INFINITY || dy < 0 && b.getMinY() > Double.NEGATIVE_INFINITY
                || dz > 0 && b.getMaxZ() < Double.POSITIVE_INFINITY || dz < 0 && b.getMinZ() > Double.NEGATIVE_INFINITY;
    }

    private static boolean outside(Bounds b, double x, double y, double z) {
        return below(x, b.getMinX()) || below(y, b.getMinY()) || below(z, b.getMinZ())
                || below(-x, -b.getMaxX()) || below(-y, -b.getMaxY()) || below(-z, -b.getMaxZ());
    }

    /** Whether {@code v} lies below {@code bound} by the margin (never for an infinite bound). */
    private static boolean below(double v, double bound) {
        return v < bound - MARGIN * (1 + Math.max(Math.abs(v), Math.abs(bound)));
    }
}
