package org.raja.fuzz;

import java.util.List;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.Tuple;
import org.raja.form.ShapeDepth;

/**
 * A fuzz case: a seed scene and the 1 to 4 mutations applied to it, in order. Its {@link
 * #toString()} describes the case (printed by jqwik with a failure); {@link #text()} is the
 * mutated text, computed once.
 */
final class FuzzCase {
    private final int seed;
    private final List<Mutation> mutations;
    private final String text;

    FuzzCase(int seed, List<Mutation> mutations) {
        this.seed = seed;
        this.mutations = List.copyOf(mutations);
        List<FuzzSeeds.Seed> seeds = FuzzSeeds.all();
        String t = seeds.get(seed % seeds.size()).text();
        for (Mutation m : this.mutations) {
            t = m.apply(t);
        }
        this.text = t;
    }

    /** @return the seed scene */
    FuzzSeeds.Seed seed() {
        List<FuzzSeeds.Seed> seeds = FuzzSeeds.all();
        return seeds.get(seed % seeds.size());
    }

    /** @return the mutations, in the order applied */
    List<Mutation> mutations() {
        return mutations;
    }

    /** @return the mutated text */
    String text() {
        return text;
    }

    @Override
    public String toString() {
        return seed().name() + " " + mutations + " -> " + text.length() + " chars";
    }

    // ------------------------------------------------------------------ the arbitrary

    /** @return the arbitrary of fuzz cases: a seed and 1 to 4 mutations */
    static Arbitrary<FuzzCase> arbitrary() {
        int seeds = FuzzSeeds.all().size();
        return Combinators.combine(Arbitraries.integers().between(0, seeds - 1),
                mutation().list().ofMinSize(1).ofMaxSize(4)).as(FuzzCase::new);
    }

    /**
     * Sizes through a code in 1..20,000: a code divisible by 200 (not an end of the range) gives a
     * rare size, one in 5 of the others a size in 65..medium, the rest 1..common.
     */
    private static Arbitrary<Integer> sized(int common, int medium, java.util.function.IntUnaryOperator rare) {
        return Arbitraries.integers().between(1, 19_999).map(c -> c % 200 == 0 ? rare.applyAsInt(c / 200)
                : c % 5 == 0 ? 65 + c % (medium - 64) : 1 + c % common);
    }

    /** @return the arbitrary of single mutations, weighted */
    @SuppressWarnings("unchecked")
    static Arbitrary<Mutation> mutation() {
        Arbitrary<Integer> at = Arbitraries.integers().between(0, Integer.MAX_VALUE);
        Arbitrary<Integer> small = Arbitraries.integers().between(0, 1 << 16);
        Arbitrary<Integer> run = Arbitraries.frequencyOf(
                Tuple.of(8, Arbitraries.integers().between(1, 16)),
                Tuple.of(3, Arbitraries.integers().between(17, 400)),
                Tuple.of(1, Arbitraries.integers().between(401, 20_000)));
        Arbitrary<Integer> nameLength = Arbitraries.frequencyOf(
                Tuple.of(2, Arbitraries.of(1023, 1024, 1025, 100_000)),
                Tuple.of(1, Arbitraries.integers().between(1, 2000)));
        Arbitrary<Integer> depth = Arbitraries.frequencyOf(
                Tuple.of(12, Arbitraries.integers().between(1, 64)),
                Tuple.of(3, Arbitraries.integers().between(65, 2000)),
                Tuple.of(2, Arbitraries.integers().between(4088, 4100)),
                Tuple.of(1, Arbitraries.integers().between(4101, 100_000)));
        Arbitrary<Integer> times = Arbitraries.frequencyOf(
                Tuple.of(9, Arbitraries.just(1)),
                Tuple.of(1, Arbitraries.integers().between(2, 50)));
        Arbitrary<Mutation> delete = Combinators.combine(at, run).as(Mutation.DeleteRun::new);
        Arbitrary<Mutation> copy = Combinators.combine(at, at, run).as(Mutation.InsertCopy::new);
        Arbitrary<Mutation> token = Combinators.combine(at, small, times).as(Mutation.InsertToken::new);
        Arbitrary<Mutation> truncate = at.map(Mutation.Truncate::new);
        Arbitrary<Integer> count = Arbitraries.frequencyOf(
                Tuple.of(8, Arbitraries.just(1)),
                Tuple.of(3, Arbitraries.integers().between(2, 8)),
                Tuple.of(1, Arbitraries.just(Integer.MAX_VALUE)));
        Arbitrary<Mutation> number = Combinators.combine(small, count, small).as(Mutation.ReplaceNumbers::new);
        Arbitrary<Mutation> longName = Combinators.combine(small, nameLength).as(Mutation.LongName::new);
        Arbitrary<Mutation> typo = Combinators.combine(small, small, small, small).as(Mutation.Typo::new);
        Arbitrary<Mutation> duplicate = small.map(Mutation.DuplicateField::new);
        Arbitrary<Mutation> nest = Combinators.combine(small, depth, small).as(Mutation.Nest::new);
        Arbitrary<Mutation> swap = Combinators.combine(small, small).as(Mutation.SwapLabels::new);
        Arbitrary<Mutation> unlabel = small.map(Mutation.RemoveLabelDefinition::new);
        Arbitrary<Mutation> graft = Combinators.combine(small, small, small).as(Mutation.Graft::new);
        Arbitrary<Mutation> priority = Combinators.combine(small, small, small).as(Mutation.AddPriority::new);
        Arbitrary<Mutation> share = Combinators.combine(small, Arbitraries.integers().between(1,
                FuzzConfig.shareLevels()), small).as(Mutation.Share::new);
        // Chains through labels and solids sharing a form: mostly short; rarely (1 code in 200)
        // around the depth limit or far beyond it, or tens of thousands of solids, each such case
        // reading megabytes for seconds. Sizes come through a code so that jqwik's edge cases
        // (the ends of ranges, mixed in often) stay small.
        Arbitrary<Integer> chain = sized(64, 2000, c -> c % 2 == 0
                ? ShapeDepth.MAX - 8 + c % 17 : ShapeDepth.MAX + 9 + (int) ((c * 7919L) % 70_000));
        Arbitrary<Mutation> labelChain = Combinators.combine(small, chain, small).as(Mutation.LabelChain::new);
        Arbitrary<Integer> copies = sized(64, 500, c -> 2001 + (int) ((c * 7919L) % 48_000));
        Arbitrary<Mutation> shareForm = Combinators.combine(small, copies, small).as(Mutation.ShareForm::new);
        Arbitrary<Mutation> hugeColour = Combinators.combine(small, small, small).as(Mutation.HugeColour::new);
        // Nested aggregates, whose cost once grew as 2^levels (issue 24, item 1): now linear, so
        // that 40 levels render at once; beyond the depth limit a clean refusal.
        Arbitrary<Integer> levels = Arbitraries.frequencyOf(
                Tuple.of(6, Arbitraries.integers().between(1, 12)),
                Tuple.of(3, Arbitraries.integers().between(13, 40)),
                Tuple.of(1, Arbitraries.integers().between(41, 300)));
        Arbitrary<Mutation> nestAggregates = Combinators.combine(small, levels, small).as(Mutation.NestAggregates::new);
        return Arbitraries.frequencyOf(
                Tuple.of(3, delete),
                Tuple.of(3, copy),
                Tuple.of(3, token),
                Tuple.of(1, truncate),
                Tuple.of(6, number),
                Tuple.of(1, longName),
                Tuple.of(3, typo),
                Tuple.of(2, duplicate),
                Tuple.of(2, nest),
                Tuple.of(2, swap),
                Tuple.of(2, unlabel),
                Tuple.of(4, graft),
                Tuple.of(2, priority),
                Tuple.of(1, share),
                Tuple.of(1, labelChain),
                Tuple.of(1, shareForm),
                Tuple.of(2, hugeColour),
                Tuple.of(1, nestAggregates));
    }
}
