package org.raja.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import java.io.RandomAccessFile;
import java.nio.file.Path;
import java.util.Arrays;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Files far larger than a scene: the streaming reader fails at the first error with a positioned
 * message, holding only its window of the text, and never gives advice (more heap) that cannot
 * help. The large files are sparse, or streams made up as they are read, so that the tests take
 * no disk.
 */
@Tag("slow")
class LargeFileTest {

    /** A sparse file of {@code size} zero bytes. */
    private static Path zeros(Path dir, String name, long size) throws IOException {
        Path f = dir.resolve(name);
        try (RandomAccessFile r = new RandomAccessFile(f.toFile(), "rw")) {
            r.setLength(size);
        }
        return f;
    }

    @Test
    void fifteenHundredMegabytesOfNulBytesFailAtTheFirstByte(@TempDir Path dir) throws IOException {
        Path f = zeros(dir, "nul.raj", 1536L << 20);
        SceneException e = assertThrows(SceneException.class, () -> SceneReader.standard().read(f));
        assertEquals(f + ":1:1: unexpected character U+0000", e.getMessage());
    }

    @Test
    void aFileNoArrayCanHoldIsNeverReadWhole(@TempDir Path dir) throws IOException {
        // 3 GB: the streaming reader reports its own first error; the tree parser refuses to
        // read it whole (Java arrays stop short of 2 GB), where it ran out of memory and the
        // command line advised raising -Xmx.
        Path f = zeros(dir, "three.raj", 3L << 30);
        SceneException streamed = assertThrows(SceneException.class, () -> SceneReader.standard().read(f));
        assertEquals(f + ":1:1: unexpected character U+0000", streamed.getMessage());
        SceneException tree = assertThrows(SceneException.class, () -> SceneParser.parse(f));
        assertEquals(f + ": cannot read file: too large to parse as a tree (3221225472 bytes, more than 2147483639);"
                + " SceneReader.read(Path) streams it", tree.getMessage());
    }

    /** {@code size} bytes of {@code fill}, made as they are read. */
    private static InputStream repeated(long size, byte fill) {
        return new InputStream() {
            private long left = size;

            @Override
            public int read() {
                if (left == 0) {
                    return -1;
                }
                left--;
                return fill;
            }

            @Override
            public int read(byte[] b, int off, int len) {
                if (left == 0) {
                    return -1;
                }
                int n = (int) Math.min(len, left);
                Arrays.fill(b, off, off + n, fill);
                left -= n;
                return n;
            }
        };
    }

    @Test
    void aLineLongerThanPositionsCanCountIsAPositionedError() {
        // 2^31 + 2^20 blanks on one line: the column would pass Integer.MAX_VALUE (it went
        // negative: "negative line or column", exit 1). The lexer stops while the position is
        // still right.
        SceneException e = assertThrows(SceneException.class, () -> SceneParser.parse(repeated((1L << 31) + (1 << 20),
                (byte) ' '), "long.raj", SceneParser.Options.DEFAULTS));
        assertEquals(1, e.getLine());
        assertTrue(e.getColumn() > Integer.MAX_VALUE - (1 << 18), e::getMessage);
        assertTrue(e.getDetail().startsWith("file too large: its lines or columns pass "), e::getMessage);
    }

    @Test
    void aGigabyteOfBlanksEndsWithThePositionOfTheEnd() {
        SceneException e = assertThrows(SceneException.class, () -> SceneParser.parse(repeated(1L << 30, (byte) ' '),
                "blank.raj", SceneParser.Options.DEFAULTS));
        assertEquals("blank.raj:1:1073741825: expected a value (number, object, @label, list or graph), found end"
                + " of file", e.getMessage());
    }
}
