package org.raja.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import java.util.concurrent.atomic.AtomicReference;

/** Helpers shared by the tests of org.raja.io. */
final class TestSupport {

    /** A thread stack as small as the default of many JVMs. */
    static final long SMALL_STACK = 512 * 1024;

    private TestSupport() {
    }

    /** The directory of the original scenes. */
    static Path originalScenes() {
        return Path.of(System.getProperty("raja.shared", "../shared")).resolve("scenes").resolve("original");
    }

    /** One of the original scenes. */
    /** @return the scene files under scenes/ and the original's, sorted (the latter when ../shared is there) */
    static java.util.List<Path> shippedScenes() throws IOException {
        java.util.List<Path> out = new java.util.ArrayList<>();
        for (Path root : java.util.List.of(Path.of("scenes"), originalScenes())) {
            if (java.nio.file.Files.isDirectory(root)) {
                try (java.util.stream.Stream<Path> s = java.nio.file.Files.walk(root)) {
                    s.filter(p -> p.toString().endsWith(".raj")).sorted().forEach(out::add);
                }
            }
        }
        return out;
    }

    static Path original(String name) {
        return originalScenes().resolve(name);
    }

    /** The text of one of the original scenes. */
    static String originalText(String name) throws IOException {
        return Files.readString(original(name), StandardCharsets.UTF_8);
    }

    /** Parses with the file name "t.raj". */
    static SceneNode parse(String text) {
        return SceneParser.parse(text, "t.raj");
    }

    /** Asserts that parsing fails with exactly this message (file "t.raj") and returns the exception. */
    static SceneException assertError(String text, String message) {
        SceneException e = assertThrows(SceneException.class, () -> parse(text));
        assertEquals(message, e.getMessage());
        return e;
    }

    /** Runs a task on a thread with a small stack, rethrowing what it throws. */
    static <T> T onSmallStack(Callable<T> task) throws Exception {
        AtomicReference<T> result = new AtomicReference<>();
        AtomicReference<Throwable> failure = new AtomicReference<>();
        Thread t = new Thread(null, () -> {
            try {
                result.set(task.call());
            } catch (Throwable e) {
                failure.set(e);
            }
        }, "small-stack", SMALL_STACK);
        t.start();
        t.join();
        Throwable e = failure.get();
        if (e instanceof Exception ex) {
            throw ex;
        }
        if (e instanceof Error err) {
            throw err;
        }
        return result.get();
    }

    /** {@code n} lists inside each other: "[ [ ... ] ]". */
    static String nestedLists(int n) {
        return "[ ".repeat(n) + " ]".repeat(n);
    }

    /** {@code n} objects inside each other: "A { a = A { a = ... 1 } }". */
    static String nestedObjects(int n) {
        return "A { a = ".repeat(n) + "1" + " }".repeat(n);
    }
}
