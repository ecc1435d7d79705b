package org.raja.cli;

import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.HexFormat;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import org.raja.Numbers;
import org.raja.image.ImageEncoder;
import org.raja.renderer.RenderOptions;
import org.raja.tile.Tile;

/**
 * The PNG text entries of a tile of {@code raja render --tile} or {@code --region}: its window
 * and the full size, and the fingerprint {@code raja merge} compares
 * ({@link Tile#FINGERPRINT_KEYS}): the SHA-256 of the scene's bytes as they were read (once,
 * for parsing, binding and the digest alike), the options
 * that decide the pixels (not the thread count), and the Raja version.
 */
final class TileFingerprint {
    private TileFingerprint() {
    }

    /** @return a digest for {@link #of}, to be given every byte of the scene as the reader reads it */
    static MessageDigest newDigest() {
        try {
            return MessageDigest.getInstance("SHA-256");
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("every Java has SHA-256", e);
        }
    }

    /**
     * @param scene the SHA-256 digest of the scene's bytes, as the reader read them
     * @param o the options, with the tile's window
     * @param format the output format
     * @param alpha whether there is an alpha channel
     * @param gamma the transfer function
     * @param solver the --solver override, or null
     * @return the entries, in the order they are written
     */
    static Map<String, String> of(MessageDigest scene, RenderOptions o, ImageEncoder.Format format, boolean alpha,
            ImageEncoder.Gamma gamma, String solver) {
        Map<String, String> m = new LinkedHashMap<>();
        m.put(ImageEncoder.WINDOW_KEY, o.getWindow().toString());
        m.put(ImageEncoder.SIZE_KEY, o.getWidth() + "," + o.getHeight());
        m.put(Tile.SCENE_KEY, "sha256:" + HexFormat.of().formatHex(scene.digest()));
        m.put(Tile.OPTIONS_KEY, String.format(Locale.ROOT, "%dx%d, %s, depth %d, accuracy %s, %s%s, gamma %s%s",
                o.getWidth(), o.getHeight(), o.getSampler(), o.getDepth(), Numbers.plain(o.getAccuracy()),
                format.name().toLowerCase(Locale.ROOT), alpha ? " with alpha" : "", gamma.name().toLowerCase(Locale.ROOT),
                solver != null ? ", solver " + solver.trim().toLowerCase(Locale.ROOT) : ""));
        m.put(Tile.VERSION_KEY, RajaCommand.version());
        return m;
    }
}
