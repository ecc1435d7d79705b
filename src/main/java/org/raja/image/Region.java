package org.raja.image;

/**
 * A rectangular window of an image: columns {@code x .. x+width-1}, rows
 * {@code y .. y+height-1}, with (0, 0) at the top left. Pixel (i, j) of a region render is
 * computed exactly as pixel (x+i, y+j) of the full render. Immutable.
 */
public final class Region {
    private final int x;
    private final int y;
    private final int width;
    private final int height;

    /**
     * @param x first column
     * @param y first row
     * @param width columns, at least 1
     * @param height rows, at least 1
     * @throws IllegalArgumentException on a negative offset or an empty size
     */
    public Region(int x, int y, int width, int height) {
        if (x < 0 || y < 0) {
            throw new IllegalArgumentException("region offset must be non-negative, was " + x + "," + y);
        }
        if (width < 1 || height < 1) {
            throw new IllegalArgumentException("region size must be at least 1x1, was " + width + "x" + height);
        }
        this.x = x;
        this.y = y;
        this.width = width;
        this.height = height;
    }

    /**
     * Parses {@code X,Y,W,H}.
     *
     * @param text the region
     * @return the region
     * @throws IllegalArgumentException when the text is not four integers or is invalid
     */
    public static Region parse(String text) {
        String[] p = text.split(",", -1);
        if (p.length != 4) {
            throw new IllegalArgumentException("expected X,Y,W,H, found '" + text + "'");
        }
        try {
            return new Region(Integer.parseInt(p[0].trim()), Integer.parseInt(p[1].trim()),
                    Integer.parseInt(p[2].trim()), Integer.parseInt(p[3].trim()));
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("expected X,Y,W,H with integers, found '" + text + "'");
        }
    }

    /**
     * Tile {@code index} of {@code count} horizontal bands of a {@code width × height}
     * image: band {@code k} holds rows {@code floor(k·H/N) .. floor((k+1)·H/N) - 1} and
     * the full width. Bands differ in height by at most one row.
     *
     * @param index the band, from 0
     * @param count the number of bands, from 1 to the height
     * @param width image width
     * @param height image height
     * @return the band
     * @throws IllegalArgumentException when index or count is out of range
     */
    public static Region band(int index, int count, int width, int height) {
        if (count < 1 || count > height) {
            throw new IllegalArgumentException("tile count must lie in 1.." + height + " (the image height), was " + count);
        }
        if (index < 0 || index >= count) {
            throw new IllegalArgumentException("tile index must lie in 0.." + (count - 1) + ", was " + index);
        }
        int y0 = (int) ((long) index * height / count);
        int y1 = (int) ((long) (index + 1) * height / count);
        return new Region(0, y0, width, y1 - y0);
    }

    /**
     * @param imageWidth image width
     * @param imageHeight image height
     * @return whether the region lies inside the image
     */
    public boolean fitsIn(int imageWidth, int imageHeight) {
        return (long) x + width <= imageWidth && (long) y + height <= imageHeight;
    }

    /** @return first column */
    public int getX() {
        return x;
    }

    /** @return first row */
    public int getY() {
        return y;
    }

    /** @return columns */
    public int getWidth() {
        return width;
    }

    /** @return rows */
    public int getHeight() {
        return height;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Region && ((Region) o).x == x && ((Region) o).y == y
                && ((Region) o).width == width && ((Region) o).height == height;
    }

    @Override
    public int hashCode() {
        return ((x * 31 + y) * 31 + width) * 31 + height;
    }

    /** @return {@code X,Y,W,H} */
    @Override
    public String toString() {
        return x + "," + y + "," + width + "," + height;
    }
}
