/**
 * Reading and writing scene files in the Raja object notation: the syntax layer.
 *
 * <h2>The notation</h2>
 * <pre>
 * value   := number | object | '@'label | list | graph
 * object  := ClassName [ '(' '@'label ')' ] '{' body '}'
 * body    := { field '=' value }          named fields, any order, no separators
 *          | number { ';' number }        positional numbers: raja.Point3D { 1 ; 2 ; 3 }
 *          |                              empty: raja.shape.Sphere { }
 * list    := '[' [ value { ',' value } ] ']'
 * graph   := '[[' [ '@'a '&gt;&gt;' '@'b { ',' '@'a '&gt;&gt;' '@'b } ] ']]'
 * comment := '//' to the end of the line
 * </pre>
 * <ul>
 * <li>Class names are dotted ({@code raja.shape.Sphere}) or short ({@code Sphere}): segments of a
 * letter or {@code _} followed by letters, digits and {@code _}. Field names are single segments.
 * Labels, after {@code @}, are made of letters, digits, {@code _} and {@code .} (as in
 * {@code @raja.RGB_edb2fb1e}). Only ASCII is allowed outside comments.</li>
 * <li>Numbers are an optional {@code -}, digits, an optional {@code .} and digits, with at least
 * one digit ({@code 1}, {@code .5}, {@code 5.}, {@code -.5}); as an extension, an exponent
 * {@code e} or {@code E} with an optional sign and digits may follow ({@code 1e-9},
 * {@code 2.5E12}). {@code +1}, {@code NaN}, {@code Infinity} and numbers too large for a double
 * ({@code 1e999}) are errors.</li>
 * <li>{@code [[} always starts a graph; a list whose first item is a list is written
 * {@code [ [}. {@code ]]} closes a graph, or two lists.</li>
 * <li>A field given twice keeps its last value.</li>
 * <li>Text after the top-level value is ignored, as in the original, unless the parser is
 * {@linkplain org.raja.io.SceneParser.Options#strictTrailingText() strict}.</li>
 * <li>Whitespace is space, tab, form feed and line breaks ({@code \n}, {@code \r\n} or a lone
 * {@code \r}); a byte order mark at the start is skipped. Files are read as UTF-8.</li>
 * </ul>
 *
 * <h2>The tree</h2>
 * {@link org.raja.io.SceneParser} turns text into an immutable tree of
 * {@link org.raja.io.SceneNode}s ({@link org.raja.io.NumberNode}, {@link org.raja.io.ObjectNode},
 * {@link org.raja.io.ReferenceNode}, {@link org.raja.io.ListNode}, {@link org.raja.io.GraphNode})
 * that knows nothing of the classes named in the file; each node has the
 * {@link org.raja.io.Position} where it starts. Equality of nodes ignores positions.
 * {@link org.raja.io.SceneNodeWriter} prints a tree back, so that parsing what it writes gives an
 * equal tree.
 *
 * <h2>Reading: one lexer, one parser, two targets</h2>
 * {@code SceneLexer} reads bytes in a 64 KiB window (ASCII fast path, UTF-8 checked where a
 * comment holds other bytes, a byte order mark and {@code \r\n} handled, names shared through a
 * cache); {@code SceneParser} reads its tokens and sends each value, with its position, to a
 * {@code ParserTarget}: {@code TreeBuilder} makes the tree of {@link org.raja.io.SceneParser#parse(
 * java.nio.file.Path)} for the writer and tools, {@code Binder} makes the objects of
 * {@link org.raja.io.SceneReader#read(java.nio.file.Path)}. The binder calls each type's read
 * function at the object's closing brace, through its own {@link org.raja.io.ObjectReader};
 * an object that cannot be made there (it uses a label defined later, or making it fails) is kept
 * as a node and bound on first use through the node's {@code ObjectReader}, exactly as a tree is
 * bound, so the values, the sharing of labelled objects and the messages are those of
 * {@link org.raja.io.SceneReader#bind(org.raja.io.SceneNode, Class) binding the tree}. A label
 * defined twice is reported when the file has been read, before any binding error. Every input is
 * read once (a pipe or a FIFO too): an error is reported from that pass, the first in the text.
 * Binding at the brace requires the {@link org.raja.io.ObjectType}s' read functions to have no
 * effect other than making their value. Numbers of at most 15 significant digits and 22 decimals
 * are one correctly rounded division, the value {@link java.lang.Double#parseDouble} gives.
 *
 * <h2>Errors</h2>
 * Every error in a scene file is a {@link org.raja.io.SceneException} whose message is
 * {@code FILE:LINE:COLUMN: message}, lines and columns counting from 1 at the start of the
 * offending token (or at the end of the file), for example:
 * <pre>
 * scene.raj:12:7: expected '=' after field name 'radius', found '{'
 * scene.raj:40:1: unterminated object raja.shape.Sphere opened at 3:11
 * scene.raj:5:14: bad number '1e999'
 * scene.raj:2:3: unexpected character U+00E9 'é'
 * scene.raj:9:20: nesting deeper than 4096
 * </pre>
 * "Opened at" gives where the unterminated container starts: the class name of an object, the
 * {@code [} of a list, the {@code [[} of a graph.
 * A file that cannot be read gives {@code FILE: cannot read file: REASON}. The parser does not
 * recurse on the Java stack and limits nesting and the length of names, so hostile input gives
 * one of these errors and never another exception.
 */
package org.raja.io;
