package org.raja.cli.preview;

import com.sun.net.httpserver.Headers;
import com.sun.net.httpserver.HttpExchange;
import com.sun.net.httpserver.HttpServer;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.URI;
import java.net.URLDecoder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.security.SecureRandom;
import java.util.HexFormat;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.TimeUnit;
import java.util.function.Function;
import org.raja.scene.Scene;

/**
 * The web server of {@code raja preview}: the JDK's {@code com.sun.net.httpserver}, bound to
 * 127.0.0.1 only, serving the page (plain HTML, JavaScript and CSS from the jar), its event
 * stream (Server-Sent Events: the frames of each pass as PNG data, the scene's errors, the
 * settings) and its two actions (new settings, save).
 *
 * <p>Security: every URL starts with a random token of 128 bits ({@link SecureRandom}), which
 * only the printed URL holds; a request without it gets 403. A request whose {@code Host}
 * header is not {@code 127.0.0.1:PORT} or {@code localhost:PORT} gets 421, so that a page of
 * another site cannot reach the server through a name that resolves to 127.0.0.1 (DNS
 * rebinding). A POST whose {@code Origin} is another site's gets 403. Nothing is served to
 * another host: the socket listens on the loopback address.
 */
public final class PreviewServer implements AutoCloseable {
    /** Reads a scene file; throws, with the message to show, when it does not read. */
    @FunctionalInterface
    public interface SceneLoader {
        /**
         * @param file the scene file
         * @return the scene
         */
        Scene load(Path file);
    }

    /** Writes the current settings' render, as the {@code raja render} command line would. */
    @FunctionalInterface
    public interface Saver {
        /**
         * @param renderArguments the arguments of {@code raja render} (after {@code render})
         * @return what to tell the user (e.g. the file written)
         * @throws RuntimeException when nothing was written, with the message to show
         */
        String save(List<String> renderArguments);
    }

    private static final String RESOURCES = "/org/raja/cli/preview/";
    private static final Map<String, String> PAGES = Map.of("", "index.html", "preview.js", "preview.js",
            "preview.css", "preview.css");

    private final HttpServer http;
    private final ExecutorService executor;
    private final String token;
    private final int port;
    private final PreviewSession session;
    private final FileWatch watch;
    private final String sceneName;
    private final Saver saver;
    private final List<Client> clients = new CopyOnWriteArrayList<>();
    /** The latest event of each name but frames, sent to a page that connects. */
    private final Map<String, String> latest = new ConcurrentHashMap<>();
    /** The frames of the passes done of the latest render, sent to a page that connects. */
    private final List<String> passes = new java.util.ArrayList<>();
    private final CountDownLatch closed = new CountDownLatch(1);

    private PreviewServer(Builder b) throws IOException {
        byte[] secret = new byte[16];
        new SecureRandom().nextBytes(secret);
        this.token = HexFormat.of().formatHex(secret);
        this.sceneName = b.sceneName != null ? b.sceneName : b.scene.toString();
        this.saver = b.saver;
        this.executor = Executors.newCachedThreadPool(r -> {
            Thread t = new Thread(r, "raja-preview-http");
            t.setDaemon(true);
            return t;
        });
        this.http = HttpServer.create(new InetSocketAddress(InetAddress.getByAddress(new byte[] {127, 0, 0, 1}),
                b.port), 16);
        this.port = http.getAddress().getPort();
        http.createContext("/", this::handle);
        http.setExecutor(executor);
        this.session = new PreviewSession(b.scene, b.loader, b.describe, b.settings, this::broadcast);
        this.watch = new FileWatch(b.scene, b.pollMillis, at -> session.reload("file", at));
        latest.put("settings", settingsEvent());
        http.start();
        session.reload("start", System.nanoTime());
        watch.start();
    }

    /**
     * @param scene the scene file to watch and render
     * @param loader reads it
     * @return a builder of a server for that file
     */
    public static Builder builder(Path scene, SceneLoader loader) {
        return new Builder(scene, loader);
    }

    /** @return the URL to open, with the token */
    public URI getUrl() {
        return URI.create("http://127.0.0.1:" + port + "/" + token + "/");
    }

    /** @return the port listened on */
    public int getPort() {
        return port;
    }

    /** @return the generation of the latest render started: one more for every change */
    public long getGeneration() {
        return session.getGeneration();
    }

    /** @return the generation whose final pass was sent last, or -1 */
    public long getFinalGeneration() {
        return session.getFinalGeneration();
    }

    /**
     * Waits until the server is closed.
     *
     * @throws InterruptedException when the waiting thread is interrupted
     */
    public void awaitClose() throws InterruptedException {
        closed.await();
    }

    /** Stops watching and rendering, and closes the server and the pages' streams. */
    @Override
    public void close() {
        watch.close();
        session.close();
        for (Client c : clients) {
            c.close();
        }
        http.stop(0);
        executor.shutdownNow();
        closed.countDown();
    }

    private String settingsEvent() {
        PreviewSettings s = session.getSettings();
        List<String> args = s.renderArguments(sceneName, defaultOutput());
        return "{\"scene\":" + Json.quote(sceneName) + ",\"output\":" + Json.quote(defaultOutput())
                + ",\"settings\":" + s.toJson() + ",\"command\":" + Json.quote(commandLine(args))
                + ",\"canSave\":" + (saver != null) + "}";
    }

    private String defaultOutput() {
        String n = session.getFile().getFileName().toString();
        int dot = n.lastIndexOf('.');
        return (dot > 0 ? n.substring(0, dot) : n) + ".png";
    }

    /**
     * @param args the arguments of {@code raja render}
     * @return the command line, quoted for a POSIX shell where needed
     */
    static String commandLine(List<String> args) {
        StringBuilder b = new StringBuilder("raja render");
        for (String a : args) {
            b.append(' ').append(a.matches("[A-Za-z0-9_./:=,+@%^-]+") ? a : "'" + a.replace("'", "'\\''") + "'");
        }
        return b.toString();
    }

    private synchronized void broadcast(String name, String json) {
        if (name.equals("frame")) {
            if (!json.contains("\"partial\":true")) {
                if (json.contains("\"pass\":0,")) {
                    passes.clear(); // a new render
                }
                passes.add(json);
            }
        } else {
            latest.put(name, json);
        }
        if (name.equals("settings")) {
            latest.put(name, settingsEvent());
            json = latest.get(name);
        }
        for (Client c : clients) {
            c.send(name, json);
        }
    }

    /** A page's event stream. */
    private final class Client {
        private final OutputStream out;
        private final CountDownLatch gone = new CountDownLatch(1);

        Client(OutputStream out) {
            this.out = out;
        }

        synchronized void send(String name, String json) {
            write("event: " + name + "\ndata: " + json + "\n\n");
        }

        synchronized void write(String text) {
            if (gone.getCount() == 0) {
                return;
            }
            try {
                out.write(text.getBytes(StandardCharsets.UTF_8));
                out.flush();
            } catch (IOException e) {
                close();
            }
        }

        void close() {
            clients.remove(this);
            gone.countDown();
            try {
                out.close();
            } catch (IOException e) {
                // the page has gone
            }
        }
    }

    private void handle(HttpExchange ex) throws IOException {
        try {
            Headers h = ex.getResponseHeaders();
            h.set("Cache-Control", "no-store");
            h.set("Referrer-Policy", "no-referrer");
            h.set("X-Content-Type-Options", "nosniff");
            h.set("X-Frame-Options", "DENY");
            String host = ex.getRequestHeaders().getFirst("Host");
            if (!allowedHost(host)) {
                send(ex, 421, "text/plain", "misdirected request: this preview answers to 127.0.0.1:" + port
                        + " and localhost:" + port + " only\n");
                return;
            }
            String path = ex.getRequestURI().getRawPath();
            String prefix = "/" + token;
            if (!startsWithToken(path, prefix)) {
                send(ex, 403, "text/plain", "forbidden: open the URL that raja preview printed, with its token\n");
                return;
            }
            if (path.length() == prefix.length()) {
                h.set("Location", prefix + "/");
                send(ex, 303, "text/plain", "");
                return;
            }
            String rest = path.substring(prefix.length() + 1);
            String method = ex.getRequestMethod();
            if (method.equals("POST")) {
                String origin = ex.getRequestHeaders().getFirst("Origin");
                if (origin != null && !origin.equals("http://127.0.0.1:" + port)
                        && !origin.equals("http://localhost:" + port)) {
                    send(ex, 403, "text/plain", "forbidden: a request from another site\n");
                    return;
                }
                post(ex, rest);
            } else if (method.equals("GET") || method.equals("HEAD")) {
                get(ex, rest);
            } else {
                h.set("Allow", "GET, HEAD, POST");
                send(ex, 405, "text/plain", "method not allowed\n");
            }
        } finally {
            ex.close();
        }
    }

    private boolean allowedHost(String host) {
        if (host == null) {
            return false;
        }
        String hl = host.toLowerCase(Locale.ROOT);
        return hl.equals("127.0.0.1:" + port) || hl.equals("localhost:" + port);
    }

    /** Whether the path is the token's, compared in a time that does not tell how much of it matched. */
    private static boolean startsWithToken(String path, String prefix) {
        if (path == null || path.length() < prefix.length()
                || (path.length() > prefix.length() && path.charAt(prefix.length()) != '/')) {
            return false;
        }
        return MessageDigest.isEqual(path.substring(0, prefix.length()).getBytes(StandardCharsets.US_ASCII),
                prefix.getBytes(StandardCharsets.US_ASCII));
    }

    private void get(HttpExchange ex, String rest) throws IOException {
        if (rest.equals("events")) {
            events(ex);
            return;
        }
        String page = PAGES.get(rest);
        if (page == null) {
            send(ex, 404, "text/plain", "not found\n");
            return;
        }
        byte[] body;
        try (InputStream in = PreviewServer.class.getResourceAsStream(RESOURCES + page)) {
            if (in == null) {
                send(ex, 500, "text/plain", "the page " + page + " is missing from the jar\n");
                return;
            }
            body = in.readAllBytes();
        }
        String type = page.endsWith(".html") ? "text/html; charset=utf-8"
                : page.endsWith(".js") ? "text/javascript; charset=utf-8" : "text/css; charset=utf-8";
        if (page.endsWith(".html")) {
            ex.getResponseHeaders().set("Content-Security-Policy",
                    "default-src 'self'; img-src 'self' data:; connect-src 'self'; frame-ancestors 'none'");
        }
        ex.getResponseHeaders().set("Content-Type", type);
        boolean head = ex.getRequestMethod().equals("HEAD");
        ex.sendResponseHeaders(200, head ? -1 : body.length);
        if (!head) {
            ex.getResponseBody().write(body);
        }
    }

    private void events(HttpExchange ex) throws IOException {
        ex.getResponseHeaders().set("Content-Type", "text/event-stream; charset=utf-8");
        ex.sendResponseHeaders(200, 0);
        Client c = new Client(ex.getResponseBody());
        synchronized (this) {
            // the state so far, then every event as it comes
            for (String name : List.of("settings", "scene")) {
                String json = latest.get(name);
                if (json != null) {
                    c.send(name, json);
                }
            }
            for (String json : passes) {
                c.send("frame", json);
            }
            clients.add(c);
        }
        try {
            while (!c.gone.await(10, TimeUnit.SECONDS)) {
                c.write(": keep-alive\n\n"); // finds a page that has gone
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } finally {
            c.close();
        }
    }

    private void post(HttpExchange ex, String rest) throws IOException {
        Map<String, String> form = form(ex);
        if (rest.equals("settings")) {
            PreviewSettings s;
            try {
                s = session.getSettings().with(form);
            } catch (IllegalArgumentException e) {
                send(ex, 400, "application/json", "{\"ok\":false,\"message\":" + Json.quote(e.getMessage()) + "}");
                return;
            }
            session.update(s);
            send(ex, 200, "application/json", "{\"ok\":true}");
        } else if (rest.equals("save")) {
            if (saver == null) {
                send(ex, 404, "application/json", "{\"ok\":false,\"message\":\"saving is off\"}");
                return;
            }
            String output = form.getOrDefault("output", defaultOutput()).trim();
            if (output.isEmpty()) {
                output = defaultOutput();
            }
            List<String> args = session.getSettings().renderArguments(sceneName, output);
            String command = commandLine(args);
            try {
                String message = saver.save(args);
                send(ex, 200, "application/json", "{\"ok\":true,\"message\":" + Json.quote(message) + ",\"command\":"
                        + Json.quote(command) + "}");
            } catch (RuntimeException e) {
                send(ex, 200, "application/json", "{\"ok\":false,\"message\":" + Json.quote(e.getMessage())
                        + ",\"command\":" + Json.quote(command) + "}");
            }
        } else {
            send(ex, 404, "text/plain", "not found\n");
        }
    }

    private static Map<String, String> form(HttpExchange ex) throws IOException {
        byte[] body = ex.getRequestBody().readNBytes(1 << 16);
        Map<String, String> m = new LinkedHashMap<>();
        for (String pair : new String(body, StandardCharsets.UTF_8).split("&")) {
            if (pair.isEmpty()) {
                continue;
            }
            int eq = pair.indexOf('=');
            String k = URLDecoder.decode(eq < 0 ? pair : pair.substring(0, eq), StandardCharsets.UTF_8);
            String v = eq < 0 ? "" : URLDecoder.decode(pair.substring(eq + 1), StandardCharsets.UTF_8);
            m.put(k, v);
        }
        return m;
    }

    private static void send(HttpExchange ex, int code, String type, String text) throws IOException {
        byte[] b = text.getBytes(StandardCharsets.UTF_8);
        ex.getResponseHeaders().set("Content-Type", type.contains("charset") ? type : type + "; charset=utf-8");
        boolean head = ex.getRequestMethod().equals("HEAD") || b.length == 0;
        ex.sendResponseHeaders(code, head ? -1 : b.length);
        if (!head) {
            ex.getResponseBody().write(b);
        }
    }

    /** Builds and starts a {@link PreviewServer}. */
    public static final class Builder {
        private final Path scene;
        private final SceneLoader loader;
        private String sceneName;
        private PreviewSettings settings = PreviewSettings.recommended();
        private int port;
        private long pollMillis = 100;
        private Function<RuntimeException, String> describe = RuntimeException::getMessage;
        private Saver saver;

        private Builder(Path scene, SceneLoader loader) {
            this.scene = Objects.requireNonNull(scene, "scene");
            this.loader = Objects.requireNonNull(loader, "loader");
        }

        /**
         * @param name the scene file as the command line named it, for the equivalent command
         *     (default: the path)
         * @return this builder
         */
        public Builder sceneName(String name) {
            this.sceneName = name;
            return this;
        }

        /**
         * @param s the first settings
         * @return this builder
         */
        public Builder settings(PreviewSettings s) {
            this.settings = Objects.requireNonNull(s, "settings");
            return this;
        }

        /**
         * @param p the port, 0 for a free one (the default)
         * @return this builder
         */
        public Builder port(int p) {
            this.port = p;
            return this;
        }

        /**
         * @param millis how often the scene file is looked at (default 100 ms)
         * @return this builder
         */
        public Builder pollMillis(long millis) {
            this.pollMillis = millis;
            return this;
        }

        /**
         * @param d the text of an error of the scene or the render, as the command line prints
         *     it (default: the message)
         * @return this builder
         */
        public Builder describe(Function<RuntimeException, String> d) {
            this.describe = Objects.requireNonNull(d, "describe");
            return this;
        }

        /**
         * @param s writes the current settings' render; without one the page cannot save
         * @return this builder
         */
        public Builder saver(Saver s) {
            this.saver = s;
            return this;
        }

        /**
         * Starts the server, reads and renders the scene, and watches it.
         *
         * @return the server
         * @throws java.io.UncheckedIOException when the port cannot be bound
         */
        public PreviewServer start() {
            try {
                return new PreviewServer(this);
            } catch (IOException e) {
                throw new java.io.UncheckedIOException("cannot start the preview's server on 127.0.0.1:" + port
                        + ": " + e.getMessage(), e);
            }
        }
    }
}
