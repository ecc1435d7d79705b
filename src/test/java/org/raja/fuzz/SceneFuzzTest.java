package org.raja.fuzz;

import static org.junit.jupiter.api.Assertions.fail;

import net.jqwik.api.AfterFailureMode;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.EdgeCasesMode;
import net.jqwik.api.ForAll;
import net.jqwik.api.GenerationMode;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.ShrinkingMode;
import net.jqwik.api.Tag;
import net.jqwik.api.lifecycle.AddLifecycleHook;

/**
 * The fuzz test of the reader and the renderer: every shipped scene, mutated by 1 to 4
 * of the operators of {@link Mutation}, must be read into a scene or rejected with a positioned
 * {@code SceneException}, and a loaded scene must render tiny or be refused with a documented
 * exception; see {@link Oracle}. 10,000 cases with a fixed seed by default; {@link FuzzConfig}
 * tells how to run more ({@code -Draja.fuzz.tries=1000000}), with another seed, or gathering every
 * distinct failure. A failing case is minimized before it is reported (jqwik's own shrinking is
 * off: it would shrink the mutation parameters, not the text). See {@code docs/reliability.md}.
 */
@Tag("slow")
class SceneFuzzTest {

    /** The fixed seed of the normal runs. */
    static final String DEFAULT_SEED = "4004";

    /** In collect mode, the run stops after this many timeouts (their threads keep running). */
    static final int MAX_TIMEOUTS = 5;

    /** The time allowed to minimize a failing case, in milliseconds. */
    static final long MINIMIZE_MILLIS = 30_000;

    private static volatile FuzzStats stats = new FuzzStats();

    /** Starts the statistics of a run. */
    static FuzzStats startRun() {
        stats = new FuzzStats();
        return stats;
    }

    @AddLifecycleHook(FuzzSettings.class)
    @Property(tries = 10_000, seed = DEFAULT_SEED, shrinking = ShrinkingMode.OFF,
            afterFailure = AfterFailureMode.RANDOM_SEED, edgeCases = EdgeCasesMode.MIXIN,
            generation = GenerationMode.RANDOMIZED)
    void mutatedScenesAreReadOrRejectedAndRenderedOrRefused(@ForAll("mutatedScenes") FuzzCase c) {
        FuzzStats s = stats;
        int every = FuzzConfig.renderEvery();
        boolean render = every > 0 && s.cases() % every == 0;
        Oracle.Result r = Oracle.check(c.text(), render, FuzzConfig.timeoutMillis(), FuzzConfig.stackSize());
        FuzzStats.Failure first = s.record(c, r);
        if (!r.failed()) {
            return;
        }
        if (first != null && !(r.error() instanceof Oracle.Timeout)) {
            first.minimized = Minimizer.minimize(c.text(), render, r.signature(), MINIMIZE_MILLIS);
            first.minimizedResult = Oracle.check(first.minimized, render);
        }
        if (!FuzzConfig.collect()) {
            FuzzStats.Failure f = first != null ? first : s.failures().get(r.signature());
            fail(f.describe());
        }
        if (r.error() instanceof Oracle.Timeout && s.timeouts() >= MAX_TIMEOUTS) {
            // Each timed-out case leaves its thread running: do not pile them up.
            fail(MAX_TIMEOUTS + " cases timed out, stopping the collection; see the report");
        }
    }

    @Provide
    Arbitrary<FuzzCase> mutatedScenes() {
        return FuzzCase.arbitrary();
    }
}
