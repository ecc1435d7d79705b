package org.raja.spark;

/** A Spark render that failed: says which task (tile, frame) and why. */
public final class RenderFailedException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    /**
     * @param message which task failed and why
     * @param cause the job's failure
     */
    public RenderFailedException(String message, Throwable cause) {
        super(message, cause);
    }
}
