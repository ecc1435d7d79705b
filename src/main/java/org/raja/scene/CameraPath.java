package org.raja.scene;

import java.util.List;
import java.util.Objects;
import org.raja.InvalidArgumentException;
import org.raja.Point3D;
import org.raja.Ray;
import org.raja.Vector3D;

/**
 * A camera that moves: {@linkplain Key keyframes}, each a {@link HorizontalCamera} at a time,
 * interpolated smoothly between them; {@link #at(double)} gives the camera of any time. Times
 * are frame numbers, as the keyframes of Blender sit on frames ({@code raja render --frames
 * A..B} renders frame {@code f} with {@code at(f)}); a time may be fractional. As a plain
 * {@link Camera} (a still render) the path is its first key's camera.
 *
 * <ul>
 * <li><b>Positions</b> follow a centripetal Catmull-Rom spline through the keys' origins
 * (Barry and Goldman's pyramid with knot intervals {@code |P(i+1) - P(i)|^0.5}): it passes
 * through every key, has a continuous tangent, and, unlike the uniform spline, makes no cusp
 * or loop between unevenly spaced keys (Yuksel, Schaefer and Keyser, 2011). Between two keys
 * the spline's parameter moves linearly with time.
 * <li><b>The look direction</b> of a horizontal camera has no roll (its up is always +z), so it
 * is two angles: the azimuth, unwrapped so that each key turns the shorter way from the one
 * before (a full turn is keys at 0, 90, 180, 270 and 360 degrees), and the elevation. Each
 * follows a Catmull-Rom spline in time (knots at the key times), so the rate of turn is
 * continuous; there is no roll to interpolate, and the camera stays level.
 * <li><b>Focal length and screen size</b> follow the same spline in time on their logarithms,
 * so a zoom stays positive and proportional.
 * </ul>
 *
 * Before the first key the camera is the first key's, after the last the last's. A path whose
 * last key repeats its first camera is a loop: the spline's ends take their neighbours across
 * the seam, so frames that cycle have no jolt at the seam. At a key's time, the camera is
 * exactly that key's. Immutable and thread-safe.
 */
public final class CameraPath implements Camera {
    private final List<Key> keys;
    private final boolean loop;
    private final double[] times;
    private final Point3D[] origins;
    private final double[] azimuths;
    private final double[] elevations;
    private final double[] logFocal;
    private final double[] logWidth;
    private final double[] logHeight;

    /**
     * One keyframe: a camera at a time.
     */
    public static final class Key {
        private final double time;
        private final HorizontalCamera camera;

        /**
         * @param time the time (a frame number), finite
         * @param camera the camera at that time
         * @throws IllegalArgumentException when the time is not finite
         */
        public Key(double time, HorizontalCamera camera) {
            if (!Double.isFinite(time)) {
                throw new InvalidArgumentException("time", time, "time must be finite, was " + time);
            }
            this.time = time;
            this.camera = Objects.requireNonNull(camera, "camera");
        }

        /** @return the time (a frame number) */
        public double getTime() {
            return time;
        }

        /** @return the camera at that time */
        public HorizontalCamera getCamera() {
            return camera;
        }
    }

    /**
     * @param keys the keyframes, at least one, in strictly increasing time
     * @throws IllegalArgumentException when there is no key or times do not increase
     */
    public CameraPath(List<Key> keys) {
        if (keys == null || keys.isEmpty()) {
            throw new InvalidArgumentException("keys", keys, "keys must hold at least one key");
        }
        this.keys = List.copyOf(keys);
        int n = this.keys.size();
        times = new double[n];
        origins = new Point3D[n];
        azimuths = new double[n];
        elevations = new double[n];
        logFocal = new double[n];
        logWidth = new double[n];
        logHeight = new double[n];
        for (int i = 0; i < n; i++) {
            Key k = this.keys.get(i);
            if (i > 0 && !(k.getTime() > times[i - 1])) {
                throw new InvalidArgumentException("keys", keys,
                        "keys must be in strictly increasing time: key " + i + " at "
                        + k.getTime() + " follows one at " + times[i - 1]);
            }
            HorizontalCamera c = k.getCamera();
            times[i] = k.getTime();
            origins[i] = c.getOrigin();
            Vector3D d = c.getDirection();
            double a = Math.atan2(d.getY(), d.getX());
            if (i > 0) {
                // the shorter way from the previous key's azimuth
                double prev = azimuths[i - 1];
                a += 2 * Math.PI * Math.rint((prev - a) / (2 * Math.PI));
            }
            azimuths[i] = a;
            elevations[i] = Math.atan2(d.getZ(), Math.hypot(d.getX(), d.getY()));
            logFocal[i] = Math.log(c.getFocal());
            logWidth[i] = Math.log(c.getScreenWidth());
            logHeight[i] = Math.log(c.getScreenHeight());
        }
        HorizontalCamera first = this.keys.get(0).getCamera();
        HorizontalCamera last = this.keys.get(n - 1).getCamera();
        loop = n > 2 && first.getOrigin().equals(last.getOrigin()) && first.getDirection().equals(last.getDirection())
                && first.getFocal() == last.getFocal() && first.getScreenWidth() == last.getScreenWidth()
                && first.getScreenHeight() == last.getScreenHeight();
    }

    /** @return the keyframes, in time order */
    public List<Key> getKeys() {
        return keys;
    }

    /** @return whether the last key repeats the first camera: the path is a loop */
    public boolean isLoop() {
        return loop;
    }

    /** @return the first key's time */
    public double getStart() {
        return times[0];
    }

    /** @return the last key's time */
    public double getEnd() {
        return times[times.length - 1];
    }

    /**
     * @param time a time (a frame number)
     * @return the camera at that time: a key's own camera at its time, the first before the
     *     first key, the last after the last
     * @throws IllegalArgumentException when the time is not finite, or the interpolated camera
     *     is not valid (looks straight up or down)
     */
    public HorizontalCamera at(double time) {
        if (!Double.isFinite(time)) {
            throw new InvalidArgumentException("time", time, "time must be finite, was " + time);
        }
        int n = times.length;
        if (time <= times[0]) {
            return keys.get(0).getCamera();
        }
        if (time >= times[n - 1]) {
            return keys.get(n - 1).getCamera();
        }
        int i = 0;
        while (times[i + 1] <= time) {
            i++;
        }
        if (time == times[i]) {
            return keys.get(i).getCamera();
        }
        double s = (time - times[i]) / (times[i + 1] - times[i]);
        Point3D origin = centripetal(i, s);
        double az = inTime(azimuths, i, time, true);
        double el = inTime(elevations, i, time, false);
        double ce = Math.cos(el);
        Vector3D dir = new Vector3D(ce * Math.cos(az), ce * Math.sin(az), Math.sin(el));
        return new HorizontalCamera(origin, dir, Math.exp(inTime(logFocal, i, time, false)),
                Math.exp(inTime(logWidth, i, time, false)), Math.exp(inTime(logHeight, i, time, false)));
    }

    /** The first key's camera: a still render of a path is its first frame. */
    @Override
    public Ray ray(double x, double y) {
        return keys.get(0).getCamera().ray(x, y);
    }

    // ---------------------------------------------------------------- the splines

    /** The point at fraction s of the way from key i to key i+1, on the centripetal spline. */
    private Point3D centripetal(int i, double s) {
        Point3D p1 = origins[i];
        Point3D p2 = origins[i + 1];
        if (p1.equals(p2)) {
            return p1; // the camera stands while it turns
        }
        Point3D p0 = neighbourPoint(i - 1, p1, p2);
        Point3D p3 = neighbourPoint(i + 2, p2, p1);
        double t0 = 0;
        double t1 = t0 + Math.sqrt(p1.distance(p0));
        double t2 = t1 + Math.sqrt(p2.distance(p1));
        double t3 = t2 + Math.sqrt(p3.distance(p2));
        double u = t1 + s * (t2 - t1);
        double[] a1 = lerp(p0, p1, t0, t1, u);
        double[] a2 = lerp(p1, p2, t1, t2, u);
        double[] a3 = lerp(p2, p3, t2, t3, u);
        double[] b1 = lerp(a1, a2, t0, t2, u);
        double[] b2 = lerp(a2, a3, t1, t3, u);
        double[] c = lerp(b1, b2, t1, t2, u);
        return new Point3D(c[0], c[1], c[2]);
    }

    /**
     * The origin of key j, or past an end the reflection of the inner neighbour (across the
     * seam for a loop), never equal to {@code next}: a repeated point stands for its reflection.
     */
    private Point3D neighbourPoint(int j, Point3D next, Point3D beyond) {
        int n = origins.length;
        Point3D p = null;
        if (j >= 0 && j < n) {
            p = origins[j];
        } else if (loop) {
            p = origins[j < 0 ? n - 2 : 1];
        }
        if (p == null || p.equals(next)) {
            p = new Point3D(2 * next.getX() - beyond.getX(), 2 * next.getY() - beyond.getY(),
                    2 * next.getZ() - beyond.getZ());
        }
        return p;
    }

    private static double[] lerp(Point3D p, Point3D q, double ta, double tb, double u) {
        return lerp(new double[] {p.getX(), p.getY(), p.getZ()}, new double[] {q.getX(), q.getY(), q.getZ()}, ta, tb,
                u);
    }

    private static double[] lerp(double[] p, double[] q, double ta, double tb, double u) {
        double wa = (tb - u) / (tb - ta);
        double wb = (u - ta) / (tb - ta);
        return new double[] {wa * p[0] + wb * q[0], wa * p[1] + wb * q[1], wa * p[2] + wb * q[2]};
    }

    /**
     * A value of the keys at a time in segment i, on the Catmull-Rom spline whose knots are the
     * key times (past the ends: reflected, or across the seam of a loop).
     */
    private double inTime(double[] v, int i, double time, boolean angle) {
        double[] t = new double[4];
        double[] x = new double[4];
        for (int k = 0; k < 4; k++) {
            int j = i - 1 + k;
            t[k] = knotTime(j);
            x[k] = knotValue(v, j, angle);
        }
        double a1 = lin(x[0], x[1], t[0], t[1], time);
        double a2 = lin(x[1], x[2], t[1], t[2], time);
        double a3 = lin(x[2], x[3], t[2], t[3], time);
        double b1 = lin(a1, a2, t[0], t[2], time);
        double b2 = lin(a2, a3, t[1], t[3], time);
        return lin(b1, b2, t[1], t[2], time);
    }

    private double knotTime(int j) {
        int n = times.length;
        if (j >= 0 && j < n) {
            return times[j];
        }
        if (j < 0) {
            return times[0] - (loop ? times[n - 1] - times[n - 2] : times[1] - times[0]);
        }
        return times[n - 1] + (loop ? times[1] - times[0] : times[n - 1] - times[n - 2]);
    }

    private double knotValue(double[] v, int j, boolean angle) {
        int n = v.length;
        if (j >= 0 && j < n) {
            return v[j];
        }
        if (loop) {
            // across the seam; an angle carries the path's whole turn with it
            double turn = angle ? v[n - 1] - v[0] : 0;
            return j < 0 ? v[n - 2] - turn : v[1] + turn;
        }
        return j < 0 ? 2 * v[0] - v[1] : 2 * v[n - 1] - v[n - 2];
    }

    private static double lin(double p, double q, double ta, double tb, double u) {
        return ((tb - u) * p + (u - ta) * q) / (tb - ta);
    }
}
