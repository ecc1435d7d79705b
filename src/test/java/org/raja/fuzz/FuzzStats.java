package org.raja.fuzz;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.EnumMap;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.TreeMap;
import java.util.stream.Collectors;

/**
 * What a fuzz run met: the count of each verdict, the kinds of reader errors and render refusals
 * (their messages with numbers and quoted text blanked), and every distinct failure with its first
 * case. Written as a report to {@code target/fuzz/}.
 */
final class FuzzStats {

    /** A distinct failure: its first occurrence and how often it was met. */
    static final class Failure {
        final String signature;
        final String caseDescription;
        final String text;
        final Oracle.Result result;
        String minimized;
        Oracle.Result minimizedResult;
        int count;

        Failure(String signature, String caseDescription, String text, Oracle.Result result) {
            this.signature = signature;
            this.caseDescription = caseDescription;
            this.text = text;
            this.result = result;
        }

        String describe() {
            StringBuilder b = new StringBuilder();
            b.append("FAILURE ").append(signature).append(" (").append(count).append(" case").append(count == 1 ? "" : "s")
                    .append(")\n");
            b.append("  first case: ").append(caseDescription).append('\n');
            b.append("  ").append(result.describe().replace("\n", "\n  ")).append('\n');
            if (minimized != null) {
                b.append("  minimized input (").append(minimized.length()).append(" chars): ")
                        .append(SceneText.literal(minimized, 3000)).append('\n');
                if (minimizedResult != null) {
                    b.append("  minimized: ").append(minimizedResult.describe().replace("\n", "\n  ")).append('\n');
                }
            }
            b.append("  input (").append(text.length()).append(" chars, shortened): ")
                    .append(SceneText.literal(text, 1500)).append('\n');
            return b.toString();
        }
    }

    private final long start = System.nanoTime();
    private final long startCpu = processCpuNanos();
    private final Map<Oracle.Verdict, Integer> verdicts = new EnumMap<>(Oracle.Verdict.class);
    private final Map<String, Integer> sceneErrors = new TreeMap<>();
    private final Map<String, Integer> renderRefusals = new TreeMap<>();
    private final Map<String, Failure> failures = new LinkedHashMap<>();
    private final Map<String, int[]> byMutation = new TreeMap<>();
    private long slowestNanos;
    private String slowest;
    private int cases;
    private int loaded;

    synchronized int cases() {
        return cases;
    }

    /** @return the number of loaded cases so far, this one excluded */
    synchronized int loadedSoFar() {
        return loaded;
    }

    synchronized void countLoaded() {
        loaded++;
    }

    synchronized Map<String, Failure> failures() {
        return failures;
    }

    /** Records a case; returns the new failure when it is the first of its signature, else null. */
    synchronized Failure record(FuzzCase c, Oracle.Result r) {
        cases++;
        verdicts.merge(r.verdict(), 1, Integer::sum);
        for (String m : c.mutations().stream().map(x -> x.getClass().getSimpleName()).distinct().toList()) {
            byMutation.computeIfAbsent(m, k -> new int[Oracle.Verdict.values().length])[r.verdict().ordinal()]++;
        }
        if (r.nanos() > slowestNanos) {
            slowestNanos = r.nanos();
            slowest = c.toString();
        }
        if (r.verdict() == Oracle.Verdict.SCENE_ERROR) {
            sceneErrors.merge(kind(((org.raja.io.SceneException) r.error()).getDetail()), 1, Integer::sum);
        } else if (r.verdict() == Oracle.Verdict.RENDER_REJECTED || r.verdict() == Oracle.Verdict.UNKNOWN_PRIORITY) {
            renderRefusals.merge(r.error().getClass().getSimpleName() + ": " + kind(r.error().getMessage()), 1,
                    Integer::sum);
        }
        if (!r.failed()) {
            return null;
        }
        String sig = r.signature();
        Failure f = failures.get(sig);
        boolean first = f == null;
        if (first) {
            f = new Failure(sig, c.toString(), c.text(), r);
            failures.put(sig, f);
        }
        f.count++;
        return first ? f : null;
    }

    /** @return the CPU time of the JVM so far (all threads), or 0 when unknown */
    static long processCpuNanos() {
        java.lang.management.OperatingSystemMXBean os = java.lang.management.ManagementFactory.getOperatingSystemMXBean();
        if (os instanceof com.sun.management.OperatingSystemMXBean sun) {
            return Math.max(0, sun.getProcessCpuTime());
        }
        return 0;
    }

    synchronized int timeouts() {
        int n = 0;
        for (Failure f : failures.values()) {
            if (f.result.error() instanceof Oracle.Timeout) {
                n += f.count;
            }
        }
        return n;
    }

    /** @return a message with its numbers, quoted text and labels blanked, for counting kinds */
    static String kind(String message) {
        String m = String.valueOf(message);
        m = m.replaceAll("'[^']*'", "'_'").replaceAll("@[A-Za-z0-9_.]+", "@_")
                .replaceAll("-?\\b\\d[\\d.eE+-]*\\b", "N").replaceAll("\\(N, N, N\\)", "(N,N,N)");
        return m.length() > 160 ? m.substring(0, 160) + "..." : m;
    }

    /** @return the report of the run */
    synchronized String report(String title) {
        double seconds = (System.nanoTime() - start) / 1e9;
        StringBuilder b = new StringBuilder();
        b.append(title).append('\n');
        double cpu = (processCpuNanos() - startCpu) / 1e9;
        b.append(String.format("%d cases in %.1f s (%.1f s per 10,000; CPU of the JVM %.1f s, %.1f s per 10,000)%n",
                cases, seconds, cases == 0 ? 0 : seconds * 10_000 / cases, cpu, cases == 0 ? 0 : cpu * 10_000 / cases));
        b.append("verdicts: ").append(verdicts).append('\n');
        b.append(String.format("slowest case: %.1f ms, %s%n", slowestNanos / 1e6, slowest));
        b.append("verdicts by mutation present in the case ").append(java.util.Arrays.toString(Oracle.Verdict.values()))
                .append(":\n");
        byMutation.forEach((k, v) -> b.append(String.format("  %-22s %s%n", k, java.util.Arrays.toString(v))));
        b.append("distinct failures: ").append(failures.size()).append('\n');
        for (Failure f : failures.values()) {
            b.append('\n').append(f.describe());
        }
        b.append("\nrender refusals (by kind):\n");
        renderRefusals.entrySet().stream().sorted(Map.Entry.<String, Integer>comparingByValue().reversed())
                .forEach(e -> b.append(String.format("  %7d  %s%n", e.getValue(), e.getKey())));
        b.append("\nreader errors (by kind, top 60 of ").append(sceneErrors.size()).append("):\n");
        b.append(sceneErrors.entrySet().stream().sorted(Map.Entry.<String, Integer>comparingByValue().reversed())
                .limit(60).map(e -> String.format("  %7d  %s", e.getValue(), e.getKey()))
                .collect(Collectors.joining("\n")));
        b.append('\n');
        return b.toString();
    }

    /** Writes the report to {@code target/fuzz/NAME}; returns the file, or null when it cannot be written. */
    synchronized Path write(String name, String title) {
        try {
            Path dir = FuzzConfig.reportDirectory();
            Files.createDirectories(dir);
            Path file = dir.resolve(name);
            Files.writeString(file, report(title), StandardCharsets.UTF_8);
            return file;
        } catch (IOException e) {
            return null;
        }
    }
}
