package org.raja.examples.paraboloid;

import java.nio.file.Path;
import org.raja.image.ImageEncoder;
import org.raja.io.SceneReader;
import org.raja.io.SceneRegistry;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.scene.Scene;

/**
 * Renders a scene file that may use the paraboloid:
 * {@code java -cp ... org.raja.examples.paraboloid.RenderParaboloid scenes/paraboloid.raj out.png [W H]}.
 */
public final class RenderParaboloid {
    private RenderParaboloid() {
    }

    /**
     * Reads the scene through the standard registry plus every installed extension (this
     * jar's service file brings the paraboloid) and writes the image.
     *
     * @param scene the scene file
     * @param width the image width
     * @param height the image height
     * @param png the image to write
     */
    public static void render(Path scene, int width, int height, Path png) {
        SceneReader reader = new SceneReader(SceneRegistry.withInstalledExtensions(
                RenderParaboloid.class.getClassLoader()));
        Scene s = reader.read(scene);
        Renderer renderer = new Renderer(RenderOptions.builder().size(width, height).build());
        ImageEncoder.writePng(renderer.render(s), png);
    }

    /**
     * @param args the scene file, the PNG to write, and optionally the width and height
     */
    public static void main(String[] args) {
        if (args.length != 2 && args.length != 4) {
            System.err.println("usage: RenderParaboloid SCENE.raj OUT.png [WIDTH HEIGHT]");
            System.exit(2);
        }
        int w = args.length == 4 ? Integer.parseInt(args[2]) : 640;
        int h = args.length == 4 ? Integer.parseInt(args[3]) : 480;
        render(Path.of(args[0]), w, h, Path.of(args[1]));
    }
}
