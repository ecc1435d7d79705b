package org.raja.io;

/**
 * An error in one field of an object of a scene file: missing, of the wrong kind, out of range,
 * or refused by the object's constructor. The message is the {@link SceneException}'s; the
 * field and the type are given apart, so that nothing need be read from the message.
 */
public class FieldException extends SceneException {
    private static final long serialVersionUID = 1L;

    /** The field. */
    private final String field;
    /** The qualified name of the object's type. */
    private final String typeName;

    /**
     * @param position where the error is
     * @param detail the message, without the position
     * @param field the field
     * @param typeName the qualified name of the object's type
     * @param cause the exception of the constructor, or null
     */
    public FieldException(Position position, String detail, String field, String typeName, Throwable cause) {
        super(position, detail, cause);
        this.field = field;
        this.typeName = typeName;
    }

    /** @return the field */
    public String getField() {
        return field;
    }

    /** @return the qualified name of the object's type */
    public String getTypeName() {
        return typeName;
    }
}
