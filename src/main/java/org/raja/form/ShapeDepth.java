package org.raja.form;

/**
 * The limit on the depth of a scene graph: how many textured forms and solids may lie inside
 * one another along one path from the world's solid down to a leaf. A leaf
 * ({@code BasicTexturedForm}) is 1 deep; a {@code Complement}, {@code Union},
 * {@code Intersection}, {@code BasicSolid} or {@code Aggregate} is one more than its deepest
 * part (1 when it has none). A part shared by several objects, or reused through a label of
 * a scene file, counts once per path, not once per use: the depth is that of the graph as
 * built, measured by each constructor from the depths its parts already know, so that
 * computing it costs one step per object whatever the sharing.
 *
 * <p>The tracer recurses once per level of this graph (and once per bounce of a ray), on the
 * render threads' stack. {@link #MAX} keeps that recursion within the stack of those threads
 * with a wide margin, so that no scene, read or built in Java, can overflow it:
 * docs/reliability.md gives the measurements behind the value. The constructors of the
 * library's textured forms and solids throw {@link IllegalArgumentException} when they would
 * exceed it, so that an over-deep graph cannot be built at all, inside a world or not; a
 * scene file gets the same message at the position of the object that exceeds it. A
 * user's own implementation of {@code TexturedForm} or {@code Solid} that holds other
 * shapes reports its depth with {@link #above}.
 */
public final class ShapeDepth {
    /** The greatest depth of a scene graph. */
    public static final int MAX = 50_000;

    private ShapeDepth() {
    }

    /**
     * The depth of an object whose deepest part is {@code deepest} deep.
     *
     * @param deepest the greatest depth of the object's parts, 0 when it has none
     * @param kind how the error message names the object (its class, say)
     * @return {@code deepest + 1}
     * @throws IllegalArgumentException when that is more than {@link #MAX}
     */
    public static int above(int deepest, String kind) {
        if (deepest >= MAX) {
            throw new IllegalArgumentException(kind + " would nest " + ((long) deepest + 1) + " levels of textured"
                    + " forms and solids, more than the limit of " + MAX + " (the render threads' stack holds"
                    + " that many; each shared part counts once per path)");
        }
        return deepest + 1;
    }
}
