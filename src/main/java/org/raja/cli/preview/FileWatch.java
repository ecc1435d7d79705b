package org.raja.cli.preview;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.BasicFileAttributes;
import java.util.Objects;
import java.util.function.LongConsumer;

/**
 * Watches one file by polling its modification time, size and identity (the inode, where the
 * system has one). Polling sees every way an editor saves: in place, or by writing another
 * file and renaming it over this one (a new inode), even when the file is missing for a
 * moment in between; a directory watch would need the events of the directory and a rename
 * into it sorted out. A change is reported once it has held for one short check, so that a
 * file seen while it is being written is read when the writing is over.
 */
final class FileWatch implements AutoCloseable {
    private final Path file;
    private final long intervalMillis;
    private final LongConsumer changed;
    private final Thread thread;
    private volatile boolean closed;

    /**
     * @param file the file
     * @param intervalMillis how often to look
     * @param changed told of a change, with the {@link System#nanoTime()} it was seen at
     */
    FileWatch(Path file, long intervalMillis, LongConsumer changed) {
        this.file = file;
        this.intervalMillis = intervalMillis;
        this.changed = changed;
        this.thread = new Thread(this::loop, "raja-preview-watch");
        this.thread.setDaemon(true);
    }

    /** Starts watching, from the file as it is now. */
    void start() {
        thread.start();
    }

    /** What is known of the file: absent, or its time, size and identity. */
    private static final class Stamp {
        final long modifiedNanos;
        final long size;
        final Object key;

        Stamp(BasicFileAttributes a) {
            this.modifiedNanos = a.lastModifiedTime().to(java.util.concurrent.TimeUnit.NANOSECONDS);
            this.size = a.size();
            this.key = a.fileKey();
        }

        @Override
        public boolean equals(Object o) {
            if (!(o instanceof Stamp)) {
                return false;
            }
            Stamp s = (Stamp) o;
            return modifiedNanos == s.modifiedNanos && size == s.size && Objects.equals(key, s.key);
        }

        @Override
        public int hashCode() {
            return Objects.hash(modifiedNanos, size, key);
        }
    }

    private Stamp stamp() {
        try {
            return new Stamp(Files.readAttributes(file, BasicFileAttributes.class));
        } catch (IOException e) {
            return null; // missing for now (an editor's rename), or unreadable: looked at again
        }
    }

    private void loop() {
        Stamp seen = stamp();
        try {
            while (!closed) {
                Thread.sleep(intervalMillis);
                Stamp now = stamp();
                if (now == null || now.equals(seen)) {
                    continue;
                }
                long at = System.nanoTime();
                Thread.sleep(Math.max(1, intervalMillis / 3));
                Stamp again = stamp();
                if (!now.equals(again)) {
                    continue; // still being written: looked at again at the next turn
                }
                seen = now;
                try {
                    changed.accept(at);
                } catch (RuntimeException e) {
                    // the session reports its own errors; the watch goes on
                }
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    @Override
    public void close() {
        closed = true;
        thread.interrupt();
    }
}
