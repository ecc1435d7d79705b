package org.raja.check;

/**
 * Forms of one class with the same parameters, in different objects: where they coincide, a ray
 * leaving one meets another at once (acne).
 *
 * @param form a description of the form (its class and parameters)
 * @param objects how many distinct objects have them, at least 2
 */
public record Copies(String form, int objects) {
}
