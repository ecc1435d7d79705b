package org.raja.file;

import java.io.IOException;
import java.nio.channels.Channels;
import java.nio.channels.FileChannel;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Assumptions;

/** FIFOs for the tests of outputs that are written through as streams. */
public final class Fifo {
    private Fifo() {
    }

    /**
     * Makes a FIFO with mkfifo, or skips the test (an assumption) where there is none.
     *
     * @param p its path
     * @return the path
     */
    public static Path make(Path p) throws IOException, InterruptedException {
        Process mk;
        try {
            mk = new ProcessBuilder("mkfifo", p.toString()).inheritIO().start();
        } catch (IOException e) {
            Assumptions.abort("no mkfifo here: " + e.getMessage());
            throw e;
        }
        Assumptions.assumeTrue(mk.waitFor(30, TimeUnit.SECONDS) && mk.exitValue() == 0, "mkfifo failed");
        return p;
    }

    /**
     * Reads what was written into a FIFO through a channel opened read-write beforehand (so
     * that neither side blocks on open), up to a length.
     *
     * @param ch the channel
     * @param length the bytes to read
     * @return them
     */
    public static byte[] read(FileChannel ch, int length) throws IOException {
        return Channels.newInputStream(ch).readNBytes(length);
    }
}
