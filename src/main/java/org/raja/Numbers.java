package org.raja;

import java.math.BigDecimal;

/** Numbers written for people: in messages, labels and file names. */
public final class Numbers {
    private Numbers() {
    }

    /**
     * @param v a number
     * @return it as it was probably typed: "600", "0.5", "0.000001"
     */
    public static String plain(double v) {
        return Double.isFinite(v) ? BigDecimal.valueOf(v).stripTrailingZeros().toPlainString() : Double.toString(v);
    }

    /**
     * @param v a number
     * @return a whole number without decimals ("4"), any other as {@link Double#toString} writes it ("0.1", "1.0E-6")
     */
    public static String brief(double v) {
        return v == Math.rint(v) && Math.abs(v) < 1e9 ? Long.toString((long) v) : Double.toString(v);
    }
}
