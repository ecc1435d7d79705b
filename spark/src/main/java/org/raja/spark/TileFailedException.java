package org.raja.spark;

/**
 * A task's failure, saying which tile of which frame and why (the cause's class and message):
 * Spark carries it to the driver, which names it when the job fails.
 */
public final class TileFailedException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    /**
     * @param message which tile failed, and why
     * @param cause the failure
     */
    public TileFailedException(String message, Throwable cause) {
        super(message, cause);
    }
}
