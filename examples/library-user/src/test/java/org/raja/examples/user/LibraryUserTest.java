package org.raja.examples.user;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.form.BasicFormContract;
import org.raja.geometry.LocalGeometry;
import org.raja.renderer.RenderJob;
import org.raja.renderer.RenderProgress;
import org.raja.scene.HorizontalCamera;
import org.raja.scene.Scene;
import org.raja.solid.Material;
import org.raja.texture.LocalTexture;
import org.raja.volume.IsotropicVolume;

/**
 * The library as a user sees it, through its published artifacts only: the builders and
 * presets, a render job with progress and cancel, and a form of one's own under the test
 * kit's contract.
 */
class LibraryUserTest {
    @TempDir
    Path dir;

    // ------------------------------------------------------------------ the form

    @Test
    void theBoxKeepsTheBasicFormContract() {
        BasicFormContract.verify(new Box(new Point3D(-1, -1, -1), new Point3D(1, 1, 1)), new Point3D(0, 0, 0), 1.5);
        BasicFormContract.verify(new Box(new Point3D(2, -3, 0.5), new Point3D(2.5, 1, 4)), new Point3D(2.2, -1, 2), 2);
    }

    @Test
    void theBoxIsHitOnItsFaces() {
        Box box = new Box(new Point3D(-0.5, 0.8, 0), new Point3D(0.5, 1.8, 1));
        LocalGeometry g = box.intersection(new Ray(new Point3D(-7, 1.3, 0.5), new Vector3D(1, 0, 0)));
        assertEquals(0, g.distance(new Point3D(-0.5, 1.3, 0.5)));
        assertEquals(new Vector3D(-1, 0, 0), g.getNormal());
        assertTrue(box.contains(g) && !box.strictlyContains(g));
        assertThrows(IllegalArgumentException.class, () -> new Box(new Point3D(0, 0, 0), new Point3D(1, 0, 1)));
    }

    // ------------------------------------------------------------------ builders and presets

    @Test
    void buildersKeepTheFileFormatsDefaults() {
        LocalTexture t = LocalTexture.builder().kd(0.5).build();
        assertEquals(LocalTexture.DEFAULT_NS, t.getNs());
        assertTrue(t.getKrg().isBlack() && t.getKtg().isBlack());
        IllegalStateException e = assertThrows(IllegalStateException.class,
                () -> HorizontalCamera.builder().origin(new Point3D(0, 0, 0)).build());
        assertTrue(e.getMessage().contains("'direction'"), e.getMessage());
        assertEquals(1.5, ((IsotropicVolume) Material.glass(1.5).getVolume()).getIndex());
        assertEquals(LocalTexture.glass(), ((org.raja.texture.PlainTexture) Material.glass(1.5).getTexture())
                .getLocalTexture());
    }

    // ------------------------------------------------------------------ rendering

    private static boolean bluish(int rgb) {
        int r = (rgb >> 16) & 0xff;
        int g = (rgb >> 8) & 0xff;
        int b = rgb & 0xff;
        return b > 100 && b > 1.8 * r && b > 1.4 * g;
    }

    private static boolean golden(int rgb) {
        int r = (rgb >> 16) & 0xff;
        int g = (rgb >> 8) & 0xff;
        int b = rgb & 0xff;
        return r > 90 && g > 60 && b < 0.6 * g;
    }

    @Test
    void rendersWithProgressToTheLastTile() throws Exception {
        Scene scene = LibraryUser.scene();
        List<RenderProgress> reports = new ArrayList<>();
        BufferedImage image = LibraryUser.render(scene, 160, 120, reports);
        assertEquals(160, image.getWidth());
        assertFalse(reports.isEmpty(), "no progress report");
        int total = reports.get(0).getTilesTotal();
        int most = 0;
        for (RenderProgress p : reports) {
            assertEquals(total, p.getTilesTotal());
            most = Math.max(most, p.getTilesDone());
        }
        assertEquals(total, most, "some report must say every tile is done");
        int box = 0;
        int gold = 0;
        for (int y = 0; y < 120; y++) {
            for (int x = 0; x < 160; x++) {
                box += bluish(image.getRGB(x, y)) && y > 40 ? 1 : 0;
                gold += golden(image.getRGB(x, y)) ? 1 : 0;
            }
        }
        System.out.println("library user, 160x120: " + reports.size() + " progress reports, " + box
                + " pixels of the blue box below the horizon, " + gold + " gold pixels");
        assertTrue(box > 100, "the blue box should show: " + box + " pixels");
        assertTrue(gold > 100, "the gold ball should show: " + gold + " pixels");
        Path png = dir.resolve("user.png");
        ImageIO.write(image, "png", png.toFile());
        assertEquals(image.getRGB(80, 60), ImageIO.read(png.toFile()).getRGB(80, 60));
    }

    @Test
    void aCancelledRenderStops() {
        long start = System.nanoTime();
        RenderJob<BufferedImage> job = LibraryUser.startAndCancel(LibraryUser.scene());
        long ms = (System.nanoTime() - start) / 1_000_000;
        assertTrue(job.getResult().isCancelled(), "the job should be cancelled");
        assertTrue(job.isCancelRequested());
        RenderProgress p = job.getProgress();
        System.out.println("cancelled 1600x1200 render: stopped after " + ms + " ms, " + p);
        assertTrue(p.getTilesDone() < p.getTilesTotal(), "it stopped before the end: " + p);
    }

    @Test
    void theProgramWritesItsImage() throws Exception {
        Path png = dir.resolve("main.png");
        LibraryUser.main(new String[] {png.toString(), "80", "60"});
        BufferedImage img = ImageIO.read(png.toFile());
        assertEquals(80, img.getWidth());
        assertEquals(60, img.getHeight());
        assertTrue(new RGB(0, 0, 0).isBlack());
    }
}
