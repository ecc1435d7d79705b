package org.raja.fuzz;

import java.nio.file.Path;
import java.util.Locale;

/**
 * The settings of a fuzz run, each a system property with an environment variable as fallback
 * (for runs where the system property cannot reach the test JVM):
 * <ul>
 * <li>{@code raja.fuzz.tries} / {@code RAJA_FUZZ_TRIES}: the number of cases (default: the
 * {@code tries} of the {@code @Property}, 10,000);</li>
 * <li>{@code raja.fuzz.seed} / {@code RAJA_FUZZ_SEED}: the jqwik seed, a long, or {@code random}
 * (default: the fixed {@code seed} of the {@code @Property});</li>
 * <li>{@code raja.fuzz.collect} / {@code RAJA_FUZZ_COLLECT}: {@code true} to go on after a failure,
 * gathering every distinct failure (each minimized) into the report, and fail at the end;</li>
 * <li>{@code raja.fuzz.renderEvery} / {@code RAJA_FUZZ_RENDER_EVERY}: render one loaded case in N
 * (default 1: every loaded case; 0: none);</li>
 * <li>{@code raja.fuzz.timeout} / {@code RAJA_FUZZ_TIMEOUT}: milliseconds allowed per case
 * (default 10,000);</li>
 * <li>{@code raja.fuzz.stack} / {@code RAJA_FUZZ_STACK}: the stack size of the case thread, bytes
 * with an optional k or m (default 0: the JVM's default, {@code -Xss});</li>
 * <li>{@code raja.fuzz.shareLevels} / {@code RAJA_FUZZ_SHARE_LEVELS}: the most levels of the
 * {@link Mutation.Share} mutation (default 6, i.e. up to 64 copies of a sub-form; 12 and more find
 * the blow-up of shared sub-forms, see docs/reliability.md, and FuzzRegressionTest).</li>
 * </ul>
 * The report of each run is written to {@code target/fuzz/}.
 */
final class FuzzConfig {

    private FuzzConfig() {
    }

    static String get(String property) {
        String v = System.getProperty(property);
        if (v == null || v.isBlank()) {
            String env = property.replace("raja.fuzz.", "RAJA_FUZZ_").replaceAll("([a-z])([A-Z])", "$1_$2")
                    .toUpperCase(Locale.ROOT);
            v = System.getenv(env);
        }
        return v == null || v.isBlank() ? null : v.trim();
    }

    /** @return the number of tries asked for, or null for the default */
    static Integer tries() {
        String v = get("raja.fuzz.tries");
        return v == null ? null : Integer.valueOf(v.replace("_", ""));
    }

    /** @return the seed asked for ("" for a random one), or null for the default */
    static String seed() {
        String v = get("raja.fuzz.seed");
        if (v == null) {
            return null;
        }
        if (v.equalsIgnoreCase("random")) {
            return "";
        }
        return String.valueOf(Long.parseLong(v));
    }

    static boolean collect() {
        return Boolean.parseBoolean(get("raja.fuzz.collect"));
    }

    static int renderEvery() {
        String v = get("raja.fuzz.renderEvery");
        return v == null ? 1 : Integer.parseInt(v);
    }

    static long timeoutMillis() {
        String v = get("raja.fuzz.timeout");
        return v == null ? Oracle.DEFAULT_TIMEOUT_MILLIS : Long.parseLong(v);
    }

    static long stackSize() {
        String v = get("raja.fuzz.stack");
        if (v == null) {
            return 0;
        }
        String s = v.toLowerCase(Locale.ROOT);
        long unit = s.endsWith("k") ? 1024 : s.endsWith("m") ? 1024 * 1024 : 1;
        return Long.parseLong(unit == 1 ? s : s.substring(0, s.length() - 1)) * unit;
    }

    static int shareLevels() {
        String v = get("raja.fuzz.shareLevels");
        return v == null ? 40 : Integer.parseInt(v);
    }

    /** @return the directory of the reports */
    static Path reportDirectory() {
        return Path.of("target", "fuzz");
    }
}
