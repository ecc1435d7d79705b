package org.raja.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.raja.cli.MainTest.Run;
import org.raja.tile.Tile;

/**
 * The output files of the command line (docs/reliability.md, "Output files"): checked before
 * the render, replaced atomically with their mode, links and devices kept, standard output,
 * temporary files, and the errors of a careless or hostile user: {@code @file} arguments,
 * file names under {@code LC_ALL=C}, a full disk, an exact render that would never end.
 */
@Tag("slow")
class OutputFilesCliTest {
    private static final Path SCENE = Path.of("scenes", "nested-glass.raj").toAbsolutePath();

    @TempDir
    Path dir;

    private static Run render(Path out, String... more) {
        List<String> args = new ArrayList<>(List.of("render", SCENE.toString(), "-r", "8x6", "-q", "-o", out.toString()));
        args.addAll(List.of(more));
        return MainTest.run(args.toArray(new String[0]));
    }

    private static void assertUsage(Run r, String message) {
        assertEquals(Main.USAGE, r.code(), r::toString);
        assertEquals("raja: " + message, r.err().strip(), r::toString);
        r.assertNoStackTrace();
    }

    private List<String> names() throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            return s.map(p -> p.getFileName().toString()).sorted().collect(Collectors.toList());
        }
    }

    private static String mode(Path p) throws IOException {
        return PosixFilePermissions.toString(Files.getPosixFilePermissions(p, LinkOption.NOFOLLOW_LINKS));
    }

    private static BufferedImage png(byte[] bytes) throws IOException {
        BufferedImage im = ImageIO.read(new ByteArrayInputStream(bytes));
        assertNotNull(im, "not a PNG");
        return im;
    }

    // ------------------------------------------------------------------ checked before the render

    @Test
    void aTargetThatCannotBeWrittenIsAUsageErrorBeforeTheSceneIsEvenRead() throws IOException {
        // the scene does not exist: an output checked after reading it would report the scene
        String missingScene = dir.resolve("missing.raj").toString();
        Path plain = Files.writeString(dir.resolve("plain.txt"), "text");
        Path images = Files.createDirectory(dir.resolve("images"));
        String tooLong = dir.resolve("x".repeat(256) + ".png").toString();
        String[][] cases = {
            {dir.resolve("no/such/x.png").toString(), "directory " + dir.resolve("no/such") + " does not exist"},
            {images.toString(), "is a directory"},
            {"/", "is a directory"},
            {"", "the file name is empty"},
            {tooLong, "file name too long"},
            {plain.resolve("x.png").toString(), "not a directory"},
            {dir.resolve("new.png") + "/", "not a directory (the name ends with '/')"},
            {"/proc/self/oom_score_adj", "is a file of the kernel's proc file system (a setting or a report of the "
                + "kernel, not a file to hold an image)"},
        };
        for (String[] c : cases) {
            Run r = MainTest.run("render", missingScene, "-q", "-o", c[0]);
            assertUsage(r, "cannot write " + (c[0].isEmpty() ? "''" : c[0]) + ": " + c[1]);
        }
        assertEquals(List.of("images", "plain.txt"), names(), "nothing is created, no temporary file either");
        assertEquals(List.of(), Files.list(images).toList());
    }

    @Test
    void namesOfUpTo255BytesAreWrittenThoughTheTemporaryNameAddsToThem() throws IOException {
        for (int n : new int[] {221, 235, 251}) { // with ".png": 225, 239, 255 bytes
            Path out = dir.resolve("n".repeat(n) + ".png");
            Run r = render(out);
            assertEquals(0, r.code(), r::toString);
            assertEquals(8, png(Files.readAllBytes(out)).getWidth());
            assertEquals(0, render(out).code(), "and rendered over");
        }
        assertEquals(3, names().size(), names()::toString);
    }

    // ------------------------------------------------------------------ what the target is

    @Test
    void aReRenderKeepsTheModeOfTheFileForRenderPfmAndMerge() throws IOException {
        Path png = dir.resolve("a.png");
        Path pfm = dir.resolve("a.pfm");
        Path merged = dir.resolve("m.png");
        Path t0 = dir.resolve("t0.png");
        Path t1 = dir.resolve("t1.png");
        assertEquals(0, render(t0, "--tile", "0/2").code());
        assertEquals(0, render(t1, "--tile", "1/2").code());
        for (String perms : new String[] {"rw-r--r--", "rw-r-----", "rw-rw-rw-"}) {
            for (Path p : new Path[] {png, pfm, merged}) {
                Files.writeString(p, "old");
                Files.setPosixFilePermissions(p, PosixFilePermissions.fromString(perms));
            }
            assertEquals(0, render(png).code());
            assertEquals(0, render(pfm).code());
            Run m = MainTest.run("merge", merged.toString(), t0.toString(), t1.toString());
            assertEquals(0, m.code(), m::toString);
            for (Path p : new Path[] {png, pfm, merged}) {
                assertEquals(perms, mode(p), p + " keeps its mode");
                assertFalse(Files.readString(p, StandardCharsets.ISO_8859_1).equals("old"), p + " is rewritten");
            }
        }
    }

    @Test
    void newFilesGetTheUmasksModeNotOwnerOnly() throws IOException {
        Path direct = Files.createFile(dir.resolve("direct"));
        for (String name : new String[] {"n.png", "n.pfm"}) {
            assertEquals(0, render(dir.resolve(name)).code());
            assertEquals(mode(direct), mode(dir.resolve(name)), name);
        }
    }

    @Test
    void aSymbolicLinksTargetIsWrittenAndAHardLinkKept() throws IOException {
        Path real = Files.writeString(dir.resolve("real.png"), "old");
        Path link = Files.createSymbolicLink(dir.resolve("link.png"), Path.of("real.png"));
        assertEquals(0, render(link).code());
        assertTrue(Files.isSymbolicLink(link), "the link is not replaced");
        assertEquals(8, png(Files.readAllBytes(real)).getWidth());

        Path one = Files.writeString(dir.resolve("one.png"), "old");
        Path two = Files.createLink(dir.resolve("two.png"), one);
        assertEquals(0, render(one).code());
        assertTrue(Files.isSameFile(one, two), "the hard link is kept");
        assertEquals(8, png(Files.readAllBytes(two)).getWidth());
    }

    @Test
    void aReadOnlyFileInAWritableDirectoryIsRefusedNotReplaced() throws IOException {
        Path out = Files.writeString(dir.resolve("keep.png"), "precious");
        Files.setPosixFilePermissions(out, PosixFilePermissions.fromString("r--r--r--"));
        assertUsage(render(out), "cannot write " + out + ": the file is not writable (mode 444): make it writable or "
                + "remove it to replace it");
        assertEquals("precious", Files.readString(out));
        assertEquals(List.of("keep.png"), names());
    }

    @Test
    void dashIsStandardOutput() throws IOException {
        Path file = dir.resolve("f.png");
        assertEquals(0, render(file).code());
        MainTest.RawRun r = MainTest.runRaw("render", SCENE.toString(), "-r", "8x6", "-q", "-o", "-");
        assertEquals(0, r.code(), r.err());
        assertArrayEquals(Files.readAllBytes(file), r.out(), "the PNG of the file, on standard output");
        assertFalse(Files.exists(Path.of("-")), "no file named -");
        MainTest.RawRun pfm = MainTest.runRaw("render", SCENE.toString(), "-r", "8x6", "-q", "--format", "pfm", "-o", "-");
        assertEquals(0, pfm.code(), pfm.err());
        assertEquals("PF\n8 6\n-1.0\n", new String(pfm.out(), 0, 12, StandardCharsets.US_ASCII));
        assertEquals(12 + 8 * 6 * 12, pfm.out().length);
    }

    /** In a new JVM, its standard output redirected to a file: /dev/stdout writes into that file, in place. */
    @Test
    void devStdoutIsWrittenThroughToWhatItIsOpenOn() throws Exception {
        Path file = dir.resolve("f.png");
        assertEquals(0, render(file).code());
        Path redirected = Files.writeString(dir.resolve("redirected.png"), "x".repeat(1000));
        Object inode = Files.getAttribute(redirected, "unix:ino");
        Process p = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-XX:-UsePerfData", "-cp", System.getProperty("java.class.path"), Main.class.getName(), "render",
                SCENE.toString(), "-r", "8x6", "-q", "-o", "/dev/stdout").redirectOutput(redirected.toFile()).start();
        String err = new String(p.getErrorStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(p.waitFor(60, TimeUnit.SECONDS));
        assertEquals(0, p.exitValue(), err);
        assertArrayEquals(Files.readAllBytes(file), Files.readAllBytes(redirected));
        assertEquals(inode, Files.getAttribute(redirected, "unix:ino"), "the file the shell opened, not a new one");
        assertEquals(List.of("f.png", "redirected.png"), names());
    }

    @Test
    void aFifoIsWrittenThrough() throws Exception {
        Path fifo = org.raja.file.Fifo.make(dir.resolve("pipe"));
        Path file = dir.resolve("f.png");
        assertEquals(0, render(file).code());
        byte[] expected = Files.readAllBytes(file);
        try (FileChannel ch = FileChannel.open(fifo, StandardOpenOption.READ, StandardOpenOption.WRITE)) {
            Run r = render(fifo); // a PNG of 8x6 pixels fits the pipe's buffer
            assertEquals(0, r.code(), r::toString);
            assertArrayEquals(expected, org.raja.file.Fifo.read(ch, expected.length));
        }
        assertEquals(010000, (Integer) Files.getAttribute(fifo, "unix:mode") & 0170000, "still a FIFO");
    }

    @Test
    void asRootANullDeviceStaysADevice() throws Exception {
        Assumptions.assumeTrue(Unprivileged.root(), "only root can make a device node (and replace /dev/null)");
        // a device node of our own rather than the machine's /dev/null, which a bug would destroy
        Path dev = dir.resolve("null");
        Process mk = new ProcessBuilder("mknod", "-m", "666", dev.toString(), "c", "1", "3").inheritIO().start();
        Assumptions.assumeTrue(mk.waitFor(30, TimeUnit.SECONDS) && mk.exitValue() == 0, "mknod failed (no CAP_MKNOD?)");
        for (String format : new String[] {"png", "png16", "pfm"}) {
            Run r = render(dev, "--format", format);
            assertEquals(0, r.code(), r::toString);
            assertEquals(020000, (Integer) Files.getAttribute(dev, "unix:mode") & 0170000, "still a character device");
        }
        assertEquals(List.of("null"), names());
    }

    @Test
    void aFullDeviceSaysNoSpaceLeftAndExitsOne() {
        Path full = Path.of("/dev/full");
        Assumptions.assumeTrue(Files.isWritable(full), "no writable /dev/full here");
        Run r = render(full);
        assertEquals(Main.FAILURE, r.code(), r::toString);
        assertEquals("raja: cannot write /dev/full: no space left on device", r.err().strip(), r::toString);
        r.assertNoStackTrace();
    }

    /**
     * A full file system, a tmpfs of 64 KB filled up, in a mount namespace of its own (root
     * only): the PNG cannot be written, the message says why, the old file is intact and no
     * temporary file is left.
     */
    @Test
    void aFullDiskSaysNoSpaceLeftAndLeavesTheOldFile() throws Exception {
        Assumptions.assumeTrue(Unprivileged.root(), "mounting a small file system needs root");
        Path unshare = Path.of("/usr/bin/unshare");
        Assumptions.assumeTrue(Files.isExecutable(unshare), "no unshare here");
        Path mnt = Files.createDirectory(dir.resolve("small"));
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        String script = "mount -t tmpfs -o size=64k tmpfs \"$1\" || exit 99; printf old > \"$1/x.png\"; "
                + "head -c 1000000 /dev/zero > \"$1/fill\" 2>/dev/null; "
                + "\"$2\" -XX:-UsePerfData -cp \"$3\" " + Main.class.getName() + " render \"$4\" -r 64x48 -q -o \"$1/x.png\"; "
                + "echo \"rc=$?\"; cat \"$1/x.png\"; echo; ls -A \"$1\"";
        Process p = new ProcessBuilder(unshare.toString(), "--mount", "sh", "-c", script, "sh", mnt.toString(), java,
                System.getProperty("java.class.path"), SCENE.toString()).start();
        String err = new String(p.getErrorStream().readAllBytes(), StandardCharsets.UTF_8);
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(p.waitFor(120, TimeUnit.SECONDS));
        Assumptions.assumeTrue(p.exitValue() != 99 && !err.contains("unshare:"), () -> "cannot mount a tmpfs: " + err);
        assertEquals("raja: cannot write " + mnt.resolve("x.png") + ": no space left on device", err.strip(), out);
        assertEquals(List.of("rc=1", "old", "fill", "x.png"), out.lines().toList(), "the old file, no temporary file");
    }

    /**
     * Issue 24, item 7 (repro 05-symlink-dir-swap): {@code -o dlink/ng.raj} with dlink switched
     * to the scene's directory during the render. Before, the check ran by name before the
     * render only: exit 0, and the scene was now a PNG. The switch is made once a render thread
     * runs (after the check, before the write).
     */
    @Test
    void aDirectoryLinkSwitchedDuringTheRenderCannotWriteOverTheScene() throws Exception {
        Path scenes = Files.createDirectory(dir.resolve("scenes"));
        Files.createDirectory(dir.resolve("other"));
        Path scene = Files.copy(SCENE, scenes.resolve("ng.raj"));
        byte[] text = Files.readAllBytes(scene);
        Path dlink = Files.createSymbolicLink(dir.resolve("dlink"), Path.of("other"));
        Path out = dlink.resolve("ng.raj");
        java.util.concurrent.CompletableFuture<Run> run = java.util.concurrent.CompletableFuture.supplyAsync(
                () -> MainTest.run("render", scene.toString(), "-r", "128x96", "-q", "-o", out.toString()));
        boolean switched = false;
        while (!run.isDone() && !switched) {
            if (Thread.getAllStackTraces().keySet().stream().anyMatch(t -> t.getName().startsWith("raja-render-"))) {
                Path fresh = Files.createSymbolicLink(dir.resolve("dlink.new"), Path.of("scenes"));
                Files.move(fresh, dlink, java.nio.file.StandardCopyOption.REPLACE_EXISTING,
                        java.nio.file.StandardCopyOption.ATOMIC_MOVE);
                switched = !run.isDone();
            }
            Thread.sleep(1);
        }
        Run r = run.get(120, TimeUnit.SECONDS);
        Assumptions.assumeTrue(switched, "the render ended before the link could be switched");
        assertEquals(Main.FAILURE, r.code(), r::toString);
        assertEquals("raja: refusing to write the image over the scene file " + scene + ": " + out + " has come to "
                + "name it since it was checked; nothing was written", r.err().strip(), r::toString);
        r.assertNoStackTrace();
        assertArrayEquals(text, Files.readAllBytes(scene), "the scene is intact");
        try (Stream<Path> s = Files.list(scenes)) {
            assertEquals(List.of("ng.raj"), s.map(p -> p.getFileName().toString()).toList(), "no temporary file");
        }
        // and before the render, by identity as well: the link now leads to the scene
        assertUsage(MainTest.run("render", scene.toString(), "-r", "8x6", "-q", "-o", out.toString()),
                "refusing to write the image over the scene file " + scene);
        assertArrayEquals(text, Files.readAllBytes(scene));
    }

    // ------------------------------------------------------------------ permissions (as an unprivileged user)

    @Test
    void aReadOnlyDirectorySaysPermissionDenied() throws Exception {
        Unprivileged.open(dir, "rwxr-xr-x");
        Path ro = Unprivileged.open(Files.createDirectory(dir.resolve("ro")), "r-xr-xr-x");
        Path out = ro.resolve("x.png");
        // a copy: nobody may not reach the checkout's scene (a clone in root's home, mode 700)
        Run r = Unprivileged.run(dir, "render", Unprivileged.readable(SCENE).toString(), "-r", "8x6", "-q", "-o",
                out.toString());
        assertUsage(r, "cannot write " + out + ": permission denied (creating a file in " + ro + ")");
        assertFalse(Files.exists(out));
    }

    @Test
    void aWritableFileInAnUnwritableDirectoryIsWrittenInPlaceAsTheShellWould() throws Exception {
        Unprivileged.open(dir, "rwxr-xr-x");
        Path locked = Files.createDirectory(dir.resolve("locked"));
        Path out = Files.writeString(locked.resolve("x.png"), "old");
        Files.setPosixFilePermissions(out, PosixFilePermissions.fromString("rw-rw-rw-"));
        Unprivileged.open(locked, "r-xr-xr-x");
        Run r = Unprivileged.run(dir, "render", Unprivileged.readable(SCENE).toString(), "-r", "8x6", "-q", "-o",
                out.toString());
        assertEquals(0, r.code(), r::toString);
        assertEquals(8, png(Files.readAllBytes(out)).getWidth());
        assertEquals("rw-rw-rw-", mode(out));
        assertEquals(List.of("x.png"), Files.list(locked).map(p -> p.getFileName().toString()).toList());
    }

    // ------------------------------------------------------------------ temporary files

    @Test
    void aLaterRunRemovesTheTemporaryFilesOfAKilledOne() throws Exception {
        Process gone = new ProcessBuilder("true").start();
        assertTrue(gone.waitFor(30, TimeUnit.SECONDS));
        Path stale = Files.writeString(dir.resolve(".x.png.raja-" + gone.pid() + ".tmp"), "half an image");
        Path legacy = Files.writeString(dir.resolve(".x.png." + gone.pid() + ".4858165760148991563.tmp"), "half");
        assertEquals(0, render(dir.resolve("x.png")).code());
        assertFalse(Files.exists(stale), "removed: its process has ended (kill -9)");
        assertFalse(Files.exists(legacy), "and the name of earlier versions too");
        assertEquals(List.of("x.png"), names());
    }

    /** Ctrl-C (SIGINT) while merge writes its output: the shutdown hook removes the temporary file. */
    @Test
    void mergeInterruptedWhileWritingLeavesNoTemporaryFile() throws Exception {
        Path kill = Path.of("/bin/kill");
        Assumptions.assumeTrue(Files.isExecutable(kill), "no /bin/kill to send SIGINT");
        // two tiles of noise (slow to encode), as --tile 0/2 and 1/2 of a 2400x2400 image would be
        List<String> args = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-Xmx1g", "-cp", System.getProperty("java.class.path"), Main.class.getName(), "merge",
                dir.resolve("merged.png").toString()));
        java.util.Random random = new java.util.Random(16);
        for (int i = 0; i < 2; i++) {
            BufferedImage im = new BufferedImage(2400, 1200, BufferedImage.TYPE_INT_RGB);
            for (int y = 0; y < 1200; y++) {
                for (int x = 0; x < 2400; x++) {
                    im.setRGB(x, y, random.nextInt());
                }
            }
            java.util.Map<String, String> text = new java.util.LinkedHashMap<>();
            text.put("raja.window", "0," + 1200 * i + ",2400,1200");
            text.put("raja.size", "2400,2400");
            for (String key : Tile.FINGERPRINT_KEYS) {
                text.put(key, "same");
            }
            Path t = dir.resolve("t" + i + ".png");
            org.raja.image.ImageEncoder.writePng(im, t, text);
            args.add(t.toString());
        }
        Process p = new ProcessBuilder(args).redirectOutput(ProcessBuilder.Redirect.DISCARD)
                .redirectError(ProcessBuilder.Redirect.DISCARD).start();
        Path status = Path.of("/proc", Long.toString(p.pid()), "status");
        Assumptions.assumeTrue(Files.isReadable(status), "no /proc here to see the signals a process ignores");
        String ignored = Files.readAllLines(status).stream().filter(l -> l.startsWith("SigIgn:")).findFirst().orElse("");
        Assumptions.assumeFalse(!ignored.isEmpty() && (Long.parseLong(ignored.substring(7).trim(), 16) & 2) != 0,
                "SIGINT is ignored here (started in the background by a shell without job control)");
        // the temporary file of the write, seen twice 0.1 s apart: not the one the check before the
        // merge creates and removes at once
        boolean seen = false;
        while (p.isAlive() && !seen) {
            if (names().stream().anyMatch(n -> n.startsWith(".merged.png.raja-"))) {
                Thread.sleep(100);
                seen = names().stream().anyMatch(n -> n.startsWith(".merged.png.raja-"));
            }
            Thread.sleep(2);
        }
        Assumptions.assumeTrue(seen && p.isAlive(), "the merge ended before its write could be interrupted");
        new ProcessBuilder(kill.toString(), "-INT", Long.toString(p.pid())).start().waitFor();
        assertTrue(p.waitFor(60, TimeUnit.SECONDS));
        assertEquals(130, p.exitValue(), "stopped by SIGINT");
        assertEquals(List.of("t0.png", "t1.png"), names(), "no temporary file, and no half image");
    }

    // ------------------------------------------------------------------ arguments

    @Test
    void atFileArgumentsAreFileNamesNotListsOfArguments() throws IOException {
        Path scene = Files.copy(SCENE, dir.resolve("scene.raj"));
        Run r = MainTest.run("check", "@" + scene);
        assertEquals(Main.USAGE, r.code(), r::toString);
        assertTrue(r.err().startsWith("@" + scene + ": cannot read file"), r::toString);
        r.assertNoStackTrace();
        Path secret = Files.writeString(dir.resolve("secret"), "the-content-of-a-private-file");
        Run s = MainTest.run("check", "@" + secret);
        assertEquals(Main.USAGE, s.code(), s::toString);
        assertFalse(s.err().contains("the-content-of-a-private-file"), s::toString);
        Run h = MainTest.run("check", "@/etc/hostname");
        assertEquals(Main.USAGE, h.code(), h::toString);
        assertTrue(h.err().startsWith("@/etc/hostname: cannot read file"), h::toString);
    }

    private Process javaWithLocale(String locale, String... args) throws IOException {
        List<String> cmd = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-XX:-UsePerfData", "-cp", System.getProperty("java.class.path"), Main.class.getName()));
        cmd.addAll(List.of(args));
        ProcessBuilder pb = new ProcessBuilder(cmd).directory(dir.toFile());
        pb.environment().keySet().removeIf(k -> k.equals("LANG") || k.startsWith("LC_"));
        pb.environment().put("LC_ALL", locale);
        return pb.start();
    }

    @Test
    void aNonAsciiSceneNameUnderTheCLocaleIsAClearUsageError() throws Exception {
        Path scene;
        try {
            scene = Files.copy(SCENE, dir.resolve("scène.raj"));
        } catch (java.nio.file.InvalidPathException e) {
            Assumptions.abort("the tests themselves run under an ASCII locale");
            return;
        }
        Process p = javaWithLocale("C", "check", "scène.raj");
        String err = new String(p.getErrorStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(p.waitFor(60, TimeUnit.SECONDS));
        assertEquals(Main.USAGE, p.exitValue(), err);
        assertTrue(err.contains("cannot use the file name") && err.contains("run under a UTF-8 locale, e.g. LC_ALL=C.UTF-8"),
                err);
        assertFalse(err.contains("Exception"), err);
        // the advice works (where the system has C.UTF-8)
        Process u = javaWithLocale("C.UTF-8", "check", "scène.raj");
        String out = new String(u.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(u.waitFor(60, TimeUnit.SECONDS));
        Assumptions.assumeTrue(u.exitValue() == 0, "no C.UTF-8 locale here");
        assertTrue(out.startsWith("scène.raj: OK"), out);
        assertTrue(Files.exists(scene));
    }

    /**
     * The launcher runs Java under C.UTF-8 when the locale is C, POSIX or none (and leaves
     * another locale alone): run on a copy, with a stand-in for java that prints its locale.
     */
    @Test
    void theLauncherRunsJavaUnderAUtf8LocaleWhenTheLocaleIsC() throws Exception {
        Path home = Files.createDirectories(dir.resolve("raja"));
        Path launcher = Files.copy(Path.of("raja"), home.resolve("raja"));
        Files.createDirectories(home.resolve("target"));
        Files.writeString(home.resolve("target").resolve("raja-0-cli.jar"), ""); // no sources: not stale
        Path fake = Files.writeString(dir.resolve("java"), "#!/bin/sh\necho \"LC_ALL=${LC_ALL-unset} $*\"\n");
        Files.setPosixFilePermissions(fake, PosixFilePermissions.fromString("rwxr-xr-x"));
        String[][] cases = {{"C", "C.UTF-8"}, {"POSIX", "C.UTF-8"}, {"", "C.UTF-8"}, {"en_US.UTF-8", "en_US.UTF-8"}};
        for (String[] c : cases) {
            ProcessBuilder pb = new ProcessBuilder("bash", launcher.toString(), "check", "scène.raj");
            pb.environment().keySet().removeIf(k -> k.equals("LANG") || k.startsWith("LC_"));
            if (!c[0].isEmpty()) {
                pb.environment().put("LC_ALL", c[0]);
            }
            pb.environment().put("RAJA_JAVA", fake.toString());
            Process p = pb.start();
            String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8).strip();
            String err = new String(p.getErrorStream().readAllBytes(), StandardCharsets.UTF_8);
            assertTrue(p.waitFor(60, TimeUnit.SECONDS));
            assertEquals("LC_ALL=" + c[1] + " -jar " + home.resolve("target").resolve("raja-0-cli.jar")
                    + " check scène.raj", out, "locale '" + c[0] + "': " + err);
            if (c[1].equals("C.UTF-8")) { // (bash itself warns of a locale the system lacks)
                assertEquals("", err, "no warning from bash");
            }
        }
    }

    // ------------------------------------------------------------------ exact mode

    @Test
    void anExactRenderThatWouldNeverEndIsRefusedWithItsEstimate() throws IOException {
        Path out = dir.resolve("e.png");
        Run r = MainTest.run("render", SCENE.toString(), "-r", "2x2", "-e", "-d", "1000", "-q", "-o", out.toString());
        assertEquals(Main.USAGE, r.code(), r::toString);
        assertTrue(r.err().startsWith("raja: this render would trace about "), r::toString);
        assertTrue(r.err().contains("extrapolated beyond") && r.err().contains("years"), r::toString);
        assertTrue(r.err().contains("over --budget 600 s") && r.err().contains("--budget 0 renders anyway"),
                r::toString);
        assertTrue(r.err().matches("(?s).*Ways on: -d \\d+ fits the budget; without -e, --accuracy 1 fits the budget.*"),
                r::toString);
        r.assertNoStackTrace();
        assertFalse(Files.exists(out));
    }

    @Test
    void theBudgetDecidesAndZeroLiftsIt() throws IOException {
        Path out = dir.resolve("e.png");
        Run tight = MainTest.run("render", SCENE.toString(), "-r", "8x6", "-e", "-q", "--budget", "1e-9", "-o",
                out.toString());
        assertEquals(Main.USAGE, tight.code(), tight::toString);
        assertTrue(tight.err().startsWith("raja: this render would trace about "), tight::toString);
        assertTrue(tight.err().contains("over --budget 0.000000001 s"), tight::toString);
        assertFalse(Files.exists(out));
        assertEquals(0, MainTest.run("render", SCENE.toString(), "-r", "8x6", "-e", "-q", "--budget", "0", "-o",
                out.toString()).code());
        assertTrue(Files.exists(out));
        assertEquals(0, MainTest.run("render", SCENE.toString(), "-r", "8x6", "-e", "-q", "-o", out.toString()).code(),
                "a cheap exact render fits the default budget");
        assertEquals(Main.USAGE, MainTest.run("render", SCENE.toString(), "-r", "8x6", "-e", "-q", "--exact-budget",
                "1e-9", "-o", out.toString()).code(), "the old name of the option still works");
        assertUsage(MainTest.run("render", SCENE.toString(), "-e", "--budget", "-1", "-o", out.toString()),
                "invalid value for --budget: must be a finite number of seconds, at least 0 (0: no limit), was -1");
    }

    @Test
    void theGuardCoversRendersOutOfExactModeToo() throws IOException {
        // a shell whose texture reflects and transmits all it receives (krg = ktg = 1): the cut
        // level never prunes, and the rays grow geometrically with the depth
        Path shell = dir.resolve("shell.raj");
        Files.writeString(shell, AMPLIFYING_SHELL);
        Path out = dir.resolve("s.png");
        Run r = MainTest.run("render", shell.toString(), "-r", "64x48", "-d", "40", "-q", "-o", out.toString());
        assertEquals(Main.USAGE, r.code(), r::toString);
        assertTrue(r.err().startsWith("raja: this render would trace about "), r::toString);
        assertTrue(r.err().matches("(?s).*Ways on: -d \\d+ fits the budget.*"), r::toString);
        assertFalse(r.err().contains("--accuracy"), "accuracy is already 1: the advice does not name it. " + r);
        assertFalse(Files.exists(out));
        Run tiny = MainTest.run("render", SCENE.toString(), "-r", "2x2", "-d", "1000", "--accuracy", "4.9e-324", "-q",
                "-o", out.toString());
        assertEquals(Main.USAGE, tiny.code(), tiny::toString);
        assertTrue(tiny.err().contains("--accuracy 1 fits the budget"), tiny::toString);
        assertFalse(tiny.err().contains("without -e"), tiny::toString);
    }

    /** A glass shell of amplifying texture around a light, the camera inside. */
    static final String AMPLIFYING_SHELL = "Scene { world = World { solid = Aggregate { solids = [\n"
            + "  BasicSolid { texturedForm = Intersection { texturedForms = [\n"
            + "     BasicTexturedForm { form = Sphere { center = Point3D { 0 ; 0 ; 0 } radius = 2 } texture = "
            + "PlainTexture (@t) { localTexture = LocalTexture { kd = 0.1 krg = 1 ktg = 1 } } },\n"
            + "     Complement { texturedForm = BasicTexturedForm { form = Sphere { center = Point3D { 0 ; 0 ; 0 } "
            + "radius = 1 } texture = @t } } ] }\n"
            + "     volume = IsotropicVolume { 1.5 } } ] }\n"
            + "  lights = [ PointLightSource { origin = Point3D { 0 ; 0 ; 0.5 } } ] backgroundLight = "
            + "RGB { 0.3 ; 0.4 ; 0.6 } }\n"
            + "  camera = HorizontalCamera { origin = Point3D { -0.5 ; 0 ; 0 } direction = Vector3D { 1 ; 0 ; 0 } "
            + "focal = 2 screenWidth = 1 screenHeight = 0.75 } }\n";
}
