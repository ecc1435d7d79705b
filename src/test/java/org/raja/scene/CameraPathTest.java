package org.raja.scene;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.Vector3D;

class CameraPathTest {
    static HorizontalCamera cam(double x, double y, double z, Point3D target) {
        Point3D o = new Point3D(x, y, z);
        return new HorizontalCamera(o, target.subtract(o), 2.5, 2, 1.5);
    }

    /** A turn of radius r around the target, n keys and the first repeated, one every 6 frames. */
    static CameraPath circle(int n, double r) {
        Point3D target = new Point3D(0, 0, 1);
        List<CameraPath.Key> keys = new ArrayList<>();
        for (int k = 0; k <= n; k++) {
            double a = 2 * Math.PI * (k % n) / n;
            keys.add(new CameraPath.Key(6 * k, cam(r * Math.cos(a), r * Math.sin(a), 3, target)));
        }
        return new CameraPath(keys);
    }

    @Test
    void keysAreExactAtTheirTimes() {
        CameraPath p = circle(8, 4.5);
        assertTrue(p.isLoop());
        for (CameraPath.Key k : p.getKeys()) {
            assertSame(k.getCamera(), p.at(k.getTime()));
        }
        assertSame(p.getKeys().get(0).getCamera(), p.at(-3), "before the first key");
        assertSame(p.getKeys().get(8).getCamera(), p.at(1000), "after the last");
        assertEquals(p.getKeys().get(0).getCamera().ray(0.3, 0.7).getOrigin(), p.ray(0.3, 0.7).getOrigin(),
                "a still render is the first key");
    }

    @Test
    void aTurnStaysNearItsCircleAndLooksAtItsTarget() {
        CameraPath p = circle(8, 4.5);
        double worstRadius = 0;
        double worstAim = 0;
        for (double t = 0; t <= 48; t += 0.25) {
            HorizontalCamera c = p.at(t);
            Point3D o = c.getOrigin();
            worstRadius = Math.max(worstRadius, Math.abs(Math.hypot(o.getX(), o.getY()) - 4.5));
            assertEquals(3, o.getZ(), 1e-12, "the keys' height");
            Vector3D toTarget = new Point3D(0, 0, 1).subtract(o).normalize();
            worstAim = Math.max(worstAim, Math.acos(Math.min(1, toTarget.dot(c.getDirection().normalize()))));
        }
        assertTrue(worstRadius < 0.02 * 4.5, "within 2% of the circle: " + worstRadius);
        assertTrue(worstAim < Math.toRadians(1.5), "aims within 1.5 degrees: " + Math.toDegrees(worstAim));
    }

    @Test
    void theMotionIsSmoothAcrossKeysAndTheSeamOfALoop() {
        CameraPath p = circle(8, 4.5);
        double h = 1e-4;
        for (double t : new double[] {6, 12, 24, 42}) {
            // the velocity just before and just after a key agree (a continuous tangent)
            Vector3D before = p.at(t).getOrigin().subtract(p.at(t - h).getOrigin()).scale(1 / h);
            Vector3D after = p.at(t + h).getOrigin().subtract(p.at(t).getOrigin()).scale(1 / h);
            assertTrue(before.subtract(after).norm() < 0.01 * before.norm(), "at " + t + ": " + before + " " + after);
            double turnBefore = angle(p.at(t - h).getDirection(), p.at(t).getDirection()) / h;
            double turnAfter = angle(p.at(t).getDirection(), p.at(t + h).getDirection()) / h;
            assertEquals(turnBefore, turnAfter, 0.01 * turnBefore, "rate of turn at " + t);
        }
        // across the seam: frame 48 is frame 0, and the velocity at 0+ continues that at 48-
        Vector3D end = p.at(48).getOrigin().subtract(p.at(48 - h).getOrigin()).scale(1 / h);
        Vector3D start = p.at(h).getOrigin().subtract(p.at(0).getOrigin()).scale(1 / h);
        assertTrue(end.subtract(start).norm() < 0.01 * end.norm(), end + " " + start);
    }

    static double angle(Vector3D a, Vector3D b) {
        return Math.acos(Math.min(1, a.normalize().dot(b.normalize())));
    }

    @Test
    void azimuthTakesTheShorterWay() {
        Point3D target = new Point3D(0, 0, 0);
        // from looking along -x just above +pi to just below -pi: a small turn, not a full one
        HorizontalCamera a = new HorizontalCamera(new Point3D(0, 0, 1), new Vector3D(-1, 0.1, 0), 1, 1, 1);
        HorizontalCamera b = new HorizontalCamera(new Point3D(0, 0, 1), new Vector3D(-1, -0.1, 0), 1, 1, 1);
        CameraPath p = new CameraPath(List.of(new CameraPath.Key(0, a), new CameraPath.Key(10, b)));
        assertFalse(p.isLoop());
        Vector3D mid = p.at(5).getDirection();
        assertEquals(-1, mid.getX(), 1e-9);
        assertEquals(0, mid.getY(), 1e-9);
        assertEquals(target.getZ(), 0);
    }

    @Test
    void zoomAndStandingStill() {
        Point3D o = new Point3D(1, 2, 3);
        HorizontalCamera wide = new HorizontalCamera(o, new Vector3D(1, 0, 0), 1, 2, 1.5);
        HorizontalCamera tele = new HorizontalCamera(o, new Vector3D(1, 0, 0), 4, 2, 1.5);
        CameraPath p = new CameraPath(List.of(new CameraPath.Key(0, wide), new CameraPath.Key(2, tele)));
        assertEquals(o, p.at(1).getOrigin(), "a camera that stands stays exactly in place");
        assertEquals(2, p.at(1).getFocal(), 1e-12, "the focal length's logarithm moves linearly between two keys");
    }

    @Test
    void invalidPaths() {
        HorizontalCamera c = cam(1, 0, 0, new Point3D(0, 0, 0));
        assertThrows(IllegalArgumentException.class, () -> new CameraPath(List.of()));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> new CameraPath(List.of(new CameraPath.Key(1, c), new CameraPath.Key(1, c))));
        assertTrue(e.getMessage().startsWith("keys must be in strictly increasing time"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> new CameraPath.Key(Double.NaN, c));
        CameraPath one = new CameraPath(List.of(new CameraPath.Key(3, c)));
        assertSame(c, one.at(0));
        assertSame(c, one.at(7.5));
        assertThrows(IllegalArgumentException.class, () -> one.at(Double.POSITIVE_INFINITY));
    }
}
