package org.raja.cli;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.DigestInputStream;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.HexFormat;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import org.raja.Numbers;
import org.raja.file.FileErrors;
import org.raja.image.ImageEncoder;
import org.raja.renderer.RenderOptions;
import org.raja.tile.Tile;

/**
 * The PNG text entries of a tile of {@code raja render --tile} or {@code --region}: its window
 * and the full size, and the fingerprint {@code raja merge} compares
 * ({@link Tile#FINGERPRINT_KEYS}): the SHA-256 of the scene file's bytes, the options
 * that decide the pixels (not the thread count), and the Raja version.
 */
final class TileFingerprint {
    private TileFingerprint() {
    }

    /**
     * @param scene the scene file, or null for the embedded default scene
     * @param o the options, with the tile's window
     * @param format the output format
     * @param alpha whether there is an alpha channel
     * @param gamma the transfer function
     * @param solver the --solver override, or null
     * @return the entries, in the order they are written
     */
    static Map<String, String> of(Path scene, RenderOptions o, ImageEncoder.Format format, boolean alpha,
            ImageEncoder.Gamma gamma, String solver) {
        Map<String, String> m = new LinkedHashMap<>();
        m.put(ImageEncoder.WINDOW_KEY, o.getWindow().toString());
        m.put(ImageEncoder.SIZE_KEY, o.getWidth() + "," + o.getHeight());
        m.put(Tile.SCENE_KEY, "sha256:" + sceneDigest(scene));
        m.put(Tile.OPTIONS_KEY, String.format(Locale.ROOT, "%dx%d, %s, depth %d, accuracy %s, %s%s, gamma %s%s",
                o.getWidth(), o.getHeight(), o.getSampler(), o.getDepth(), Numbers.plain(o.getAccuracy()),
                format.name().toLowerCase(Locale.ROOT), alpha ? " with alpha" : "", gamma.name().toLowerCase(Locale.ROOT),
                solver != null ? ", solver " + solver.trim().toLowerCase(Locale.ROOT) : ""));
        m.put(Tile.VERSION_KEY, RajaCommand.version());
        return m;
    }

    /** The SHA-256 of the scene file's bytes (of the embedded default scene's text without one), in hex. */
    private static String sceneDigest(Path scene) {
        MessageDigest sha;
        try {
            sha = MessageDigest.getInstance("SHA-256");
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("every Java has SHA-256", e);
        }
        if (scene == null) {
            return HexFormat.of().formatHex(sha.digest(RenderCommand.defaultSceneText().getBytes(StandardCharsets.UTF_8)));
        }
        try (InputStream in = new DigestInputStream(Files.newInputStream(scene), sha)) {
            in.transferTo(java.io.OutputStream.nullOutputStream());
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + scene + ": " + FileErrors.reason(e), e);
        }
        return HexFormat.of().formatHex(sha.digest());
    }
}
