package org.raja.tradeoff;

import java.util.ArrayList;
import java.util.List;

/** The Pareto front of a scene's results: those no other result beats in both time and PSNR. */
final class ParetoFront {
    private ParetoFront() {
    }

    /** Marks the results no other result beats in both time and PSNR. */
    static List<Result> mark(List<Result> results) {
        List<Result> out = new ArrayList<>(results.size());
        for (Result a : results) {
            boolean front = true;
            for (Result b : results) {
                if (b != a && b.medianSeconds() <= a.medianSeconds() && b.plottedPsnr() >= a.plottedPsnr()
                        && (b.medianSeconds() < a.medianSeconds() || b.plottedPsnr() > a.plottedPsnr())) {
                    front = false;
                    break;
                }
            }
            out.add(a.withPareto(front));
        }
        return out;
    }
}
