package org.raja.golden;

import java.util.List;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Vector3D;
import org.raja.form.BasicForm;
import org.raja.form.Cone;
import org.raja.form.Cylinder;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.light.DirectionalLightSource;
import org.raja.light.PointLightSource;
import org.raja.scene.HorizontalCamera;
import org.raja.scene.Scene;
import org.raja.scene.World;
import org.raja.solid.Aggregate;
import org.raja.solid.BasicSolid;
import org.raja.solid.DirectedGraph;
import org.raja.solid.Solid;
import org.raja.texture.DamierTexture;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;
import org.raja.texture.Texture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.texturedform.Complement;
import org.raja.texturedform.Intersection;
import org.raja.texturedform.Union;
import org.raja.volume.IsotropicVolume;

/** The original's csg.raj scene (a conformance scene), built through the Java API. */
public final class CsgScene {
    private CsgScene() {
    }

    private static Point3D p(double x, double y, double z) {
        return new Point3D(x, y, z);
    }

    private static Vector3D v(double x, double y, double z) {
        return new Vector3D(x, y, z);
    }

    private static PlainTexture plain(RGB kd, double krl, double krg, int ns) {
        return new PlainTexture(new LocalTexture(kd, RGB.grey(krl), RGB.grey(krg), RGB.BLACK, RGB.BLACK, ns, 0));
    }

    private static BasicTexturedForm tf(BasicForm f, Texture t) {
        return new BasicTexturedForm(f, t);
    }

    private static BasicSolid solid(org.raja.texturedform.TexturedForm f) {
        return new BasicSolid(f, new IsotropicVolume(1.0));
    }

    /** @return the scene */
    public static Scene build() {
        RGB black = new RGB(0, 0, 0);
        Texture floorTexture = new DamierTexture(new RGB(0.9, 0.9, 0.9), new RGB(0.2, 0.2, 0.3), black, black,
                1, 1, 1.5, 0, 0);
        PlainTexture red = plain(new RGB(0.8, 0.1, 0.1), 0.6, 0.15, 30);
        PlainTexture yellow = plain(new RGB(0.9, 0.8, 0.1), 0.2, 0.0, 10);
        PlainTexture blue = plain(new RGB(0.1, 0.3, 0.9), 0.5, 0.2, 40);
        PlainTexture green = plain(new RGB(0.1, 0.8, 0.2), 0.3, 0.0, 20);
        PlainTexture green2 = plain(new RGB(0.2, 0.7, 0.3), 0.4, 0.1, 25);
        List<Solid> solids = List.of(
                solid(tf(new Plane(p(0, 0, -2), v(0, 0, 1)), floorTexture)),
                solid(new Union(List.of(
                        tf(new Sphere(p(2, 3, -0.8), 1.2), red),
                        tf(new Sphere(p(2, 2, 0.4), 0.9), red)))),
                solid(new Intersection(List.of(
                        new BasicTexturedForm(new Sphere(p(1, 0, -0.5), 1.4), yellow, blue),
                        new Complement(tf(new Sphere(p(0, -0.6, 0.3), 1.0), green))))),
                solid(new Intersection(List.of(
                        tf(new Cylinder(p(3, -3, 0), v(0, 0, 1), 0.8), green2),
                        tf(new Plane(p(0, 0, 0.5), v(0, 0, 1)), green2),
                        tf(new Plane(p(0, 0, -2), v(0, 0, -1)), green2)))),
                solid(new Intersection(List.of(
                        tf(new Cone(p(4, -0.5, 2.2), v(0, 0, 1), 0.35), blue),
                        tf(new Plane(p(0, 0, 2.2), v(0, 0, 1)), blue),
                        tf(new Plane(p(0, 0, -2), v(0, 0, -1)), blue)))));
        World world = new World(new Aggregate(solids, DirectedGraph.empty()),
                List.of(new PointLightSource(p(-4, 4, 6), new RGB(0.8, 0.8, 0.8)),
                        new DirectionalLightSource(v(0.3, -0.5, -1.0), new RGB(0.3, 0.3, 0.35))),
                new RGB(0.1, 0.15, 0.3), new RGB(0.15, 0.15, 0.15), new IsotropicVolume(1.0));
        return new Scene(world, new HorizontalCamera(p(-9, 0, 2.5), v(1, 0, -0.25), 2.0, 2.0, 1.5));
    }
}
