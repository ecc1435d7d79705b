package org.raja.io;

import java.util.List;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Vector3D;
import org.raja.form.Cone;
import org.raja.form.Cylinder;
import org.raja.form.Form;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.form.Torus;
import org.raja.light.DirectionalLightSource;
import org.raja.light.LightSource;
import org.raja.light.PointLightSource;
import org.raja.math.QuarticSolver;
import org.raja.scene.Camera;
import org.raja.scene.HorizontalCamera;
import org.raja.scene.Scene;
import org.raja.scene.StereoCamera;
import org.raja.scene.World;
import org.raja.solid.Aggregate;
import org.raja.solid.BasicSolid;
import org.raja.solid.Solid;
import org.raja.texture.DamierTexture;
import org.raja.texture.HamierTexture;
import org.raja.texture.LocalTexture;
import org.raja.texture.MamierTexture;
import org.raja.texture.PlainTexture;
import org.raja.texture.Texture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.texturedform.Complement;
import org.raja.texturedform.Intersection;
import org.raja.texturedform.TexturedForm;
import org.raja.texturedform.Union;
import org.raja.volume.IsotropicVolume;
import org.raja.volume.Volume;

/**
 * The classes of the original Raja, under their original names, with the defaults of
 * {@code docs/scene-format.md} (the original had none: every field was required), and the
 * torus ({@code raja.shape.Torus}), which the original did not have.
 */
final class StandardTypes {
    /** The most basic forms one solid's shape may expand to (uses of shared parts counted). */
    static final long MAX_CSG_LEAVES = 100_000;
    /** The most basic forms a world may expand to. */
    static final long MAX_WORLD_LEAVES = 10_000_000;

    /** Default highlight exponent where a file gives none. */
    static final int DEFAULT_NS = LocalTexture.DEFAULT_NS;

    private StandardTypes() {
    }

    static List<ObjectType<?>> all() {
        return List.of(
                ObjectType.builder("raja.renderer.Scene", Scene.class)
                        .fields("world", "camera")
                        .reader(r -> new Scene(r.object("world", World.class), r.object("camera", Camera.class)))
                        .writer((s, w) -> w.object("world", s.getWorld()).object("camera", s.getCamera()))
                        .build(),
                ObjectType.builder("raja.renderer.World", World.class)
                        .fields("solid", "lights", "backgroundLight", "ambiantLight", "ambiantVolume")
                        .reader(r -> r.build(() -> new World(worldSolid(r),
                                r.list("lights", LightSource.class, List.of()),
                                r.object("backgroundLight", RGB.class, World.DEFAULT_BACKGROUND_LIGHT),
                                r.object("ambiantLight", RGB.class, World.DEFAULT_AMBIANT_LIGHT),
                                r.object("ambiantVolume", Volume.class, World.DEFAULT_AMBIANT_VOLUME))))
                        .writer((x, w) -> w.object("solid", x.getSolid()).list("lights", x.getLights())
                                .object("backgroundLight", x.getBackgroundLight())
                                .object("ambiantLight", x.getAmbiantLight())
                                .object("ambiantVolume", x.getAmbiantVolume()))
                        .build(),
                ObjectType.builder("raja.renderer.HorizontalCamera", HorizontalCamera.class)
                        .fields("origin", "direction", "focal", "screenWidth", "screenHeight", "pixelWidth", "pixelHeight")
                        .reader(r -> {
                            r.number("pixelWidth", 0); // accepted and ignored, as in the original
                            r.number("pixelHeight", 0);
                            return r.build(() -> new HorizontalCamera(r.point("origin"), r.vector("direction"),
                                    r.number("focal"), r.number("screenWidth"), r.number("screenHeight")));
                        })
                        .writer((c, w) -> w.object("origin", c.getOrigin()).object("direction", c.getDirection())
                                .number("focal", c.getFocal()).number("screenWidth", c.getScreenWidth())
                                .number("screenHeight", c.getScreenHeight()))
                        .build(),
                ObjectType.builder("raja.renderer.StereoCamera", StereoCamera.class)
                        // pixelwidth, pixelheight (lower case here) and cross: any value, ignored, as in the original
                        .fields("origin", "direction", "focal", "screenWidth", "screenHeight", "step", "pixelwidth",
                                "pixelheight", "cross")
                        .reader(r -> r.build(() -> new StereoCamera(r.point("origin"), r.vector("direction"),
                                r.number("focal"), r.number("screenWidth"), r.number("screenHeight"), r.number("step"))))
                        .writer((c, w) -> w.object("origin", c.getOrigin()).object("direction", c.getDirection())
                                .number("focal", c.getFocal()).number("screenWidth", c.getScreenWidth())
                                .number("screenHeight", c.getScreenHeight()).number("step", c.getStep()))
                        .build(),
                ObjectType.builder("raja.shape.Aggregate", Aggregate.class)
                        .fields("solids", "priorities")
                        .reader(r -> r.build(() -> new Aggregate(r.list("solids", Solid.class),
                                r.graph("priorities", Solid.class), r.label())))
                        .writer((a, w) -> w.list("solids", a.getSolids()).graph("priorities", a.getPriorities()))
                        .build(),
                ObjectType.builder("raja.shape.BasicSolid", BasicSolid.class)
                        .fields("texturedForm", "volume")
                        .reader(r -> {
                            TexturedForm form = r.object("texturedForm", TexturedForm.class);
                            if (form.leafCount() > MAX_CSG_LEAVES) {
                                throw new SceneException(r.position("texturedForm"), "the shape of this solid expands "
                                        + "to " + (form.leafCount() == Long.MAX_VALUE ? "more than 2^63" : form.leafCount())
                                        + " basic forms (each use of a shared part counts), more than the limit of "
                                        + MAX_CSG_LEAVES);
                            }
                            Volume volume = r.object("volume", Volume.class, IsotropicVolume.VACUUM);
                            return r.build(() -> new BasicSolid(form, volume, r.label()));
                        })
                        .writer((s, w) -> w.object("texturedForm", s.getTexturedForm()).object("volume", s.getVolume()))
                        .build(),
                ObjectType.builder("raja.shape.BasicTexturedForm", BasicTexturedForm.class)
                        .fields("form", "texture", "textureIn", "textureOut")
                        .reader(r -> {
                            Form form = r.object("form", Form.class);
                            if (r.has("texture")) {
                                return new BasicTexturedForm(form, r.object("texture", Texture.class));
                            }
                            if (!r.has("textureIn") && !r.has("textureOut")) {
                                throw new SceneException(r.position(), "raja.shape.BasicTexturedForm is missing "
                                        + "required field 'texture' (or both 'textureIn' and 'textureOut')");
                            }
                            return new BasicTexturedForm(form, r.object("textureIn", Texture.class),
                                    r.object("textureOut", Texture.class));
                        })
                        .writer((f, w) -> {
                            w.object("form", f.getForm());
                            if (f.getTextureIn() == f.getTextureOut()) {
                                w.object("texture", f.getTextureIn());
                            } else {
                                w.object("textureIn", f.getTextureIn()).object("textureOut", f.getTextureOut());
                            }
                        })
                        .build(),
                ObjectType.builder("raja.shape.Union", Union.class)
                        .fields("texturedForms")
                        .reader(r -> r.build(() -> new Union(r.list("texturedForms", TexturedForm.class))))
                        .writer((u, w) -> w.list("texturedForms", u.getTexturedForms()))
                        .build(),
                ObjectType.builder("raja.shape.Intersection", Intersection.class)
                        .fields("texturedForms")
                        .reader(r -> r.build(() -> new Intersection(r.list("texturedForms", TexturedForm.class))))
                        .writer((u, w) -> w.list("texturedForms", u.getTexturedForms()))
                        .build(),
                ObjectType.builder("raja.shape.Complement", Complement.class)
                        .fields("texturedForm")
                        .reader(r -> r.build(() -> new Complement(r.object("texturedForm", TexturedForm.class))))
                        .writer((c, w) -> w.object("texturedForm", c.getTexturedForm()))
                        .build(),
                ObjectType.builder("raja.shape.Sphere", Sphere.class)
                        .fields("center", "radius")
                        .reader(r -> r.build(() -> new Sphere(r.point("center"), r.number("radius"))))
                        .writer((s, w) -> w.object("center", s.getCenter()).number("radius", s.getRadius()))
                        .build(),
                ObjectType.builder("raja.shape.Plane", Plane.class)
                        .fields("origin", "normal")
                        .reader(r -> r.build(() -> new Plane(r.point("origin"), r.vector("normal"))))
                        .writer((p, w) -> w.object("origin", p.getOrigin()).object("normal", p.getGivenNormal()))
                        .build(),
                ObjectType.builder("raja.shape.Cylinder", Cylinder.class)
                        .fields("origin", "direction", "radius")
                        .reader(r -> r.build(() -> new Cylinder(r.point("origin"), r.vector("direction"),
                                r.number("radius"))))
                        .writer((c, w) -> w.object("origin", c.getOrigin()).object("direction", c.getGivenDirection())
                                .number("radius", c.getRadius()))
                        .build(),
                ObjectType.builder("raja.shape.Cone", Cone.class)
                        .fields("origin", "direction", "angle")
                        .reader(r -> r.build(() -> new Cone(r.point("origin"), r.vector("direction"),
                                r.number("angle"))))
                        .writer((c, w) -> w.object("origin", c.getOrigin()).object("direction", c.getGivenDirection())
                                .number("angle", c.getAngle()))
                        .build(),
                // The torus is not in the original; solver = 0 (fast, the default) or 1 (robust).
                ObjectType.builder("raja.shape.Torus", Torus.class)
                        .fields("center", "axis", "majorRadius", "minorRadius", "solver")
                        .reader(r -> {
                            QuarticSolver solver = r.build(() -> QuarticSolver.ofCode(r.number("solver",
                                    QuarticSolver.FAST.code())));
                            return r.build(() -> new Torus(r.point("center"), r.vector("axis"),
                                    r.number("majorRadius"), r.number("minorRadius"), solver));
                        })
                        .writer((t, w) -> w.object("center", t.getCenter()).object("axis", t.getGivenAxis())
                                .number("majorRadius", t.getMajorRadius()).number("minorRadius", t.getMinorRadius())
                                .integer("solver", t.getSolver().code()))
                        .build(),
                ObjectType.builder("raja.shape.IsotropicVolume", IsotropicVolume.class)
                        .positional(1)
                        .reader(r -> r.build(() -> new IsotropicVolume(r.numbers()[0])))
                        .writer((v, w) -> w.numbers(v.getIndex()))
                        .build(),
                ObjectType.builder("raja.shape.PlainTexture", PlainTexture.class)
                        .fields("localTexture")
                        .reader(r -> new PlainTexture(r.object("localTexture", LocalTexture.class)))
                        .writer((t, w) -> w.object("localTexture", t.getLocalTexture()))
                        .build(),
                ObjectType.builder("raja.shape.LocalTexture", LocalTexture.class)
                        .fields("kd", "krl", "krg", "ktl", "ktg", "ns", "nt", "color")
                        .reader(StandardTypes::localTexture)
                        .writer((t, w) -> w.object("kd", t.getKd()).object("krl", t.getKrl()).object("krg", t.getKrg())
                                .object("ktl", t.getKtl()).object("ktg", t.getKtg()).integer("ns", t.getNs())
                                .integer("nt", t.getNt()))
                        .build(),
                ObjectType.builder("raja.test.DamierTexture", DamierTexture.class)
                        .fields("kdUn", "kdDeux", "kr", "kt", "ns", "nt", "step", "x", "y")
                        .reader(r -> r.build(() -> new DamierTexture(r.colourOrGrey("kdUn", DamierTexture.DEFAULT_KD_UN),
                                r.colourOrGrey("kdDeux", DamierTexture.DEFAULT_KD_DEUX),
                                r.colourOrGrey("kr", DamierTexture.DEFAULT_KR),
                                r.colourOrGrey("kt", DamierTexture.DEFAULT_KT),
                                r.integer("ns", DamierTexture.DEFAULT_NS), r.integer("nt", DamierTexture.DEFAULT_NT),
                                r.number("step"), r.number("x", DamierTexture.DEFAULT_OFFSET),
                                r.number("y", DamierTexture.DEFAULT_OFFSET))))
                        .writer((t, w) -> w.object("kdUn", t.getKdUn()).object("kdDeux", t.getKdDeux())
                                .object("kr", t.getKr()).object("kt", t.getKt()).integer("ns", t.getNs())
                                .integer("nt", t.getNt()).number("step", t.getStep()).number("x", t.getX())
                                .number("y", t.getY()))
                        .build(),
                ObjectType.builder("raja.test.HamierTexture", HamierTexture.class)
                        .fields(CELL_TEXTURE_FIELDS)
                        .reader(r -> cellTexture(r, HamierTexture::new))
                        .writer((t, w) -> writeCellTexture(w, t.getKdUn(), t.getKdDeux(), t.getKr(), t.getKt(),
                                t.getNs(), t.getNt(), t.getStep(), t.getX(), t.getY()))
                        .build(),
                ObjectType.builder("raja.test.MamierTexture", MamierTexture.class)
                        .fields(CELL_TEXTURE_FIELDS)
                        .reader(r -> cellTexture(r, MamierTexture::new))
                        .writer((t, w) -> writeCellTexture(w, t.getKdUn(), t.getKdDeux(), t.getKr(), t.getKt(),
                                t.getNs(), t.getNt(), t.getStep(), t.getX(), t.getY()))
                        .build(),
                ObjectType.builder("raja.light.PointLightSource", PointLightSource.class)
                        .fields("origin", "light")
                        .reader(r -> r.build(() -> new PointLightSource(r.point("origin"),
                                r.object("light", RGB.class, RGB.WHITE))))
                        .writer((l, w) -> w.object("origin", l.getOrigin()).object("light", l.getMax()))
                        .build(),
                ObjectType.builder("raja.light.DirectionalLightSource", DirectionalLightSource.class)
                        .fields("direction", "light")
                        .reader(r -> r.build(() -> new DirectionalLightSource(r.vector("direction"),
                                r.object("light", RGB.class, RGB.WHITE))))
                        .writer((l, w) -> w.object("direction", l.getGivenDirection()).object("light", l.getMax()))
                        .build(),
                ObjectType.builder("raja.Point3D", Point3D.class)
                        .positional(3)
                        .reader(r -> {
                            double[] n = r.numbers();
                            return new Point3D(n[0], n[1], n[2]);
                        })
                        .writer((p, w) -> w.numbers(p.getX(), p.getY(), p.getZ()))
                        .build(),
                ObjectType.builder("raja.Vector3D", Vector3D.class)
                        .positional(3)
                        .reader(r -> {
                            double[] n = r.numbers();
                            return new Vector3D(n[0], n[1], n[2]);
                        })
                        .writer((v, w) -> w.numbers(v.getX(), v.getY(), v.getZ()))
                        .build(),
                ObjectType.builder("raja.RGB", RGB.class)
                        .positional(3)
                        .reader(r -> {
                            double[] n = r.numbers();
                            if (!RGB.isValid(n[0], n[1], n[2])) {
                                throw new SceneException(r.position(), "raja.RGB components must be finite, "
                                        + "non-negative and at most 1e6 (RGB.MAX_COMPONENT), found " + n[0] + " ; "
                                        + n[1] + " ; " + n[2]);
                            }
                            return new RGB(n[0], n[1], n[2]);
                        })
                        .writer((c, w) -> w.numbers(c.getRed(), c.getGreen(), c.getBlue()))
                        .build());
    }

    /** The fields of the original's HamierTexture and MamierTexture (those of DamierTexture). */
    private static final String[] CELL_TEXTURE_FIELDS = {"kdUn", "kdDeux", "kr", "kt", "ns", "nt", "step", "x", "y"};

    /** The constructor the original's HamierTexture and MamierTexture share. */
    private interface CellTextureConstructor<T> {
        T make(RGB kdUn, RGB kdDeux, RGB kr, RGB kt, int ns, int nt, double step, double x, double y);
    }

    /**
     * HamierTexture and MamierTexture as the original builds them: every field required (the
     * original loaded a file without a colour and failed at the first point shaded), the
     * colours RGB objects (a plain number is not a grey here), the exponents integer parts.
     */
    private static <T> T cellTexture(ObjectReader r, CellTextureConstructor<T> constructor) {
        return r.build(() -> constructor.make(r.object("kdUn", RGB.class), r.object("kdDeux", RGB.class),
                r.object("kr", RGB.class), r.object("kt", RGB.class), r.integer("ns"), r.integer("nt"),
                r.number("step"), r.number("x"), r.number("y")));
    }

    private static void writeCellTexture(ObjectWriter w, RGB kdUn, RGB kdDeux, RGB kr, RGB kt, int ns, int nt,
            double step, double x, double y) {
        w.object("kdUn", kdUn).object("kdDeux", kdDeux).object("kr", kr).object("kt", kt).integer("ns", ns)
                .integer("nt", nt).number("step", step).number("x", x).number("y", y);
    }

    private static Solid worldSolid(ObjectReader r) {
        Solid s = r.object("solid", Solid.class);
        if (s.leafCount() > MAX_WORLD_LEAVES) {
            throw new SceneException(r.position("solid"), "the world expands to "
                    + (s.leafCount() == Long.MAX_VALUE ? "more than 2^63" : s.leafCount())
                    + " basic forms (each use of a shared part counts), more than the limit of " + MAX_WORLD_LEAVES);
        }
        return s;
    }

    private static LocalTexture localTexture(ObjectReader r) {
        int ns = r.integer("ns", DEFAULT_NS);
        int nt = r.integer("nt", LocalTexture.DEFAULT_NT);
        if (r.has("color")) {
            RGB color = r.object("color", RGB.class);
            double kd = greyNumber(r, "kd");
            return r.build(() -> new LocalTexture(color.scale(kd), RGB.grey(greyNumber(r, "krl")),
                    RGB.grey(greyNumber(r, "krg")), RGB.grey(greyNumber(r, "ktl")), RGB.grey(greyNumber(r, "ktg")),
                    ns, nt));
        }
        RGB none = LocalTexture.DEFAULT_COEFFICIENT;
        return r.build(() -> new LocalTexture(r.colourOrGrey("kd", none), r.colourOrGrey("krl", none),
                r.colourOrGrey("krg", none), r.colourOrGrey("ktl", none), r.colourOrGrey("ktg", none), ns, nt));
    }

    private static double greyNumber(ObjectReader r, String field) {
        double v = r.number(field, 0);
        if (!(v >= 0)) {
            throw new SceneException(r.position(field), "field '" + field + "' of raja.shape.LocalTexture must be "
                    + "a non-negative number, found " + v);
        }
        return v;
    }
}
