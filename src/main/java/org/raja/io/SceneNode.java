package org.raja.io;

/**
 * A value of the Raja object notation, as read by {@link SceneParser}: an untyped syntax tree
 * that knows nothing of the classes named in it.
 *
 * <p>The kinds of value are {@link NumberNode} ({@code 1.5}), {@link ObjectNode} ({@code
 * raja.Point3D { 1 ; 2 ; 3 }}), {@link ReferenceNode} ({@code @label}), {@link ListNode} ({@code
 * [ a, b ]}) and {@link GraphNode} ({@code [[ @a >> @b ]]}).
 *
 * <p>All nodes are immutable. <b>Positions are excluded from {@code equals} and {@code
 * hashCode}</b>: two nodes are equal when they have the same structure and content wherever they
 * were read from, so that {@code parse(write(node))} equals {@code node}. Comparison does not
 * recurse on the Java stack, so arbitrarily deep trees can be compared. {@code toString()} returns
 * the node in the notation, as {@link SceneNodeWriter#write(SceneNode)} does, without the final
 * line break.
 */
public sealed interface SceneNode permits NumberNode, ObjectNode, ReferenceNode, ListNode, GraphNode {

    /**
     * Returns where this node starts in its file: the first character of the number, class name,
     * {@code @}, {@code [} or {@code [[}.
     *
     * @return the position, {@link Position#NONE} for nodes not read from a file
     */
    Position position();
}
