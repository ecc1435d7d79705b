package org.raja.file;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.AccessDeniedException;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.FileSystemException;
import java.nio.file.NoSuchFileException;
import java.nio.file.NotDirectoryException;

/** The reasons of I/O failures, in the operating system's words, for every message about a file. */
public final class FileErrors {
    private FileErrors() {
    }

    /**
     * The reason of an I/O failure in the operating system's words, without the file names
     * Java puts in some messages: "permission denied", "no space left on device", "file name
     * too long". The innermost I/O exception is the one asked (ImageIO, for one, wraps the
     * error of its stream in "I/O error writing PNG file!"), or the runtime exception it wraps
     * (ImageIO's "Caught exception during read: " wraps "Invalid scanline stride").
     *
     * @param e the failure (an {@link IOException} or an {@link UncheckedIOException})
     * @return its reason, lower case first
     */
    public static String reason(Exception e) {
        Throwable t = e instanceof UncheckedIOException && e.getCause() != null ? e.getCause() : e;
        while (t.getCause() instanceof IOException) {
            t = t.getCause();
        }
        if (t instanceof AccessDeniedException) {
            return "permission denied";
        } else if (t instanceof NoSuchFileException) {
            return "no such file or directory";
        } else if (t instanceof NotDirectoryException) {
            return "not a directory";
        } else if (t instanceof FileAlreadyExistsException) {
            return "file exists";
        } else if (t instanceof FileSystemException) {
            String r = ((FileSystemException) t).getReason();
            return r != null ? lowerFirst(r) : t.getClass().getSimpleName();
        }
        if (t instanceof java.io.EOFException) {
            return "unexpected end of file";
        }
        if (t.getCause() instanceof RuntimeException) {
            t = t.getCause(); // ImageIO's "Caught exception during read: " says nothing of its cause
        }
        String m = t.getMessage();
        return m == null || m.isBlank() ? t.getClass().getSimpleName() : lowerFirst(m);
    }

    /** "No space left on device" becomes "no space left on device"; "I/O error" and "PNG..." stay. */
    private static String lowerFirst(String s) {
        if (s.length() > 1 && Character.isUpperCase(s.charAt(0))
                && (Character.isLowerCase(s.charAt(1)) || s.charAt(1) == ' ')) {
            return Character.toLowerCase(s.charAt(0)) + s.substring(1);
        }
        return s;
    }
}
