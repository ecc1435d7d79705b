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

    private final double red;
    private final double green;
    private final double blue;

    /**
     * Creates a colour.
     *
     * @param red red component
     * @param green green component
     * @param blue blue component
     */
    public RGB(double red, double green, double blue) {
        this.red = red;
        this.green = green;
        this.blue = blue;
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
        return red;
    }

    /** @return the green component */
    public double getGreen() {
        return green;
    }

    /** @return the blue component */
    public double getBlue() {
        return blue;
    }

    /**
     * @param c another colour
     * @return the componentwise sum
     */
    public RGB add(RGB c) {
        return new RGB(red + c.red, green + c.green, blue + c.blue);
    }

    /**
     * @param c another colour
     * @return the componentwise product
     */
    public RGB multiply(RGB c) {
        return new RGB(red * c.red, green * c.green, blue * c.blue);
    }

    /**
     * @param t a scale
     * @return every component times {@code t}
     */
    public RGB scale(double t) {
        return new RGB(red * t, green * t, blue * t);
    }

    /**
     * @param c another colour
     * @return the componentwise maximum
     */
    public RGB max(RGB c) {
        return new RGB(Math.max(red, c.red), Math.max(green, c.green), Math.max(blue, c.blue));
    }

    /** @return true when every component is zero */
    public boolean isBlack() {
        return red == 0 && green == 0 && blue == 0;
    }

    /** @return true when every component is finite and non-negative */
    public boolean isValid() {
        return red >= 0 && green >= 0 && blue >= 0
                && red < Double.POSITIVE_INFINITY && green < Double.POSITIVE_INFINITY
                && blue < Double.POSITIVE_INFINITY;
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
        return Double.compare(red, c.red) == 0 && Double.compare(green, c.green) == 0
                && Double.compare(blue, c.blue) == 0;
    }

    @Override
    public int hashCode() {
        return Double.hashCode(red) * 31 * 31 + Double.hashCode(green) * 31 + Double.hashCode(blue);
    }

    @Override
    public String toString() {
        return "RGB(" + red + ", " + green + ", " + blue + ")";
    }
}
