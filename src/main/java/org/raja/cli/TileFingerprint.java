package org.raja.cli;

import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.HexFormat;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import org.raja.image.ImageOutput;
import org.raja.renderer.RenderOptions;
import org.raja.tradeoff.TradeoffStudy;

/**
 * The PNG text entries of a tile of {@code raja render --tile} or {@code --region}: its window
 * and the full size, and the fingerprint {@code raja merge} compares
 * ({@link ImageOutput#FINGERPRINT_KEYS}): the SHA-256 of the scene's bytes as they were read (once,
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
    static Map<String, String> of(MessageDigest scene, RenderOptions o, ImageOutput.Format format, boolean alpha,
            ImageOutput.Gamma gamma, String solver) {
        Map<String, String> m = new LinkedHashMap<>();
        m.put(ImageOutput.WINDOW_KEY, o.getWindow().toString());
        m.put(ImageOutput.SIZE_KEY, o.getWidth() + "," + o.getHeight());
        m.put(ImageOutput.SCENE_KEY, "sha256:" + HexFormat.of().formatHex(scene.digest()));
        m.put(ImageOutput.OPTIONS_KEY, String.format(Locale.ROOT, "%dx%d, %s, depth %d, accuracy %s, %s%s, gamma %s%s",
                o.getWidth(), o.getHeight(), o.getSampler(), o.getDepth(), TradeoffStudy.plain(o.getAccuracy()),
                format.name().toLowerCase(Locale.ROOT), alpha ? " with alpha" : "", gamma.name().toLowerCase(Locale.ROOT),
                solver != null ? ", solver " + solver.trim().toLowerCase(Locale.ROOT) : ""));
        m.put(ImageOutput.VERSION_KEY, RajaCommand.version());
        return m;
    }
}
