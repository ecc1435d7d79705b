package org.raja;

import java.util.List;
import org.raja.form.Plane;
import org.raja.form.Sphere;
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
import org.raja.texturedform.BasicTexturedForm;
import org.raja.volume.IsotropicVolume;

/**
 * The original's nested.raj scene (a conformance scene) built through the Java API: a glass ball
 * (r 1.5, n 1.5) holding water (centre (0, 0, -0.2), r 1.25, n 1.33), with an air bubble
 * (centre (-0.5, 0.4, 0.5), r 0.45, n 1.0) crossing the water's surface, over a
 * checkered floor; priorities water >> glass, bubble >> water, bubble >> glass. Not a test.
 */
public final class NestedScene {
    public final BasicSolid floor;
    public final BasicSolid glass;
    public final BasicSolid water;
    public final BasicSolid bubble;
    public final Aggregate aggregate;

    public NestedScene() {
        RGB black = RGB.BLACK;
        floor = new BasicSolid(new BasicTexturedForm(new Plane(new Point3D(0, 0, -1.6), new Vector3D(0, 0, 1)),
                new DamierTexture(RGB.WHITE, RGB.grey(0.1), black, black, 1, 1, 0.5, 0, 0)),
                new IsotropicVolume(1.0), "floor");
        glass = new BasicSolid(new BasicTexturedForm(new Sphere(Point3D.ORIGIN, 1.5), new PlainTexture(
                new LocalTexture(RGB.grey(0.02), RGB.grey(0.8), RGB.grey(0.05), black, RGB.grey(0.9), 60, 0))),
                new IsotropicVolume(1.5), "glass");
        water = new BasicSolid(new BasicTexturedForm(new Sphere(new Point3D(0, 0, -0.2), 1.25), new PlainTexture(
                new LocalTexture(new RGB(0, 0.02, 0.04), RGB.grey(0.5), RGB.grey(0.02), black,
                        new RGB(0.7, 0.85, 0.95), 40, 0))),
                new IsotropicVolume(1.33), "water");
        bubble = new BasicSolid(new BasicTexturedForm(new Sphere(new Point3D(-0.5, 0.4, 0.5), 0.45), new PlainTexture(
                new LocalTexture(black, RGB.grey(0.5), RGB.grey(0.05), black, RGB.grey(0.95), 40, 0))),
                new IsotropicVolume(1.0), "bubble");
        DirectedGraph<Solid> priorities = new DirectedGraph<>(List.of(new DirectedGraph.Edge<>(water, glass),
                new DirectedGraph.Edge<>(bubble, water), new DirectedGraph.Edge<>(bubble, glass)));
        aggregate = new Aggregate(List.of(floor, glass, water, bubble), priorities);
    }

    /** @return the whole scene of nested.raj */
    public Scene scene() {
        World world = new World(aggregate,
                List.of(new PointLightSource(new Point3D(-6, 5, 8), RGB.WHITE)),
                new RGB(0.25, 0.35, 0.5), RGB.grey(0.1), new IsotropicVolume(1.0));
        return new Scene(world, new HorizontalCamera(new Point3D(-6, 0, 1.2), new Vector3D(1, 0, -0.2), 2.2, 2.0, 1.5));
    }
}
