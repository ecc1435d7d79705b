package org.raja.production;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.raja.golden.Conformance;
import org.raja.image.FloatRaster;
import org.raja.image.ImageEncoder;
import org.raja.io.SceneReader;
import org.raja.renderer.RenderJob;
import org.raja.renderer.RenderListener;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;
import org.raja.scene.Scene;

/** Keeps the example of docs/embedding.md compiled, running, and identical to the document. */
class EmbeddingExampleTest {

    static FloatRaster example(Path sceneFile, Path dir) throws Exception {
        // EMBEDDING-EXAMPLE-BEGIN
        Scene scene = SceneReader.standard().read(sceneFile);
        Renderer renderer = new Renderer(RenderOptions.builder().size(320, 240).depth(5).build());

        // 1. A job on its own threads, with progress and a future.
        RenderJob<FloatRaster> job = renderer.start(scene, p ->
                System.err.printf("%d/%d tiles, ETA %s%n", p.getTilesDone(), p.getTilesTotal(),
                        p.getEta().map(eta -> eta.toMillis() / 1000.0 + " s").orElse("unknown")));
        FloatRaster raster = job.getResult().get(1, TimeUnit.MINUTES);
        System.err.println(job.getStatistics());                     // times, rays, rays/s, memory
        ImageEncoder.write(raster, dir.resolve("out.pfm"), ImageEncoder.Format.PFM, false,
                ImageEncoder.Gamma.LINEAR);                           // linear floats
        ImageEncoder.write(raster, dir.resolve("out.png"), ImageEncoder.Format.PNG, true,
                ImageEncoder.Gamma.LINEAR);                           // 8-bit + coverage alpha

        // 2. Into an image a UI shows while it fills; cancelled after the first tile.
        BufferedImage canvas = new BufferedImage(320, 240, BufferedImage.TYPE_INT_RGB);
        RenderJob<BufferedImage> preview = renderer.startInto(scene, canvas, RenderListener.NONE);
        preview.cancel();                                             // stops within a pixel's time
        preview.awaitTermination(10, TimeUnit.SECONDS);
        boolean cancelled = preview.getResult().isCancelled();       // true unless it had finished

        // 3. One window of the image (e.g. for a render farm): pixel (i, j) is pixel
        //    (100 + i, 50 + j) of the full render.
        Renderer window = new Renderer(renderer.getOptions().toBuilder().region(100, 50, 64, 32).build());
        BufferedImage part = window.render(scene);
        // EMBEDDING-EXAMPLE-END
        assertEquals(64, part.getWidth());
        assertTrue(cancelled || preview.isDone());
        return raster;
    }

    @Test
    @Conformance
    void theExampleRuns(@TempDir Path dir) throws Exception {
        FloatRaster raster = example(org.raja.golden.Shared.originalScene("csg.raj"), dir);
        assertEquals(320, raster.getWidth());
        assertTrue(Files.size(dir.resolve("out.pfm")) > 320 * 240 * 12);
        assertTrue(Files.isRegularFile(dir.resolve("out.png")));
    }

    @Test
    void theDocumentShowsExactlyThisExample() throws IOException {
        String source = Files.readString(Paths.get("src/test/java/org/raja/production/EmbeddingExampleTest.java"),
                StandardCharsets.UTF_8);
        String doc = Files.readString(Paths.get("docs/embedding.md"), StandardCharsets.UTF_8);
        String begin = "// EMBEDDING-EXAMPLE-BEGIN";
        String end = "// EMBEDDING-EXAMPLE-END";
        String body = source.substring(source.indexOf(begin) + begin.length(), source.indexOf(end));
        StringBuilder expected = new StringBuilder();
        for (String line : body.strip().split("\n")) {
            expected.append(line.strip()).append('\n');
        }
        StringBuilder shown = new StringBuilder();
        for (String line : doc.split("\n")) {
            shown.append(line.strip()).append('\n');
        }
        assertTrue(shown.toString().contains(expected.toString()),
                "docs/embedding.md must contain the example of EmbeddingExampleTest verbatim (modulo indentation)");
    }

}
