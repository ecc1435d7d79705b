package org.raja.spark;

import java.io.Serializable;
import java.math.BigDecimal;
import java.nio.ByteBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.HexFormat;
import java.util.Locale;
import java.util.Objects;
import org.raja.image.Region;
import org.raja.io.SceneReader;
import org.raja.io.SceneRegistry;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.renderer.Samplers;
import org.raja.scene.CameraPath;
import org.raja.scene.Scene;

/**
 * What every task of a job needs, sent once to each executor as a broadcast: the scene file's
 * name and bytes with their SHA-256, the render options by the names of {@code raja render}
 * (rebuilt into {@link RenderOptions} where they are used, since a sampler is not
 * serialisable), the bands per image and the frames. Immutable (the scene parsed from the bytes
 * is cached in a transient field, once per executor).
 */
public final class RenderSpec implements Serializable {
    private static final long serialVersionUID = 1L;

    private final String sceneName;
    private final byte[] sceneBytes;
    private final String sceneSha256;
    private final int width;
    private final int height;
    private final int depth;
    private final double accuracy;
    private final String sampler;
    private final int level;
    private final double threshold;
    private final int threads;
    private final int tiles;
    private final int[] frames;
    private final int failFirstAttemptOf;
    private transient volatile Scene scene;

    /**
     * @param sceneName the scene file's name, as errors give it
     * @param sceneBytes the scene file's bytes (copied)
     * @param width image width
     * @param height image height
     * @param depth maximum depth
     * @param accuracy cut-level factor (0: exact)
     * @param sampler the sampler's name ({@link Samplers#NAMES})
     * @param level the sampler's level (-a)
     * @param threshold the adaptive sampler's threshold
     * @param threads render threads of each task
     * @param tiles horizontal bands per image, 1 to the height
     * @param frames the frames to render, or null for one still image
     * @param failFirstAttemptOf a test hook: the task (partition) whose first attempt fails, or -1
     * @throws IllegalArgumentException on invalid settings
     */
    public RenderSpec(String sceneName, byte[] sceneBytes, int width, int height, int depth, double accuracy,
            String sampler, int level, double threshold, int threads, int tiles, int[] frames, int failFirstAttemptOf) {
        this.sceneName = Objects.requireNonNull(sceneName, "sceneName");
        this.sceneBytes = sceneBytes.clone();
        this.sceneSha256 = sha256(sceneBytes);
        this.width = width;
        this.height = height;
        this.depth = depth;
        this.accuracy = accuracy;
        this.sampler = Objects.requireNonNull(sampler, "sampler");
        this.level = level;
        this.threshold = threshold;
        this.threads = threads;
        if (tiles < 1 || tiles > height) {
            throw new IllegalArgumentException("tiles must lie in 1.." + height + " (the image height), was " + tiles);
        }
        this.tiles = tiles;
        this.frames = frames == null ? null : frames.clone();
        this.failFirstAttemptOf = failFirstAttemptOf;
        options(); // checks the settings
    }

    /** @return the scene file's name */
    public String getSceneName() {
        return sceneName;
    }

    /** @return the SHA-256 of the scene file's bytes, in hex */
    public String getSceneSha256() {
        return sceneSha256;
    }

    /** @return the horizontal bands of each image */
    public int getTiles() {
        return tiles;
    }

    /** @return whether the job renders frames of a camera path rather than one still */
    public boolean isAnimation() {
        return frames != null;
    }

    /** @return the frames, in order (one frame, 0, for a still image) */
    public int[] getFrames() {
        return frames == null ? new int[] {0} : frames.clone();
    }

    /** @return the number of tasks: frames × tiles */
    public int getTaskCount() {
        return (frames == null ? 1 : frames.length) * tiles;
    }

    /**
     * @param task a task, from 0
     * @return the index of its frame in {@link #getFrames()}
     */
    public int frameIndexOf(int task) {
        return task / tiles;
    }

    /**
     * @param task a task, from 0
     * @return its band of the image
     */
    public int tileOf(int task) {
        return task % tiles;
    }

    /** @return the test hook: the task whose first attempt fails, or -1 */
    int getFailFirstAttemptOf() {
        return failFirstAttemptOf;
    }

    /**
     * @return the options of the full image, with the sampler made from its name as {@link Samplers#parse} does
     * @throws IllegalArgumentException on invalid settings
     */
    public RenderOptions options() {
        return RenderOptions.builder().size(width, height).depth(depth).accuracy(accuracy)
                .sampler(Samplers.parse(sampler, level, threshold)).threads(threads).build();
    }

    /**
     * @param tile a band, from 0
     * @return its window of the image: {@link Region#band}, the bands of {@code raja render --tile}
     */
    public Region band(int tile) {
        return Region.band(tile, tiles, width, height);
    }

    /**
     * What decides the pixels, as one line: the size, sampler, depth and accuracy (the
     * {@code raja.options} of a tile of {@code raja render --tile}, for an 8-bit linear PNG).
     *
     * @return the line
     */
    public String optionsFingerprint() {
        RenderOptions o = options();
        return String.format(Locale.ROOT, "%dx%d, %s, depth %d, accuracy %s, png, gamma linear", o.getWidth(),
                o.getHeight(), o.getSampler(), o.getDepth(), plain(o.getAccuracy()));
    }

    /**
     * The scene, read from the bytes with the standard registry and the installed extensions;
     * parsed once per JVM (the broadcast value is shared by the tasks of an executor). The
     * bytes are checked against their SHA-256 first.
     *
     * @return the scene
     * @throws org.raja.io.SceneException on an error in the scene, with its FILE:LINE:COL
     * @throws IllegalStateException when the bytes do not match their SHA-256
     */
    public Scene scene() {
        Scene s = scene;
        if (s == null) {
            synchronized (this) {
                s = scene;
                if (s == null) {
                    if (!sha256(sceneBytes).equals(sceneSha256)) {
                        throw new IllegalStateException("the bytes of " + sceneName + " do not match their SHA-256 "
                                + sceneSha256 + ": the scene was damaged on its way");
                    }
                    s = readScene(sceneName, sceneBytes, RenderSpec.class.getClassLoader());
                    scene = s;
                }
            }
        }
        return s;
    }

    /**
     * @param frame a frame of the job
     * @return the scene of that frame: for an animation, the world seen by the camera of the
     *     frame's time on the scene's {@link CameraPath}; else the scene
     */
    public Scene sceneAt(int frame) {
        Scene s = scene();
        if (!isAnimation()) {
            return s;
        }
        return new Scene(s.getWorld(), ((CameraPath) s.getCamera()).at(frame));
    }

    /**
     * Reads a scene from a file's bytes, as {@code raja render} reads the file.
     *
     * @param name the file's name, for errors
     * @param bytes its bytes, UTF-8
     * @param loader where to look for installed {@link org.raja.io.SceneExtension}s
     * @return the scene
     * @throws org.raja.io.SceneException on an error in the scene, or bytes that are not UTF-8
     */
    public static Scene readScene(String name, byte[] bytes, ClassLoader loader) {
        String text;
        try {
            text = StandardCharsets.UTF_8.newDecoder().onMalformedInput(CodingErrorAction.REPORT)
                    .onUnmappableCharacter(CodingErrorAction.REPORT).decode(ByteBuffer.wrap(bytes)).toString();
        } catch (CharacterCodingException e) {
            throw new org.raja.io.SceneException(name, 1, 1, "the file is not UTF-8 text");
        }
        return new SceneReader(SceneRegistry.withInstalledExtensions(loader)).read(text, name);
    }

    /** @return the version of the library that renders here (its jar's manifest), or "(development build)" */
    public static String libraryVersion() {
        String v = Renderer.class.getPackage().getImplementationVersion();
        return v != null ? v : "(development build)";
    }

    /**
     * @param s a job
     * @return the SHA-256 of its scene bytes as they are here, after {@link #scene()} checked them
     */
    static String sha256Checked(RenderSpec s) {
        s.scene();
        return s.sceneSha256;
    }

    static String sha256(byte[] bytes) {
        try {
            return HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256").digest(bytes));
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("every Java has SHA-256", e);
        }
    }

    static String plain(double v) {
        return Double.isFinite(v) ? BigDecimal.valueOf(v).stripTrailingZeros().toPlainString() : Double.toString(v);
    }
}
