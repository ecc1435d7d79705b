package org.raja;

/** The check of a builder's required fields, for the builders of every package (and an extension's). */
public final class RequiredFields {
    private RequiredFields() {
    }

    /**
     * @param type the name of the class built
     * @param namesAndValues each field's name followed by its value, null when not set
     * @throws IllegalStateException naming every field whose value is null
     */
    public static void check(String type, Object... namesAndValues) {
        StringBuilder missing = new StringBuilder();
        int count = 0;
        for (int i = 0; i < namesAndValues.length; i += 2) {
            if (namesAndValues[i + 1] == null) {
                missing.append(count++ == 0 ? "" : ", ").append('\'').append(namesAndValues[i]).append('\'');
            }
        }
        if (count > 0) {
            throw new IllegalStateException(type + " is missing required field" + (count > 1 ? "s " : " ") + missing
                    + " (set " + (count > 1 ? "them" : "it") + " on the builder: the scene format has no default)");
        }
    }
}
