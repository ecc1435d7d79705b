package org.raja.io;

import java.util.ArrayList;
import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.ServiceLoader;

/**
 * The names a scene file may use, and what they mean: an immutable map from qualified and
 * short class names to {@link ObjectType}s. {@link #standard()} knows the original's
 * classes; extensions join explicitly, with {@link #with(ObjectType)} or by installing a
 * {@link SceneExtension}. A file can name nothing else: nothing is loaded by reflection.
 */
public final class SceneRegistry {
    private static final SceneRegistry STANDARD = new SceneRegistry(concat(StandardTypes.all(), CameraPathTypes.all()));

    private static List<ObjectType<?>> concat(List<ObjectType<?>> a, List<ObjectType<?>> b) {
        List<ObjectType<?>> all = new ArrayList<>(a);
        all.addAll(b);
        return all;
    }

    private final Map<String, ObjectType<?>> byName = new LinkedHashMap<>();
    private final Map<String, List<ObjectType<?>>> byShortName = new LinkedHashMap<>();
    private final List<ObjectType<?>> types;

    private SceneRegistry(Collection<ObjectType<?>> types) {
        this.types = List.copyOf(types);
        for (ObjectType<?> t : this.types) {
            if (byName.put(t.getName(), t) != null) {
                throw new IllegalArgumentException("type " + t.getName() + " registered twice");
            }
            byShortName.computeIfAbsent(t.getShortName(), k -> new ArrayList<>()).add(t);
        }
    }

    /**
     * @return the registry of the original's classes, plus the built-in {@code raja.shape.Torus}
     *     and the camera path ({@code raja.renderer.CameraPath}, {@code raja.renderer.CameraKey})
     */
    public static SceneRegistry standard() {
        return STANDARD;
    }

    /**
     * @param type a type to add
     * @return a new registry with the type added
     * @throws IllegalArgumentException when a type of that qualified name exists
     */
    public SceneRegistry with(ObjectType<?> type) {
        List<ObjectType<?>> all = new ArrayList<>(types);
        all.add(type);
        return new SceneRegistry(all);
    }

    /**
     * The command line's {@code raja render --solver}: a registry in which every torus type (of
     * Java class {@link org.raja.form.Torus}, with a {@code solver} field) reads its solver as
     * {@code solver}, whatever the file gives there. The reading itself is unchanged: one pass,
     * no tree.
     *
     * @param solver the solver of every torus
     * @return a new registry
     */
    public SceneRegistry withTorusSolver(org.raja.math.QuarticSolver solver) {
        java.util.Objects.requireNonNull(solver, "solver");
        List<ObjectType<?>> all = new ArrayList<>(types.size());
        for (ObjectType<?> t : types) {
            boolean torus = t.getJavaClass() == org.raja.form.Torus.class && t.getFields().contains("solver");
            all.add(torus ? t.withReaderOf(r -> new FieldOverride(r, "solver", solver.code())) : t);
        }
        return new SceneRegistry(all);
    }

    /**
     * @param extension an extension
     * @return a new registry with the extension's types added
     */
    public SceneRegistry with(SceneExtension extension) {
        List<ObjectType<?>> all = new ArrayList<>(types);
        all.addAll(extension.types());
        return new SceneRegistry(all);
    }

    /**
     * The standard registry plus every {@link SceneExtension} the class loader offers as a
     * service ({@code META-INF/services/org.raja.io.SceneExtension}): the command line uses
     * this, so that a jar on the class path brings its forms to scene files.
     *
     * @param loader the class loader to search
     * @return the registry
     */
    public static SceneRegistry withInstalledExtensions(ClassLoader loader) {
        SceneRegistry r = standard();
        for (SceneExtension e : ServiceLoader.load(SceneExtension.class, loader)) {
            r = r.with(e);
        }
        return r;
    }

    /** @return every type, in registration order */
    public List<ObjectType<?>> getTypes() {
        return types;
    }

    /**
     * @param name a qualified name, or a short name that only one type has
     * @return the type, or null
     * @throws IllegalArgumentException when a short name is ambiguous
     */
    public ObjectType<?> find(String name) {
        ObjectType<?> t = byName.get(name);
        if (t != null || name.indexOf('.') >= 0) {
            return t;
        }
        List<ObjectType<?>> s = byShortName.get(name);
        if (s == null) {
            return null;
        }
        if (s.size() > 1) {
            List<String> names = new ArrayList<>();
            for (ObjectType<?> x : s) {
                names.add(x.getName());
            }
            throw new IllegalArgumentException("short class name '" + name + "' is ambiguous: " + String.join(", ", names));
        }
        return s.get(0);
    }

    /**
     * @param javaClass the class of an object
     * @return the type that writes it (the nearest superclass with a writable type), or null
     */
    public ObjectType<?> forClass(Class<?> javaClass) {
        for (Class<?> c = javaClass; c != null; c = c.getSuperclass()) {
            for (ObjectType<?> t : types) {
                if (t.getJavaClass() == c && t.isWritable()) {
                    return t;
                }
            }
        }
        return null;
    }

    /**
     * @param name a name not found
     * @return the registered name closest to it, or null
     */
    String suggest(String name) {
        String best = null;
        int bestDistance = Integer.MAX_VALUE;
        String shortName = name.substring(name.lastIndexOf('.') + 1);
        for (ObjectType<?> t : types) {
            int d = Math.min(distance(name, t.getName()), distance(shortName, t.getShortName()));
            if (d < bestDistance) {
                bestDistance = d;
                best = t.getName();
            }
        }
        return bestDistance <= Math.max(2, shortName.length() / 3) ? best : null;
    }

    private static int distance(String a, String b) {
        if (Math.abs(a.length() - b.length()) > 8 || a.length() > 200 || b.length() > 200) {
            return Integer.MAX_VALUE;
        }
        return EditDistance.between(a, b);
    }
}
