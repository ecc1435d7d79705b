package org.raja.cli;

/** A user error on the command line that picocli cannot see (exit code 2). */
final class UsageException extends IllegalArgumentException {
    private static final long serialVersionUID = 1L;

    UsageException(String message) {
        super(message);
    }
}
