package org.raja.form;

import org.raja.Point3D;
import org.raja.Ray;
import org.raja.Vector3D;

/**
 * The checks of the checking mode of {@link BasicForm} ({@code raja.checkForms=true}), made on
 * what a form's own code returns, at render time, where the tracer uses it.
 */
final class FormCheck {
    /**
     * How far from 1 the length of a normal may be. A normal normalised in double precision is
     * within a few ulps of unit length (about 1e-15), so every form that normalises passes with
     * nine orders of magnitude to spare, and so does a formula that is unit only up to rounding
     * (the original's cone). What the tracer computes from a normal of length 1 + e (cosines,
     * mirror directions) is off by a factor of about 1 + e, so the error allowed changes a
     * shaded value by at most one part in a million: a 4,000th of one 8-bit level at full
     * white. The broken forms this mode is for are off by far more.
     */
    static final double NORMAL_TOLERANCE = 1e-6;

    private FormCheck() {
    }

    /**
     * Checks the roots a form returned for a ray, and its normals at those in (0, tMax).
     *
     * @param form the form
     * @param ray the ray
     * @param n the count returned
     * @param out the roots
     * @param tMax the bound of the crossings the tracer keeps
     * @throws FormContractException when the form breaks its contract
     */
    static void check(BasicForm form, Ray ray, int n, double[] out, double tMax) {
        Point3D o = ray.getOrigin();
        Vector3D d = ray.getDirection();
        if (n < 0 || n > form.maxRoots() || n > out.length) {
            throw broken(form, "roots(...) returned a count of " + n + " roots, outside 0.." + form.maxRoots()
                    + " (maxRoots())", o, d);
        }
        for (int i = 0; i < n; i++) {
            if (Double.isNaN(out[i])) {
                throw broken(form, "roots(...) returned NaN as root " + (i + 1) + " of " + n, o, d);
            }
            if (i > 0 && out[i] < out[i - 1]) {
                throw broken(form, "roots(...) returned roots out of ascending order: " + out[i - 1] + " then "
                        + out[i], o, d);
            }
        }
        for (int i = 0; i < n; i++) {
            double t = out[i];
            if (t > 0 && t < tMax) {
                double x = o.getX() + t * d.getX();
                double y = o.getY() + t * d.getY();
                double z = o.getZ() + t * d.getZ();
                Vector3D normal = form.normal(x, y, z);
                double length = normal == null ? Double.NaN : normal.norm();
                if (!(Math.abs(length - 1) <= NORMAL_TOLERANCE)) {
                    throw broken(form, "normal(" + x + ", " + y + ", " + z + ") returned " + normal + ", of length "
                            + length + " where a unit normal is due (within " + NORMAL_TOLERANCE
                            + "), at the crossing t = " + t, o, d);
                }
            }
        }
    }

    private static FormContractException broken(BasicForm form, String what, Point3D o, Vector3D d) {
        return new FormContractException("form " + form.getClass().getName() + " broke the BasicForm contract: "
                + what + ", for the line from " + o + " along " + d + " (checked because raja.checkForms=true)");
    }
}
