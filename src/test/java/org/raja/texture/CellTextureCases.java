package org.raja.texture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;

import java.awt.image.BufferedImage;
import java.util.List;
import java.util.Random;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.form.Plane;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.scene.HorizontalCamera;
import org.raja.scene.Scene;
import org.raja.scene.World;
import org.raja.solid.BasicSolid;
import org.raja.texturedform.BasicTexturedForm;

/**
 * What the tests of DamierTexture, HamierTexture and MamierTexture share: the original's
 * test vectors, random parameter sets and points (a quarter of them exactly on grid lines),
 * and a render of the plane z = 0 whose every pixel is predicted from a formula.
 */
final class CellTextureCases {
    static final RGB UN = new RGB(1, 0, 0);
    static final RGB DEUX = new RGB(0, 0, 1);
    static final RGB KR = new RGB(0.25, 0.5, 0.125);
    static final RGB KT = new RGB(0.375, 0, 0.75);

    /** Makes one of the three textures. */
    interface Maker {
        Texture make(RGB kdUn, RGB kdDeux, RGB kr, RGB kt, int ns, int nt, double step, double x, double y);
    }

    /** Which colour a formula gives at (px, py) for the parameters step, x, y: true for kdUn. */
    interface Formula {
        boolean un(double px, double py, double step, double x, double y);
    }

    /** The points of the original's test vectors, for step 0.5, x 0.5, y 0. */
    static final double[][] VECTOR_POINTS = {
        {0.2, 0.1}, {1.2, 0.3}, {2.1, 0.4}, {0.3, -1.2}, {-0.9, -2.4}, {-2.2, 0.6},
        {0.5, 0.0}, {0.0, 0.5}, {1.0, 0.5}, {1.5, -0.5}, {3.3, 1.9}, {-1.7, -0.2},
    };

    private CellTextureCases() {
    }

    /** Asserts the original's answers ('U' kdUn, 'D' kdDeux, one per point of {@link #VECTOR_POINTS}). */
    static void assertVectors(Maker maker, String expected) {
        Texture t = maker.make(UN, DEUX, KR, KT, 7, 2, 0.5, 0.5, 0);
        for (int k = 0; k < VECTOR_POINTS.length; k++) {
            double[] p = VECTOR_POINTS[k];
            for (double z : new double[] {0, -3.75, 1e6}) {
                RGB kd = t.getLocalTexture(new Point3D(p[0], p[1], z)).getKd();
                assertSame(expected.charAt(k) == 'U' ? UN : DEUX, kd, "at (" + p[0] + ", " + p[1] + ", " + z + ")");
            }
        }
    }

    /** The original's test vectors as a formula sees them: 'U' where it gives kdUn. */
    static String vectors(Formula f) {
        StringBuilder b = new StringBuilder();
        for (double[] p : VECTOR_POINTS) {
            b.append(f.un(p[0], p[1], 0.5, 0.5, 0) ? 'U' : 'D');
        }
        return b.toString();
    }

    /** The grid of row j (top: j = 3) and column i (from -4) of the original's tables, for step 1. */
    static String table(Maker maker) {
        Texture t = maker.make(UN, DEUX, KR, KT, 1, 1, 1, 0, 0);
        StringBuilder b = new StringBuilder();
        for (int j = 3; j >= -3; j--) {
            for (int i = -4; i <= 4; i++) {
                b.append(t.getLocalTexture(new Point3D(i + 0.5, j + 0.5, 0)).getKd() == UN ? '#' : '.');
            }
            b.append('\n');
        }
        return b.toString();
    }

    /**
     * Compares a texture with a formula on 60 parameter sets (steps from -3 to 3, dyadic ones
     * among them so that grid lines are exact, offsets with x ≠ y, and a step of 0) and
     * {@code points} points each, a quarter of them on grid lines of either orientation.
     * Every local texture must be kdUn's or kdDeux's, with kr, kt, ns and nt. With
     * {@code positiveSteps} (for DamierTexture, which refuses other steps) a step s ≤ 0
     * becomes 0.125 - s.
     *
     * @return the number of points where the texture and the formula disagree
     */
    static long mismatches(Maker maker, Formula formula, long seed, int points, boolean assertLocal,
            boolean positiveSteps) {
        Random rnd = new Random(seed);
        long mismatches = 0;
        for (int set = 0; set < 60; set++) {
            double step;
            if (set == 0) {
                step = 0;
            } else if (set % 3 == 0) {
                step = (rnd.nextInt(48) - 24) / 8.0; // dyadic, possibly 0 or negative
            } else {
                step = (rnd.nextBoolean() ? 1 : -1) * (0.05 + 2.95 * rnd.nextDouble());
            }
            if (positiveSteps && !(step > 0)) {
                step = 0.125 - step;
            }
            double x = set % 2 == 0 ? (rnd.nextInt(41) - 20) / 8.0 : 10 * rnd.nextDouble() - 5;
            double y = x + (set % 5 == 0 ? (rnd.nextInt(17) - 8) / 4.0 : 10 * rnd.nextDouble() - 5);
            Texture t = maker.make(UN, DEUX, KR, KT, 7, 3, step, x, y);
            LocalTexture un = null;
            LocalTexture deux = null;
            for (int n = 0; n < points; n++) {
                double px = 20 * rnd.nextDouble() - 10;
                double py = 20 * rnd.nextDouble() - 10;
                int kind = rnd.nextInt(8);
                // points on grid lines: offset + k step, along x, y or both (both offsets, as
                // the swapped Hamier puts its lines elsewhere)
                double ox = rnd.nextBoolean() ? x : y;
                double oy = rnd.nextBoolean() ? y : x;
                if (kind == 0 || kind == 2) {
                    px = ox + (rnd.nextInt(41) - 20) * step;
                }
                if (kind == 1 || kind == 2) {
                    py = oy + (rnd.nextInt(41) - 20) * step;
                }
                LocalTexture lt = t.getLocalTexture(new Point3D(px, py, 100 * rnd.nextGaussian()));
                boolean isUn = lt.getKd() == UN;
                if (assertLocal) {
                    if (isUn) {
                        un = un == null ? lt : un;
                        assertSame(un, lt, "the same local texture for every kdUn cell");
                    } else {
                        assertSame(DEUX, lt.getKd());
                        deux = deux == null ? lt : deux;
                        assertSame(deux, lt, "the same local texture for every kdDeux cell");
                    }
                    assertSame(KR, lt.getKrl());
                    assertSame(KR, lt.getKrg());
                    assertSame(KT, lt.getKtl());
                    assertSame(KT, lt.getKtg());
                    assertEquals(7, lt.getNs());
                    assertEquals(3, lt.getNt());
                }
                if (isUn != formula.un(px, py, step, x, y)) {
                    mismatches++;
                }
            }
        }
        return mismatches;
    }

    /** The camera of the pixel-by-pixel comparison: oblique, looking down at z = 0. */
    static final HorizontalCamera CAMERA = new HorizontalCamera(new Point3D(-2.5, -3.1, 2.2), new Vector3D(1, 1.3, -0.9),
            1, 1.2, 0.9);

    /**
     * Renders the plane z = 0 with a texture (kdUn red, kdDeux blue, ambient light 1, no
     * lights, step 0.37, x 0.3, y -0.45) at 160x120, and counts the pixels whose colour the
     * formula, evaluated at the camera ray's own intersection with the plane, gets wrong.
     *
     * @return {mismatched pixels, pixels where the formula predicts a change from the left
     *         or upper neighbour}
     */
    static int[] pixelMismatches(Maker maker, Formula formula) {
        double step = 0.37;
        double x = 0.3;
        double y = -0.45;
        Texture t = maker.make(UN, DEUX, RGB.BLACK, RGB.BLACK, 0, 0, step, x, y);
        BasicSolid plane = new BasicSolid(new BasicTexturedForm(new Plane(Point3D.ORIGIN, new Vector3D(0, 0, 1)), t));
        World world = new World(plane, List.of(), RGB.BLACK, RGB.WHITE,
                org.raja.volume.IsotropicVolume.VACUUM);
        int w = 160;
        int h = 120;
        BufferedImage image = new Renderer(RenderOptions.builder().size(w, h).threads(2).build())
                .render(new Scene(world, CAMERA));
        int mismatches = 0;
        int changes = 0;
        boolean[][] predicted = new boolean[w][h];
        for (int i = 0; i < w; i++) {
            for (int j = 0; j < h; j++) {
                Ray r = CAMERA.ray((i + 0.5) / w, (j + 0.5) / h);
                double s = -r.getOrigin().getZ() / r.getDirection().getZ();
                int rgb = image.getRGB(i, j) & 0xffffff;
                if (!(s > 0)) {
                    assertEquals(0, rgb, "the sky is black");
                    continue;
                }
                double px = r.getOrigin().getX() + s * r.getDirection().getX();
                double py = r.getOrigin().getY() + s * r.getDirection().getY();
                predicted[i][j] = formula.un(px, py, step, x, y);
                int expected = predicted[i][j] ? 0xff0000 : 0x0000ff;
                if (rgb != expected) {
                    mismatches++;
                }
                if ((i > 0 && predicted[i - 1][j] != predicted[i][j]) || (j > 0 && predicted[i][j - 1] != predicted[i][j])) {
                    changes++;
                }
            }
        }
        return new int[] {mismatches, changes};
    }
}
