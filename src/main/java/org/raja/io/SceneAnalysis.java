package org.raja.io;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Collections;
import java.util.Comparator;
import java.util.Deque;
import java.util.IdentityHashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.raja.Point3D;
import org.raja.Vector3D;
import org.raja.form.BasicForm;
import org.raja.form.Cone;
import org.raja.form.Cylinder;
import org.raja.form.Form;
import org.raja.form.Plane;
import org.raja.form.ShapeDepth;
import org.raja.form.Sphere;
import org.raja.form.Torus;
import org.raja.scene.Scene;
import org.raja.shape.Bounds;
import org.raja.solid.Aggregate;
import org.raja.solid.BasicSolid;
import org.raja.solid.DirectedGraph;
import org.raja.solid.Solid;
import org.raja.solid.Transparency;
import org.raja.texturedform.BasicForms;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.texturedform.Complement;
import org.raja.texturedform.CompositeForm;
import org.raja.texturedform.TexturedForm;

/**
 * What can be told of a scene without rendering it, for {@code raja check}: the depth of its
 * graph, the copies of one form that would show acne, and the problems of its priorities. Each
 * object of the scene's graph is visited once, so the analysis is linear in the size of the
 * graph (and bounded where pairs of solids are compared: see {@link #MAX_PAIRS}).
 *
 * <ul>
 * <li><b>Copies of one form.</b> The acne rule tells a ray's own starting surface by identity
 * (the same object): a form written out twice with the same numbers makes two coincident
 * surfaces, and a ray leaving one finds the other again at a distance of rounding, which shows
 * as acne, as it did in the original. A form shared through a label is one object and renders
 * clean. Copies are forms of the same class with exactly the same parameters (unit vectors as
 * normalised): spheres, planes, cylinders, cones and tori, and users' forms whose class defines
 * {@code equals}.</li>
 * <li><b>Overlaps without a priority.</b> Two members of an aggregate whose interiors meet need
 * a priority between them when one of them lets light through (a ray inside it may reach the
 * overlap): the first ray that meets the overlap stops the render with an
 * {@code UnknownPriorityException}. Pairs are found by their boxes; a solid of one sphere (a
 * ball) or one plane (a half-space) is then compared exactly, any other pair by looking for a
 * point strictly inside both on a grid of {@value #GRID}<sup>3</sup> points of their common box.
 * Every overlap reported is certain; an overlap thinner than the grid may be missed.</li>
 * <li><b>Cycles of priorities</b> ({@code a >> b}, {@code b >> c}, {@code c >> a}), accepted as
 * the original accepted them: a point that all the solids of the cycle contain has no main
 * solid, and a ray meeting one stops the render.</li>
 * </ul>
 */
public final class SceneAnalysis {
    /** The most pairs of members of one aggregate compared, so that the analysis stays fast. */
    public static final long MAX_PAIRS = 4_000_000;
    /** The most overlaps listed per aggregate. */
    public static final int MAX_OVERLAPS = 10;
    /** The points per axis of the grid on which a pair of solids is searched for a common point. */
    public static final int GRID = 16;
    /** The most pairs of one aggregate searched on the grid. */
    public static final int MAX_SEARCHED_PAIRS = 1000;

    /**
     * Forms of one class with the same parameters, in different objects.
     *
     * @param form a description of the form (its class and parameters)
     * @param objects how many distinct objects have them, at least 2
     */
    public record Copies(String form, int objects) {
    }

    /**
     * Two members of an aggregate, without a priority between them, whose interiors overlap.
     *
     * @param first how the first is named (its label, or its place in its aggregate)
     * @param second how the second is named
     * @param at a point strictly inside both, or null when the overlap is known from their shapes
     *        (balls and half-spaces)
     */
    public record Overlap(String first, String second, Point3D at) {
    }

    /**
     * Two solids of one aggregate that touch along a surface: a form of each is the same
     * surface ({@link BasicForm#isSameSurface}), so they are one boundary between them and need
     * no priority there (see {@code org.raja.form}, "Coincident surfaces").
     *
     * @param first how the first solid is named (its label, or its place in the aggregate)
     * @param second how the second is named
     * @param form a description of the shared form (the first solid's)
     */
    public record Contact(String first, String second, String form) {
    }

    /**
     * Solids of one aggregate whose priorities form a cycle.
     *
     * @param solids how they are named, in the order of the aggregate
     */
    public record Cycle(List<String> solids) {
    }

    private final int depth;
    private final List<Copies> copies = new ArrayList<>();
    private final List<Overlap> overlaps = new ArrayList<>();
    private final List<Contact> contacts = new ArrayList<>();
    private boolean contactsIncomplete;
    private final List<Cycle> cycles = new ArrayList<>();
    private boolean moreOverlaps;
    private boolean searchIncomplete;
    private final Map<Solid, Boolean> transmitting = new IdentityHashMap<>();

    private SceneAnalysis(int depth) {
        this.depth = depth;
    }

    /**
     * @param scene a scene
     * @return what can be told of it without rendering
     */
    public static SceneAnalysis of(Scene scene) {
        Solid top = scene.getWorld().getSolid();
        SceneAnalysis a = new SceneAnalysis(top.depth());
        // Each form that can be compared, by key: the distinct objects, each with the solid it
        // was met in (copies in solids whose boxes are apart never coincide).
        Map<Object, Map<BasicForm, Solid>> byKey = new LinkedHashMap<>();
        Set<Object> seen = Collections.newSetFromMap(new IdentityHashMap<>());
        Deque<Object[]> todo = new ArrayDeque<>(); // {object, the solid it is in}
        todo.push(new Object[] {top, null});
        while (!todo.isEmpty()) {
            Object[] item = todo.pop();
            Object o = item[0];
            if (!seen.add(o)) {
                continue;
            }
            Solid in = o instanceof BasicSolid ? (Solid) o : (Solid) item[1];
            if (o instanceof Aggregate) {
                Aggregate g = (Aggregate) o;
                a.priorities(g);
                a.contacts(g);
                g.getSolids().forEach(m -> todo.push(new Object[] {m, null}));
            } else if (o instanceof BasicSolid) {
                todo.push(new Object[] {((BasicSolid) o).getTexturedForm(), in});
            } else if (o instanceof CompositeForm) {
                ((CompositeForm) o).getTexturedForms().forEach(m -> todo.push(new Object[] {m, in}));
            } else if (o instanceof Complement) {
                todo.push(new Object[] {((Complement) o).getTexturedForm(), in});
            } else if (o instanceof BasicTexturedForm) {
                Form f = ((BasicTexturedForm) o).getForm();
                Object key = f instanceof BasicForm ? key((BasicForm) f) : null;
                if (key != null) {
                    byKey.computeIfAbsent(key, k -> new IdentityHashMap<>()).putIfAbsent((BasicForm) f, in);
                }
            }
        }
        for (Map<BasicForm, Solid> objects : byKey.values()) {
            java.util.Iterator<BasicForm> it = objects.keySet().iterator();
            if (objects.size() > 1 && it.next().isSameSurface(it.next())) {
                continue; // copies of a form that knows them as one surface: no acne
            }
            if (objects.size() > 1 && anyTwoMayCoincide(new ArrayList<>(objects.values()))) {
                a.copies.add(new Copies(describe(objects.keySet().iterator().next()), objects.size()));
            }
        }
        return a;
    }

    /**
     * Whether two copies, in these solids, may coincide where they are boundary: in one solid;
     * where one is the whole shape of its solid (a solid of one plane, say: its boundary is all
     * of the form, so the other copy's piece lies on it); or in solids whose boxes are both
     * finite and meet (closed boxes: touching counts). Copies in two solids of unbounded boxes
     * cannot be told apart and are not reported. At most {@link #MAX_PAIRS} pairs are compared;
     * beyond, they are taken to coincide.
     */
    private static boolean anyTwoMayCoincide(List<Solid> solids) {
        long budget = MAX_PAIRS;
        for (int i = 0; i < solids.size(); i++) {
            for (int j = i + 1; j < solids.size(); j++) {
                Solid s = solids.get(i);
                Solid t = solids.get(j);
                if (--budget < 0 || s == t || isLeaf(s) || isLeaf(t)) {
                    return true;
                }
                Bounds a = s == null ? Bounds.INFINITE : s.bounds();
                Bounds b = t == null ? Bounds.INFINITE : t.bounds();
                if (a.isFinite() && b.isFinite() && a.getMinX() <= b.getMaxX() && b.getMinX() <= a.getMaxX()
                        && a.getMinY() <= b.getMaxY() && b.getMinY() <= a.getMaxY() && a.getMinZ() <= b.getMaxZ()
                        && b.getMinZ() <= a.getMaxZ()) {
                    return true;
                }
            }
        }
        return false;
    }

    /** Whether a solid's shape is one form (under complements, if any): its boundary is all of it. */
    private static boolean isLeaf(Solid s) {
        if (!(s instanceof BasicSolid)) {
            return false;
        }
        TexturedForm f = ((BasicSolid) s).getTexturedForm();
        while (f instanceof Complement) {
            f = ((Complement) f).getTexturedForm();
        }
        return f instanceof BasicTexturedForm;
    }

    /** @return the depth of the scene's graph ({@link Solid#depth()} of the world's solid) */
    public int getDepth() {
        return depth;
    }

    /** @return the limit on that depth, {@link ShapeDepth#MAX} */
    public int getMaxDepth() {
        return ShapeDepth.MAX;
    }

    /** @return the forms written more than once, in the order first met */
    public List<Copies> getCopies() {
        return Collections.unmodifiableList(copies);
    }

    /**
     * @return members of aggregates that overlap without a priority (at most
     *         {@link #MAX_OVERLAPS} per aggregate)
     */
    public List<Overlap> getOverlaps() {
        return Collections.unmodifiableList(overlaps);
    }

    /** @return whether an aggregate has more overlaps than the {@link #MAX_OVERLAPS} listed */
    public boolean hasMoreOverlaps() {
        return moreOverlaps;
    }

    /**
     * @return whether the search for overlaps stopped early in an aggregate (more than
     *         {@link #MAX_PAIRS} pairs of members to compare, or {@link #MAX_SEARCHED_PAIRS} to
     *         search on the grid): then some overlaps may not be listed
     */
    public boolean isSearchIncomplete() {
        return searchIncomplete;
    }

    /** @return the cycles of priorities */
    public List<Cycle> getCycles() {
        return Collections.unmodifiableList(cycles);
    }

    // ------------------------------------------------------------------ copies of one form

    /** A form's class and parameters, compared by value; null for a form that cannot be compared. */
    private static Object key(BasicForm f) {
        if (f instanceof Sphere s) {
            return List.of("Sphere", point(s.getCenter()), s.getRadius());
        } else if (f instanceof Plane p) {
            return List.of("Plane", point(p.getOrigin()), vector(p.getNormal()));
        } else if (f instanceof Cylinder c) {
            return List.of("Cylinder", point(c.getOrigin()), vector(c.getDirection()), c.getRadius());
        } else if (f instanceof Cone c) {
            return List.of("Cone", point(c.getOrigin()), vector(c.getDirection()), c.getAngle());
        } else if (f instanceof Torus t) {
            return List.of("Torus", point(t.getCenter()), vector(t.getAxis()), t.getMajorRadius(),
                    t.getMinorRadius());
        }
        try {
            return f.getClass().getMethod("equals", Object.class).getDeclaringClass() != Object.class ? f : null;
        } catch (NoSuchMethodException e) {
            return null;
        }
    }

    private static List<Double> point(Point3D p) {
        return List.of(p.getX(), p.getY(), p.getZ());
    }

    private static List<Double> vector(Vector3D v) {
        return List.of(v.getX(), v.getY(), v.getZ());
    }

    private static String describe(BasicForm f) {
        if (f instanceof Sphere s) {
            return "Sphere (center " + s.getCenter() + ", radius " + s.getRadius() + ")";
        } else if (f instanceof Plane p) {
            return "Plane (origin " + p.getOrigin() + ", normal " + p.getNormal() + ")";
        } else if (f instanceof Cylinder c) {
            return "Cylinder (origin " + c.getOrigin() + ", direction " + c.getDirection() + ", radius "
                    + c.getRadius() + ")";
        } else if (f instanceof Cone c) {
            return "Cone (origin " + c.getOrigin() + ", direction " + c.getDirection() + ", angle " + c.getAngle()
                    + ")";
        } else if (f instanceof Torus t) {
            return "Torus (center " + t.getCenter() + ", axis " + t.getAxis() + ", radii " + t.getMajorRadius()
                    + " and " + t.getMinorRadius() + ")";
        }
        return f.getClass().getSimpleName() + " " + f;
    }

    // ------------------------------------------------------------------ priorities

    private void priorities(Aggregate g) {
        List<Solid> members = g.getSolids();
        DirectedGraph<Solid> p = g.getPriorities();
        overlapsWithoutPriority(g, members, p);
        Map<Solid, Integer> place = new IdentityHashMap<>();
        for (int i = 0; i < members.size(); i++) {
            place.put(members.get(i), i);
        }
        for (List<Solid> cycle : p.cycles(members)) {
            List<String> names = new ArrayList<>();
            for (Solid m : cycle) {
                names.add(name(g, members, place.get(m)));
            }
            cycles.add(new Cycle(names));
        }
    }

    /** The kinds of {@link Region}. */
    private enum Kind { NONE, BALL, HALF_SPACE, BOX, ALL }

    /**
     * A region holding a solid: a ball (centre, radius), a half-space {@code n·x <= d} (n, d),
     * a box (min, max), nothing or all of space.
     */
    private record Region(Kind kind, double[] p) {
        boolean exact() {
            return kind == Kind.BALL || kind == Kind.HALF_SPACE;
        }

        /** The box of the region: its x extent orders the sweep. */
        double minX() {
            return kind == Kind.BALL ? p[0] - p[3] : kind == Kind.BOX ? p[0] : Double.NEGATIVE_INFINITY;
        }

        double maxX() {
            return kind == Kind.BALL ? p[0] + p[3] : kind == Kind.BOX ? p[3] : Double.POSITIVE_INFINITY;
        }

        boolean bounded() {
            return kind == Kind.BALL || kind == Kind.BOX;
        }

        /** The region's box as {min x, y, z, max x, y, z}, infinite where it is unbounded. */
        double[] box() {
            if (kind == Kind.BALL) {
                return new double[] {p[0] - p[3], p[1] - p[3], p[2] - p[3], p[0] + p[3], p[1] + p[3], p[2] + p[3]};
            }
            if (kind == Kind.BOX) {
                return p.clone();
            }
            double inf = Double.POSITIVE_INFINITY;
            return new double[] {-inf, -inf, -inf, inf, inf, inf};
        }
    }

    private static Region region(Solid s) {
        if (s instanceof BasicSolid && ((BasicSolid) s).getTexturedForm() instanceof BasicTexturedForm) {
            Form f = ((BasicTexturedForm) ((BasicSolid) s).getTexturedForm()).getForm();
            if (f instanceof Sphere sp) {
                Point3D c = sp.getCenter();
                return new Region(Kind.BALL, new double[] {c.getX(), c.getY(), c.getZ(), sp.getRadius()});
            }
            if (f instanceof Plane pl) {
                Vector3D n = pl.getNormal();
                Point3D o = pl.getOrigin();
                return new Region(Kind.HALF_SPACE, new double[] {n.getX(), n.getY(), n.getZ(),
                    n.getX() * o.getX() + n.getY() * o.getY() + n.getZ() * o.getZ()});
            }
        }
        Bounds b = s.bounds();
        if (b.isEmpty()) {
            return new Region(Kind.NONE, new double[0]);
        }
        if (!b.isFinite()) {
            return new Region(Kind.ALL, new double[0]);
        }
        return new Region(Kind.BOX, new double[] {b.getMinX(), b.getMinY(), b.getMinZ(), b.getMaxX(), b.getMaxY(),
            b.getMaxZ()});
    }

    /** Whether the interiors of two regions may meet (touching does not count). */
    private static boolean meet(Region a, Region b) {
        if (a.kind().ordinal() > b.kind().ordinal()) {
            return meet(b, a);
        }
        double[] p = a.p();
        double[] q = b.p();
        switch (a.kind()) {
            case NONE:
                return false;
            case BALL:
                switch (b.kind()) {
                    case BALL: {
                        double dx = p[0] - q[0];
                        double dy = p[1] - q[1];
                        double dz = p[2] - q[2];
                        double r = p[3] + q[3];
                        return dx * dx + dy * dy + dz * dz < r * r;
                    }
                    case HALF_SPACE:
                        return q[0] * p[0] + q[1] * p[1] + q[2] * p[2] - p[3] < q[3];
                    case BOX: {
                        double d = 0;
                        for (int k = 0; k < 3; k++) {
                            double v = p[k] < q[k] ? q[k] - p[k] : p[k] > q[3 + k] ? p[k] - q[3 + k] : 0;
                            d += v * v;
                        }
                        return d < p[3] * p[3];
                    }
                    default:
                        return true;
                }
            case HALF_SPACE:
                switch (b.kind()) {
                    case HALF_SPACE:
                        // Only opposite half-spaces that do not reach each other are disjoint.
                        return !(p[0] == -q[0] && p[1] == -q[1] && p[2] == -q[2]) || -q[3] < p[3];
                    case BOX: {
                        // The corner of the box lowest along the normal.
                        double low = 0;
                        for (int k = 0; k < 3; k++) {
                            low += p[k] * (p[k] >= 0 ? q[k] : q[3 + k]);
                        }
                        return low < p[3];
                    }
                    default:
                        return true;
                }
            case BOX:
                if (b.kind() == Kind.BOX) {
                    return p[0] < q[3] && q[0] < p[3] && p[1] < q[4] && q[1] < p[4] && p[2] < q[5] && q[2] < p[5];
                }
                return true;
            default:
                return true;
        }
    }

    /**
     * The pairs of members without a priority whose interiors overlap, one of them letting light
     * through: bounded members are swept in the order of their lower x (a pair is compared only
     * when their x extents overlap), the unbounded ones compared with every other. Stops at
     * {@link #MAX_OVERLAPS} overlaps, {@link #MAX_PAIRS} pairs compared or
     * {@link #MAX_SEARCHED_PAIRS} pairs searched.
     */
    private void overlapsWithoutPriority(Aggregate g, List<Solid> members, DirectedGraph<Solid> p) {
        int n = members.size();
        Region[] r = new Region[n];
        boolean[] transmits = new boolean[n];
        List<Integer> bounded = new ArrayList<>();
        List<Integer> unbounded = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            r[i] = region(members.get(i));
            transmits[i] = mayTransmit(members.get(i), transmitting);
            if (r[i].bounded()) {
                bounded.add(i);
            } else if (r[i].kind() != Kind.NONE) {
                unbounded.add(i);
            }
        }
        boolean any = false;
        for (boolean t : transmits) {
            any |= t;
        }
        if (!any) {
            return; // no ray enters any member: no overlap is ever met
        }
        bounded.sort(Comparator.comparingDouble(i -> r[i].minX()));
        long[] budget = {MAX_PAIRS, MAX_SEARCHED_PAIRS};
        List<Object[]> found = new ArrayList<>();
        search:
        {
            // Each unbounded member against every bounded one and every later unbounded one.
            for (int i : unbounded) {
                for (int k = 0; k < n; k++) {
                    if (k != i && r[k].kind() != Kind.NONE && (r[k].bounded() || k > i)
                            && !compare(members, p, r, transmits, i, k, found, budget)) {
                        break search;
                    }
                }
            }
            for (int a = 0; a < bounded.size(); a++) {
                int i = bounded.get(a);
                for (int b = a + 1; b < bounded.size() && r[bounded.get(b)].minX() < r[i].maxX(); b++) {
                    if (!compare(members, p, r, transmits, i, bounded.get(b), found, budget)) {
                        break search;
                    }
                }
            }
        }
        found.sort(Comparator.<Object[]>comparingInt(x -> (Integer) x[0]).thenComparingInt(x -> (Integer) x[1]));
        for (Object[] x : found) {
            overlaps.add(new Overlap(name(g, members, (Integer) x[0]), name(g, members, (Integer) x[1]),
                    (Point3D) x[2]));
        }
    }

    /** Compares one pair; false when the listing or a budget is exhausted. */
    private boolean compare(List<Solid> members, DirectedGraph<Solid> p, Region[] r, boolean[] transmits, int i,
            int j, List<Object[]> found, long[] budget) {
        if (--budget[0] < 0) {
            searchIncomplete = true;
            return false;
        }
        Solid a = members.get(i);
        Solid b = members.get(j);
        if (!(transmits[i] || transmits[j]) || p.hasEdge(a, b) || p.hasEdge(b, a)) {
            return true;
        }
        if (!meet(r[i], r[j])) {
            return true;
        }
        Point3D at = null;
        if (!(r[i].exact() && r[j].exact())) {
            if (--budget[1] < 0) {
                searchIncomplete = true;
                return false;
            }
            at = commonPoint(a, b, r[i].box(), r[j].box());
            if (at == null) {
                return true;
            }
        }
        if (found.size() == MAX_OVERLAPS) {
            moreOverlaps = true;
            return false;
        }
        found.add(new Object[] {Math.min(i, j), Math.max(i, j), at});
        return true;
    }

    /**
     * A point strictly inside both solids, on a grid of {@link #GRID}<sup>3</sup> cell centres of
     * the intersection of their boxes; null when none is, or the intersection is unbounded.
     */
    private static Point3D commonPoint(Solid a, Solid b, double[] p, double[] q) {
        double[] lo = new double[3];
        double[] step = new double[3];
        for (int k = 0; k < 3; k++) {
            lo[k] = Math.max(p[k], q[k]);
            double hi = Math.min(p[3 + k], q[3 + k]);
            if (!(lo[k] < hi) || !Double.isFinite(hi - lo[k])) {
                return null;
            }
            step[k] = (hi - lo[k]) / GRID;
        }
        for (int i = 0; i < GRID; i++) {
            double x = lo[0] + (i + 0.5) * step[0];
            for (int j = 0; j < GRID; j++) {
                double y = lo[1] + (j + 0.5) * step[1];
                for (int k = 0; k < GRID; k++) {
                    double z = lo[2] + (k + 0.5) * step[2];
                    if (a.strictlyContains(x, y, z, null) && b.strictlyContains(x, y, z, null)) {
                        return new Point3D(x, y, z);
                    }
                }
            }
        }
        return null;
    }

    /** Whether light may enter a solid: any of its shapes may transmit light. */
    private static boolean mayTransmit(Solid s, Map<Solid, Boolean> known) {
        Boolean k = known.get(s);
        if (k != null) {
            return k;
        }
        boolean t;
        if (s instanceof BasicSolid) {
            t = Transparency.mayTransmit(((BasicSolid) s).getTexturedForm());
        } else if (s instanceof Aggregate) {
            t = false;
            for (Solid m : ((Aggregate) s).getSolids()) {
                t = t || mayTransmit(m, known);
            }
        } else {
            t = true;
        }
        known.put(s, t);
        return t;
    }

    /** The most forms of one aggregate's members compared for contacts. */
    static final int MAX_CONTACT_FORMS = 20_000;

    /**
     * The pairs of members of {@code g} that touch: a basic form of one is the same surface as
     * a basic form of the other, and their boxes meet (or one is a single form, whose boundary
     * is all of it: {@link #anyTwoMayCoincide}); forms of one class compared two by two, at most
     * {@link #MAX_PAIRS} comparisons and {@link #MAX_CONTACT_FORMS} forms; beyond, the search
     * stops and says so.
     */
    private void contacts(Aggregate g) {
        List<Solid> members = g.getSolids();
        List<BasicForm> forms = new ArrayList<>();
        List<Integer> owner = new ArrayList<>();
        for (int i = 0; i < members.size() && forms.size() <= MAX_CONTACT_FORMS; i++) {
            if (members.get(i) instanceof BasicSolid) {
                List<BasicForm> own = BasicForms.of(((BasicSolid) members.get(i)).getTexturedForm());
                for (BasicForm f : own == null ? List.<BasicForm>of() : own) {
                    forms.add(f);
                    owner.add(i);
                }
            }
        }
        if (forms.size() > MAX_CONTACT_FORMS) {
            contactsIncomplete = true;
            return;
        }
        long budget = MAX_PAIRS;
        Set<Long> pairs = new java.util.HashSet<>();
        for (int i = 0; i < forms.size(); i++) {
            for (int j = i + 1; j < forms.size(); j++) {
                int a = owner.get(i);
                int b = owner.get(j);
                if (a == b || forms.get(i).getClass() != forms.get(j).getClass()) {
                    continue;
                }
                if (--budget < 0) {
                    contactsIncomplete = true;
                    return;
                }
                if (forms.get(i).isSameSurface(forms.get(j)) && !pairs.contains((long) a * members.size() + b)
                        && anyTwoMayCoincide(List.of(members.get(a), members.get(b)))
                        && pairs.add((long) a * members.size() + b)) {
                    contacts.add(new Contact(name(g, members, a), name(g, members, b), describe(forms.get(i))));
                }
            }
        }
    }

    /** @return the pairs of solids that touch along a surface, in the order found */
    public List<Contact> getContacts() {
        return List.copyOf(contacts);
    }

    /** @return whether the search for contacts stopped early in some aggregate */
    public boolean isContactSearchIncomplete() {
        return contactsIncomplete;
    }

    /** A member's label, or its place in its aggregate. */
    private static String name(Aggregate g, List<Solid> members, int i) {
        String l = members.get(i).getLabel();
        if (l != null) {
            return "@" + l;
        }
        return "solid #" + (i + 1) + " of " + (g.getLabel() != null ? "@" + g.getLabel() : "an aggregate");
    }
}
