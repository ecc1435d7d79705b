package org.raja.fuzz;

import java.nio.file.Path;
import net.jqwik.api.lifecycle.AroundPropertyHook;
import net.jqwik.api.lifecycle.PropertyExecutionResult;
import net.jqwik.api.lifecycle.PropertyExecutor;
import net.jqwik.api.lifecycle.PropertyLifecycleContext;

/**
 * Applies {@link FuzzConfig} to the fuzz property: the number of tries and the seed (a
 * {@code @Property} annotation can only hold constants), then writes the report of the run to
 * {@code target/fuzz/} and, in collect mode, fails the property when any failure was gathered.
 */
public final class FuzzSettings implements AroundPropertyHook {

    /** Creates the hook (jqwik instantiates it). */
    public FuzzSettings() {
    }

    @Override
    public PropertyExecutionResult aroundProperty(PropertyLifecycleContext context, PropertyExecutor property) {
        Integer tries = FuzzConfig.tries();
        if (tries != null) {
            context.attributes().setTries(tries);
        }
        String seed = FuzzConfig.seed();
        if (seed != null) {
            context.attributes().setSeed(seed);
        }
        FuzzStats stats = SceneFuzzTest.startRun();
        PropertyExecutionResult result = property.execute();
        String title = context.extendedLabel() + ": tries " + context.attributes().tries().orElse(null)
                + ", seed " + result.seed().orElse("?") + ", collect " + FuzzConfig.collect()
                + ", render one loaded case in " + FuzzConfig.renderEvery() + ", status " + result.status();
        Path file = stats.write(context.extendedLabel().replaceAll("[^A-Za-z0-9.]+", "_") + ".txt", title);
        String summary = stats.report(title);
        System.out.println(summary.substring(0, summary.indexOf("\nrender refusals")).trim()
                + (file != null ? "\n(full report: " + file.toAbsolutePath() + ")" : ""));
        if (FuzzConfig.collect() && !stats.failures().isEmpty()
                && result.status() == PropertyExecutionResult.Status.SUCCESSFUL) {
            return result.mapToFailed(stats.failures().size() + " distinct failure(s) in " + stats.cases()
                    + " cases; see " + file + "\n" + stats.failures().values().iterator().next().describe());
        }
        return result;
    }
}
