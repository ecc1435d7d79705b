package org.raja.fuzz;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.stream.Stream;
import org.raja.golden.Shared;

/**
 * The seeds of the fuzz test: the text of every shipped scene, {@code shared/scenes/original/*.raj}
 * (found through {@code -Draja.shared}, default {@code ../shared}; left out when absent, as in a
 * clone of the repository alone) and {@code scenes/**}{@code /*.raj} of the project directory,
 * in a fixed order (by path) so that a jqwik seed always means the same cases (given the same
 * files).
 */
final class FuzzSeeds {

    /** A seed scene: where it comes from and its text. */
    record Seed(String name, String text) {
        @Override
        public String toString() {
            return name + " (" + text.length() + " chars)";
        }
    }

    private static volatile List<Seed> all;

    private FuzzSeeds() {
    }

    /** The directory of the original scenes (absent from a clone without ../shared). */
    static Path originalScenes() {
        return Shared.location().resolve("scenes").resolve("original");
    }

    /** The directory of the project's scenes, {@code scenes/} of the project directory. */
    static Path projectScenes() {
        return Shared.projectDir().resolve("scenes");
    }

    /** @return every seed, loaded once */
    static List<Seed> all() {
        List<Seed> s = all;
        if (s == null) {
            List<Seed> out = new ArrayList<>();
            out.addAll(load(originalScenes(), "shared/scenes/original/"));
            out.addAll(load(projectScenes(), "scenes/"));
            if (out.size() < 2) {
                throw new IllegalStateException("fuzz seeds not found: no *.raj under "
                        + originalScenes().toAbsolutePath() + " and " + projectScenes().toAbsolutePath()
                        + " (run from the project directory, set -Draja.shared=DIR)");
            }
            s = List.copyOf(out);
            all = s;
        }
        return s;
    }

    /** @return the text of one of the original scenes, e.g. "csg.raj" */
    static String original(String name) {
        try {
            return Files.readString(originalScenes().resolve(name), StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    private static List<Seed> load(Path dir, String prefix) {
        if (!Files.isDirectory(dir)) {
            return List.of();
        }
        try (Stream<Path> files = Files.walk(dir)) {
            List<Path> paths = files.filter(p -> p.toString().endsWith(".raj") && Files.isRegularFile(p))
                    .sorted(Comparator.comparing(p -> dir.relativize(p).toString().replace('\\', '/')))
                    .toList();
            List<Seed> out = new ArrayList<>();
            for (Path p : paths) {
                out.add(new Seed(prefix + dir.relativize(p).toString().replace('\\', '/'),
                        Files.readString(p, StandardCharsets.UTF_8)));
            }
            return out;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
