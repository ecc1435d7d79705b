package org.raja.cli.preview;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.OutputStream;
import java.net.Socket;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Map;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.stream.Collectors;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.raja.io.SceneReader;

/**
 * The preview's server without a browser: who it answers, the passes it plans, and its event
 * stream through a save, a broken save and new settings.
 */
class PreviewServerTest {
    /** A small scene: a ball over a checkered floor. */
    private static final String SCENE = "Scene {\n"
            + "  world = World {\n"
            + "    solid = Aggregate { solids = [\n"
            + "      BasicSolid { texturedForm = BasicTexturedForm {\n"
            + "        form = Plane { origin = Point3D { 0 ; 0 ; 0 } normal = Vector3D { 0 ; 0 ; 1 } }\n"
            + "        texture = DamierTexture { kdUn = RGB { 0.9 ; 0.9 ; 0.9 } kdDeux = RGB { 0.1 ; 0.1 ; 0.3 } step = 1 } } },\n"
            + "      BasicSolid { texturedForm = BasicTexturedForm {\n"
            + "        form = Sphere { center = Point3D { 0 ; 0 ; 1 } radius = 1 }\n"
            + "        texture = PlainTexture { localTexture = LocalTexture { kd = RGB { 0.8 ; 0.2 ; 0.1 } } } } }\n"
            + "    ] }\n"
            + "    lights = [ PointLightSource { origin = Point3D { -5 ; 5 ; 8 } light = RGB { 1 ; 1 ; 1 } } ]\n"
            + "  }\n"
            + "  camera = HorizontalCamera { origin = Point3D { -6 ; 0 ; 2 } direction = Vector3D { 1 ; 0 ; -0.15 }"
            + " focal = 1.5 screenWidth = 2 screenHeight = 1.5 }\n"
            + "}\n";

    @TempDir
    Path dir;

    private PreviewServer start(Path scene) {
        return PreviewServer.builder(scene, SceneReader.standard()::read).sceneName("ball.raj")
                .settings(new PreviewSettings("adaptive", 2, 0.1, 5, 1, 64, 48, 2)).pollMillis(30).start();
    }

    @Test
    void sceneParses() throws IOException {
        Path scene = dir.resolve("ball.raj");
        Files.writeString(scene, SCENE);
        SceneReader.standard().read(scene);
    }

    /** @return the status line of a raw request, with the headers given */
    private static String status(int port, String path, String host, String method, String extra) throws IOException {
        try (Socket s = new Socket("127.0.0.1", port)) {
            s.setSoTimeout(30_000); // a server that never answers fails the test
            OutputStream out = s.getOutputStream();
            out.write((method + " " + path + " HTTP/1.1\r\n" + (host != null ? "Host: " + host + "\r\n" : "") + extra
                    + "Content-Length: 0\r\nConnection: close\r\n\r\n").getBytes(StandardCharsets.US_ASCII));
            out.flush();
            return new BufferedReader(new InputStreamReader(s.getInputStream(), StandardCharsets.US_ASCII)).readLine();
        }
    }

    @Test
    void onlyTheTokenAndTheLoopbackNamesAreAnswered() throws IOException {
        Path scene = dir.resolve("ball.raj");
        Files.writeString(scene, SCENE);
        try (PreviewServer server = start(scene)) {
            int port = server.getPort();
            String path = server.getUrl().getRawPath();
            assertTrue(path.matches("/[0-9a-f]{32}/"), path);
            assertEquals("127.0.0.1", server.getUrl().getHost());
            assertEquals("HTTP/1.1 200 OK", status(port, path, "127.0.0.1:" + port, "GET", ""));
            assertEquals("HTTP/1.1 200 OK", status(port, path, "localhost:" + port, "GET", ""));
            assertEquals("HTTP/1.1 200 OK", status(port, path + "preview.js", "LOCALHOST:" + port, "GET", ""));
            // no token, a wrong one, one cut short or made longer
            String token = path.substring(1, 33);
            for (String p : List.of("/", "/index.html", "/" + token.substring(0, 31) + "/", "/" + token + "0/",
                    "/" + token.replace(token.charAt(0), token.charAt(0) == 'a' ? 'b' : 'a') + "/", "/events")) {
                assertTrue(status(port, p, "127.0.0.1:" + port, "GET", "").startsWith("HTTP/1.1 403"), p);
            }
            // another name for 127.0.0.1 (DNS rebinding), another port, no Host at all: 421
            for (String host : new String[] {"evil.example:" + port, "evil.example", "127.0.0.1", "127.0.0.1:1",
                "[::1]:" + port, "localhost.evil.example:" + port}) {
                assertTrue(status(port, path, host, "GET", "").startsWith("HTTP/1.1 421"), host);
            }
            assertTrue(status(port, path, null, "GET", "").startsWith("HTTP/1.1 4"), "no Host");
            // a form posted by another site's page
            assertTrue(status(port, path + "settings", "127.0.0.1:" + port, "POST",
                    "Origin: http://evil.example\r\n").startsWith("HTTP/1.1 403"));
            assertTrue(status(port, path + "settings", "127.0.0.1:" + port, "POST",
                    "Origin: http://127.0.0.1:" + port + "\r\n").startsWith("HTTP/1.1 200"));
            assertTrue(status(port, path + "nothing", "127.0.0.1:" + port, "GET", "").startsWith("HTTP/1.1 404"));
            assertTrue(status(port, path, "127.0.0.1:" + port, "DELETE", "").startsWith("HTTP/1.1 405"));
        }
    }

    @Test
    void thePassesGoFromCoarseToTheSettingsOwnRender() {
        PreviewSettings a4 = new PreviewSettings("adaptive", 4, 0.1, 8, 1, 256, 192, 2);
        List<PreviewSession.Pass> p = PreviewSession.plan(a4);
        assertEquals(List.of("coarse 1/8 (32x24, basic)", "basic", "adaptive 2", "adaptive 4"),
                p.stream().map(x -> x.name).collect(Collectors.toList()));
        assertEquals(32, p.get(0).options.getWidth());
        assertTrue(p.get(p.size() - 1).options == a4.toOptions(), "the last pass is the settings' render");
        assertEquals(List.of("coarse 1/8 (1x1, basic)", "basic"), PreviewSession.plan(
                new PreviewSettings("basic", 3, 0.1, 5, 1, 5, 3, 1)).stream().map(x -> x.name).collect(Collectors.toList()));
        assertEquals(List.of("coarse 1/8 (13x10, basic)", "basic", "grid 2", "grid 3"), PreviewSession.plan(
                new PreviewSettings("grid", 3, 0.1, 5, 1, 100, 75, 1)).stream().map(x -> x.name).collect(Collectors.toList()));
        assertEquals(List.of("scenes/a b.raj", "-o", "out.png", "-r", "256x192", "-d", "8", "--sampler", "adaptive",
                "-a", "4", "--threshold", "0.1", "--accuracy", "1", "--threads", "2"), a4.renderArguments("scenes/a b.raj",
                "out.png"));
        assertEquals("raja render 'scenes/a b.raj' -o out.png", PreviewServer.commandLine(List.of("scenes/a b.raj", "-o",
                "out.png")));
        assertEquals(2, new PreviewSettings("adaptive", 0, 0.1, 8, 1, 8, 8, 1).getLevel(), "0: the default level");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> a4.with(Map.of("depth", "x")));
        assertEquals("depth: expected an integer, found 'x'", e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> a4.with(Map.of("sampler", "fancy")));
        assertThrows(IllegalArgumentException.class, () -> a4.with(Map.of("width", "0")));
        assertEquals(8, a4.with(Map.of("sampler", "basic")).toOptions().getDepth());
    }

    @Test
    @Timeout(value = 240, threadMode = Timeout.ThreadMode.SEPARATE_THREAD) // a hang fails, not stalls CI
    void theStreamFollowsSavesErrorsAndSettings() throws Exception {
        Path scene = dir.resolve("ball.raj");
        Files.writeString(scene, SCENE);
        try (PreviewServer server = start(scene)) {
            HttpClient http = HttpClient.newBuilder().connectTimeout(Duration.ofSeconds(5)).build();
            BlockingQueue<String> lines = new LinkedBlockingQueue<>();
            follow(http, server.getUrl().resolve("events"), lines);
            String settings = awaitEvent(lines, "settings", d -> true);
            assertTrue(settings.contains("\"command\":\"raja render ball.raj -o ball.png -r 64x48 -d 5 --sampler "
                    + "adaptive -a 2 --threshold 0.1 --accuracy 1 --threads 2\""), settings);
            String fin = awaitEvent(lines, "frame", d -> d.contains("\"final\":true"));
            assertTrue(fin.contains("\"generation\":1,") && fin.contains("\"name\":\"adaptive 2\""), fin);
            assertTrue(fin.contains("\"rms\":"), fin);
            // a page that connects later gets every pass of the render so far
            BlockingQueue<String> late = new LinkedBlockingQueue<>();
            follow(http, server.getUrl().resolve("events"), late);
            assertTrue(awaitEvent(late, "frame", d -> true).contains("\"generation\":1,\"pass\":0,"));
            assertTrue(awaitEvent(late, "frame", d -> true).contains("\"generation\":1,\"pass\":1,"));
            assertTrue(awaitEvent(late, "frame", d -> true).contains("\"generation\":1,\"pass\":2,"));

            // a broken save: the error as raja render prints it, and no frame
            Files.writeString(scene, SCENE.replace("radius = 1", "radius = "));
            String error = awaitEvent(lines, "scene", d -> d.contains("\"ok\":false"));
            String expected = assertThrows(org.raja.io.SceneException.class, () -> SceneReader.standard().read(scene))
                    .getMessage();
            assertTrue(expected.startsWith(scene + ":8:66: "), expected);
            assertTrue(error.contains("\"message\":" + Json.quote(expected) + "}"), error);
            assertEquals(1, server.getGeneration());

            // fixed: rendered again
            Files.writeString(scene, SCENE.replace("0.8 ; 0.2 ; 0.1", "0.1 ; 0.8 ; 0.2"));
            awaitEvent(lines, "scene", d -> d.contains("\"ok\":true"));
            String second = awaitEvent(lines, "frame", d -> d.contains("\"final\":true"));
            assertTrue(second.contains("\"generation\":2,"), second);
            assertFalse(imageOf(second).equals(imageOf(fin)), "a new image");

            // new settings
            HttpResponse<String> r = http.send(HttpRequest.newBuilder(server.getUrl().resolve("settings"))
                    .POST(HttpRequest.BodyPublishers.ofString("sampler=basic&depth=2")).build(),
                    HttpResponse.BodyHandlers.ofString());
            assertEquals(200, r.statusCode(), r.body());
            String third = awaitEvent(lines, "frame", d -> d.contains("\"final\":true"));
            assertTrue(third.contains("\"generation\":3,") && third.contains("\"passes\":2,"), third);
            HttpResponse<String> bad = http.send(HttpRequest.newBuilder(server.getUrl().resolve("settings"))
                    .POST(HttpRequest.BodyPublishers.ofString("level=-1&sampler=grid")).build(),
                    HttpResponse.BodyHandlers.ofString());
            assertEquals(400, bad.statusCode());
            assertTrue(bad.body().contains("the supersampling level must be 0 or more"), bad.body());
        }
    }

    /**
     * Reads an event stream into {@code into} on a daemon thread of its own. (A
     * {@code thenAccept} on the response would read it on the calling thread when the headers
     * have already arrived: the stream never ends, and the test hung there.)
     */
    private static void follow(HttpClient http, URI uri, BlockingQueue<String> into) {
        Thread t = new Thread(() -> {
            try {
                http.send(HttpRequest.newBuilder(uri).build(), HttpResponse.BodyHandlers.ofLines()).body()
                        .forEach(into::add);
            } catch (IOException | java.io.UncheckedIOException e) {
                // the server closed the stream: the test is over, or awaitEvent reports what is missing
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }, "preview-test-events");
        t.setDaemon(true);
        t.start();
    }

    private static String imageOf(String frame) {
        return frame.substring(frame.indexOf("\"image\":"));
    }

    /** @return the data of the next event of that name whose data passes the test */
    private static String awaitEvent(BlockingQueue<String> lines, String name, java.util.function.Predicate<String> test)
            throws InterruptedException {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
        String event = null;
        while (System.nanoTime() < end) {
            String line = lines.poll(1, TimeUnit.SECONDS);
            if (line == null) {
                continue;
            }
            if (line.startsWith("event: ")) {
                event = line.substring(7);
            } else if (line.startsWith("data: ") && name.equals(event) && test.test(line.substring(6))) {
                return line.substring(6);
            } else if (line.startsWith("data: ") && "scene".equals(event) && !name.equals(event)
                    && line.contains("\"ok\":false")) {
                throw new AssertionError("a scene error came: " + line);
            }
        }
        throw new AssertionError("no " + name + " event came");
    }
}
