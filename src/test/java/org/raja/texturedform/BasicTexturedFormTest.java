package org.raja.texturedform;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.raja.TestGeometry.maxDiff;
import static org.raja.TestGeometry.randomPoint;
import static org.raja.TestGeometry.randomUnit;
import static org.raja.texturedform.CsgFixtures.id;
import static org.raja.texturedform.CsgFixtures.randomForm;
import static org.raja.texturedform.CsgFixtures.samplePoints;
import static org.raja.texturedform.CsgFixtures.tex;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.raja.LightRay;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.form.BasicForm;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.geometry.LocalGeometry;
import org.raja.geometry.TexturedLocalGeometry;
import org.raja.texture.DamierTexture;
import org.raja.texture.PlainTexture;

class BasicTexturedFormTest {

    @Test
    void rejectsNulls() {
        Sphere s = new Sphere(Point3D.ORIGIN, 1);
        PlainTexture t = tex(1);
        assertThrows(NullPointerException.class, () -> new BasicTexturedForm(null, t));
        assertThrows(NullPointerException.class, () -> new BasicTexturedForm(s, null));
        assertThrows(NullPointerException.class, () -> new BasicTexturedForm(s, t, null));
        assertThrows(NullPointerException.class, () -> new BasicTexturedForm(s, null, t));
    }

    @Test
    void oneTextureDressesBothSides() {
        PlainTexture t = tex(0.5);
        BasicTexturedForm f = new BasicTexturedForm(new Sphere(Point3D.ORIGIN, 1), t);
        assertSame(t, f.getTextureIn());
        assertSame(t, f.getTextureOut());
    }

    @Test
    void hitsCarryTheFormTheNormalAndBothTextures() {
        Random rnd = new Random(9001);
        for (int i = 0; i < 2000; i++) {
            BasicForm form = randomForm(rnd, i);
            BasicTexturedForm f = new BasicTexturedForm(form, tex(0.25), tex(0.75));
            Ray ray = new Ray(randomPoint(rnd, 6), randomUnit(rnd));
            LocalGeometry bare = form.intersection(ray);
            TexturedLocalGeometry g = f.intersection(ray);
            if (bare == null) {
                assertNull(g);
                continue;
            }
            assertTrue(bare.sameLocation(g));
            assertSame(form, g.getSurface());
            assertFalse(g.isFlipped());
            assertEquals(0, maxDiff(g.getNormal(), bare.getNormal()), 0);
            assertEquals(0.25, id(g.getInLocalTexture()));
            assertEquals(0.75, id(g.getOutLocalTexture()));
        }
    }

    @Test
    void containmentIsTheFormsIdentityAware() {
        Random rnd = new Random(9002);
        for (int i = 0; i < 300; i++) {
            BasicForm form = randomForm(rnd, i);
            BasicTexturedForm f = new BasicTexturedForm(form, tex(1));
            for (Point3D p : samplePoints(rnd, 10, form)) {
                assertEquals(form.contains(p), f.contains(p));
                assertEquals(form.strictlyContains(p), f.strictlyContains(p));
            }
            TexturedLocalGeometry g = f.intersection(new Ray(randomPoint(rnd, 6), randomUnit(rnd)));
            if (g != null) {
                assertTrue(f.contains(g));
                assertFalse(f.strictlyContains(g));
            }
        }
    }

    @Test
    void texturesAreEvaluatedAtTheHitPoint() {
        // The original's checkerboard, step 1 from (0, 0): squares with i - j even get kdUn.
        DamierTexture damier = new DamierTexture(RGB.grey(0.9), RGB.grey(0.1), RGB.BLACK, RGB.BLACK, 1, 1, 1, 0, 0);
        BasicTexturedForm floor = new BasicTexturedForm(new Plane(Point3D.ORIGIN, new Vector3D(0, 0, 1)), damier);
        Random rnd = new Random(9003);
        for (int k = 0; k < 1000; k++) {
            double x = 20 * rnd.nextDouble() - 10;
            double y = 20 * rnd.nextDouble() - 10;
            if (Math.abs(x - Math.rint(x)) < 1e-9 || Math.abs(y - Math.rint(y)) < 1e-9) {
                continue;
            }
            TexturedLocalGeometry g = floor.intersection(new Ray(new Point3D(x, y, 5), new Vector3D(0, 0, -1)));
            long i = (long) Math.floor(x);
            long j = (long) Math.floor(y);
            double expected = Math.floorMod(i - j, 2) == 0 ? 0.9 : 0.1;
            assertEquals(expected, id(g.getOutLocalTexture()), "at " + x + ", " + y);
        }
    }

    @Test
    void shadowsOfABareTexturedForm() {
        BasicTexturedForm f = new BasicTexturedForm(new Sphere(Point3D.ORIGIN, 1), tex(1));
        Point3D from = new Point3D(-3, 0, 0);
        assertTrue(f.intersects(new LightRay(from, new Vector3D(1, 0, 0), RGB.WHITE, 2.5)));
        assertFalse(f.intersects(new LightRay(from, new Vector3D(1, 0, 0), RGB.WHITE, 1.5)));
        assertFalse(f.intersects(new LightRay(from, new Vector3D(0, 1, 0), RGB.WHITE, 100)));
    }
}
