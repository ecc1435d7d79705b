package org.raja.tile;

/** A tile that cannot be merged: an {@link IllegalArgumentException} whose message names it. */
final class BadTileException extends IllegalArgumentException {
    private static final long serialVersionUID = 1L;

    BadTileException(String message) {
        super(message);
    }

    BadTileException(String message, Throwable cause) {
        super(message, cause);
    }
}
