package org.raja.numerics;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.form.BasicForm;
import org.raja.form.Cone;
import org.raja.form.Cylinder;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.light.DirectionalLightSource;
import org.raja.light.LightSource;
import org.raja.light.PointLightSource;
import org.raja.renderer.AdvancedRayTracer;
import org.raja.renderer.RenderStatistics;
import org.raja.renderer.TraceContext;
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
import org.raja.texturedform.TexturedForm;
import org.raja.texturedform.Union;
import org.raja.volume.IsotropicVolume;

/**
 * Finite colours: no NaN or infinity reaches a pixel for any valid scene. A seeded property
 * test over random valid scenes: random spheres, planes, cylinders and cones (at random scales,
 * far from the origin or not, sometimes axis-aligned, sometimes coincident with one another or
 * reused), in random CSG trees with random plain or checkered textures, in solids of index
 * 0.5..3 ordered by a complete priority graph, random lights, random camera (sometimes looking
 * exactly along a cylinder's axis). The raw colour of every sample ray (the 32x24 pixel
 * centres and the exact centre of the screen) must be finite and non-negative, and no
 * exception may escape.
 */
class RandomScenesTest {
    static final int SCENES = 200;
    static final int W = 32;
    static final int H = 24;

    private final Random rnd = new Random(20250505L);
    private final List<BasicForm> made = new ArrayList<>();
    private double scale;
    private Point3D centre;

    private double u(double a, double b) {
        return a + (b - a) * rnd.nextDouble();
    }

    private Vector3D unit() {
        if (rnd.nextInt(4) == 0) {
            Vector3D[] axes = {new Vector3D(1, 0, 0), new Vector3D(0, 1, 0), new Vector3D(0, 0, 1),
                new Vector3D(0, 0, -1), new Vector3D(-1, 0, 0)};
            return axes[rnd.nextInt(axes.length)];
        }
        while (true) {
            Vector3D v = new Vector3D(u(-1, 1), u(-1, 1), u(-1, 1));
            double n = v.norm();
            if (n > 0.1 && n <= 1) {
                return v.normalize();
            }
        }
    }

    private Point3D near(double spread) {
        return new Point3D(centre.getX() + scale * u(-spread, spread), centre.getY() + scale * u(-spread, spread),
                centre.getZ() + scale * u(-spread, spread));
    }

    private RGB colour(double max) {
        return new RGB(u(0, max), u(0, max), u(0, max));
    }

    private Texture texture() {
        if (rnd.nextInt(3) == 0) {
            return new DamierTexture(colour(1), colour(1), colour(0.6), colour(0.6), rnd.nextInt(60), rnd.nextInt(3),
                    scale * u(0.05, 2), centre.getX() + scale * u(-3, 3), centre.getY() + scale * u(-3, 3));
        }
        return new PlainTexture(new LocalTexture(colour(1), colour(1), colour(0.8), colour(0.5),
                rnd.nextInt(3) == 0 ? RGB.BLACK : colour(1), rnd.nextInt(100), rnd.nextInt(3)));
    }

    private BasicForm form() {
        if (!made.isEmpty() && rnd.nextInt(8) == 0) {
            return made.get(rnd.nextInt(made.size())); // the same form reused
        }
        BasicForm f;
        switch (rnd.nextInt(4)) {
            case 0 -> f = new Sphere(near(3), scale * u(0.2, 2));
            case 1 -> f = new Plane(near(3), unit());
            case 2 -> f = new Cylinder(near(3), unit(), scale * u(0.1, 1.5));
            default -> f = new Cone(near(3), unit(), u(0.05, 1.5));
        }
        if (!made.isEmpty() && rnd.nextInt(8) == 0) {
            f = copy(made.get(rnd.nextInt(made.size()))); // an equal but distinct form: coincident surfaces
        }
        made.add(f);
        return f;
    }

    private static BasicForm copy(BasicForm f) {
        if (f instanceof Sphere s) {
            return new Sphere(s.getCenter(), s.getRadius());
        } else if (f instanceof Plane p) {
            return rnd(p.hashCode()) ? new Plane(p.getOrigin(), p.getNormal()) : new Plane(p.getOrigin(), p.getNormal().negate());
        } else if (f instanceof Cylinder c) {
            return new Cylinder(c.getOrigin(), c.getDirection(), c.getRadius());
        } else {
            Cone c = (Cone) f;
            return new Cone(c.getOrigin(), c.getDirection(), c.getAngle());
        }
    }

    private static boolean rnd(int h) {
        return (h & 1) == 0;
    }

    private TexturedForm tree(int depth) {
        int kind = depth <= 0 ? 0 : rnd.nextInt(5);
        switch (kind) {
            case 1:
                return new Complement(tree(depth - 1));
            case 2:
            case 3: {
                List<TexturedForm> members = new ArrayList<>();
                int n = 2 + rnd.nextInt(2);
                for (int i = 0; i < n; i++) {
                    members.add(tree(depth - 1));
                }
                return kind == 2 ? new Union(members) : new Intersection(members);
            }
            default:
                Texture t = texture();
                return rnd.nextInt(3) == 0 ? new BasicTexturedForm(form(), t, texture()) : new BasicTexturedForm(form(), t);
        }
    }

    private Scene scene(StringBuilder notes) {
        made.clear();
        scale = Math.pow(10, u(-3, 6));
        centre = rnd.nextInt(3) == 0 ? new Point3D(0, 0, 0)
                : new Point3D(scale * u(-1e4, 1e4), scale * u(-1e4, 1e4), scale * u(-1e4, 1e4));
        int n = 1 + rnd.nextInt(5);
        List<Solid> solids = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            solids.add(new BasicSolid(tree(2), new IsotropicVolume(u(0.5, 3))));
        }
        List<DirectedGraph.Edge<Solid>> edges = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            for (int j = i + 1; j < n; j++) {
                edges.add(new DirectedGraph.Edge<>(solids.get(i), solids.get(j)));
            }
        }
        Solid top = n == 1 && rnd.nextBoolean() ? solids.get(0) : new Aggregate(solids, new DirectedGraph<>(edges));
        List<LightSource> lights = new ArrayList<>();
        for (int i = rnd.nextInt(4); i > 0; i--) {
            lights.add(rnd.nextBoolean() ? new PointLightSource(near(6), colour(1)) : new DirectionalLightSource(unit(), colour(1)));
        }
        World world = new World(top, lights, colour(1), colour(0.5), new IsotropicVolume(u(0.5, 3)));
        Vector3D dir = null;
        for (BasicForm f : made) {
            if (f instanceof Cylinder c && rnd.nextInt(3) == 0) {
                dir = c.getDirection(); // the central ray along the cylinder's axis (up to an ulp)
            }
        }
        Point3D eye = near(8);
        if (dir == null || Math.abs(dir.getX()) + Math.abs(dir.getY()) == 0) {
            do {
                // towards the middle of the scene, give or take
                dir = near(1.5).subtract(eye);
            } while (Math.abs(dir.getX()) + Math.abs(dir.getY()) < 1e-3 * dir.norm());
        }
        double focal = scale * u(0.1, 2);
        double w = focal * u(0.3, 2);
        HorizontalCamera camera = new HorizontalCamera(eye, dir, focal, w, 0.75 * w);
        notes.append("scale ").append(scale).append(", centre ").append(centre).append(", ").append(n)
                .append(" solids, ").append(made.size()).append(" forms, ").append(lights.size()).append(" lights");
        return new Scene(world, camera);
    }

    @Test
    void noNaNOrInfinityReachesAPixel() {
        List<String> failures = new ArrayList<>();
        long rays = 0;
        TraceContext context = new TraceContext();
        for (int k = 0; k < SCENES; k++) {
            StringBuilder notes = new StringBuilder();
            Scene scene = scene(notes);
            int depth = 1 + rnd.nextInt(6);
            double accuracy = rnd.nextInt(3) == 0 ? 0 : 1;
            AdvancedRayTracer tracer = new AdvancedRayTracer(scene.getWorld(), depth, accuracy);
            String where = "scene " + k + " (" + notes + ", depth " + depth + ", accuracy " + accuracy + ")";
            try {
                for (int i = 0; i <= W && failures.size() < 20; i++) {
                    for (int j = 0; j < H; j++) {
                        double x = i == W ? 0.5 : (i + 0.5) / W;
                        double y = i == W ? 0.5 : (j + 0.5) / H;
                        Ray ray = scene.getCamera().ray(x, y);
                        double[] acc = new double[3];
                        tracer.trace(ray, context, acc);
                        RGB c = new RGB(acc[0], acc[1], acc[2]);
                        rays++;
                        if (!c.isValid() || Double.isNaN(c.getRed() + c.getGreen() + c.getBlue())) {
                            failures.add(where + ", sample " + x + "," + y + ": " + c);
                            break;
                        }
                        if (i == W) {
                            break;
                        }
                    }
                }
            } catch (RuntimeException e) {
                failures.add(where + ": " + e);
            }
        }
        RenderStatistics st = context.getStatistics();
        System.out.println("Random scenes: " + SCENES + " scenes, " + rays + " sample rays (" + st.getReflected()
                + " reflected, " + st.getRefracted() + " refracted, " + st.getShadow() + " shadow rays), "
                + failures.size() + " failures");
        failures.forEach(f -> System.out.println("  " + f));
        assertTrue(st.getReflected() + st.getRefracted() > rays, "the scenes must be seen, not mostly missed");
        assertTrue(failures.isEmpty(), () -> failures.size() + " failures, first: " + failures.get(0));
    }
}
