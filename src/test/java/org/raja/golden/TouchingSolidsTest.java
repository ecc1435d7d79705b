package org.raja.golden;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.util.List;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Vector3D;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.io.SceneReader;
import org.raja.light.PointLightSource;
import org.raja.renderer.BasicSampler;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.scene.HorizontalCamera;
import org.raja.scene.Scene;
import org.raja.scene.World;
import org.raja.solid.Aggregate;
import org.raja.solid.BasicSolid;
import org.raja.solid.DirectedGraph;
import org.raja.solid.Solid;
import org.raja.solid.UnknownPriorityException;
import org.raja.texture.DamierTexture;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.texturedform.Intersection;
import org.raja.texturedform.TexturedForm;
import org.raja.volume.IsotropicVolume;

/**
 * Solids that touch along a face (issue 28): a glass block standing on the floor renders
 * without a priority, as the limit of a gap closing between them — the same pixels as the
 * block lifted by 1e-12 — and a real overlap still needs its priority.
 */
class TouchingSolidsTest {
    private static final PlainTexture GLASS = new PlainTexture(new LocalTexture(RGB.grey(0.01), RGB.grey(0.6),
            RGB.grey(0.05), RGB.BLACK, new RGB(0.85, 0.92, 0.95), 80, 0));

    private static BasicTexturedForm face(double ox, double oy, double oz, double nx, double ny, double nz) {
        return new BasicTexturedForm(new Plane(new Point3D(ox, oy, oz), new Vector3D(nx, ny, nz)), GLASS);
    }

    /** A glass box [-0.8, 0.8] x [-0.6, 0.6] x [lift, 1] on the floor z <= 0, a glass ball on it. */
    private static Scene scene(double lift, double sink) {
        BasicSolid floor = new BasicSolid(new BasicTexturedForm(new Plane(new Point3D(0, 0, 0), new Vector3D(0, 0, 1)),
                new DamierTexture(new RGB(0.9, 0.9, 0.88), new RGB(0.15, 0.18, 0.3), RGB.grey(0.05), RGB.BLACK, 10, 1,
                        0.5, 0.1, 0.2)), new IsotropicVolume(1.0), "floor");
        List<TexturedForm> faces = List.of(face(0, 0, lift, 0, 0, -1), face(0, 0, 1, 0, 0, 1), face(0.8, 0, 0, 1, 0, 0),
                face(-0.8, 0, 0, -1, 0, 0), face(0, 0.6, 0, 0, 1, 0), face(0, -0.6, 0, 0, -1, 0));
        BasicSolid block = new BasicSolid(new Intersection(faces), new IsotropicVolume(1.5), "block");
        BasicSolid ball = new BasicSolid(new BasicTexturedForm(new Sphere(new Point3D(0.1, 0, 1.45 - sink), 0.45), GLASS),
                new IsotropicVolume(1.5), "ball");
        World world = new World(new Aggregate(List.of(floor, block, ball), DirectedGraph.<Solid>empty(), null),
                List.of(new PointLightSource(new Point3D(-3, -4, 6), new RGB(0.85, 0.85, 0.8))),
                new RGB(0.3, 0.38, 0.55), RGB.grey(0.14), new IsotropicVolume(1.0));
        return new Scene(world, new HorizontalCamera(new Point3D(0.4, -5.2, 2.6), new Vector3D(0.05, 1, -0.35), 2, 2,
                1.5));
    }

    private static int[] pixels(BufferedImage image) {
        return image.getRGB(0, 0, image.getWidth(), image.getHeight(), null, 0, image.getWidth());
    }

    private static Renderer renderer() {
        return new Renderer(RenderOptions.builder().size(160, 120).depth(8).sampler(BasicSampler.INSTANCE).build());
    }

    @Test
    void aGlassBlockStandingOnTheFloorRendersAsTheLimitOfAGapClosing() {
        int[] touching = pixels(renderer().render(scene(0, 0)));
        assertArrayEquals(pixels(renderer().render(scene(1e-12, 0))), touching, "the same pixels as lifted by 1e-12");
        assertArrayEquals(pixels(renderer().render(scene(1e-9, 0))), touching, "and as lifted by 1e-9");
    }

    @Test
    void aRealOverlapStillNeedsItsPriority() {
        // the ball sunk 0.05 into the block: a volume shared, no priority
        assertThrows(UnknownPriorityException.class, () -> renderer().render(scene(0, 0.05)));
    }

    @Test
    @Conformance
    void touchRajRendersAsItsContactsLiftedBy1eMinus12() throws Exception {
        String text = Files.readString(Shared.originalScene("touch.raj"));
        String lifted = text.replace("origin = raja.Point3D { 0 ; 0 ; 0 } normal = raja.Vector3D { 0 ; 0 ; -1 }",
                "origin = raja.Point3D { 0 ; 0 ; 1e-12 } normal = raja.Vector3D { 0 ; 0 ; -1 }");
        Renderer r = new Renderer(RenderOptions.recommended().toBuilder().size(256, 192).build());
        int[] touching = pixels(r.render(SceneReader.standard().read(text, "touch.raj")));
        assertArrayEquals(pixels(r.render(SceneReader.standard().read(lifted, "lifted.raj"))), touching);
    }
}
