package org.raja.solid;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.form.Plane;
import org.raja.geometry.SolidLocalGeometry;
import org.raja.renderer.AdvancedRayTracer;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.texturedform.Intersection;
import org.raja.texturedform.TexturedForm;
import org.raja.volume.IsotropicVolume;

/**
 * A face shared by two touching transparent solids (issue 28, item 2): a cube of glass (1.5)
 * standing on a cube of ice (1.31). The face is one interface from one index to the other:
 * Snell's law and the Fresnel factor between 1.5 and 1.31, not the two interfaces of a gap of
 * air, which would reflect totally beyond 41.8 degrees.
 */
class SharedFaceTest {
    private static final PlainTexture CLEAR = new PlainTexture(new LocalTexture(RGB.BLACK, RGB.BLACK, RGB.grey(0.05),
            RGB.BLACK, RGB.grey(0.9), 10, 0));

    private static TexturedForm box(double z0, double z1) {
        return new Intersection(List.of(face(0, 0, z0, 0, 0, -1), face(0, 0, z1, 0, 0, 1), face(2, 0, 0, 1, 0, 0),
                face(-2, 0, 0, -1, 0, 0), face(0, 2, 0, 0, 1, 0), face(0, -2, 0, 0, -1, 0)));
    }

    private static BasicTexturedForm face(double ox, double oy, double oz, double nx, double ny, double nz) {
        return new BasicTexturedForm(new Plane(new Point3D(ox, oy, oz), new Vector3D(nx, ny, nz)), CLEAR);
    }

    private final BasicSolid glass = new BasicSolid(box(0, 1), new IsotropicVolume(1.5), "glass");
    private final BasicSolid ice = new BasicSolid(box(-1, 0), new IsotropicVolume(1.31), "ice");
    private final Aggregate pair = new Aggregate(List.of(ice, glass), DirectedGraph.<Solid>empty(), null);

    /** A ray at {@code degrees} from the vertical, from {@code z} towards the face z = 0. */
    private static Ray towardsTheFace(double z, double degrees) {
        double a = Math.toRadians(degrees);
        double down = z > 0 ? -1 : 1;
        return new Ray(new Point3D(-Math.tan(a) * Math.abs(z), 0.3, z), new Vector3D(Math.sin(a), 0, down * Math.cos(a)));
    }

    /** Snell's refracted direction through a face of normal {@code n} (towards the ray's side). */
    private static Vector3D refracted(Vector3D d, Vector3D n, double n1, double n2) {
        double k = n1 / n2;
        double cosI = -n.dot(d);
        double cos2T = 1 - k * k * (1 - cosI * cosI);
        return d.scale(k).add(k * cosI - Math.sqrt(cos2T), n);
    }

    @Test
    void fromTheGlassTheFaceIsOneInterfaceToTheIce() {
        Ray ray = towardsTheFace(0.5, 50);
        SolidLocalGeometry g = pair.intersection(ray);
        assertNotNull(g);
        assertEquals(0, g.getZ(), 1e-12);
        assertEquals(1.5, g.getInRefractiveIndex(), "the glass on the ray's side");
        assertEquals(1.31, g.getOutRefractiveIndex(), "the ice beyond, with no gap of another index");
        // Snell: 1.5 sin 50 = 1.31 sin t, below the critical angle of the pair (60.8 degrees)
        Vector3D t = refracted(ray.getDirection(), new Vector3D(0, 0, 1), 1.5, 1.31);
        assertEquals(1.5 * Math.sin(Math.toRadians(50)), 1.31 * Math.hypot(t.getX(), t.getY()) / t.norm(), 1e-12);
        SolidLocalGeometry next = pair.intersection(g.spawnTransmittedRay(t));
        assertNotNull(next);
        assertEquals(-1, next.getZ(), 1e-12, "the transmitted ray goes on inside the ice to its bottom");
        assertEquals(1.31, next.getInRefractiveIndex());
        assertTrue(next.outVolumeUndefined(), "below the ice: nothing");
        // the reflected ray stays in the glass
        Vector3D m = ray.getDirection().add(-2 * ray.getDirection().getZ(), new Vector3D(0, 0, 1));
        SolidLocalGeometry back = pair.intersection(g.spawnRay(m));
        assertEquals(1, back.getZ(), 1e-12);
        assertEquals(1.5, back.getInRefractiveIndex());
    }

    @Test
    void fromTheIceTheFaceIsOneInterfaceToTheGlass() {
        SolidLocalGeometry g = pair.intersection(towardsTheFace(-0.5, 30));
        assertEquals(0, g.getZ(), 1e-12);
        assertEquals(1.31, g.getInRefractiveIndex());
        assertEquals(1.5, g.getOutRefractiveIndex());
        assertSame(glass.getTexturedForm(), ((BasicSolid) pair.getSolids().get(1)).getTexturedForm());
    }

    @Test
    void theFresnelFactorIsThatOfThePairOfIndices() {
        double cosI = Math.cos(Math.toRadians(50));
        double sinT = 1.5 / 1.31 * Math.sin(Math.toRadians(50));
        double cosT = Math.sqrt(1 - sinT * sinT);
        double rs = (1.5 * cosI - 1.31 * cosT) / (1.5 * cosI + 1.31 * cosT);
        double rp = (1.31 * cosI - 1.5 * cosT) / (1.31 * cosI + 1.5 * cosT);
        assertEquals((rs * rs + rp * rp) / 2, AdvancedRayTracer.reflectance(cosI, 1.5, 1.31), 1e-15);
        assertTrue(AdvancedRayTracer.reflectance(cosI, 1.5, 1.31) < 0.05, "mostly transmitted");
        assertEquals(1, AdvancedRayTracer.reflectance(cosI, 1.5, 1.0), "a gap of air would reflect it all");
    }

    @Test
    void anOpaqueSolidBeyondTheFaceIsLeftToTheLimitOfAClosingGap() {
        PlainTexture matte = new PlainTexture(LocalTexture.diffuse(RGB.grey(0.5)));
        BasicSolid stone = new BasicSolid(new Intersection(List.of(new BasicTexturedForm(new Plane(new Point3D(0, 0, 0),
                new Vector3D(0, 0, 1)), matte), new BasicTexturedForm(new Plane(new Point3D(0, 0, -1), new Vector3D(0,
                0, -1)), matte))), new IsotropicVolume(1.0), "stone");
        Aggregate onStone = new Aggregate(List.of(stone, glass), DirectedGraph.<Solid>empty(), null);
        SolidLocalGeometry g = onStone.intersection(towardsTheFace(0.5, 20));
        assertEquals(1.5, g.getInRefractiveIndex());
        assertTrue(g.outVolumeUndefined(), "the gap's ambient index");
        assertNull(g.getFarSurface());
        SolidLocalGeometry floor = onStone.intersection(g.spawnTransmittedRay(new Vector3D(0.1, 0, -1)));
        assertEquals(0, floor.getZ(), 1e-12, "the stone's face, at once");
        assertEquals(1.0, floor.getInRefractiveIndex());
    }

    @Test
    void waterFillingAGlasssBoreExactlyMeetsTheGlassThroughOneInterface() {
        // The glass: a cylinder r = 1 between z = 0 and 3, less its bore (r = 0.9 above z = 0.3),
        // cut by a Complement; the water fills the bore exactly, written with its own forms.
        TexturedForm bore = new Intersection(List.of(new BasicTexturedForm(new org.raja.form.Cylinder(new Point3D(0, 0,
                0), new Vector3D(0, 0, 1), 0.9), CLEAR), face(0, 0, 0.3, 0, 0, -1)));
        BasicSolid cup = new BasicSolid(new Intersection(List.of(new BasicTexturedForm(new org.raja.form.Cylinder(
                new Point3D(0, 0, 0), new Vector3D(0, 0, 1), 1), CLEAR), face(0, 0, 3, 0, 0, 1), face(0, 0, 0, 0, 0, -1),
                new org.raja.texturedform.Complement(bore))), new IsotropicVolume(1.5), "cup");
        BasicSolid water = new BasicSolid(new Intersection(List.of(new BasicTexturedForm(new org.raja.form.Cylinder(
                new Point3D(0, 0, 0), new Vector3D(0, 0, 1), 0.9), CLEAR), face(0, 0, 2, 0, 0, 1),
                face(0, 0, 0.3, 0, 0, -1))), new IsotropicVolume(1.33), "water");
        Aggregate glassOfWater = new Aggregate(List.of(cup, water), DirectedGraph.<Solid>empty(), null);
        SolidLocalGeometry side = glassOfWater.intersection(new Ray(new Point3D(0, 0, 1), new Vector3D(1, 0, 0.2)));
        assertEquals(0.9, Math.hypot(side.getX(), side.getY()), 1e-12);
        assertEquals(1.33, side.getInRefractiveIndex());
        assertEquals(1.5, side.getOutRefractiveIndex(), "the glass beyond the bore's wall");
        SolidLocalGeometry out = glassOfWater.intersection(side.spawnTransmittedRay(new Vector3D(1, 0, 0.2)));
        assertEquals(1, Math.hypot(out.getX(), out.getY()), 1e-12, "on through the glass to its outer wall");
        assertEquals(1.5, out.getInRefractiveIndex());
        assertTrue(out.outVolumeUndefined());
        SolidLocalGeometry bottom = glassOfWater.intersection(new Ray(new Point3D(0.2, 0, 1), new Vector3D(0.1, 0, -1)));
        assertEquals(0.3, bottom.getZ(), 1e-12);
        assertEquals(1.33, bottom.getInRefractiveIndex());
        assertEquals(1.5, bottom.getOutRefractiveIndex(), "the glass's thick base below");
    }
}
