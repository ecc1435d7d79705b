package org.raja.geometry;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;
import org.raja.LightRay;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.form.Sphere;

/** The rays a hit point spawns carry the data of the acne rule; a plain ray carries none. */
class LocalGeometryTest {
    private static final Sphere BALL = new Sphere(new Point3D(1, 2, 3), 2);

    @Test
    void aSpawnedRayStartsOnTheSurfaceWithTheSignOfItsNormal() {
        LocalGeometry g = LocalGeometry.of(3, 2, 3, BALL, false); // outer normal (1, 0, 0)
        Vector3D d = new Vector3D(-3, 4, 0);
        Ray r = g.spawnRay(d);
        assertSame(g, r.getOrigin());
        assertSame(BALL, r.getOriginSurface());
        assertEquals(d.normalize(), r.getDirection());
        assertEquals(g.getFormNormal().dot(d.normalize()), r.getOriginDot(), 0.0);
        assertEquals(-0.6, r.getOriginDot(), 1e-15);
    }

    @Test
    void theSignIsThatOfTheFormsOwnNormalEvenWhenTheShapeFlipsIt() {
        LocalGeometry flipped = LocalGeometry.of(3, 2, 3, BALL, true);
        Ray r = flipped.spawnRay(new Vector3D(1, 0, 0));
        assertEquals(1, r.getOriginDot(), 0.0);
        Vector3D n = flipped.getNormal();
        assertEquals(-1, n.getX(), 0.0);
        assertEquals(0, n.getY(), 0.0);
        assertEquals(0, n.getZ(), 0.0);
    }

    @Test
    void aSpawnedLightRayCarriesTheSameDataAndTheLight() {
        LocalGeometry g = LocalGeometry.of(1, 2, 5, BALL, false); // outer normal (0, 0, 1)
        LightRay l = g.spawnLightRay(new Vector3D(0, 0, 2), RGB.WHITE, 7);
        assertSame(BALL, l.getOriginSurface());
        assertEquals(1, l.getOriginDot(), 0.0);
        assertEquals(7, l.getDistance(), 0.0);
        assertSame(RGB.WHITE, l.getLight());
    }

    @Test
    void aPlainRayFromAHitPointStartsOnNoSurface() {
        LocalGeometry g = LocalGeometry.of(3, 2, 3, BALL, false);
        Ray r = new Ray(g, new Vector3D(1, 0, 0));
        assertNull(r.getOriginSurface());
        assertEquals(0, r.getOriginDot(), 0.0);
        // outwards nothing lies ahead; inwards the far side is found, by arithmetic alone
        assertNull(BALL.intersection(r));
        assertEquals(-1, BALL.intersection(new Ray(g, new Vector3D(-1, 0, 0))).getX(), 1e-12);
    }

    @Test
    void aGeometryNeedsItsSurface() {
        assertThrows(IllegalArgumentException.class, () -> LocalGeometry.of(0, 0, 0, null, false));
    }
}
