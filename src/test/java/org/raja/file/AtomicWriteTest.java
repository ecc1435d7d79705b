package org.raja.file;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@link TargetFile#write(java.nio.file.Path, TargetFile.FileWriter)}: the target is never half-written. */
class AtomicWriteTest {
    @TempDir
    Path dir;

    private List<String> names() throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            return s.map(p -> p.getFileName().toString()).sorted().collect(Collectors.toList());
        }
    }

    @Test
    void theFileGetsThePermissionsOfAFileWrittenDirectly() throws IOException {
        // Not owner-only, as a temporary file from Files.createTempFile would leave it.
        Path direct = Files.createFile(dir.resolve("direct.txt"));
        Path out = dir.resolve("out.txt");
        TargetFile.write(out, tmp -> Files.write(tmp, "x".getBytes(StandardCharsets.UTF_8)));
        if (Files.getFileStore(dir).supportsFileAttributeView("posix")) {
            assertEquals(Files.getPosixFilePermissions(direct), Files.getPosixFilePermissions(out));
        }
    }

    @Test
    void writesThroughAHiddenTemporaryFileNamedAfterTheTarget() throws IOException {
        Path target = dir.resolve("a.txt");
        TargetFile.write(target, tmp -> {
            assertEquals(dir, tmp.getParent());
            assertEquals(".a.txt.raja-" + ProcessHandle.current().pid() + ".tmp", tmp.getFileName().toString());
            Files.writeString(tmp, "new", StandardCharsets.UTF_8);
        });
        assertEquals("new", Files.readString(target));
        assertEquals(List.of("a.txt"), names());
    }

    @Test
    void aFailedWriteLeavesTheOldFileAndNoTemporary() throws IOException {
        Path target = dir.resolve("a.txt");
        Files.writeString(target, "old");
        UncheckedIOException e = assertThrows(UncheckedIOException.class, () -> TargetFile.write(target, tmp -> {
            Files.writeString(tmp, "half");
            throw new IOException("disk full");
        }));
        assertTrue(e.getMessage().startsWith("cannot write " + target + ": disk full"), e.getMessage());
        assertEquals("old", Files.readString(target));
        assertEquals(List.of("a.txt"), names());
    }

    @Test
    void aMissingDirectoryIsSaid() {
        Path target = dir.resolve("no/a.txt");
        UncheckedIOException e = assertThrows(UncheckedIOException.class,
                () -> TargetFile.write(target, tmp -> Files.writeString(tmp, "x")));
        assertEquals("cannot write " + target + ": directory " + dir.resolve("no") + " does not exist", e.getMessage());
    }
}
