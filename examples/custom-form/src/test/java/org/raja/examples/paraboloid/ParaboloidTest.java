package org.raja.examples.paraboloid;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.raja.Point3D;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.form.BasicFormContract;
import org.raja.geometry.LocalGeometry;
import org.raja.io.SceneException;
import org.raja.io.SceneReader;
import org.raja.io.SceneRegistry;
import org.raja.io.SceneWriter;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.scene.Scene;

/** The example form: its contract, its registration both ways, and a render of its scene. */
class ParaboloidTest {
    static final Path SCENE = Path.of(System.getProperty("basedir", ".")).resolve("scenes").resolve("paraboloid.raj");
    private static final Paraboloid BOWL = new Paraboloid(new Point3D(0, 0, 0), new Vector3D(0, 0, 2), 0.25);

    @TempDir
    Path dir;

    // ------------------------------------------------------------------ the form

    @Test
    void crossingsNormalsAndContainment() {
        double[] out = new double[BOWL.maxRoots()];
        // z = (x² + y²) / (4 f) = x² for f = 1/4: the line z = 1 meets it at x = ±1.
        assertEquals(2, BOWL.roots(-5, 0, 1, 1, 0, 0, out));
        assertEquals(4, out[0], 1e-15);
        assertEquals(6, out[1], 1e-15);
        assertEquals(1, BOWL.roots(0.5, 0, 10, 0, 0, -1, out), "parallel to the axis: once");
        assertEquals(9.75, out[0], 1e-15);
        assertEquals(0, BOWL.roots(-5, 0, -1, 1, 0, 0, out), "below the apex");
        Vector3D n = BOWL.normal(1, 0, 1);
        assertEquals(1, n.norm(), 1e-15);
        assertTrue(n.getX() > 0 && n.getZ() < 0, "outward, away from the inside of the bowl: " + n);
        assertTrue(BOWL.contains(new Point3D(0, 0, 1)));
        assertFalse(BOWL.contains(new Point3D(2, 0, 1)));
        assertTrue(BOWL.contains(new Point3D(1, 0, 1)), "closed");
        assertFalse(BOWL.strictlyContains(new Point3D(1, 0, 1)), "open");
        assertSame(org.raja.shape.Bounds.INFINITE, BOWL.bounds(), "unbounded: no finite box");
    }

    @Test
    void keepsTheBasicFormContract() {
        // the library's contract check (its test jar): roots, containment, normals, acne, bounds
        BasicFormContract.verify(BOWL, new Point3D(0, 0, 1), 1.5);
        BasicFormContract.verify(new Paraboloid(new Point3D(3, -2, 1), new Vector3D(1, 1, 0), 2), new Point3D(4, -1, 1), 3);
    }

    @Test
    void aRayFromItsOwnHitPointDoesNotFindItAgain() {
        LocalGeometry g = BOWL.intersection(new Ray(new Point3D(-5, 0, 1), new Vector3D(1, 0, 0)));
        assertEquals(-1, g.getX(), 1e-15);
        // Leaving inwards it crosses the far wall; leaving outwards it finds nothing.
        LocalGeometry far = BOWL.intersection(g.spawnRay(new Vector3D(1, 0, 0)));
        assertEquals(1, far.getX(), 1e-14);
        assertNull(BOWL.intersection(g.spawnRay(new Vector3D(-1, 0, 0))));
    }

    // ------------------------------------------------------------------ registration

    @Test
    void theServiceFileInstallsTheExtension() {
        SceneRegistry r = SceneRegistry.withInstalledExtensions(ParaboloidTest.class.getClassLoader());
        assertSame(Paraboloid.class, r.find(ParaboloidExtension.NAME).getJavaClass());
        assertSame(Paraboloid.class, r.find("Paraboloid").getJavaClass(), "the short name works too");
        assertNull(SceneRegistry.standard().find(ParaboloidExtension.NAME), "the standard registry stays as it was");
    }

    @Test
    void explicitRegistrationReadsAndWrites() {
        SceneRegistry r = SceneRegistry.standard().with(new ParaboloidExtension());
        Paraboloid p = new SceneReader(r).read("examples.Paraboloid { apex = Point3D { 1 ; 2 ; 3 } "
                + "axis = Vector3D { 0 ; 0 ; 5 } focal = 0.5 }", "p.raj", Paraboloid.class);
        assertEquals(new Point3D(1, 2, 3), p.getApex());
        assertEquals(new Point3D(1, 2, 3.5), p.getFocus());
        String text = new SceneWriter(r).write(p);
        Paraboloid back = new SceneReader(r).read(text, "back.raj", Paraboloid.class);
        assertEquals(p.getGivenAxis(), back.getGivenAxis());
        assertEquals(p.getFocal(), back.getFocal());
        SceneException e = assertThrows(SceneException.class, () -> new SceneReader(r).read(
                "Paraboloid { apex = Point3D { 0 ; 0 ; 0 } axis = Vector3D { 0 ; 0 ; 1 } focal = -1 }", "bad.raj",
                Paraboloid.class));
        assertTrue(e.getMessage().startsWith("bad.raj:1:"), e.getMessage());
        assertTrue(e.getMessage().contains("focal must be positive"), e.getMessage());
        assertThrows(SceneException.class, () -> SceneReader.standard().read(Files.readString(SCENE), "std.raj"),
                "without the extension the name is unknown");
    }

    // ------------------------------------------------------------------ rendering

    private static boolean reddish(int rgb) {
        int r = (rgb >> 16) & 0xff;
        int g = (rgb >> 8) & 0xff;
        int b = rgb & 0xff;
        return r > 25 && r > 2.5 * g && r > 2.5 * b;
    }

    private static boolean golden(int rgb) {
        int r = (rgb >> 16) & 0xff;
        int g = (rgb >> 8) & 0xff;
        int b = rgb & 0xff;
        return r > 120 && g > 80 && b < g * 0.6;
    }

    @Test
    void rendersTheSceneWithTheDish() throws Exception {
        Path png = dir.resolve("paraboloid.png");
        RenderParaboloid.render(SCENE, 160, 120, png);
        BufferedImage img = ImageIO.read(png.toFile());
        assertEquals(160, img.getWidth());
        int red = 0;
        int gold = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                red += reddish(img.getRGB(x, y)) ? 1 : 0;
                gold += golden(img.getRGB(x, y)) ? 1 : 0;
            }
        }
        // The red outside and the gold inside of the dish both show, each on a good part of the image.
        System.out.println("paraboloid scene, 160x120: " + red + " red pixels, " + gold + " gold pixels");
        assertTrue(red > 150, "red pixels: " + red);
        assertTrue(gold > 150, "gold pixels: " + gold);
        // The top corners see the sky, the bottom ones the floor: neither red nor gold.
        for (int[] p : new int[][] {{0, 0}, {159, 0}, {0, 119}, {159, 119}}) {
            int c = img.getRGB(p[0], p[1]);
            assertFalse(reddish(c) || golden(c), "corner " + p[0] + "," + p[1]);
        }
        // The same scene read explicitly renders the same image.
        Scene s = new SceneReader(SceneRegistry.standard().with(ParaboloidExtension.TYPE)).read(SCENE);
        BufferedImage again = new Renderer(RenderOptions.builder().size(160, 120).build()).render(s);
        for (int y = 0; y < 120; y += 7) {
            for (int x = 0; x < 160; x += 7) {
                assertEquals(img.getRGB(x, y) & 0xffffff, again.getRGB(x, y) & 0xffffff);
            }
        }
        assertInstanceOf(Scene.class, s);
    }
}
