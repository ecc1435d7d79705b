package org.raja;

/**
 * An argument refused by a constructor or a check, naming the argument: a reader of scene
 * files puts the error at the field of that name, and an embedding program can tell which
 * argument was wrong without reading the message.
 */
public class InvalidArgumentException extends IllegalArgumentException {
    private static final long serialVersionUID = 1L;

    /** The argument's name, as the scene format's field. */
    private final String argument;
    /** The value refused, or null; not serialised (it may be any object). */
    private final transient Object value;

    /**
     * @param argument the argument's name, as the scene format names the field (e.g.
     *        {@code "radius"})
     * @param value the value refused, or null
     * @param message the whole message, which starts with the argument's name
     */
    public InvalidArgumentException(String argument, Object value, String message) {
        super(message);
        this.argument = argument;
        this.value = value;
    }

    /** @return the argument's name, as the scene format's field */
    public String getArgument() {
        return argument;
    }

    /** @return the value refused, or null (also after deserialisation) */
    public Object getValue() {
        return value;
    }
}
