package org.raja.scene;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.raja.TestGeometry.cross;
import static org.raja.TestGeometry.diff;
import static org.raja.TestGeometry.maxDiff;
import static org.raja.TestGeometry.norm;
import static org.raja.TestGeometry.plus;
import static org.raja.TestGeometry.randomPoint;
import static org.raja.TestGeometry.randomUnit;
import static org.raja.TestGeometry.scale;
import static org.raja.TestGeometry.sub;
import static org.raja.TestGeometry.unit;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.Ray;
import org.raja.Vector3D;

class HorizontalCameraTest {

    private static Point3D move(Point3D p, Vector3D v) {
        return new Point3D(p.getX() + v.getX(), p.getY() + v.getY(), p.getZ() + v.getZ());
    }

    private static Vector3D pos(Point3D p) {
        return new Vector3D(p.getX(), p.getY(), p.getZ());
    }

    @Test
    void raysStartOnTheScreenAtTheInterpolatedCorners() {
        Random rnd = new Random(11001);
        for (int i = 0; i < 2000; i++) {
            Point3D origin = randomPoint(rnd, 50);
            Vector3D dir = randomUnit(rnd).scale(0.1 + 5 * rnd.nextDouble());
            if (Math.hypot(dir.getX(), dir.getY()) < 1e-3 * norm(dir)) {
                continue;
            }
            double focal = 0.1 + 5 * rnd.nextDouble();
            double w = 0.1 + 4 * rnd.nextDouble();
            double h = 0.1 + 4 * rnd.nextDouble();
            HorizontalCamera cam = new HorizontalCamera(origin, dir, focal, w, h);
            // the original's camera, in its order of operations, computed independently
            Vector3D d = unit(dir);
            Point3D c = move(origin, scale(focal, d));
            Vector3D u = unit(new Vector3D(-d.getY(), d.getX(), 0));
            Vector3D v = cross(d, u);
            Point3D tl = move(c, plus(scale(w / 2, u), scale(h / 2, v)));
            Point3D tr = move(c, sub(scale(h / 2, v), scale(w / 2, u)));
            Point3D bl = move(c, sub(scale(w / 2, u), scale(h / 2, v)));
            double x = rnd.nextDouble();
            double y = rnd.nextDouble();
            Point3D p = move(tl, plus(scale(x, diff(tr, tl)), scale(y, diff(bl, tl))));
            Ray ray = cam.ray(x, y);
            double scale = norm(pos(origin)) + focal + w + h;
            assertEquals(0, maxDiff(pos(ray.getOrigin()), pos(p)), 1e-14 * scale);
            assertEquals(0, maxDiff(ray.getDirection(), unit(diff(p, origin))), 1e-14 * scale / focal);
            // the centre of the image is origin + focal d, looking along d
            Ray centre = cam.ray(0.5, 0.5);
            assertEquals(0, maxDiff(pos(centre.getOrigin()), pos(c)), 1e-14 * scale);
            assertEquals(0, maxDiff(centre.getDirection(), d), 1e-15);
            // corners
            assertEquals(0, maxDiff(pos(cam.ray(0, 0).getOrigin()), pos(tl)), 1e-14 * scale);
            assertEquals(0, maxDiff(pos(cam.ray(1, 0).getOrigin()), pos(tr)), 1e-14 * scale);
            assertEquals(0, maxDiff(pos(cam.ray(0, 1).getOrigin()), pos(bl)), 1e-14 * scale);
            // the screen is horizontal: its top edge is level, "up" points up
            assertEquals(cam.ray(0, 0).getOrigin().getZ(), cam.ray(1, 0).getOrigin().getZ(), 1e-14 * scale);
            assertTrue(cam.ray(0.5, 0).getOrigin().getZ() > cam.ray(0.5, 1).getOrigin().getZ());
        }
    }

    @Test
    void leftOfTheImageIsTheViewersLeft() {
        // Looking along +x with z up, the viewer's left is +y: u = (0, 1, 0), v = (0, 0, 1).
        HorizontalCamera cam = new HorizontalCamera(Point3D.ORIGIN, new Vector3D(2, 0, 0), 1, 2, 1);
        Ray tl = cam.ray(0, 0);
        assertEquals(0, maxDiff(pos(tl.getOrigin()), new Vector3D(1, 1, 0.5)), 0);
        assertEquals(0, maxDiff(pos(cam.ray(1, 1).getOrigin()), new Vector3D(1, -1, -0.5)), 0);
        assertEquals(0, maxDiff(tl.getDirection(), new Vector3D(1, 1, 0.5).normalize()), 1e-16);
        assertEquals(new Vector3D(2, 0, 0), cam.getDirection());
        assertEquals(1, cam.getFocal());
        assertEquals(2, cam.getScreenWidth());
        assertEquals(1, cam.getScreenHeight());
    }

    @Test
    void constructorRejectsInvalidArguments() {
        Point3D o = Point3D.ORIGIN;
        Vector3D x = new Vector3D(1, 0, 0);
        assertThrows(IllegalArgumentException.class, () -> new HorizontalCamera(o, new Vector3D(0, 0, 1), 1, 1, 1));
        assertThrows(IllegalArgumentException.class, () -> new HorizontalCamera(o, new Vector3D(0, 0, -3), 1, 1, 1));
        assertThrows(IllegalArgumentException.class, () -> new HorizontalCamera(o, Vector3D.ZERO, 1, 1, 1));
        assertThrows(IllegalArgumentException.class, () -> new HorizontalCamera(o, new Vector3D(Double.NaN, 0, 0), 1, 1, 1));
        assertThrows(IllegalArgumentException.class, () -> new HorizontalCamera(new Point3D(Double.NaN, 0, 0), x, 1, 1, 1));
        assertThrows(IllegalArgumentException.class, () -> new HorizontalCamera(null, x, 1, 1, 1));
        for (double bad : new double[] {0, -1, Double.NaN, Double.POSITIVE_INFINITY}) {
            assertThrows(IllegalArgumentException.class, () -> new HorizontalCamera(o, x, bad, 1, 1));
            assertThrows(IllegalArgumentException.class, () -> new HorizontalCamera(o, x, 1, bad, 1));
            assertThrows(IllegalArgumentException.class, () -> new HorizontalCamera(o, x, 1, 1, bad));
        }
    }

    @Test
    void directionsDoNotDependOnWhereTheCameraIs() {
        // Far from the origin the screen points lose digits, but the directions must not.
        Random rnd = new Random(11002);
        for (int i = 0; i < 500; i++) {
            Vector3D dir = new Vector3D(rnd.nextDouble() - 0.5, rnd.nextDouble() - 0.5, rnd.nextDouble() - 0.5);
            if (Math.hypot(dir.getX(), dir.getY()) < 0.05) {
                continue;
            }
            HorizontalCamera here = new HorizontalCamera(Point3D.ORIGIN, dir, 1.5, 2, 1.5);
            double far = Math.pow(10, 3 + 6 * rnd.nextDouble());
            HorizontalCamera there = new HorizontalCamera(new Point3D(far, -far, far), dir, 1.5, 2, 1.5);
            double x = rnd.nextDouble();
            double y = rnd.nextDouble();
            assertEquals(0, maxDiff(here.ray(x, y).getDirection(), there.ray(x, y).getDirection()), 1e-15,
                    "at " + far);
        }
    }
}
