package org.raja.file;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.io.UncheckedIOException;
import java.nio.charset.Charset;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.DirectoryStream;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;
import java.nio.file.attribute.BasicFileAttributes;
import java.util.Collection;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * A file Raja is about to write: checked by {@link #of} before any work is done, then written
 * by {@link #write} or {@link #writeStream}, which check it again, through a temporary file
 * moved into place where that loses nothing ({@link Method}). The rules for links (at most
 * {@value #MAX_LINKS}), devices, the kernel's files, modes, hard links, the inputs to spare
 * ({@link ProtectedFileException}) and temporary files are in docs/reliability.md, "Output
 * files". Failures are {@link UncheckedIOException}s: {@code cannot write FILE: REASON}.
 */
public final class TargetFile {
    /** The most symbolic links followed, as Linux's {@code open} does. */
    public static final int MAX_LINKS = 40;
    /** The longest file name, in bytes, on the usual file systems (ext4, xfs, btrfs, tmpfs). */
    static final int NAME_MAX = 255;
    /** A temporary file of Raja: group 1 the target's name (perhaps shortened), 2 the process. */
    private static final Pattern TEMPORARY = Pattern.compile("\\.(.*)\\.raja-(\\d+)(?:-\\d+)?\\.tmp");
    /** The temporary files of this process that exist now, removed by a shutdown hook. */
    private static final Set<Path> LIVE = ConcurrentHashMap.newKeySet();
    private static final AtomicBoolean HOOK = new AtomicBoolean();

    private static final Path PROC = Path.of("/proc");
    private static final int S_IFMT = 0170000;
    private static final int S_IFSOCK = 0140000;
    private static final int S_IFBLK = 0060000;
    /**
     * The file systems whose files are the kernel's interfaces (settings, reports, controls),
     * not data: {@code /proc}, {@code /sys} and what is mounted under them. A write there is a
     * command to the kernel ({@code /proc/sysrq-trigger}) or fails after the render
     * ({@code /proc/self/oom_score_adj}: "invalid argument").
     */
    private static final Set<String> KERNEL_FILE_SYSTEMS = Set.of("proc", "sysfs", "cgroup", "cgroup2", "debugfs",
            "tracefs", "securityfs", "configfs", "efivarfs", "bpf", "pstore", "selinuxfs", "fusectl", "binfmt_misc",
            "nsfs", "rpc_pipefs");

    /** How a file is written. */
    public enum Method {
        /** A new file: written to a temporary file beside it, moved into place. */
        CREATE,
        /** An existing regular file: replaced atomically by a temporary file with its mode, owner and group. */
        REPLACE,
        /** An existing regular file written in place, as the shell's {@code >} does (not atomic). */
        IN_PLACE,
        /** A device or a FIFO: written through as a stream. */
        STREAM
    }

    /** Writes the content of a file to the path it is given (a temporary file, or the file itself). */
    @FunctionalInterface
    public interface FileWriter {
        /**
         * @param file the file to write
         * @throws IOException on failure
         */
        void write(Path file) throws IOException;
    }

    /** Writes the content of a file to a stream. */
    @FunctionalInterface
    public interface StreamWriter {
        /**
         * @param out the stream of the file (closed by the caller)
         * @throws IOException on failure
         */
        void write(OutputStream out) throws IOException;
    }

    private final Path file;
    private final Path target;
    private final Method method;
    private final String why;
    /** At write time, the temporary file of CREATE and REPLACE (created, attributes set); else null. */
    private final Path temporary;
    /** The files not to write over. */
    private final Spared spared;
    /**
     * What is written (moved onto, or opened): the target in the real path of its directory,
     * resolved when the temporary file is created; the target itself for STREAM.
     */
    private final Path at;

    private TargetFile(Path file, Path target, Method method, String why, Path temporary, Spared spared, Path at) {
        this.file = file;
        this.target = target;
        this.method = method;
        this.why = why;
        this.temporary = temporary;
        this.spared = spared;
        this.at = at;
    }

    /**
     * Checks that a file can be written, by the rules of this class, without writing it.
     *
     * @param file the file, as the user named it (messages name it so)
     * @return the file and how it will be written
     * @throws UncheckedIOException {@code cannot write FILE: REASON} when it cannot be
     */
    public static TargetFile of(Path file) {
        return plan(file, false, Spared.NONE);
    }

    /**
     * Checks that a file can be written, as {@link #of(Path)}, and that it is none of the files
     * to spare: not the same file (device and inode) as any of them, whatever the names and the
     * links. The check is made again, against the identities recorded now and those the names
     * lead to then, when the file is written, and just before the final rename (or the opening
     * of a file written in place).
     *
     * @param file the file, as the user named it (messages name it so)
     * @param spared the files that must not be written over, e.g. a command's inputs (those
     *     that do not exist are ignored)
     * @return the file and how it will be written
     * @throws ProtectedFileException when the file is one of {@code spared}
     * @throws UncheckedIOException {@code cannot write FILE: REASON} when it cannot be written
     */
    public static TargetFile of(Path file, Collection<Path> spared) {
        return plan(file, false, Spared.of(spared));
    }

    /** @return the file as it was named */
    public Path getFile() {
        return file;
    }

    /** @return the file that is written: absolute, symbolic links followed */
    public Path getTarget() {
        return target;
    }

    /** @return how the file is written (as checked by {@link #of}; checked again when written) */
    public Method getMethod() {
        return method;
    }

    /** @return why the file is written in place, or null when it is not */
    public String getInPlaceReason() {
        return why;
    }

    /**
     * Writes the file: checks it again, then writes it by its method.
     *
     * @param writer writes the content to the path it is given (a temporary file, or the file itself)
     * @throws ProtectedFileException when the file has become one of the files to spare
     *     since it was checked (nothing is written)
     * @throws UncheckedIOException {@code cannot write FILE: REASON} on failure; a file
     *     written through a temporary file is then as it was, the temporary file removed
     */
    public void write(FileWriter writer) {
        plan(file, true, spared.again()).execute(writer);
    }

    /**
     * Writes the file through a buffered stream: as {@link #write}.
     *
     * @param writer writes the content
     * @throws UncheckedIOException {@code cannot write FILE: REASON} on failure
     */
    public void writeStream(StreamWriter writer) {
        write(buffered(writer));
    }

    /**
     * Checks a file and writes it at once, as {@code of(file).write(writer)} does without
     * checking it twice (the check creates the temporary file).
     *
     * @param file the file, as the user named it
     * @param writer writes the content to the path it is given
     * @throws UncheckedIOException {@code cannot write FILE: REASON} when it cannot be written
     */
    public static void write(Path file, FileWriter writer) {
        plan(file, true, Spared.NONE).execute(writer);
    }

    /**
     * {@link #write(Path, FileWriter)} through a buffered stream.
     *
     * @param file the file, as the user named it
     * @param writer writes the content
     * @throws UncheckedIOException {@code cannot write FILE: REASON} when it cannot be written
     */
    public static void writeStream(Path file, StreamWriter writer) {
        write(file, buffered(writer));
    }

    private static FileWriter buffered(StreamWriter writer) {
        return path -> {
            try (OutputStream out = new BufferedOutputStream(
                    Files.newOutputStream(path, StandardOpenOption.WRITE, StandardOpenOption.TRUNCATE_EXISTING), 1 << 16)) {
                writer.write(out);
            }
        };
    }

    private void execute(FileWriter writer) {
        if (temporary == null) {
            spared.check(file, key(at, true), true); // what opening the file would write
            try {
                writer.write(at);
            } catch (IOException | UncheckedIOException e) {
                throw failure(file, FileErrors.reason(e) + (method == Method.IN_PLACE ? " (written in place: the file may be incomplete)" : ""), e);
            }
            return;
        }
        boolean moved = false;
        try {
            writer.write(temporary);
            // the final check: what the rename would replace (a link itself, not what it leads to)
            spared.check(file, key(at, false), true);
            try {
                Files.move(temporary, at, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(temporary, at, StandardCopyOption.REPLACE_EXISTING);
            }
            moved = true;
        } catch (ProtectedFileException e) {
            throw e;
        } catch (IOException | UncheckedIOException e) {
            throw failure(file, FileErrors.reason(e), e);
        } finally {
            if (!moved) {
                delete(temporary);
            }
            LIVE.remove(temporary);
        }
    }

    /**
     * Works out how a file is written, or why it cannot be.
     *
     * @param keep whether to keep the temporary file of CREATE and REPLACE (to write it), or
     *     to create it only to prove that it can be, and remove it
     * @param spared the files not to write over
     */
    private static TargetFile plan(Path file, boolean keep, Spared spared) {
        if (file.toString().isEmpty()) {
            throw failure(file, "the file name is empty", null);
        }
        Path target = file.toAbsolutePath();
        Attributes a;
        for (int links = 0;; links++) {
            try {
                a = Attributes.of(target);
            } catch (NoSuchFileException e) {
                a = null;
            } catch (IOException e) {
                throw failure(file, FileErrors.reason(e), e);
            }
            if (a == null || !a.symbolicLink) {
                break;
            }
            if (links == MAX_LINKS) {
                throw failure(file, "too many levels of symbolic links", null);
            }
            try {
                if (target.getParent().toRealPath().startsWith(PROC)) {
                    // /dev/stdout, /dev/fd/N: a descriptor of the process, whose "link" names no file
                    // (pipe:[1234]) or a file another process holds open: written through, as > does
                    if (!Files.isWritable(target)) {
                        throw failure(file, "permission denied", null);
                    }
                    spared.check(file, key(target, true), keep); // the file the descriptor is open on
                    return new TargetFile(file, target, Method.STREAM, null, null, spared, target);
                }
                target = target.resolveSibling(Files.readSymbolicLink(target));
            } catch (IOException e) {
                throw failure(file, FileErrors.reason(e), e);
            }
        }
        if (a != null) {
            spared.check(file, a.key, keep);
        }
        Path dir = target.getParent();
        Path name = target.getFileName(); // null for "/", a directory
        if (a == null) {
            checkDirectory(file, target);
            String fs = kernelFileSystem(dir);
            if (fs != null) {
                throw failure(file, shownDirectory(file, target) + " is a directory of the kernel's " + fs
                        + " file system, which holds no images", null);
            }
            Path real = realDirectory(dir);
            Path tmp;
            try {
                tmp = createTemporary(real, name.toString());
            } catch (IOException e) {
                throw failure(file, FileErrors.reason(e) + " (creating a file in " + shownDirectory(file, target) + ")", e);
            }
            return new TargetFile(file, target, Method.CREATE, null, kept(tmp, keep), spared, real.resolve(name));
        }
        if (a.directory) {
            throw failure(file, "is a directory", null);
        }
        String fs = kernelFileSystem(target);
        if (fs != null) {
            throw failure(file, "is a file of the kernel's " + fs + " file system (a setting or a report of the "
                    + "kernel, not a file to hold an image)", null);
        }
        if (!a.regular) {
            if (a.mode >= 0 && (a.mode & S_IFMT) == S_IFSOCK) {
                throw failure(file, "is a socket", null);
            }
            if (a.mode >= 0 && (a.mode & S_IFMT) == S_IFBLK) {
                throw failure(file, "is a block device: an image written over it would destroy what the disk "
                        + "holds (to mean it: -o - > DEVICE)", null);
            }
            if (!Files.isWritable(target)) {
                throw failure(file, "permission denied", null);
            }
            return new TargetFile(file, target, Method.STREAM, null, null, spared, target);
        }
        if (a.mode >= 0 && (a.mode & 0222) == 0) {
            throw failure(file, "the file is not writable (mode " + Integer.toOctalString(a.mode & 07777)
                    + "): make it writable or remove it to replace it", null);
        }
        if (!Files.isWritable(target)) {
            throw failure(file, readOnlyFileSystem(target) ? "read-only file system" : "permission denied", null);
        }
        Path real = realDirectory(dir);
        Path at = real.resolve(name);
        if (a.links > 1) {
            return new TargetFile(file, target, Method.IN_PLACE, "it has " + a.links + " hard links", null, spared, at);
        }
        Path tmp;
        try {
            tmp = createTemporary(real, name.toString());
        } catch (IOException e) {
            return new TargetFile(file, target, Method.IN_PLACE, "no file can be created in its directory ("
                    + FileErrors.reason(e) + ")", null, spared, at);
        }
        try {
            a.copyTo(tmp);
        } catch (IOException | UnsupportedOperationException e) {
            discard(tmp);
            return new TargetFile(file, target, Method.IN_PLACE, "its owner or group cannot be kept", null, spared, at);
        }
        return new TargetFile(file, target, Method.REPLACE, null, kept(tmp, keep), spared, at);
    }

    /**
     * The real path of a directory (links resolved), in which the temporary file is made and
     * which the rename goes into: a link on the way switched later cannot redirect the write.
     * The directory as given when it cannot be resolved (the failure is then the write's).
     */
    private static Path realDirectory(Path dir) {
        try {
            return dir.toRealPath();
        } catch (IOException e) {
            return dir;
        }
    }

    /**
     * @return the type of a kernel file system ({@link #KERNEL_FILE_SYSTEMS}) the file lies on,
     *     or null when it lies on another or this cannot be told
     */
    private static String kernelFileSystem(Path p) {
        try {
            String type = Files.getFileStore(p).type();
            return KERNEL_FILE_SYSTEMS.contains(type) ? type : null;
        } catch (IOException | RuntimeException e) {
            return null;
        }
    }

    /** The identity of a file (device and inode), or null when it does not exist or cannot be known. */
    private static Object key(Path p, boolean followLinks) {
        try {
            return (followLinks ? Files.readAttributes(p, BasicFileAttributes.class)
                    : Files.readAttributes(p, BasicFileAttributes.class, LinkOption.NOFOLLOW_LINKS)).fileKey();
        } catch (IOException | RuntimeException e) {
            return null;
        }
    }

    /**
     * The files an output must not be written over, by identity: those recorded when it was
     * checked and, at write time, those their names lead to then (an input replaced since).
     */
    private static final class Spared {
        static final Spared NONE = new Spared(List.of(), Map.of());

        private final List<Path> paths;
        /** Identity to the input, as named. */
        private final Map<Object, Path> keys;

        private Spared(List<Path> paths, Map<Object, Path> keys) {
            this.paths = paths;
            this.keys = keys;
        }

        static Spared of(Collection<Path> paths) {
            if (paths.isEmpty()) {
                return NONE;
            }
            List<Path> l = List.copyOf(paths);
            Map<Object, Path> keys = new HashMap<>();
            for (Path p : l) {
                Object k = key(p, true);
                if (k != null) {
                    keys.putIfAbsent(k, p);
                }
            }
            return new Spared(l, keys);
        }

        /** @return these identities and those the names lead to now */
        Spared again() {
            if (paths.isEmpty()) {
                return this;
            }
            Map<Object, Path> now = new HashMap<>(keys);
            for (Path p : paths) {
                Object k = key(p, true);
                if (k != null) {
                    now.putIfAbsent(k, p);
                }
            }
            return new Spared(paths, now);
        }

        /**
         * @param file the output, as named
         * @param key the identity of what would be written, or null
         * @param whileWriting whether the output is being written (else checked)
         * @throws ProtectedFileException when it is one of these files
         */
        void check(Path file, Object key, boolean whileWriting) {
            Path input = key == null ? null : keys.get(key);
            if (input != null) {
                throw new ProtectedFileException(file, input, whileWriting);
            }
        }
    }

    private static Path kept(Path tmp, boolean keep) {
        if (!keep) {
            discard(tmp);
            return null;
        }
        return tmp;
    }

    /** Removes a temporary file made by {@link #plan} and forgets it. */
    private static void discard(Path tmp) {
        delete(tmp);
        LIVE.remove(tmp);
    }

    /** Fails unless the directory of a new file exists. */
    private static void checkDirectory(Path file, Path target) {
        try {
            if (!Files.readAttributes(target.getParent(), BasicFileAttributes.class).isDirectory()) {
                throw failure(file, shownDirectory(file, target) + " is not a directory", null);
            }
        } catch (NoSuchFileException e) {
            throw failure(file, "directory " + shownDirectory(file, target) + " does not exist", e);
        } catch (IOException e) {
            throw failure(file, FileErrors.reason(e), e);
        }
    }

    /** The directory of a file as the user would name it: relative when the file was. */
    private static Path shownDirectory(Path file, Path target) {
        if (target.equals(file.toAbsolutePath()) && file.getParent() != null) {
            return file.getParent();
        }
        return target.equals(file.toAbsolutePath()) ? Path.of(".") : target.getParent();
    }

    private static boolean readOnlyFileSystem(Path p) {
        try {
            return Files.getFileStore(p).isReadOnly();
        } catch (IOException e) {
            return false;
        }
    }

    /** What the operating system says of a file: {@code unix} attributes where there are, else basic ones. */
    private static final class Attributes {
        final boolean symbolicLink;
        final boolean directory;
        final boolean regular;
        /** {@code st_mode}, type bits included, or -1 when unknown. */
        final int mode;
        final int links;
        final int uid;
        final int gid;
        /** The identity (device and inode), or null. */
        final Object key;

        private Attributes(boolean symbolicLink, boolean directory, boolean regular, int mode, int links, int uid,
                int gid, Object key) {
            this.symbolicLink = symbolicLink;
            this.directory = directory;
            this.regular = regular;
            this.mode = mode;
            this.links = links;
            this.uid = uid;
            this.gid = gid;
            this.key = key;
        }

        /** The attributes of a path itself (a link is not followed). */
        static Attributes of(Path p) throws IOException {
            BasicFileAttributes b = Files.readAttributes(p, BasicFileAttributes.class, LinkOption.NOFOLLOW_LINKS);
            Map<String, Object> u;
            try {
                u = Files.readAttributes(p, "unix:mode,nlink,uid,gid", LinkOption.NOFOLLOW_LINKS);
            } catch (UnsupportedOperationException | IllegalArgumentException e) {
                return new Attributes(b.isSymbolicLink(), b.isDirectory(), b.isRegularFile(), -1, 1, -1, -1, b.fileKey());
            }
            return new Attributes(b.isSymbolicLink(), b.isDirectory(), b.isRegularFile(), (Integer) u.get("mode"),
                    (Integer) u.get("nlink"), (Integer) u.get("uid"), (Integer) u.get("gid"), b.fileKey());
        }

        /** Gives a new file these owner, group and permissions (in this order: a change of owner clears set-id bits). */
        void copyTo(Path p) throws IOException {
            if (mode < 0) {
                return;
            }
            Attributes now = of(p);
            if (now.uid != uid) {
                Files.setAttribute(p, "unix:uid", uid);
            }
            if (now.gid != gid) {
                Files.setAttribute(p, "unix:gid", gid);
            }
            Files.setAttribute(p, "unix:mode", mode & 07777);
        }
    }

    // ------------------------------------------------------------------ temporary files

    /**
     * The name of a temporary file of this process for a target: {@code .NAME.raja-PID.tmp},
     * {@code .NAME.raja-PID-K.tmp} for the K-th when several are written at once. When that
     * would be longer than {@value #NAME_MAX} bytes (in the file name encoding), NAME is a
     * prefix of the target's name followed by {@code ~} and a hash of the whole name.
     *
     * @param name the target's file name
     * @param pid the process
     * @param k 0 for the first temporary file of the target, then 1, 2...
     * @return the name
     */
    static String temporaryName(String name, long pid, int k) {
        String suffix = ".raja-" + pid + (k == 0 ? "" : "-" + k) + ".tmp";
        if (bytes("." + name + suffix) <= NAME_MAX) {
            return "." + name + suffix;
        }
        String tag = String.format("~%08x", name.hashCode());
        int room = NAME_MAX - bytes("." + tag + suffix);
        int end = 0;
        while (end < name.length()) {
            int next = name.offsetByCodePoints(end, 1);
            if (bytes(name.substring(0, next)) > room) {
                break;
            }
            end = next;
        }
        return "." + name.substring(0, end) + tag + suffix;
    }

    /** The bytes of a file name in the encoding the JVM gives file names ({@code sun.jnu.encoding}). */
    private static int bytes(String name) {
        Charset cs;
        try {
            cs = Charset.forName(System.getProperty("sun.jnu.encoding", Charset.defaultCharset().name()));
        } catch (RuntimeException e) {
            cs = Charset.defaultCharset();
        }
        return name.getBytes(cs).length;
    }

    /** Creates a new temporary file for a target, after removing those that dead processes left in the directory. */
    private static Path createTemporary(Path dir, String name) throws IOException {
        removeStale(dir, name);
        long pid = ProcessHandle.current().pid();
        for (int k = 0;; k++) {
            Path p = dir.resolve(temporaryName(name, pid, k));
            LIVE.add(p);
            installHook();
            try {
                return Files.createFile(p);
            } catch (FileAlreadyExistsException e) {
                LIVE.remove(p);
                if (k >= 1000) {
                    throw e;
                }
            } catch (IOException | RuntimeException e) {
                LIVE.remove(p);
                throw e;
            }
        }
    }

    private static void installHook() {
        if (HOOK.compareAndSet(false, true)) {
            try {
                Runtime.getRuntime().addShutdownHook(new Thread(TargetFile::deleteTemporaries, "raja-temporary-files"));
            } catch (IllegalStateException shuttingDown) {
                // the JVM is stopping: a temporary file left now is removed by a later write
            }
        }
    }

    /** Removes the temporary files of this process (the shutdown hook). */
    private static void deleteTemporaries() {
        for (Path p : LIVE) {
            delete(p);
        }
    }

    /**
     * Removes the temporary files that processes which have ended left in a directory (a
     * process killed while it wrote): Raja's ({@code .NAME.raja-PID.tmp}) for any target, and
     * those of earlier versions of Raja ({@code .NAME.PID.RANDOM.tmp}) for this target.
     * Best effort: what cannot be listed or removed stays.
     *
     * @param dir the directory
     * @param name the target's file name
     */
    static void removeStale(Path dir, String name) {
        Pattern legacy = Pattern.compile("\\." + Pattern.quote(name) + "\\.(\\d+)\\.\\d+\\.tmp");
        try (DirectoryStream<Path> ds = Files.newDirectoryStream(dir, ".*.tmp")) {
            for (Path p : ds) {
                String n = p.getFileName().toString();
                Matcher m = TEMPORARY.matcher(n);
                Matcher l = legacy.matcher(n);
                String pid = m.matches() ? m.group(2) : l.matches() ? l.group(1) : null;
                if (pid != null && hasEnded(pid)) {
                    delete(p);
                }
            }
        } catch (IOException | RuntimeException e) {
            // best effort: a directory that cannot be listed keeps its files
        }
    }

    /** Whether the process of a temporary file's name has ended (a number too large for a PID has). */
    private static boolean hasEnded(String pid) {
        long n;
        try {
            n = Long.parseLong(pid);
        } catch (NumberFormatException e) {
            return true;
        }
        return n != ProcessHandle.current().pid() && ProcessHandle.of(n).map(h -> !h.isAlive()).orElse(true);
    }

    private static void delete(Path p) {
        try {
            Files.deleteIfExists(p);
        } catch (IOException e) {
            // best effort: the name says whose it is, and a later write removes it
        }
    }

    // ------------------------------------------------------------------ messages

    private static UncheckedIOException failure(Path file, String reason, Throwable cause) {
        String message = "cannot write " + (file.toString().isEmpty() ? "''" : file) + ": " + reason;
        return new UncheckedIOException(message,
                cause instanceof IOException ? (IOException) cause : new IOException(message, cause));
    }
}
