package org.raja.file;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.AccessDeniedException;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import javax.imageio.IIOException;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The rules of {@link TargetFile}: what each kind of target becomes, the modes, the temporary
 * files and the messages. The cases that need another user than root are in
 * {@code org.raja.cli.OutputFilesCliTest}, which can run the command line as nobody.
 */
class TargetFileTest {
    @TempDir
    Path dir;

    private static final byte[] NEW = "new content".getBytes(StandardCharsets.UTF_8);

    private static void writeNew(Path file) {
        TargetFile.of(file).writeStream(out -> out.write(NEW));
    }

    private List<String> names() throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            return s.map(p -> p.getFileName().toString()).sorted().collect(Collectors.toList());
        }
    }

    private static String mode(Path p) throws IOException {
        return PosixFilePermissions.toString(Files.getPosixFilePermissions(p, LinkOption.NOFOLLOW_LINKS));
    }

    private static boolean root() {
        return "root".equals(System.getProperty("user.name"));
    }

    private String failure(Path file) {
        return assertThrows(UncheckedIOException.class, () -> TargetFile.of(file)).getMessage();
    }

    @Test
    void aNewFileIsCreatedThroughATemporaryFileWithTheUmasksMode() throws IOException {
        Path direct = Files.createFile(dir.resolve("direct"));
        Path out = dir.resolve("out.png");
        TargetFile f = TargetFile.of(out);
        assertEquals(TargetFile.Method.CREATE, f.getMethod());
        assertEquals(List.of("direct"), names(), "checking writes nothing");
        writeNew(out);
        assertArrayEquals(NEW, Files.readAllBytes(out));
        assertEquals(mode(direct), mode(out));
        assertEquals(List.of("direct", "out.png"), names());
    }

    @Test
    void aRegularFileIsReplacedAtomicallyWithTheModeItHad() throws IOException {
        for (String perms : new String[] {"rw-r--r--", "rw-------", "rw-rw-r--", "rwxr-x---"}) {
            Path out = dir.resolve("out.png");
            Files.write(out, "old".getBytes(StandardCharsets.UTF_8));
            Files.setPosixFilePermissions(out, PosixFilePermissions.fromString(perms));
            Object inode = Files.getAttribute(out, "unix:ino");
            assertEquals(TargetFile.Method.REPLACE, TargetFile.of(out).getMethod());
            writeNew(out);
            assertArrayEquals(NEW, Files.readAllBytes(out));
            assertEquals(perms, mode(out), "the mode is kept");
            assertFalse(inode.equals(Files.getAttribute(out, "unix:ino")), "a new file was moved into place");
            Files.delete(out);
        }
    }

    @Test
    void asRootTheOwnerAndGroupOfAReplacedFileAreKept() throws IOException {
        Assumptions.assumeTrue(root(), "only root can give a file to another user");
        Path out = dir.resolve("theirs.png");
        Files.write(out, "old".getBytes(StandardCharsets.UTF_8));
        Files.setAttribute(out, "unix:uid", 65534);
        Files.setAttribute(out, "unix:gid", 65534);
        writeNew(out);
        assertEquals(65534, Files.getAttribute(out, "unix:uid"));
        assertEquals(65534, Files.getAttribute(out, "unix:gid"));
        assertArrayEquals(NEW, Files.readAllBytes(out));
    }

    @Test
    void aSymbolicLinkIsFollowedAndItsTargetWritten() throws IOException {
        Files.createDirectory(dir.resolve("images"));
        Path real = dir.resolve("images").resolve("real.png");
        Files.write(real, "old".getBytes(StandardCharsets.UTF_8));
        Path link = Files.createSymbolicLink(dir.resolve("link.png"), Path.of("images", "real.png"));
        Path chain = Files.createSymbolicLink(dir.resolve("chain.png"), Path.of("link.png"));
        TargetFile f = TargetFile.of(chain);
        assertEquals(real, f.getTarget());
        writeNew(chain);
        assertTrue(Files.isSymbolicLink(link) && Files.isSymbolicLink(chain), "the links stay links");
        assertArrayEquals(NEW, Files.readAllBytes(real));
        // a dangling link creates its target, as the shell's > does
        Path dangling = Files.createSymbolicLink(dir.resolve("dangling.png"), Path.of("images", "new.png"));
        assertEquals(TargetFile.Method.CREATE, TargetFile.of(dangling).getMethod());
        writeNew(dangling);
        assertTrue(Files.isSymbolicLink(dangling));
        assertArrayEquals(NEW, Files.readAllBytes(dir.resolve("images").resolve("new.png")));
        // a loop is refused
        Files.createSymbolicLink(dir.resolve("a"), Path.of("b"));
        Files.createSymbolicLink(dir.resolve("b"), Path.of("a"));
        assertEquals("cannot write " + dir.resolve("a") + ": too many levels of symbolic links", failure(dir.resolve("a")));
    }

    @Test
    void aHardLinkIsKeptByWritingInPlace() throws IOException {
        Path one = dir.resolve("one.png");
        Files.write(one, "old".getBytes(StandardCharsets.UTF_8));
        Path two = Files.createLink(dir.resolve("two.png"), one);
        TargetFile f = TargetFile.of(one);
        assertEquals(TargetFile.Method.IN_PLACE, f.getMethod());
        assertEquals("it has 2 hard links", f.getInPlaceReason());
        writeNew(one);
        assertTrue(Files.isSameFile(one, two), "still one file under two names");
        assertArrayEquals(NEW, Files.readAllBytes(two));
        assertEquals(List.of("one.png", "two.png"), names());
    }

    @Test
    void aFileWithoutWritePermissionIsRefusedEvenForRoot() throws IOException {
        Path out = dir.resolve("keep.png");
        Files.write(out, "precious".getBytes(StandardCharsets.UTF_8));
        Files.setPosixFilePermissions(out, PosixFilePermissions.fromString("r--r--r--"));
        assertEquals("cannot write " + out + ": the file is not writable (mode 444): make it writable or remove it to "
                + "replace it", failure(out));
        UncheckedIOException e = assertThrows(UncheckedIOException.class, () -> writeNew(out));
        assertTrue(e.getMessage().contains("not writable"), e.getMessage());
        assertEquals("precious", Files.readString(out));
        assertEquals("r--r--r--", mode(out));
    }

    @Test
    void whatCannotBeWrittenIsRefusedWithTheReason() throws IOException {
        Path sub = Files.createDirectory(dir.resolve("sub"));
        assertEquals("cannot write " + sub + ": is a directory", failure(sub));
        assertEquals("cannot write /: is a directory", failure(Path.of("/")));
        assertEquals("cannot write '': the file name is empty", failure(Path.of("")));
        Path missing = dir.resolve("no").resolve("x.png");
        assertEquals("cannot write " + missing + ": directory " + dir.resolve("no") + " does not exist", failure(missing));
        Path plain = Files.write(dir.resolve("plain.txt"), NEW);
        assertEquals("cannot write " + plain.resolve("x.png") + ": not a directory", failure(plain.resolve("x.png")));
        Path tooLong = dir.resolve("x".repeat(252) + ".png");
        assertEquals("cannot write " + tooLong + ": file name too long", failure(tooLong));
        assertEquals(List.of("plain.txt", "sub"), names(), "nothing is left behind");
    }

    @Test
    void namesUpToTheLimitAreWrittenThoughTheTemporaryNameIsLonger() throws IOException {
        for (int n : new int[] {200, 225, 240, 251}) {
            Path out = dir.resolve("x".repeat(n) + ".png"); // up to 255 bytes
            writeNew(out);
            assertArrayEquals(NEW, Files.readAllBytes(out));
            writeNew(out); // and replaced
            Files.delete(out);
        }
        assertEquals(List.of(), names());
    }

    @Test
    void temporaryNamesAreShortAndRecognisable() {
        assertEquals(".out.png.raja-4242.tmp", TargetFile.temporaryName("out.png", 4242, 0));
        assertEquals(".out.png.raja-4242-2.tmp", TargetFile.temporaryName("out.png", 4242, 2));
        for (String name : new String[] {"x".repeat(255), "é".repeat(127), "x".repeat(230) + ".png"}) {
            String t = TargetFile.temporaryName(name, 4194304, 12);
            assertTrue(t.getBytes(StandardCharsets.UTF_8).length <= 255, t);
            assertTrue(t.startsWith("." + name.substring(0, 100)), t);
            assertTrue(t.endsWith(".raja-4194304-12.tmp"), t);
            assertFalse(t.contains("\uFFFD"), "no character is cut in two: " + t);
        }
        assertFalse(TargetFile.temporaryName("a".repeat(255), 1, 0).equals(TargetFile.temporaryName("a".repeat(254) + "b",
                1, 0)), "shortened names of different targets differ");
    }

    /** A process that has ended: its id is free (and not reused this soon). */
    private static long deadPid() throws Exception {
        Process p = new ProcessBuilder("true").start();
        assertTrue(p.waitFor(30, TimeUnit.SECONDS));
        assertFalse(ProcessHandle.of(p.pid()).map(ProcessHandle::isAlive).orElse(false));
        return p.pid();
    }

    @Test
    void aLaterWriteRemovesTheTemporaryFilesOfProcessesThatHaveEnded() throws Exception {
        long dead = deadPid();
        long self = ProcessHandle.current().pid();
        long init = ProcessHandle.current().parent().map(ProcessHandle::pid).orElse(1L); // alive
        String[] stale = {".out.png.raja-" + dead + ".tmp", ".other.png.raja-" + dead + "-3.tmp",
            ".out.png." + dead + ".8765432109876.tmp"}; // the last one as earlier versions named them
        String[] kept = {".out.png.raja-" + init + ".tmp", ".out.png.raja-" + self + "-7.tmp",
            ".other.png." + dead + ".123.tmp", "notes.tmp", ".out.png.raja-x.tmp"};
        for (String n : stale) {
            Files.write(dir.resolve(n), NEW);
        }
        for (String n : kept) {
            Files.write(dir.resolve(n), NEW);
        }
        writeNew(dir.resolve("out.png"));
        for (String n : stale) {
            assertFalse(Files.exists(dir.resolve(n)), n + " is removed");
        }
        for (String n : kept) {
            assertTrue(Files.exists(dir.resolve(n)), n + " is kept: its process is alive, or it is not Raja's");
        }
    }

    @Test
    void aFailedWriteSaysTheOperatingSystemsReasonAndLeavesTheOldFile() throws IOException {
        Path out = dir.resolve("out.png");
        Files.write(out, "old".getBytes(StandardCharsets.UTF_8));
        // ImageIO's PNG writer wraps the error of its stream so
        UncheckedIOException e = assertThrows(UncheckedIOException.class, () -> TargetFile.of(out).writeStream(o -> {
            o.write(NEW);
            o.flush();
            throw new IIOException("I/O error writing PNG file!", new IOException("No space left on device"));
        }));
        assertEquals("cannot write " + out + ": no space left on device", e.getMessage());
        assertEquals("old", Files.readString(out));
        assertEquals(List.of("out.png"), names(), "no temporary file is left");
    }

    @Test
    void aFullDeviceSaysSo() {
        Path full = Path.of("/dev/full");
        Assumptions.assumeTrue(Files.exists(full), "no /dev/full here");
        TargetFile f = TargetFile.of(full);
        assertEquals(TargetFile.Method.STREAM, f.getMethod());
        UncheckedIOException e = assertThrows(UncheckedIOException.class, () -> writeNew(full));
        assertEquals("cannot write /dev/full: no space left on device", e.getMessage());
        assertFalse(Files.isRegularFile(full), "it is still a device");
    }

    @Test
    void reasonsAreTheOperatingSystemsWords() {
        assertEquals("permission denied", FileErrors.reason(new AccessDeniedException("/x/y")));
        assertEquals("no such file or directory", FileErrors.reason(new NoSuchFileException("/x/y")));
        assertEquals("file name too long", FileErrors.reason(new FileSystemException("/x", null, "File name too long")));
        assertEquals("no space left on device", FileErrors.reason(new UncheckedIOException(
                new IIOException("I/O error writing PNG file!", new IOException("No space left on device")))));
        assertEquals("invalid pixel stride", FileErrors.reason(
                new IIOException("Caught exception during read: ", new IllegalArgumentException("Invalid pixel stride"))));
        assertEquals("unexpected end of file", FileErrors.reason(new java.io.EOFException()));
        assertEquals("I/O error", FileErrors.reason(new IOException("I/O error")));
    }

    @Test
    void aFifoIsWrittenThroughAndStaysAFifo() throws Exception {
        Path p = Fifo.make(dir.resolve("pipe"));
        assertEquals(TargetFile.Method.STREAM, TargetFile.of(p).getMethod());
        try (FileChannel ch = FileChannel.open(p, StandardOpenOption.READ, StandardOpenOption.WRITE)) {
            writeNew(p);
            assertArrayEquals(NEW, Fifo.read(ch, NEW.length));
        }
        assertEquals(010000, (Integer) Files.getAttribute(p, "unix:mode") & 0170000, "still a FIFO");
        assertEquals(List.of("pipe"), names());
    }

    @Test
    void asRootADeviceIsWrittenThroughAndStaysADevice() throws Exception {
        Assumptions.assumeTrue(root(), "only root can make a device node");
        Path dev = dir.resolve("null");
        Process mk = new ProcessBuilder("mknod", "-m", "666", dev.toString(), "c", "1", "3").inheritIO().start();
        Assumptions.assumeTrue(mk.waitFor(30, TimeUnit.SECONDS) && mk.exitValue() == 0, "mknod failed (no CAP_MKNOD?)");
        assertEquals(TargetFile.Method.STREAM, TargetFile.of(dev).getMethod());
        writeNew(dev);
        int mode = (Integer) Files.getAttribute(dev, "unix:mode");
        assertEquals(020000, mode & 0170000, "still a character device");
        assertEquals(0, Files.size(dev), "a null device, not a file of 11 bytes");
        assertEquals(List.of("null"), names());
    }

    /**
     * Issue 24, item 9: {@code -o /proc/self/oom_score_adj} was accepted (a regular file,
     * written in place) and failed after the render with "invalid argument". The files of the
     * kernel's file systems are refused when checked, and so are new files in their directories.
     */
    @Test
    void theKernelsFilesAreRefused() throws IOException {
        Path adj = Path.of("/proc/self/oom_score_adj");
        Assumptions.assumeTrue(Files.isRegularFile(adj), "no /proc here");
        assertEquals("cannot write /proc/self/oom_score_adj: is a file of the kernel's proc file system (a setting or "
                + "a report of the kernel, not a file to hold an image)", failure(adj));
        assertEquals("cannot write /proc/self/x.png: /proc/self is a directory of the kernel's proc file system, which "
                + "holds no images", failure(Path.of("/proc/self/x.png")));
        Path link = Files.createSymbolicLink(dir.resolve("adj.png"), adj);
        assertTrue(failure(link).endsWith(": is a file of the kernel's proc file system (a setting or a report of the "
                + "kernel, not a file to hold an image)"), "through a link too");
        Path sys = null;
        if (Files.isDirectory(Path.of("/sys/kernel"))) {
            try (Stream<Path> s = Files.list(Path.of("/sys/kernel"))) {
                sys = s.filter(Files::isRegularFile).findFirst().orElse(null);
            }
        }
        if (sys != null) {
            assertEquals("cannot write " + sys + ": is a file of the kernel's sysfs file system (a setting or a report "
                    + "of the kernel, not a file to hold an image)", failure(sys));
        }
        // the descriptors of the process stay writable: /dev/stdout is a link into /proc
        assertEquals(TargetFile.Method.STREAM, TargetFile.of(Path.of("/dev/stdout")).getMethod());
        assertEquals(List.of("adj.png"), names());
    }

    /** A block device (a disk) is refused: a PNG written over it destroys its file system. */
    @Test
    void asRootABlockDeviceIsRefused() throws Exception {
        Assumptions.assumeTrue(root(), "only root can make a device node");
        // a major number no driver has (/proc/devices), so that even a bug could write nothing
        List<String> devices = Files.readAllLines(Path.of("/proc/devices"));
        int major = java.util.stream.IntStream.rangeClosed(240, 254)
                .filter(m -> devices.stream().noneMatch(l -> l.trim().startsWith(m + " "))).findFirst().orElse(-1);
        Assumptions.assumeTrue(major > 0, "no free block major number");
        Path dev = dir.resolve("disk");
        Process mk = new ProcessBuilder("mknod", "-m", "666", dev.toString(), "b", Integer.toString(major), "0")
                .inheritIO().start();
        Assumptions.assumeTrue(mk.waitFor(30, TimeUnit.SECONDS) && mk.exitValue() == 0, "mknod failed (no CAP_MKNOD?)");
        assertEquals("cannot write " + dev + ": is a block device: an image written over it would destroy what the "
                + "disk holds (to mean it: -o - > DEVICE)", failure(dev));
        assertEquals(060000, (Integer) Files.getAttribute(dev, "unix:mode") & 0170000, "still a block device");
    }

    // ------------------------------------------------------------------ files to spare (a command's inputs)

    private static final byte[] SCENE = "the scene".getBytes(StandardCharsets.UTF_8);

    /** scenes/ng.raj, an empty directory other/, and dlink -> other. */
    private Path sceneAndLink() throws IOException {
        Files.createDirectory(dir.resolve("scenes"));
        Files.createDirectory(dir.resolve("other"));
        Files.createSymbolicLink(dir.resolve("dlink"), Path.of("other"));
        return Files.write(dir.resolve("scenes").resolve("ng.raj"), SCENE);
    }

    /** Points dlink at another directory at once, as {@code ln -sfn D dlink.new && mv -T dlink.new dlink}. */
    private void switchLink(String to) throws IOException {
        Path fresh = Files.createSymbolicLink(dir.resolve("dlink.new"), Path.of(to));
        Files.move(fresh, dir.resolve("dlink"), java.nio.file.StandardCopyOption.REPLACE_EXISTING,
                java.nio.file.StandardCopyOption.ATOMIC_MOVE);
    }

    private List<String> allNames() throws IOException {
        try (Stream<Path> s = Files.walk(dir)) {
            return s.filter(p -> !p.equals(dir)).map(p -> dir.relativize(p).toString()).sorted()
                    .collect(Collectors.toList());
        }
    }

    @Test
    void aFileToSpareIsRefusedWhenCheckedWhateverItsName() throws IOException {
        Path scene = sceneAndLink();
        Path hard = Files.createLink(dir.resolve("other").resolve("hard.png"), scene);
        Path soft = Files.createSymbolicLink(dir.resolve("soft.png"), Path.of("scenes", "ng.raj"));
        switchLink("scenes");
        for (Path name : List.of(scene, hard, soft, dir.resolve("dlink").resolve("ng.raj"),
                dir.resolve("other").resolve("..").resolve("scenes").resolve("ng.raj"))) {
            ProtectedFileException e = assertThrows(ProtectedFileException.class,
                    () -> TargetFile.of(name, List.of(scene)), name::toString);
            assertEquals("cannot write " + name + ": it is " + scene + ", which must not be written over", e.getMessage());
            assertEquals(scene, e.getSpared());
            assertFalse(e.isWhileWriting());
        }
        assertEquals(TargetFile.Method.CREATE, TargetFile.of(dir.resolve("x.png"), List.of(scene, dir.resolve("gone")))
                .getMethod(), "another file is written; a missing input is no obstacle");
        assertArrayEquals(SCENE, Files.readAllBytes(scene));
    }

    /**
     * The repro of issue 24 (item 7) without a render: checked through a directory link that led
     * elsewhere, the link switched to the scene's directory, then written. Before, the scene
     * was replaced: the check was by name, once, before the render.
     */
    @Test
    void aDirectoryLinkSwitchedAfterTheCheckCannotWriteOverTheFileToSpare() throws IOException {
        Path scene = sceneAndLink();
        Path out = dir.resolve("dlink").resolve("ng.raj");
        TargetFile f = TargetFile.of(out, List.of(scene));
        assertEquals(TargetFile.Method.CREATE, f.getMethod(), "dlink/ng.raj does not exist yet");
        switchLink("scenes");
        ProtectedFileException e = assertThrows(ProtectedFileException.class, () -> f.writeStream(o -> o.write(NEW)));
        assertTrue(e.isWhileWriting());
        assertEquals("cannot write " + out + ": it is " + scene + ", which must not be written over (it was not "
                + "when checked: a link or a name changed since); nothing was written", e.getMessage());
        assertArrayEquals(SCENE, Files.readAllBytes(scene), "the scene is intact");
        assertEquals(List.of("dlink", "other", "scenes", "scenes/ng.raj"), allNames(), "no temporary file left");
    }

    /**
     * The link switched while the content is written (after the check at write time): the
     * rename goes into the directory the temporary file was made in, the real one, so the file
     * lands where the name led when the write began, and the scene is intact.
     */
    @Test
    void aDirectoryLinkSwitchedDuringTheWriteCannotRedirectTheRename() throws IOException {
        Path scene = sceneAndLink();
        Path out = dir.resolve("dlink").resolve("ng.raj");
        TargetFile f = TargetFile.of(out, List.of(scene));
        f.write(tmp -> {
            Files.write(tmp, NEW);
            switchLink("scenes");
        });
        assertArrayEquals(SCENE, Files.readAllBytes(scene), "the scene is intact");
        assertArrayEquals(NEW, Files.readAllBytes(dir.resolve("other").resolve("ng.raj")));
        assertEquals(List.of("dlink", "other", "other/ng.raj", "scenes", "scenes/ng.raj"), allNames());
    }

    /**
     * The input itself moved under the target's name during the write: the identity is checked
     * again just before the rename, which would have replaced it.
     */
    @Test
    void theIdentityIsCheckedAgainJustBeforeTheRename() throws IOException {
        Path scene = sceneAndLink();
        Path out = dir.resolve("other").resolve("ng.raj");
        TargetFile f = TargetFile.of(out, List.of(scene));
        ProtectedFileException e = assertThrows(ProtectedFileException.class, () -> f.write(tmp -> {
            Files.write(tmp, NEW);
            Files.move(scene, out);
        }));
        assertTrue(e.isWhileWriting());
        assertArrayEquals(SCENE, Files.readAllBytes(out), "the scene, under its new name, is intact");
        assertEquals(List.of("dlink", "other", "other/ng.raj", "scenes"), allNames(), "no temporary file left");
    }

    /** A name that becomes a hard link of the input after the check is not written in place into it. */
    @Test
    void aTargetThatBecameAHardLinkOfTheInputIsNotWrittenInPlace() throws IOException {
        Path scene = sceneAndLink();
        Path out = Files.write(dir.resolve("other").resolve("out.png"), "old".getBytes(StandardCharsets.UTF_8));
        Files.createLink(dir.resolve("other").resolve("out2.png"), out);
        TargetFile f = TargetFile.of(out, List.of(scene));
        assertEquals(TargetFile.Method.IN_PLACE, f.getMethod());
        Files.delete(out);
        Files.createLink(out, scene);
        assertThrows(ProtectedFileException.class, () -> f.writeStream(o -> o.write(NEW)));
        assertArrayEquals(SCENE, Files.readAllBytes(scene));
    }
}
