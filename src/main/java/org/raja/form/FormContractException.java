package org.raja.form;

/**
 * Thrown at render time, in the checking mode of {@link BasicForm} (the system property
 * {@code raja.checkForms=true}), when a form breaks the contract of its package: its
 * {@link BasicForm#roots roots} are not in ascending order, hold NaN or are more than
 * {@link BasicForm#maxRoots()}, or its {@link BasicForm#normal normal} at a crossing is not of
 * unit length. The message names the form's class, the rule, and the line or the point.
 */
public class FormContractException extends IllegalStateException {
    private static final long serialVersionUID = 1L;

    /** @param message names the form's class, the rule broken and where */
    public FormContractException(String message) {
        super(message);
    }
}
