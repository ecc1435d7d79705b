package org.raja.golden;

import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.extension.ConditionEvaluationResult;
import org.junit.jupiter.api.extension.ExecutionCondition;
import org.junit.jupiter.api.extension.ExtensionContext;
import org.junit.platform.commons.support.AnnotationSupport;
import org.opentest4j.AssertionFailedError;

/**
 * The condition of {@link Conformance}: runs the test when {@code ../shared} is present;
 * otherwise skips it (one line per class on standard output), or fails it when
 * {@code CI=true}.
 */
public final class ConformanceCondition implements ExecutionCondition {
    private static final ExtensionContext.Namespace NAMESPACE =
            ExtensionContext.Namespace.create(ConformanceCondition.class);

    @Override
    public ConditionEvaluationResult evaluateExecutionCondition(ExtensionContext context) {
        boolean annotated = context.getElement()
                .map(e -> AnnotationSupport.isAnnotated(e, Conformance.class)).orElse(false);
        if (!annotated || Shared.isPresent()) {
            return ConditionEvaluationResult.enabled("../shared found at " + Shared.location());
        }
        String what = "the original's scenes and reference images (../shared not found at "
                + Shared.location() + ")";
        if (requiredByCi()) {
            throw new AssertionFailedError("CI=true, but conformance test " + name(context) + " cannot run: it needs "
                    + what + "; run with -Draja.shared=DIR");
        }
        if (context.getTestMethod().isEmpty()) {
            // the whole class: one line now
            System.out.println("conformance tests skipped: " + name(context) + " needs " + what
                    + "; run with -Draja.shared=DIR");
        } else {
            // some methods of a class: counted, one line when the class ends
            ExtensionContext parent = context.getParent().orElse(context);
            parent.getStore(NAMESPACE).getOrComputeIfAbsent("skipped",
                    k -> new SkippedMethods(parent.getRequiredTestClass().getSimpleName(), what),
                    SkippedMethods.class).count.incrementAndGet();
        }
        return ConditionEvaluationResult.disabled("conformance test: needs " + what
                + "; run with -Draja.shared=DIR");
    }

    private static boolean requiredByCi() {
        return "true".equalsIgnoreCase(System.getenv("CI"));
    }

    private static String name(ExtensionContext context) {
        String cls = context.getRequiredTestClass().getSimpleName();
        return context.getTestMethod().map(m -> cls + "." + m.getName()).orElse(cls);
    }

    /** The skipped methods of one class, reported when the class's context closes. */
    private static final class SkippedMethods implements AutoCloseable {
        final String cls;
        final String what;
        final AtomicInteger count = new AtomicInteger();

        SkippedMethods(String cls, String what) {
            this.cls = cls;
            this.what = what;
        }

        @Override
        public void close() {
            int n = count.get();
            System.out.println("conformance tests skipped: " + n + (n == 1 ? " test" : " tests") + " of " + cls
                    + (n == 1 ? " needs " : " need ") + what + "; run with -Draja.shared=DIR");
        }
    }
}
