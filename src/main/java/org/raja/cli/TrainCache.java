package org.raja.cli;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import org.raja.io.SceneReader;

/**
 * The launcher's training run for the JVM's start-up cache (Java 25's AOT cache keeps
 * method profiles): a large generated scene is read, so that the reader's methods are
 * profiled as a big file uses them, then the command given is run as {@code raja} would.
 * Not a command of {@code raja}: the launcher starts it with {@code -cp}.
 */
public final class TrainCache {
    /**
     * The spheres along each side of the generated scene: 40,000 spheres, about 15 MB of text.
     * The 300x300 grid's read after a training on 3,600 spheres: median 37.1 MB/s; on 40,000:
     * 47.5 (15 alternated runs each); the training takes 5.4 s instead of 4.6.
     */
    static final int GRID = 200;

    private TrainCache() {
    }

    /**
     * Reads a generated scene of {@value #GRID}² spheres (written to a temporary file, then
     * deleted; skipped when it cannot be written), then runs {@code args} as {@link Main#run}
     * does and exits with its code.
     *
     * @param args the command to run afterwards, e.g. {@code render scene.raj -q -o out.png}
     */
    public static void main(String[] args) {
        try {
            Path grid = Files.createTempFile("raja-train-", ".raj");
            try {
                Files.writeString(grid, grid(GRID), StandardCharsets.US_ASCII);
                SceneReader.standard().read(grid);
            } finally {
                Files.deleteIfExists(grid);
            }
        } catch (IOException e) {
            // no room for the file: the cache is trained on the command alone, as before
        }
        System.exit(Main.run(args));
    }

    /**
     * @param n the spheres along each side
     * @return a scene in the original's notation: a floor and {@code n}² small spheres, each
     *     with its own labelled texture
     */
    static String grid(int n) {
        StringBuilder s = new StringBuilder(400 * n * n + 1000);
        s.append("raja.renderer.Scene {\n world = raja.renderer.World {\n  solid = raja.shape.Aggregate {\n"
                + "   solids = [\n    raja.shape.BasicSolid { texturedForm = raja.shape.BasicTexturedForm {"
                + " form = raja.shape.Plane { origin = raja.Point3D { 0.0 ; 0.0 ; 0.0 }"
                + " normal = raja.Vector3D { 0.0 ; 0.0 ; 1.0 } }\n     texture = raja.test.DamierTexture {"
                + " kdUn = raja.RGB { 0.9 ; 0.9 ; 0.9 } kdDeux = raja.RGB { 0.3 ; 0.3 ; 0.3 }"
                + " kr = raja.RGB (@k0) { 0.0 ; 0.0 ; 0.0 } kt = @k0 ns = 1 nt = 1 step = 1.0 x = 0.0 y = 0.0 } } }\n");
        double sp = 10.0 / n;
        double r = sp * 0.4;
        int k = 0;
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < n; j++) {
                double x = -5 + sp * (i + 0.5);
                double y = -5 + sp * (j + 0.5);
                s.append(String.format(Locale.ROOT, "    , raja.shape.BasicSolid { texturedForm ="
                        + " raja.shape.BasicTexturedForm { form = raja.shape.Sphere { center = raja.Point3D"
                        + " { %.6f ; %.6f ; %.6f } radius = %.6f } texture = raja.shape.PlainTexture (@t%d) {"
                        + " localTexture = raja.shape.LocalTexture { kd = raja.RGB { %.3f ; 0.300 ; %.3f }"
                        + " krl = 0.5 krg = 0.2 ktl = 0.0 ktg = 0.0 ns = 20 nt = 0 } } } }\n",
                        x, y, r, r, k++, 0.2 + 0.7 * i / Math.max(1, n - 1), 0.2 + 0.7 * j / Math.max(1, n - 1)));
            }
        }
        s.append("   ]\n   priorities = [[ ]]\n  }\n  lights = [ raja.light.PointLightSource {"
                + " origin = raja.Point3D { -10.0 ; -6.0 ; 12.0 } light = raja.RGB { 1.0 ; 1.0 ; 1.0 } } ]\n"
                + "  backgroundLight = raja.RGB { 0.2 ; 0.3 ; 0.5 }\n  ambiantLight = raja.RGB { 0.15 ; 0.15 ; 0.15 }\n"
                + " }\n camera = raja.renderer.HorizontalCamera { origin = raja.Point3D { -9.0 ; 0.0 ; 7.0 }"
                + " direction = raja.Vector3D { 1.0 ; 0.0 ; -0.8 } focal = 1.2 screenWidth = 2.0 screenHeight = 1.5 }\n}\n");
        return s.toString();
    }
}
