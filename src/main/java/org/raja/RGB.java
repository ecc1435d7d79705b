package org.raja;

/**
 * A colour, or a colour weight, as three doubles (red, green, blue). Components are
 * not clamped: light sums exceed one and only the final pixel is clamped. Immutable.
 */
public final class RGB {
    /** Black (0, 0, 0). */
    public static final RGB BLACK = new RGB(0, 0, 0);
    /** White (1, 1, 1). */
    public static final RGB WHITE = new RGB(1, 1, 1);

    /** Black (0, 0, 0), under the original's name ({@link #BLACK}). */
    public static final RGB black = BLACK;
    /** Blue (0, 0, 1), under the original's name. */
    public static final RGB blue = new RGB(0, 0, 1);
    /** Cyan (0, 1, 1), under the original's name. */
    public static final RGB cyan = new RGB(0, 1, 1);
    /** Green (0, 1, 0), under the original's name. */
    public static final RGB green = new RGB(0, 1, 0);
    /** Magenta (1, 0, 1), under the original's name. */
    public static final RGB magenta = new RGB(1, 0, 1);
    /** Red (1, 0, 0), under the original's name. */
    public static final RGB red = new RGB(1, 0, 0);
    /** Yellow (1, 1, 0), under the original's name. */
    public static final RGB yellow = new RGB(1, 1, 0);
    /** White (1, 1, 1), under the original's name ({@link #WHITE}). */
    public static final RGB white = WHITE;

    /**
     * The largest component of a colour a scene holds: a light, the ambient or background
     * light, a texture's coefficients. A pixel is 1 at full white, so this leaves a million
     * times that for lights of high dynamic range and scales, while every product the tracer
     * forms from such colours stays far inside the range of a float: one hit's local light,
     * {@code (ambient + Σ lights) × (kd + krl)}, is at most about {@code 2^31 × 2e12} for as
     * many lights as a list can hold, and a pixel of a scene whose textures return no more
     * light than they receive ({@code krg + ktg <= 1}) at most a thousand times that at the
     * deepest depth, below {@code 1e25}. docs/reliability.md ("Limits") gives the argument,
     * and what the renderer does for textures that amplify light.
     */
    public static final double MAX_COMPONENT = 1e6;

    private final double r;
    private final double g;
    private final double b;

    /**
     * Creates a colour: a quantity of light or a coefficient, never negative. A colour a
     * scene holds (a light, a texture, the world's colours) must also be at most
     * {@link #MAX_COMPONENT}, which the scene's constructors check ({@link #requireValid});
     * sums of light, as the tracer returns them, may exceed it.
     *
     * @param red red component
     * @param green green component
     * @param blue blue component
     * @throws IllegalArgumentException when a component is NaN or negative
     */
    public RGB(double red, double green, double blue) {
        if (!(red >= 0) || !(green >= 0) || !(blue >= 0)) {
            throw new IllegalArgumentException("RGB components must be non-negative numbers, were " + red + " ; "
                    + green + " ; " + blue);
        }
        this.r = red;
        this.g = green;
        this.b = blue;
    }

    /** The result of arithmetic on colours, unchecked (a scaling by a negative factor is the caller's). */
    private RGB(double red, double green, double blue, boolean unchecked) {
        this.r = red;
        this.g = green;
        this.b = blue;
    }

    /**
     * The grey (grey, grey, grey), the original's one-number constructor (the same as
     * {@link #grey(double)}).
     *
     * @param grey a level
     */
    public RGB(double grey) {
        this(grey, grey, grey);
    }

    /**
     * The colour of an AWT colour, the original's constructor: each 8-bit component
     * divided by 255 (alpha is ignored).
     *
     * @param color an AWT colour
     */
    public RGB(java.awt.Color color) {
        this(color.getRed() / 255.0, color.getGreen() / 255.0, color.getBlue() / 255.0);
    }

    /**
     * @param grey a level
     * @return the grey (grey, grey, grey)
     */
    public static RGB grey(double grey) {
        return new RGB(grey, grey, grey);
    }

    /** @return the red component */
    public double getRed() {
        return r;
    }

    /** @return the green component */
    public double getGreen() {
        return g;
    }

    /** @return the blue component */
    public double getBlue() {
        return b;
    }

    /**
     * @param c another colour
     * @return the componentwise sum
     */
    public RGB add(RGB c) {
        return new RGB(r + c.r, g + c.g, b + c.b, true);
    }

    /**
     * @param c another colour
     * @return the componentwise product
     */
    public RGB multiply(RGB c) {
        return new RGB(r * c.r, g * c.g, b * c.b, true);
    }

    /**
     * @param t a scale
     * @return every component times {@code t}
     */
    public RGB scale(double t) {
        return new RGB(r * t, g * t, b * t, true);
    }

    /**
     * @param c another colour
     * @return the componentwise maximum
     */
    public RGB max(RGB c) {
        return new RGB(Math.max(r, c.r), Math.max(g, c.g), Math.max(b, c.b), true);
    }

    /** @return true when every component is zero */
    public boolean isBlack() {
        return r == 0 && g == 0 && b == 0;
    }

    /**
     * @return true when this is a colour a scene may hold: every component finite,
     *         non-negative and at most {@link #MAX_COMPONENT}
     */
    public boolean isValid() {
        return isValid(r, g, b);
    }

    /**
     * @param red red component
     * @param green green component
     * @param blue blue component
     * @return whether these components make a colour a scene may hold (see {@link #isValid()})
     */
    public static boolean isValid(double red, double green, double blue) {
        return red >= 0 && green >= 0 && blue >= 0 && red <= MAX_COMPONENT && green <= MAX_COMPONENT
                && blue <= MAX_COMPONENT;
    }

    /**
     * The check of every colour a scene holds (lights, textures, the world's colours).
     *
     * @param c a colour
     * @param name how the message names it
     * @return {@code c}
     * @throws IllegalArgumentException when {@code c} is null or not {@linkplain #isValid() valid}
     */
    public static RGB requireValid(RGB c, String name) {
        if (c == null || !c.isValid()) {
            throw new InvalidArgumentException(name, c, name + " must have finite, non-negative components of at most "
                    + "1e6 (RGB.MAX_COMPONENT), was " + c);
        }
        return c;
    }

    /**
     * Whether this colour is at or below {@code c} in every channel, the original's
     * {@code isSmaller}: the comparison of a ray's weight with the tracer's cut level.
     *
     * @param c another colour
     * @return true when each component of this colour is {@code <=} that of {@code c}
     */
    public boolean isSmaller(RGB c) {
        return r <= c.r && g <= c.g && b <= c.b;
    }

    /**
     * The AWT colour of this colour, the original's {@code getColor}: each component clamped
     * to [0, 1] (NaN to 0) and rounded to 8 bits as the image files round it
     * ({@code floor(v·255 + 0.5)} in single precision).
     *
     * @return the AWT colour
     */
    public java.awt.Color getColor() {
        return new java.awt.Color(unit(r), unit(g), unit(b));
    }

    private static float unit(double v) {
        return v > 0 ? (float) Math.min(v, 1.0) : 0f;
    }

    /**
     * The original's name for {@link #add(RGB)}.
     *
     * @param c a colour
     * @param d another colour
     * @return the componentwise sum
     */
    public static RGB sum(RGB c, RGB d) {
        return c.add(d);
    }

    /**
     * The original's name for {@link #multiply(RGB)}.
     *
     * @param c a colour
     * @param d another colour
     * @return the componentwise product
     */
    public static RGB product(RGB c, RGB d) {
        return c.multiply(d);
    }

    /**
     * The original's name for {@link #scale(double)}.
     *
     * @param c a colour
     * @param t a scale
     * @return every component times {@code t}
     */
    public static RGB product(RGB c, double t) {
        return c.scale(t);
    }

    /**
     * The original's name for {@link #max(RGB)}.
     *
     * @param c a colour
     * @param d another colour
     * @return the componentwise maximum
     */
    public static RGB max(RGB c, RGB d) {
        return c.max(d);
    }

    @Override
    public boolean equals(Object o) {
        if (this == o) {
            return true;
        }
        if (!(o instanceof RGB)) {
            return false;
        }
        RGB c = (RGB) o;
        return Double.compare(r, c.r) == 0 && Double.compare(g, c.g) == 0
                && Double.compare(b, c.b) == 0;
    }

    @Override
    public int hashCode() {
        return Double.hashCode(r) * 31 * 31 + Double.hashCode(g) * 31 + Double.hashCode(b);
    }

    @Override
    public String toString() {
        return "RGB(" + r + ", " + g + ", " + b + ")";
    }
}
