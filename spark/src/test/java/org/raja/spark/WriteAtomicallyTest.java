package org.raja.spark;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Collectors;
import org.apache.hadoop.conf.Configuration;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The driver's writes through Hadoop's FileSystem: a temporary file renamed into place. */
class WriteAtomicallyTest {
    static List<String> names(Path dir) throws Exception {
        try (var s = Files.list(dir)) {
            return s.map(p -> p.getFileName().toString()).sorted().collect(Collectors.toList());
        }
    }

    @Test
    void replacesTheFileAndLeavesNothingElse(@TempDir Path dir) throws Exception {
        Path f = dir.resolve("image.png");
        org.apache.hadoop.fs.Path target = new org.apache.hadoop.fs.Path(f.toString());
        SparkRender.writeAtomically(new byte[] {1, 2, 3}, target, new Configuration());
        SparkRender.writeAtomically(new byte[] {4, 5}, target, new Configuration());
        assertArrayEquals(new byte[] {4, 5}, Files.readAllBytes(f));
        assertEquals(List.of("image.png"), names(dir), "no temporary file and no .crc");
    }

    @Test
    void aDirectoryIsNotReplaced(@TempDir Path dir) throws Exception {
        Files.createDirectory(dir.resolve("d.png"));
        UncheckedIOException e = assertThrows(UncheckedIOException.class, () -> SparkRender.writeAtomically(
                new byte[] {1}, new org.apache.hadoop.fs.Path(dir.resolve("d.png").toString()), new Configuration()));
        assertTrue(e.getMessage().endsWith("d.png: is a directory"), e.getMessage());
        assertEquals(List.of("d.png"), names(dir), "the temporary file is removed");
    }
}
