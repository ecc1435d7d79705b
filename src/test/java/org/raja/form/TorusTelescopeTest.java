package org.raja.form;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.EnumMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Vector3D;
import org.raja.golden.ImageMetrics;
import org.raja.image.Quantization;
import org.raja.light.DirectionalLightSource;
import org.raja.math.QuarticSolver;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.scene.HorizontalCamera;
import org.raja.scene.Scene;
import org.raja.scene.World;
import org.raja.solid.BasicSolid;
import org.raja.texture.DamierTexture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.volume.IsotropicVolume;

/**
 * The telescope of the numerical-stability suite, with a torus: a torus of major radius 0.9
 * and minor radius 0.3, its axis tilted so that the hole shows, at distance D = 10^k from
 * the eye, seen through a matching narrow camera (focal 1, screen 3/D x 2.25/D), checkered
 * and lit from the side; each render is compared with the one at D = 1e5 (where the view is
 * already orthographic to well below a pixel) by the filtered PSNR of the golden tests. The
 * origin is moved to the point of each line nearest the centre before the quartic is solved,
 * so a far torus loses only what the doubles of its position lose.
 */
class TorusTelescopeTest {
    static final Point3D EYE = new Point3D(3, -2, 1);
    static final Vector3D AXIS = new Vector3D(1, 0.3, 0.2);
    static final Vector3D TORUS_AXIS = new Vector3D(1, -0.2, 0.9);
    static final int WIDTH = 200;
    static final int HEIGHT = 150;
    static final int[] KS = {5, 8, 9, 10, 11, 12};
    private static final Map<QuarticSolver, Map<Integer, Double>> PSNR = new EnumMap<>(QuarticSolver.class);

    static Scene build(int k, QuarticSolver solver) {
        double d = Double.parseDouble("1e" + k);
        double n = AXIS.norm();
        Point3D c = new Point3D(EYE.getX() + d * (AXIS.getX() / n), EYE.getY() + d * (AXIS.getY() / n),
                EYE.getZ() + d * (AXIS.getZ() / n));
        DamierTexture checker = new DamierTexture(new RGB(0.9, 0.85, 0.7), new RGB(0.15, 0.3, 0.6), RGB.BLACK,
                RGB.BLACK, 1, 1, 0.25, c.getX(), c.getY());
        BasicSolid ring = new BasicSolid(new BasicTexturedForm(new Torus(c, TORUS_AXIS, 0.9, 0.3, solver), checker),
                IsotropicVolume.VACUUM);
        World world = new World(ring, List.of(new DirectionalLightSource(new Vector3D(-0.3, 1, -0.4), RGB.grey(0.9))),
                new RGB(0.1, 0.15, 0.3), RGB.grey(0.15), IsotropicVolume.VACUUM);
        return new Scene(world, new HorizontalCamera(EYE, AXIS, 1, 3 / d, 2.25 / d));
    }

    static BufferedImage render(Scene s) {
        return new Renderer(RenderOptions.builder().size(WIDTH, HEIGHT).threads(2).build()).render(s);
    }

    @BeforeAll
    static void renderAll() {
        StringBuilder table = new StringBuilder("Torus telescope (" + WIDTH + "x" + HEIGHT
                + "), filtered PSNR against k = 5:\n");
        for (QuarticSolver s : QuarticSolver.values()) {
            BufferedImage reference = render(build(5, s));
            Map<Integer, Double> row = new TreeMap<>();
            table.append(String.format(Locale.ROOT, "  %-6s", s.id()));
            for (int k : KS) {
                double p = k == 5 ? Double.POSITIVE_INFINITY : ImageMetrics.filteredPsnr(reference, render(build(k, s)));
                row.put(k, p);
                table.append(String.format(Locale.ROOT, "  1e%d: %s", k,
                        Double.isInfinite(p) ? "identical" : String.format(Locale.ROOT, "%.1f dB", p)));
            }
            table.append('\n');
            PSNR.put(s, row);
        }
        System.out.print(table);
    }

    @Test
    void theNearRenderShowsTheRingWithItsHole() {
        BufferedImage img = render(build(5, QuarticSolver.FAST));
        int background = Quantization.toPixel(new double[] {0.1, 0.15, 0.3});
        // The centre of the image looks through the hole at the background.
        assertTrue(ImageMetrics.maxDifference(crop(img, WIDTH / 2, HEIGHT / 2), crop(solid(background), 0, 0)) <= 1,
                "the hole");
        int covered = 0;
        for (int y = 0; y < HEIGHT; y++) {
            for (int x = 0; x < WIDTH; x++) {
                covered += (img.getRGB(x, y) & 0xffffff) == background ? 0 : 1;
            }
        }
        double share = covered / (double) (WIDTH * HEIGHT);
        assertTrue(share > 0.15 && share < 0.6, "share of the image covered by the ring: " + share);
    }

    private static BufferedImage solid(int rgb) {
        BufferedImage b = new BufferedImage(1, 1, BufferedImage.TYPE_INT_RGB);
        b.setRGB(0, 0, rgb);
        return b;
    }

    private static BufferedImage crop(BufferedImage img, int x, int y) {
        return img.getSubimage(x, y, 1, 1);
    }

    @Test
    void farTorusMatchesTheNearOne() {
        for (QuarticSolver s : QuarticSolver.values()) {
            Map<Integer, Double> row = PSNR.get(s);
            assertTrue(row.get(8) >= 50, s + " at 1e8: " + row.get(8));
            assertTrue(row.get(9) >= 45, s + " at 1e9: " + row.get(9));
            assertTrue(row.get(10) >= 40, s + " at 1e10: " + row.get(10));
            assertTrue(row.get(11) >= 35, s + " at 1e11: " + row.get(11));
            assertTrue(row.get(12) >= 30, s + " at 1e12: " + row.get(12));
        }
    }

    @Test
    void bothSolversRenderTheSameRing() {
        for (int k : new int[] {5, 10}) {
            double p = ImageMetrics.filteredPsnr(render(build(k, QuarticSolver.FAST)), render(build(k, QuarticSolver.ROBUST)));
            assertTrue(p >= 50, "fast vs robust at 1e" + k + ": " + p);
        }
    }
}
