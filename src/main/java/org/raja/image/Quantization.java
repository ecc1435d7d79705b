package org.raja.image;

/**
 * Turns linear channel values into the integers of image files: 8 bits by the original's
 * rule (in single precision, see docs/original.md), and 16 bits. Both clamp to [0, 1] and
 * map NaN to 0.
 */
public final class Quantization {
    private Quantization() {
    }

    /**
     * The 8-bit value of a channel as the original computed it: clamped to [0, 1], then
     * {@code floor(v·255 + 0.5)} in single precision. NaN gives 0.
     *
     * @param v the channel value
     * @return the 8-bit value
     */
    public static int toChannel(double v) {
        if (!(v > 0)) {
            return 0;
        }
        float f = (float) Math.min(v, 1.0);
        return (int) (f * 255f + 0.5f);
    }

    /**
     * @param c three channel values (red, green, blue)
     * @return the packed 0xRRGGBB pixel of their {@link #toChannel} values
     */
    public static int toPixel(double[] c) {
        return toChannel(c[0]) << 16 | toChannel(c[1]) << 8 | toChannel(c[2]);
    }

    /**
     * @param r red
     * @param g green
     * @param b blue
     * @return the packed 0xRRGGBB pixel of their {@link #toChannel} values
     */
    public static int toPixel(double r, double g, double b) {
        return toChannel(r) << 16 | toChannel(g) << 8 | toChannel(b);
    }

    /**
     * @param v a value in [0, 1] (NaN gives 0; others are clamped)
     * @return {@code round(v·65535)} of the clamped value
     */
    public static int toChannel16(double v) {
        if (!(v > 0)) {
            return 0;
        }
        return (int) Math.floor(Math.min(v, 1.0) * 65535 + 0.5);
    }
}
