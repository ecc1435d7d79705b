package org.raja.form;

import java.util.List;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Vector3D;
import org.raja.light.PointLightSource;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.scene.HorizontalCamera;
import org.raja.scene.Scene;
import org.raja.scene.World;
import org.raja.solid.BasicSolid;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.texturedform.Union;

/**
 * Renders a {@link CrookedBall} in a union (so that every root is used), for the test of the
 * checking mode run in a JVM of its own with {@code -Draja.checkForms=true}: prints
 * {@code RENDERED} and exits 0, or prints the exception and exits 3 for a
 * {@link FormContractException}, 4 for anything else.
 */
public final class CheckedFormRender {
    private CheckedFormRender() {
    }

    /** @return a scene of the ball of that defect in front of the camera */
    static Scene scene(CrookedBall.Defect defect) {
        PlainTexture t = new PlainTexture(LocalTexture.diffuse(RGB.grey(0.8)));
        BasicTexturedForm ball = new BasicTexturedForm(new CrookedBall(defect), t);
        BasicTexturedForm other = new BasicTexturedForm(new Sphere(new Point3D(0, 5, 0), 1), t);
        World world = new World(new BasicSolid(new Union(List.of(ball, other))),
                List.of(new PointLightSource(new Point3D(-6, 2, 4), RGB.WHITE)));
        return new Scene(world, new HorizontalCamera(new Point3D(-8, 0, 0), new Vector3D(1, 0, 0), 1, 1, 1));
    }

    /** @param args the name of a {@link CrookedBall.Defect} */
    public static void main(String[] args) {
        try {
            new Renderer(RenderOptions.builder().size(8, 8).build()).render(scene(CrookedBall.Defect.valueOf(args[0])));
            System.out.println("RENDERED checkForms=" + BasicForm.CHECK_FORMS);
            System.exit(0);
        } catch (FormContractException e) {
            System.out.println(e.getClass().getSimpleName() + ": " + e.getMessage());
            System.exit(3);
        } catch (RuntimeException e) {
            System.out.println(e);
            System.exit(4);
        }
    }
}
