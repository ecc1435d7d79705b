package org.raja.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.time.Duration;
import java.util.Base64;
import java.util.List;
import java.util.function.BooleanSupplier;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.Assumptions;
import org.openqa.selenium.By;
import org.openqa.selenium.JavascriptExecutor;
import org.openqa.selenium.OutputType;
import org.openqa.selenium.WebDriver;
import org.openqa.selenium.WebElement;
import org.openqa.selenium.chrome.ChromeDriver;
import org.openqa.selenium.chrome.ChromeDriverService;
import org.openqa.selenium.chrome.ChromeOptions;
import org.raja.cli.preview.PreviewServer;
import org.raja.cli.preview.PreviewSettings;
import org.raja.io.SceneException;
import org.raja.io.SceneReader;
import org.raja.renderer.Renderer;

/**
 * {@code raja preview} in a real browser: Debian's headless Chromium, driven by Selenium
 * through Debian's chromium-driver. The page loads with the token and not without it, the
 * first image comes, it refines pass by pass, a saved edit of the scene file renders again,
 * a broken edit shows the error {@code raja render} prints (FILE:LINE:COL) and keeps the
 * image, a control changes the render, and Save writes the final pass's pixels through
 * {@code raja render}. It writes a screenshot of the page to target/preview.png, or with
 * {@code -Draja.gallery=true} to docs/gallery/preview.png (the README's picture): a plain
 * {@code mvn verify} changes no file of the project.
 *
 * <p>Where chromium or chromedriver is missing the test is skipped, saying so in one line;
 * with {@code CI=true} it fails instead (.ci/run installs them).
 */
@Tag("browser")
@Tag("slow")
class PreviewBrowserTest {
    private static final Path CHROMIUM = Path.of(System.getProperty("raja.chromium", "/usr/bin/chromium"));
    private static final Path DRIVER = Path.of(System.getProperty("raja.chromedriver", "/usr/bin/chromedriver"));
    private static final Duration WAIT = Duration.ofSeconds(30);

    @TempDir
    static Path dir;

    private static WebDriver driver;

    @BeforeAll
    static void browser() throws IOException {
        if (!Files.isExecutable(CHROMIUM) || !Files.isExecutable(DRIVER)) {
            String what = "chromium and chromium-driver (" + (Files.isExecutable(CHROMIUM) ? "" : CHROMIUM + " ")
                    + (Files.isExecutable(DRIVER) ? "" : DRIVER + " ") + "not found; apt-get install chromium "
                    + "chromium-driver, or -Draja.chromium=BIN -Draja.chromedriver=BIN)";
            if ("true".equalsIgnoreCase(System.getenv("CI"))) {
                throw new AssertionError("CI=true, but the browser test PreviewBrowserTest cannot run: it needs " + what);
            }
            System.out.println("browser test skipped: PreviewBrowserTest needs " + what);
            Assumptions.abort("browser test: needs " + what);
        }
        ChromeOptions o = new ChromeOptions();
        Path real = CHROMIUM.equals(Path.of("/usr/bin/chromium")) && Files.isExecutable(Path.of("/usr/lib/chromium/chromium"))
                ? Path.of("/usr/lib/chromium/chromium") : CHROMIUM; // Debian's wrapper script adds nothing here
        o.setBinary(real.toFile());
        o.addArguments("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                "--disable-background-networking", "--disable-component-update", "--disable-sync",
                "--disable-dev-shm-usage", "--window-size=1180,820",
                "--user-data-dir=" + Files.createTempDirectory(dir, "chromium-profile"));
        ChromeDriverService service = new ChromeDriverService.Builder().usingDriverExecutable(DRIVER.toFile())
                .usingAnyFreePort().build();
        driver = new ChromeDriver(service, o);
        driver.manage().timeouts().pageLoadTimeout(WAIT);
    }

    @AfterAll
    static void quit() {
        if (driver != null) {
            driver.quit();
        }
    }

    @Test
    void thePageShowsTheRenderAsItRefinesAndFollowsTheFileAndTheControls() throws Exception {
        // a relative name, as a user gives it (and as the screenshot shows it)
        Path work = Path.of("target", "preview-browser-test");
        Files.createDirectories(work);
        Path scene = work.resolve("nested-glass.raj");
        String original = Files.readString(Path.of("scenes/nested-glass.raj"));
        Files.writeString(scene, original);
        long t0 = System.nanoTime();
        PreviewSettings first = new PreviewSettings("adaptive", 2, 0.1, 8, 1, 128, 96, 2);
        try (PreviewServer server = PreviewCommand.open(scene, first, 0)) {
            URI url = server.getUrl();
            String bare = "http://127.0.0.1:" + server.getPort() + "/";

            // the token is required: by the browser, and by any other client
            driver.get(bare);
            assertTrue(driver.findElement(By.tagName("body")).getText().startsWith("forbidden"),
                    driver.getPageSource());
            HttpClient http = HttpClient.newHttpClient();
            assertEquals(403, http.send(HttpRequest.newBuilder(URI.create(bare + "0123456789abcdef0123456789abcdef/"))
                    .build(), HttpResponse.BodyHandlers.ofString()).statusCode());
            assertEquals(200, http.send(HttpRequest.newBuilder(url).build(), HttpResponse.BodyHandlers.ofString())
                    .statusCode());

            // the first image comes, then it refines: coarse, basic, adaptive 2
            driver.get(url.toString());
            await("a first image", () -> frames() >= 1 && src().startsWith("data:image/png;base64,"));
            long firstImage = System.nanoTime() - t0;
            String coarseMs = attr("data-coarse-ms");
            await("the final pass of the first render", () -> attr("data-final-generation").equals("1"));
            assertEquals(List.of("coarse 1/8 (16x12, basic)", "basic", "adaptive 2"), passNames());
            assertTrue(frames() >= 3, "one frame per pass at least: " + frames());
            String firstFinal = src();
            assertEquals(128, decode(firstFinal).getWidth());
            assertEquals(scene.toString() + "", driver.findElement(By.id("scene")).getText());
            assertTrue(driver.findElement(By.id("command")).getText().startsWith("raja render " + scene
                    + " -o nested-glass.png -r 128x96 -d 8 --sampler adaptive -a 2 --threshold 0.1"),
                    driver.findElement(By.id("command")).getText());
            assertTrue(driver.findElement(By.id("err")).getText().matches("[0-9.]+ of 255 \\([0-9.]+ dB\\)"),
                    driver.findElement(By.id("err")).getText());
            // the final frame is raja render's image of these settings, pixel for pixel
            assertArrayEquals(pixels(new Renderer(first.toOptions()).render(SceneReader.standard().read(scene))),
                    pixels(decode(firstFinal)));

            // a saved edit (as editors save: a new file renamed over the old) renders again
            String edited = original.replace("kdUn = RGB { 0.92 ; 0.9 ; 0.85 }", "kdUn = RGB { 0.92 ; 0.3 ; 0.3 }");
            assertNotEquals(original, edited);
            saveAs(scene, edited);
            awaitFinal("the final pass after the edit", 1);
            String editedFinal = src();
            assertNotEquals(firstFinal, editedFinal, "the edit changes the image");
            assertEquals(3, passNames().size());
            screenshot();

            // a broken edit shows the positioned error raja render prints, and keeps the image
            String broken = edited.replaceFirst("radius = 1 \\}", "radius = }");
            Files.writeString(scene, broken);
            SceneException expected = assertThrows(SceneException.class, () -> SceneReader.standard().read(scene));
            assertTrue(expected.getLine() > 0 && expected.getColumn() > 0, expected::getMessage);
            await("the error shown", () -> driver.findElement(By.id("error")).isDisplayed());
            assertEquals(expected.getMessage(), driver.findElement(By.id("error-text")).getText());
            assertTrue(expected.getMessage().startsWith(scene + ":" + expected.getLine() + ":" + expected.getColumn()
                    + ": "), expected.getMessage());
            assertEquals(editedFinal, src(), "the last good image stays");
            assertEquals("2", attr("data-generation"));

            // fixed again, the error goes and it renders
            saveAs(scene, edited);
            awaitFinal("the render of the fixed file", 2);
            assertFalse(driver.findElement(By.id("error")).isDisplayed());
            assertEquals(editedFinal, src(), "the same file, the same image");

            // a control changes the render: depth 2, the basic sampler
            assertEquals(3, server.getGeneration(), "one render per save");
            long before = generation();
            WebElement depth = driver.findElement(By.id("depth"));
            depth.clear();
            depth.sendKeys("2");
            ((JavascriptExecutor) driver).executeScript(
                    "const s = document.getElementById('sampler'); s.value = 'basic';"
                    + " s.dispatchEvent(new Event('change'));");
            awaitFinal("the render with the new settings", before);
            assertEquals(List.of("coarse 1/8 (16x12, basic)", "basic"), passNames());
            assertNotEquals(editedFinal, src());
            String command = driver.findElement(By.id("command")).getText();
            assertTrue(command.contains(" -d 2 --sampler basic --accuracy 1"), command);

            // Save: raja render with these settings writes the final pass's pixels
            Path out = work.resolve("saved.png");
            Files.deleteIfExists(out);
            WebElement output = driver.findElement(By.id("output"));
            output.clear();
            output.sendKeys(out.toString());
            driver.findElement(By.id("save")).click();
            await("the save", () -> !attr("data-saved").isEmpty());
            assertEquals("ok", attr("data-saved"), driver.findElement(By.id("save-result")).getText());
            assertEquals("wrote " + out, driver.findElement(By.id("save-result")).getText());
            assertArrayEquals(pixels(decode(src())), pixels(ImageIO.read(out.toFile())));
            // and never over the scene file
            output.clear();
            output.sendKeys(scene.toString());
            driver.findElement(By.id("save")).click();
            await("the refused save", () -> attr("data-saved").equals("failed"));
            assertTrue(driver.findElement(By.id("save-result")).getText().contains("refusing to write the image over "
                    + "the scene file"), driver.findElement(By.id("save-result")).getText());
            assertEquals(edited, Files.readString(scene), "the scene file is untouched");
            System.out.printf("preview browser test: coarse pass shown %s ms after the start (cold: the scene read "
                    + "included), %s ms after the last change (warm); first image in the page %.2f s after the start "
                    + "(two pages loaded before it); all steps %.1f s%n", coarseMs, attr("data-coarse-ms"),
                    firstImage / 1e9, (System.nanoTime() - t0) / 1e9);
        }
    }

    /** Writes a file as editors do: a new file beside it, renamed over it. */
    private static void saveAs(Path file, String text) throws IOException {
        Path tmp = file.resolveSibling("." + file.getFileName() + ".swp");
        Files.writeString(tmp, text);
        Files.move(tmp, file, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
    }

    private static void screenshot() throws IOException {
        byte[] png = ((org.openqa.selenium.TakesScreenshot) driver).getScreenshotAs(OutputType.BYTES);
        Path target = Path.of(Boolean.getBoolean("raja.gallery") ? "docs/gallery/preview.png" : "target/preview.png");
        if (Files.isDirectory(target.getParent())) {
            Files.write(target, png);
        }
    }

    private static long generation() {
        return Long.parseLong(attr("data-generation"));
    }

    /** Waits for the final pass of a render after {@code after}, shown last. */
    private static void awaitFinal(String what, long after) throws InterruptedException {
        await(what, () -> {
            long f = Long.parseLong(attr("data-final-generation"));
            return f > after && f == generation() && "true".equals(driver.findElement(By.id("frame")).getAttribute(
                    "data-final"));
        });
    }

    private static String attr(String name) {
        String v = driver.findElement(By.tagName("body")).getAttribute(name);
        return v == null ? "" : v;
    }

    private static int frames() {
        return Integer.parseInt(attr("data-frames"));
    }

    private static String src() {
        String s = driver.findElement(By.id("frame")).getAttribute("src");
        return s == null ? "" : s;
    }

    @SuppressWarnings("unchecked")
    private static List<String> passNames() {
        return (List<String>) ((JavascriptExecutor) driver).executeScript(
                "return Array.from(document.querySelectorAll('#passes-body tr td:first-child'), td => td.textContent);");
    }

    private static BufferedImage decode(String dataUri) throws IOException {
        byte[] png = Base64.getDecoder().decode(dataUri.substring(dataUri.indexOf(',') + 1)
                .getBytes(StandardCharsets.US_ASCII));
        return ImageIO.read(new ByteArrayInputStream(png));
    }

    private static int[] pixels(BufferedImage image) {
        int[] p = image.getRGB(0, 0, image.getWidth(), image.getHeight(), null, 0, image.getWidth());
        for (int i = 0; i < p.length; i++) {
            p[i] &= 0xffffff;
        }
        return p;
    }

    private static void await(String what, BooleanSupplier condition) throws InterruptedException {
        long end = System.nanoTime() + WAIT.toNanos();
        while (!condition.getAsBoolean()) {
            if (System.nanoTime() > end) {
                throw new AssertionError("timed out waiting for " + what + "; status: "
                        + driver.findElement(By.id("status")).getText() + "; settings: "
                        + driver.findElement(By.id("controls-error")).getText() + "; log: "
                        + driver.manage().logs().get("browser").getAll());
            }
            Thread.sleep(50);
        }
    }

}
