package org.raja.numerics;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Vector3D;
import org.raja.form.BasicForm;
import org.raja.form.Cone;
import org.raja.form.Cylinder;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.golden.Shared;
import org.raja.io.Field;
import org.raja.io.ListNode;
import org.raja.io.NumberNode;
import org.raja.io.ObjectNode;
import org.raja.io.SceneNode;
import org.raja.io.SceneParser;
import org.raja.io.SceneReader;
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
import org.raja.texture.PlainTexture;
import org.raja.texture.Texture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.texturedform.Complement;
import org.raja.texturedform.Intersection;
import org.raja.texturedform.Union;
import org.raja.volume.IsotropicVolume;

/**
 * The original's csg.raj scene under the similarity {@code p -> s p + (T, T, T)}:
 * every point (form origins and centres, the point light, the eye) is mapped, every length
 * (radii, the checker's step, focal and screen size) is multiplied by {@code s}, and the
 * checker's corner (x, y) is mapped too so that the checkerboard stays on the scene; directions
 * and the cone's angle are unchanged. Two constructions that give the same doubles: through the
 * Java API ({@link #build}, like {@code org.raja.golden.CsgScene}) and by rewriting the parsed
 * file ({@link #transformFile}, which also writes {@code scenes/numerics/csg-*.raj}).
 */
final class CsgScenes {
    private CsgScenes() {
    }

    /** The image of a coordinate: {@code s x + T}. */
    static double map(double x, double s, double t) {
        return s * x + t;
    }

    /**
     * @param s the scale factor
     * @param t the offset added to every coordinate of every point
     * @return csg.raj built through the Java API, mapped by {@code p -> s p + (t, t, t)}
     */
    static Scene build(double s, double t) {
        RGB black = new RGB(0, 0, 0);
        Texture floorTexture = new DamierTexture(new RGB(0.9, 0.9, 0.9), new RGB(0.2, 0.2, 0.3), black, black,
                1, 1, s * 1.5, map(0, s, t), map(0, s, t));
        PlainTexture red = Numerics.plain(new RGB(0.8, 0.1, 0.1), 0.6, 0.15, 30);
        PlainTexture yellow = Numerics.plain(new RGB(0.9, 0.8, 0.1), 0.2, 0.0, 10);
        PlainTexture blue = Numerics.plain(new RGB(0.1, 0.3, 0.9), 0.5, 0.2, 40);
        PlainTexture green = Numerics.plain(new RGB(0.1, 0.8, 0.2), 0.3, 0.0, 20);
        PlainTexture green2 = Numerics.plain(new RGB(0.2, 0.7, 0.3), 0.4, 0.1, 25);
        List<Solid> solids = List.of(
                solid(tf(new Plane(p(0, 0, -2, s, t), v(0, 0, 1)), floorTexture)),
                solid(new Union(List.of(
                        tf(new Sphere(p(2, 3, -0.8, s, t), s * 1.2), red),
                        tf(new Sphere(p(2, 2, 0.4, s, t), s * 0.9), red)))),
                solid(new Intersection(List.of(
                        new BasicTexturedForm(new Sphere(p(1, 0, -0.5, s, t), s * 1.4), yellow, blue),
                        new Complement(tf(new Sphere(p(0, -0.6, 0.3, s, t), s * 1.0), green))))),
                solid(new Intersection(List.of(
                        tf(new Cylinder(p(3, -3, 0, s, t), v(0, 0, 1), s * 0.8), green2),
                        tf(new Plane(p(0, 0, 0.5, s, t), v(0, 0, 1)), green2),
                        tf(new Plane(p(0, 0, -2, s, t), v(0, 0, -1)), green2)))),
                solid(new Intersection(List.of(
                        tf(new Cone(p(4, -0.5, 2.2, s, t), v(0, 0, 1), 0.35), blue),
                        tf(new Plane(p(0, 0, 2.2, s, t), v(0, 0, 1)), blue),
                        tf(new Plane(p(0, 0, -2, s, t), v(0, 0, -1)), blue)))));
        World world = new World(new Aggregate(solids, DirectedGraph.empty()),
                List.of(new PointLightSource(p(-4, 4, 6, s, t), new RGB(0.8, 0.8, 0.8)),
                        new DirectionalLightSource(v(0.3, -0.5, -1.0), new RGB(0.3, 0.3, 0.35))),
                new RGB(0.1, 0.15, 0.3), new RGB(0.15, 0.15, 0.15), new IsotropicVolume(1.0));
        return new Scene(world, new HorizontalCamera(p(-9, 0, 2.5, s, t), v(1, 0, -0.25), s * 2.0, s * 2.0,
                s * 1.5));
    }

    private static Point3D p(double x, double y, double z, double s, double t) {
        return new Point3D(map(x, s, t), map(y, s, t), map(z, s, t));
    }

    private static Vector3D v(double x, double y, double z) {
        return new Vector3D(x, y, z);
    }

    private static BasicTexturedForm tf(BasicForm f, Texture t) {
        return new BasicTexturedForm(f, t);
    }

    private static BasicSolid solid(org.raja.texturedform.TexturedForm f) {
        return new BasicSolid(f, new IsotropicVolume(1.0));
    }

    /** @return the parsed tree of the shared csg.raj */
    static SceneNode originalTree() {
        Path file = Shared.originalScene("csg.raj");
        return SceneParser.parse(file);
    }

    /**
     * Rewrites a parsed scene by {@code p -> s p + (t, t, t)}: the numbers of every Point3D,
     * the fields radius, step, focal, screenWidth and screenHeight (times s), and the x and y
     * of every DamierTexture (mapped like coordinates).
     *
     * @param node a parsed tree
     * @param s the scale factor
     * @param t the offset
     * @return the rewritten tree
     */
    static SceneNode transformFile(SceneNode node, double s, double t) {
        if (node instanceof ListNode list) {
            List<SceneNode> items = new ArrayList<>();
            for (SceneNode n : list.items()) {
                items.add(transformFile(n, s, t));
            }
            return new ListNode(items);
        }
        if (!(node instanceof ObjectNode o)) {
            return node; // numbers outside objects, references and graphs stay as they are
        }
        String cls = o.className().substring(o.className().lastIndexOf('.') + 1);
        if (cls.equals("Point3D")) {
            List<NumberNode> numbers = new ArrayList<>();
            for (NumberNode n : o.numbers()) {
                numbers.add(NumberNode.of(map(n.value(), s, t)));
            }
            return new ObjectNode(o.className(), o.label(), Map.of(), numbers);
        }
        Map<String, Field> fields = new LinkedHashMap<>();
        for (Field f : o.fields().values()) {
            SceneNode value = f.value();
            if (value instanceof NumberNode n) {
                switch (f.name()) {
                    case "radius", "focal", "screenWidth", "screenHeight", "step" -> value = NumberNode.of(s * n.value());
                    case "x", "y" -> {
                        if (cls.equals("DamierTexture")) {
                            value = NumberNode.of(map(n.value(), s, t));
                        }
                    }
                    default -> {
                        // colours, exponents, angles: unchanged
                    }
                }
            } else {
                value = transformFile(value, s, t);
            }
            fields.put(f.name(), new Field(f.name(), value));
        }
        if (cls.equals("DamierTexture")) {
            // The corner defaults to (0, 0): it must move with the scene all the same.
            fields.putIfAbsent("x", new Field("x", NumberNode.of(map(0, s, t))));
            fields.putIfAbsent("y", new Field("y", NumberNode.of(map(0, s, t))));
        }
        return new ObjectNode(o.className(), o.label(), fields, o.numbers());
    }

    /** @return the shared csg.raj rewritten by {@link #transformFile} and bound by the standard reader */
    static Scene fromFile(double s, double t) {
        return SceneReader.standard().bind(transformFile(originalTree(), s, t), Scene.class);
    }
}
