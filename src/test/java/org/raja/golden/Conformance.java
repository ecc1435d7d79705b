package org.raja.golden;

import java.lang.annotation.Documented;
import java.lang.annotation.ElementType;
import java.lang.annotation.Retention;
import java.lang.annotation.RetentionPolicy;
import java.lang.annotation.Target;
import org.junit.jupiter.api.extension.ExtendWith;

/**
 * Marks a test class or method that needs the original's scenes and reference images of
 * {@code ../shared} (see {@link Shared}). A clone of the repository alone has no
 * {@code ../shared}: there these tests are skipped, with one line per class on standard
 * output saying so and how to run them ({@code -Draja.shared=DIR}). Where the environment
 * variable {@code CI} is {@code true} they fail instead, since CI must run them.
 */
@Target({ElementType.TYPE, ElementType.METHOD})
@Retention(RetentionPolicy.RUNTIME)
@Documented
@ExtendWith(ConformanceCondition.class)
public @interface Conformance {
}
