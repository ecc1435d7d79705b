package org.raja.tile;

import java.awt.image.BufferedImage;
import java.util.List;
import java.util.Map;
import org.raja.image.ImageEncoder;
import org.raja.image.Region;

/**
 * A tile read back from a PNG: its image, its window and the full image size, the
 * {@code raja.*} text entries it carries, and the file it came from (for messages).
 */
public final class Tile {
    /** The PNG text keyword of the fingerprint of a tile's scene: a hash of the scene file's content. */
    public static final String SCENE_KEY = "raja.scene";
    /** The PNG text keyword of the render options of a tile that decide its pixels. */
    public static final String OPTIONS_KEY = "raja.options";
    /** The PNG text keyword of the Raja version that rendered a tile. */
    public static final String VERSION_KEY = "raja.version";
    /** The keywords of a tile's fingerprint: tiles of one image agree on every one. */
    public static final List<String> FINGERPRINT_KEYS = List.of(SCENE_KEY, OPTIONS_KEY, VERSION_KEY);

    private final BufferedImage image;
    private final Region window;
    private final int fullWidth;
    private final int fullHeight;
    private final Map<String, String> text;
    private final String name;

    /**
     * A tile without text entries, named by its window.
     *
     * @param image the pixels
     * @param window where they lie in the full image
     * @param fullWidth full image width
     * @param fullHeight full image height
     */
    public Tile(BufferedImage image, Region window, int fullWidth, int fullHeight) {
        this(image, window, fullWidth, fullHeight, Map.of(), "tile " + window);
    }

    /**
     * @param image the pixels
     * @param window where they lie in the full image
     * @param fullWidth full image width
     * @param fullHeight full image height
     * @param text its {@code raja.*} text entries, the window and size included when it had them
     * @param name what messages call it: its file
     */
    public Tile(BufferedImage image, Region window, int fullWidth, int fullHeight, Map<String, String> text,
            String name) {
        this.image = image;
        this.window = window;
        this.fullWidth = fullWidth;
        this.fullHeight = fullHeight;
        this.text = Map.copyOf(text);
        this.name = name;
    }

    /** @return the {@code raja.*} text entries the tile carried (none for a plain image) */
    public Map<String, String> getText() {
        return text;
    }

    /** @return whether it carried a window and a full size: a tile written by Raja, not a plain image */
    public boolean isTile() {
        return text.containsKey(ImageEncoder.WINDOW_KEY) && text.containsKey(ImageEncoder.SIZE_KEY);
    }

    /** @return what messages call it: its file */
    public String getName() {
        return name;
    }

    /** @return the pixels */
    public BufferedImage getImage() {
        return image;
    }

    /** @return where they lie in the full image */
    public Region getWindow() {
        return window;
    }

    /** @return full image width */
    public int getFullWidth() {
        return fullWidth;
    }

    /** @return full image height */
    public int getFullHeight() {
        return fullHeight;
    }
}
