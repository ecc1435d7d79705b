package org.raja.cli;

import java.util.Locale;
import org.raja.renderer.RenderStatistics;

/**
 * The times of a {@code raja render} process outside the renderer (JVM start, setup, read,
 * encode, write, total), and the {@code --stats} report that puts them beside the
 * renderer's {@link RenderStatistics}. -1 marks a time not measured.
 */
final class RunTimes {
    long startToMainNanos = -1;
    long classesAtMain = -1;
    long setupNanos = -1;
    long readNanos = -1;
    long encodeNanos = -1;
    long writeNanos = -1;
    long processNanos = -1;
    long classesAtEnd = -1;

    /** @return the report of {@code raja render --stats}, one figure per line */
    String report(RenderStatistics st) {
        Locale r = Locale.ROOT;
        StringBuilder b = new StringBuilder();
        if (startToMainNanos >= 0) {
            b.append(String.format(r, "jvm start  %10.3f s  (process start to main%s)%n", startToMainNanos / 1e9,
                    classesAtMain < 0 ? "" : String.format(r, ", %,d classes loaded", classesAtMain)));
        }
        if (setupNanos >= 0) {
            b.append(String.format(r, "setup      %10.3f s  (main to the read: arguments, options, output checked)%n",
                    setupNanos / 1e9));
        }
        b.append(String.format(r, "read       %10.3f s  (parsed and bound in one pass, indexes built)%n",
                readNanos / 1e9));
        b.append(String.format(r, "build      %10.3f s%n", st.getBuildNanos() / 1e9));
        b.append(String.format(r, "render     %10.3f s  (%d pixels, %d threads)%n", st.getRenderNanos() / 1e9,
                st.getPixels(), st.getThreads()));
        if (st.getFirstTileRaysPerSecond() > 0) {
            b.append(String.format(r, "warm-up    %,12.0f rays/s per thread in the first tiles, %,.0f later"
                    + " (%,.0f and %,.0f pixels/s)%n", st.getFirstTileRaysPerSecond(), st.getLaterTileRaysPerSecond(),
                    st.getFirstTilePixelsPerSecond(), st.getLaterTilePixelsPerSecond()));
        }
        if (encodeNanos >= 0) {
            b.append(String.format(r, "encode     %10.3f s%n", encodeNanos / 1e9));
        }
        if (writeNanos >= 0) {
            b.append(String.format(r, "write      %10.3f s%n", writeNanos / 1e9));
        }
        if (processNanos >= 0) {
            b.append(String.format(r, "total      %10.3f s  (process start to the file written%s)%n", processNanos / 1e9,
                    classesAtEnd < 0 ? "" : String.format(r, "; %,d classes loaded", classesAtEnd)));
        }
        b.append(String.format(r, "rays       %,12d  primary %,d, shadow %,d, reflected %,d, refracted %,d%n",
                st.getTotal(), st.getPrimary(), st.getShadow(), st.getReflected(), st.getRefracted()));
        b.append(String.format(r, "rays/s     %,12.0f%n", st.getRaysPerSecond()));
        b.append(String.format(r, "peak heap  %10.1f MB%n", st.getPeakHeapBytes() / 1048576.0));
        b.append(st.getPeakRssBytes() < 0 ? "peak RSS   unknown"
                : String.format(r, "peak RSS   %10.1f MB", st.getPeakRssBytes() / 1048576.0));
        return b.toString();
    }
}
