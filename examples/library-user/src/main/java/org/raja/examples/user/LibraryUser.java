package org.raja.examples.user;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import javax.imageio.ImageIO;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Vector3D;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.light.PointLightSource;
import org.raja.renderer.RenderJob;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.RenderProgress;
import org.raja.renderer.Renderer;
import org.raja.scene.HorizontalCamera;
import org.raja.scene.Scene;
import org.raja.scene.World;
import org.raja.solid.Aggregate;
import org.raja.solid.BasicSolid;
import org.raja.solid.DirectedGraph;
import org.raja.solid.Material;
import org.raja.texture.DamierTexture;
import org.raja.texture.LocalTexture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.volume.IsotropicVolume;

/**
 * What a new user of the library writes: a scene built in Java with the builders and the
 * material presets (and a {@link Box} of its own), rendered as a background job that reports
 * its progress, and a second job cancelled as soon as it has started.
 *
 * <p>Run it after {@code mvn -B verify -f examples/library-user/pom.xml}:
 * {@code java -cp examples/library-user/target/classes:target/raja-0.5.0-SNAPSHOT.jar:COMMONS_MATH3_JAR
 * org.raja.examples.user.LibraryUser out.png} (commons-math3 3.6.1, from the local Maven
 * repository).
 */
public final class LibraryUser {
    private LibraryUser() {
    }

    /**
     * The scene: a checkered floor, a glass ball of index 1.5, a gold ball, a mirror ball and
     * a matt blue box, under one light and a blue sky.
     *
     * @return the scene
     */
    public static Scene scene() {
        BasicSolid floor = new BasicSolid(new BasicTexturedForm(
                new Plane(new Point3D(0, 0, 0), new Vector3D(0, 0, 1)),
                DamierTexture.builder().kdUn(0.9).kdDeux(new RGB(0.2, 0.25, 0.35)).step(1).build()));
        BasicSolid glass = Material.glass(1.5).solid(new Sphere(new Point3D(0, -1.3, 1), 1), "glass");
        BasicSolid gold = Material.metal(new RGB(1, 0.78, 0.34)).solid(new Sphere(new Point3D(1.5, 1.4, 0.7), 0.7));
        BasicSolid mirror = Material.mirror().solid(new Sphere(new Point3D(2.5, -3.4, 0.8), 0.8));
        BasicSolid box = Material.of(LocalTexture.builder().kd(new RGB(0.15, 0.3, 0.8)).krl(0.3).ns(30).build(),
                IsotropicVolume.VACUUM)
                .solid(new Box(new Point3D(-0.5, 0.8, 0), new Point3D(0.5, 1.8, 1)), "box");
        World world = World.builder()
                .solid(new Aggregate(List.of(floor, glass, gold, mirror, box), DirectedGraph.empty()))
                .light(new PointLightSource(new Point3D(-5, -3, 9), RGB.WHITE))
                .backgroundLight(new RGB(0.35, 0.45, 0.65))
                .ambiantLight(RGB.grey(0.15))
                .build();
        return Scene.builder()
                .world(world)
                .camera(HorizontalCamera.builder().origin(new Point3D(-7, 0, 2.5))
                        .direction(new Vector3D(1, 0, -0.25)).focal(2).screenWidth(2).screenHeight(1.5).build())
                .build();
    }

    /**
     * Renders the scene as a background job, recording every progress report.
     *
     * @param scene the scene
     * @param width the image width
     * @param height the image height
     * @param reports receives every progress report, in the order they arrive
     * @return the image
     * @throws IllegalStateException when the render fails or takes over a minute
     */
    public static BufferedImage render(Scene scene, int width, int height, List<RenderProgress> reports) {
        Renderer renderer = new Renderer(RenderOptions.recommended().toBuilder().size(width, height).build());
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        List<RenderProgress> sink = Collections.synchronizedList(reports);
        RenderJob<BufferedImage> job = renderer.startInto(scene, image, sink::add);
        try {
            return job.getResult().get(1, TimeUnit.MINUTES);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted", e);
        } catch (ExecutionException | TimeoutException e) {
            throw new IllegalStateException("the render failed: " + e, e);
        }
    }

    /**
     * Starts a large render and cancels it at its first progress report.
     *
     * @param scene the scene
     * @return the job, cancelled, its threads stopped
     * @throws IllegalStateException when its threads do not stop within 10 s
     */
    public static RenderJob<BufferedImage> startAndCancel(Scene scene) {
        Renderer renderer = new Renderer(RenderOptions.recommended().toBuilder().size(1600, 1200).build());
        BufferedImage image = new BufferedImage(1600, 1200, BufferedImage.TYPE_INT_RGB);
        java.util.concurrent.CountDownLatch started = new java.util.concurrent.CountDownLatch(1);
        RenderJob<BufferedImage> job = renderer.startInto(scene, image, p -> started.countDown());
        try {
            started.await(10, TimeUnit.SECONDS);
            job.cancel();
            if (!job.awaitTermination(10, TimeUnit.SECONDS)) {
                throw new IllegalStateException("the cancelled render did not stop within 10 s");
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted", e);
        }
        return job;
    }

    /**
     * @param args the PNG file to write (default {@code library-user.png}), then optionally
     *        the width and height (default 640 480)
     */
    public static void main(String[] args) {
        Path out = Path.of(args.length > 0 ? args[0] : "library-user.png");
        int w = args.length > 2 ? Integer.parseInt(args[1]) : 640;
        int h = args.length > 2 ? Integer.parseInt(args[2]) : 480;
        Scene scene = scene();
        List<RenderProgress> reports = new ArrayList<>();
        BufferedImage image = render(scene, w, h, reports);
        RenderProgress last = reports.get(reports.size() - 1);
        System.err.printf("%d progress reports, the last %d/%d tiles%n", reports.size(), last.getTilesDone(),
                last.getTilesTotal());
        try {
            ImageIO.write(image, "png", out.toFile());
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        RenderJob<BufferedImage> cancelled = startAndCancel(scene);
        System.err.println("second render cancelled: " + cancelled.getResult().isCancelled() + ", "
                + cancelled.getProgress());
    }
}
