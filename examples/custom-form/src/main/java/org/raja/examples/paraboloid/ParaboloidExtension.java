package org.raja.examples.paraboloid;

import java.util.List;
import org.raja.io.ObjectType;
import org.raja.io.SceneExtension;

/**
 * Brings {@code examples.Paraboloid { apex = Point3D {...} axis = Vector3D {...} focal = f }}
 * to scene files. Registered as a service in
 * {@code META-INF/services/org.raja.io.SceneExtension}, so that
 * {@code SceneRegistry.withInstalledExtensions(loader)} (and the command line, with this jar
 * on its class path) finds it; or install it explicitly with
 * {@code SceneRegistry.standard().with(new ParaboloidExtension())}.
 */
public final class ParaboloidExtension implements SceneExtension {
    /** The name of the form in scene files; {@code Paraboloid} works as a short name. */
    public static final String NAME = "examples.Paraboloid";

    /** The type of the paraboloid: its fields, how it is read and how it is written. */
    public static final ObjectType<Paraboloid> TYPE = ObjectType.builder(NAME, Paraboloid.class)
            .fields("apex", "axis", "focal")
            .reader(r -> r.build(() -> new Paraboloid(r.point("apex"), r.vector("axis"), r.number("focal"))))
            .writer((p, w) -> w.object("apex", p.getApex()).object("axis", p.getGivenAxis())
                    .number("focal", p.getFocal()))
            .build();

    /** Creates the extension (the service loader needs a public no-argument constructor). */
    public ParaboloidExtension() {
        // stateless
    }

    @Override
    public List<ObjectType<?>> types() {
        return List.of(TYPE);
    }
}
