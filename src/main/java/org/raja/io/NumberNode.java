package org.raja.io;

import java.util.Objects;

/**
 * A number, such as {@code 1.5}, {@code -.5}, {@code 5.} or {@code 2.5E12}.
 *
 * <p>The exact source text is kept beside its value: integer fields take it apart themselves, and
 * the writer prints it back unchanged. The text always follows the number syntax (optional
 * {@code -}, digits with an optional {@code .}, optional exponent) and the value is always the
 * finite double it denotes.
 *
 * <p>Equality compares the value and the text, not the position.
 *
 * @param value    the value, finite
 * @param text     the source text, in the number syntax
 * @param position where the number starts
 */
public record NumberNode(double value, String text, Position position) implements SceneNode {

    /**
     * Checks that the text is a number of the notation and that the value is the one it denotes;
     * a {@code null} position becomes {@link Position#NONE}.
     *
     * @param value    the value, finite
     * @param text     the source text, in the number syntax
     * @param position where the number starts
     * @throws NullPointerException     if {@code text} is {@code null}
     * @throws IllegalArgumentException if the text is not a number of the notation, overflows, or
     *                                  does not denote {@code value}
     */
    public NumberNode {
        Objects.requireNonNull(text, "text");
        double parsed = Syntax.parseNumber(text);
        if (Double.isNaN(parsed)) {
            throw new IllegalArgumentException("bad number " + Syntax.quote(text));
        }
        if (Double.compare(parsed, value) != 0) {
            throw new IllegalArgumentException("number text " + Syntax.quote(text)
                    + " does not denote " + value);
        }
        position = position == null ? Position.NONE : position;
    }

    /**
     * Creates a number from its source text.
     *
     * @param text     the source text, in the number syntax
     * @param position where the number starts
     * @throws IllegalArgumentException if the text is not a finite number of the notation
     */
    public NumberNode(String text, Position position) {
        this(valueOf(text), text, position);
    }

    private static double valueOf(String text) {
        double v = Syntax.parseNumber(Objects.requireNonNull(text, "text"));
        if (Double.isNaN(v)) {
            throw new IllegalArgumentException("bad number " + Syntax.quote(text));
        }
        return v;
    }

    /**
     * Creates a number with no position from a double, written as by {@link Double#toString(double)}
     * (for example {@code 1.0}, {@code -0.0} or {@code 1.0E-9}).
     *
     * @param value a finite value
     * @return the number
     * @throws IllegalArgumentException if the value is NaN or infinite
     */
    public static NumberNode of(double value) {
        if (!Double.isFinite(value)) {
            throw new IllegalArgumentException("not a finite number: " + value);
        }
        return new NumberNode(value, Double.toString(value), Position.NONE);
    }

    /**
     * Creates a number with no position from an integer, written in decimal (for example {@code 30}).
     *
     * @param value the value
     * @return the number
     */
    public static NumberNode of(long value) {
        String text = Long.toString(value);
        return new NumberNode(Double.parseDouble(text), text, Position.NONE);
    }

    /**
     * Tells whether the text is an integer literal: an optional {@code -} and digits, without
     * {@code .} or exponent (as {@code 30}, not {@code 30.0} or {@code 3e1}).
     *
     * @return {@code true} for an integer literal
     */
    public boolean isIntegerLiteral() {
        for (int i = text.startsWith("-") ? 1 : 0; i < text.length(); i++) {
            if (!Syntax.isDigit(text.charAt(i))) {
                return false;
            }
        }
        return true;
    }

    /**
     * Compares value and text, ignoring the position.
     *
     * @param o the other object
     * @return {@code true} if {@code o} is a number with the same value and text
     */
    @Override
    public boolean equals(Object o) {
        return o instanceof NumberNode n && Double.compare(value, n.value) == 0 && text.equals(n.text);
    }

    /**
     * Hashes the text (which determines the value), not the position.
     *
     * @return the hash code
     */
    @Override
    public int hashCode() {
        return text.hashCode();
    }

    /**
     * Returns the source text.
     *
     * @return the text of the number
     */
    @Override
    public String toString() {
        return text;
    }
}
