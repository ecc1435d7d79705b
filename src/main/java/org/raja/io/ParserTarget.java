package org.raja.io;

/**
 * What {@link SceneParser} sends each value of a file to, as it reads it: a
 * {@link TreeBuilder} makes the tree of nodes, a {@link Binder} the objects. Positions are
 * a line and a column from 1 in the parser's file; a number's text is the lexer's, asked
 * for only while the event runs.
 *
 * @param <R> what the target makes of the top-level value
 */
interface ParserTarget<R> {

    /** An object opens: its class name at {@code line:column}, its label (or null), its '{'. */
    void startObject(String className, int line, int column, String label, int labelLine, int labelColumn,
            int braceLine, int braceColumn);

    /** The next value is the field {@code name} of the open object. */
    void field(String name, int line, int column);

    /** A number: a field's value, a list item, or a positional number of the open object. */
    void number(double value, SceneLexer token, int line, int column);

    /** A {@code @label} used as a value. */
    void reference(String label, int line, int column);

    /** The open object closes. */
    void endObject();

    /** A list opens at its '['. */
    void startList(int line, int column);

    /** The open list closes. */
    void endList();

    /** A priority graph, read whole (it holds only labels). */
    void graph(GraphNode graph);

    /** @return what the target made of the top-level value, once it is complete */
    R result();
}
