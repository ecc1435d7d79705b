package org.raja.tradeoff;

import org.raja.image.ImageComparison;
import org.raja.renderer.RenderStatistics;

/**
 * The measures of one setting on one scene.
 *
 * @param scene the scene's name in the outputs
 * @param setting the setting
 * @param medianSeconds the median time of its timed renders
 * @param minSeconds the least time
 * @param comparison its image compared with the reference
 * @param rays the ray counts of its render
 * @param pixels the pixels of the image
 * @param pareto whether no other result of the scene beats it in both time and PSNR
 */
public record Result(String scene, Setting setting, double medianSeconds, double minSeconds,
        ImageComparison comparison, RenderStatistics rays, long pixels, boolean pareto) {
    /** PSNR plotted for images equal to the reference. */
    public static final double PSNR_CAP = 99;

    /** @return the filtered PSNR, at most {@link #PSNR_CAP} */
    public double plottedPsnr() {
        return Math.min(PSNR_CAP, comparison.getFilteredPsnr());
    }

    /**
     * @param front whether it is on the Pareto front
     * @return this result so marked
     */
    public Result withPareto(boolean front) {
        return new Result(scene, setting, medianSeconds, minSeconds, comparison, rays, pixels, front);
    }
}
