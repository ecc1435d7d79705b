package org.raja.cli;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.Callable;
import org.raja.Numbers;
import org.raja.file.FileErrors;
import org.raja.io.SceneReader;
import org.raja.io.SceneRegistry;
import org.raja.renderer.GridSampler;
import org.raja.renderer.CostGuard;
import org.raja.renderer.RenderOptions;
import org.raja.scene.Scene;
import org.raja.tradeoff.Reference;
import org.raja.tradeoff.Result;
import org.raja.tradeoff.Setting;
import org.raja.tradeoff.StudyParameters;
import org.raja.tradeoff.Sweeps;
import org.raja.tradeoff.TradeoffStudy;
import org.raja.tradeoff.report.TradeoffReport;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code raja tradeoff}: measures the trade of speed for accuracy. For each scene it renders
 * a reference (16x16 grid, depth 16, exact by default; a cost guard lowers the depth when a probe
 * estimates the reference over {@code --reference-budget}), then a
 * sweep of depths, accuracies, samplers and levels, and writes {@code tradeoff.csv},
 * {@code tradeoff.md} and one chart per scene ({@code tradeoff.png} for the first,
 * {@code tradeoff-SCENE.png} for each). The study is {@link TradeoffStudy}'s; this command
 * reads the options and the scenes, and turns the study's {@link IllegalArgumentException}s
 * into usage errors.
 */
@Command(versionProvider = RajaCommand.Version.class, name = "tradeoff", mixinStandardHelpOptions = true,
        description = {"Measures speed against accuracy: renders a high-quality reference of each scene, then a "
            + "sweep of depths, accuracies, samplers and levels, each timed (median of repeats after a warm-up, "
            + "settings interleaved) and compared with the reference (filtered PSNR, maximum error, share of "
            + "pixels off by more than 2/255, rays traced).",
            "Writes DIR/tradeoff.csv, DIR/tradeoff.md and DIR/tradeoff.png (PSNR against time, Pareto front)."})
final class TradeoffCommand implements Callable<Integer> {
    @Parameters(arity = "0..*", paramLabel = "SCENE", description = "the scene files")
    private List<Path> scenes;

    @Option(names = {"-r", "--resolution"}, paramLabel = "WxH", defaultValue = "320x240",
            description = "image size in pixels (default: ${DEFAULT-VALUE})")
    private String resolution;

    @Option(names = "--out", paramLabel = "DIR", defaultValue = "tradeoff",
            description = "the directory of the outputs (default: ${DEFAULT-VALUE})")
    private Path out;

    @Option(names = "--repeats", paramLabel = "N", defaultValue = "3",
            description = "timed renders per setting, after one warm-up; the median is reported (default: ${DEFAULT-VALUE})")
    private int repeats;

    @Option(names = "--sweep", paramLabel = "full|quick", defaultValue = "full",
            description = "the settings: full (basic at depth 1-8 and accuracy 0-16, grid 2-4, adaptive 2-4 x "
                    + "thresholds 0.05, 0.1, 0.2 and adaptive 8, sobol 2 and 4, adaptive 4 at depth 3 and 8 and "
                    + "accuracy 0 and 4) or quick (5 cheap settings) (default: ${DEFAULT-VALUE})")
    private String sweep;

    @Option(names = "--setting", paramLabel = "SPEC",
            description = "measure these settings instead of a sweep (repeatable): "
                    + "SAMPLER[:LEVEL][:tTHRESHOLD][:dDEPTH][:aACCURACY], e.g. grid:4 or adaptive:4:t0.1:d5")
    private List<String> settings;

    @Option(names = "--reference-level", paramLabel = "L", defaultValue = "16",
            description = "grid level of the reference (default: ${DEFAULT-VALUE})")
    private int referenceLevel;

    @Option(names = "--reference-depth", paramLabel = "D", defaultValue = "16",
            description = "depth of the reference, the most it is rendered at: the cost guard may lower it "
                    + "(default: ${DEFAULT-VALUE})")
    private int referenceDepth;

    @Option(names = "--reference-accuracy", paramLabel = "X", defaultValue = "0",
            description = "cut-level factor of the reference, as render --accuracy; 0 is exact "
                    + "(default: ${DEFAULT-VALUE})")
    private double referenceAccuracy;

    @Option(names = "--reference-budget", paramLabel = "SECONDS", defaultValue = "600",
            description = "cost guard: a 16x12 probe estimates the reference's time, and its depth is lowered one "
                    + "step at a time until the estimate fits these seconds (or depth 1); the depth used is logged "
                    + "and in tradeoff.md and the reference's file name; 0 disables the guard "
                    + "(default: ${DEFAULT-VALUE})")
    private double referenceBudget;

    @Option(names = "--budget", paramLabel = "SECONDS", defaultValue = "" + CostGuard.DEFAULT_BUDGET,
            description = "cost guard of the settings, as render --budget: every setting's render is estimated before "
                    + "the study starts, and one estimated over these seconds is refused (exit 2); 0 disables it "
                    + "(default: ${DEFAULT-VALUE})")
    private double budget;

    @Option(names = "--reuse-reference",
            description = "read the reference from DIR/reference-SCENE-WxH-aL-dD[-accX].png when it exists (it is "
                    + "always written there): first at the requested depth, without a probe; else the guard "
                    + "chooses the depth and that depth's file is read, or rendered")
    private boolean reuseReference;

    @Option(names = "--redraw", description = "render nothing: redraw the charts from DIR/tradeoff.csv (with -r, "
            + "the titles give that size: the CSV does not hold it)")
    private boolean redraw;

    @picocli.CommandLine.Spec
    private picocli.CommandLine.Model.CommandSpec spec;

    @Option(names = "--threads", paramLabel = "N", description = "render threads (default: the available processors)")
    private Integer threads;

    @Option(names = {"-v", "--debug"}, description = "show stack traces of errors")
    private boolean debug;

    @Override
    public Integer call() {
        if (Files.exists(out) && !Files.isDirectory(out)) {
            throw new UsageException("invalid value for --out: " + out + " is not a directory (it holds the study's "
                    + "tradeoff.csv, tradeoff.md and charts)");
        }
        if (redraw) {
            Path csv = out.resolve("tradeoff.csv");
            if (!Files.exists(csv)) {
                throw new UsageException("no " + csv + ": --redraw draws the charts of a study that wrote it");
            }
            List<Result> all;
            try {
                all = TradeoffReport.readCsv(csv);
            } catch (IllegalArgumentException | UncheckedIOException e) {
                throw new UsageException(e.getMessage());
            }
            // the CSV has no image size: the titles have one when -r gives it
            int[] size = spec.commandLine().getParseResult().hasMatchedOption("-r")
                    ? RenderCommand.parseResolution(resolution) : null;
            System.setProperty("java.awt.headless", "true");
            List<String> names = new ArrayList<>();
            all.forEach(r -> {
                if (!names.contains(r.scene())) {
                    names.add(r.scene());
                }
            });
            for (String name : names) {
                List<Result> results = new ArrayList<>();
                all.stream().filter(r -> r.scene().equals(name)).forEach(results::add);
                String title = size != null
                        ? String.format(Locale.ROOT, "%s, %dx%d: filtered PSNR against time", name, size[0], size[1])
                        : name + ": filtered PSNR against time";
                TradeoffReport.writeChart(out.resolve("tradeoff-" + name + ".png"), results, title);
                if (name.equals(names.get(0))) {
                    TradeoffReport.writeChart(out.resolve("tradeoff.png"), results, title);
                }
            }
            return Main.OK;
        }
        if (scenes == null || scenes.isEmpty()) {
            throw new UsageException("a SCENE is required (or --redraw)");
        }
        int[] size = RenderCommand.parseResolution(resolution);
        if (repeats < 1) {
            throw new UsageException("invalid value for --repeats: must be at least 1, was " + repeats);
        }
        if (referenceLevel < 1 || referenceLevel > GridSampler.MAX_LEVEL) {
            throw new UsageException("invalid value for --reference-level: must lie in 1.." + GridSampler.MAX_LEVEL);
        }
        if (referenceDepth < 1 || referenceDepth > RenderOptions.MAX_DEPTH) {
            throw new UsageException("invalid value for --reference-depth: must lie in 1.." + RenderOptions.MAX_DEPTH);
        }
        if (!(referenceAccuracy >= 0) || Double.isInfinite(referenceAccuracy)) {
            throw new UsageException("invalid value for --reference-accuracy: must be a finite number, at least 0 "
                    + "(0: exact), was " + Numbers.plain(referenceAccuracy));
        }
        if (!(budget >= 0) || Double.isInfinite(budget)) {
            throw new UsageException("invalid value for --budget: must be a finite number of seconds, at least 0 "
                    + "(0: no cost guard), was " + Numbers.plain(budget));
        }
        if (!(referenceBudget >= 0) || Double.isInfinite(referenceBudget)) {
            throw new UsageException("invalid value for --reference-budget: must be a finite number of seconds, at "
                    + "least 0 (0: no cost guard), was " + Numbers.plain(referenceBudget));
        }
        try {
            // the image and the threads of every render, checked before the first (the reference)
            RenderOptions.Builder b = RenderOptions.builder().size(size[0], size[1]);
            if (threads != null) {
                b.threads(threads);
            }
            b.build();
        } catch (IllegalArgumentException e) {
            throw new UsageException(e.getMessage());
        }
        // every setting is parsed and checked (sampler, depth, accuracy) before anything is rendered
        List<Setting> list = new ArrayList<>();
        if (settings != null && !settings.isEmpty()) {
            for (String s : settings) {
                try {
                    list.add(Setting.parse(s));
                } catch (IllegalArgumentException e) {
                    throw new UsageException(e.getMessage());
                }
            }
        } else if (sweep.equals("full")) {
            list.addAll(Sweeps.fullSweep());
        } else if (sweep.equals("quick")) {
            list.addAll(Sweeps.quickSweep());
        } else {
            throw new UsageException("invalid value for --sweep: expected full or quick, found '" + sweep + "'");
        }
        SceneReader reader = new SceneReader(SceneRegistry.withInstalledExtensions(TradeoffCommand.class.getClassLoader()));
        List<Scene> read = new ArrayList<>();
        for (Path p : scenes) {
            read.add(reader.read(p));
        }
        if (budget != 0) {
            // every setting's render estimated before anything is rendered (the reference has its own guard)
            for (int k = 0; k < read.size(); k++) {
                for (Setting st : list) {
                    RenderOptions.Builder b = RenderOptions.builder().size(size[0], size[1]).depth(st.depth())
                            .accuracy(st.accuracy()).sampler(st.toSampler());
                    if (threads != null) {
                        b.threads(threads);
                    }
                    CostGuard.Estimate e = CostGuard.estimate(read.get(k), b.build(), budget);
                    if (!e.fits()) {
                        throw new UsageException("setting " + st.label() + " on " + scenes.get(k).getFileName() + ": "
                                + e.describe() + ", over --budget " + Numbers.plain(budget) + " s. Ways on: "
                                + (e.getFittingDepth() > 0 ? "depth d" + e.getFittingDepth() + " fits the budget; " : "")
                                + (e.getFittingAccuracy() > 0 ? "accuracy a" + Numbers.plain(e.getFittingAccuracy())
                                        + " fits the budget; " : "")
                                + "--budget 0 renders anyway");
                    }
                }
            }
        }
        try {
            Files.createDirectories(out);
        } catch (IOException e) {
            throw new UsageException("cannot create the --out directory " + out + ": " + FileErrors.reason(e));
        }
        System.setProperty("java.awt.headless", "true");
        TradeoffStudy study = new TradeoffStudy(new StudyParameters(size[0], size[1], referenceLevel, referenceDepth,
                referenceAccuracy, referenceBudget, repeats, threads, out, reuseReference), System.err);
        List<Result> all = new ArrayList<>();
        for (int k = 0; k < read.size(); k++) {
            String name = RenderCommand.baseName(scenes.get(k).getFileName().toString());
            List<Result> results = study.run(name, read.get(k), list);
            all.addAll(results);
            String title = String.format(Locale.ROOT, "%s, %dx%d: filtered PSNR against time", name, size[0], size[1]);
            TradeoffReport.writeChart(out.resolve("tradeoff-" + name + ".png"), results, title);
            if (k == 0) {
                TradeoffReport.writeChart(out.resolve("tradeoff.png"), results, title);
            }
            // written after each scene, so that a long study leaves its finished part
            TradeoffReport.writeCsv(out.resolve("tradeoff.csv"), all);
            TradeoffReport.writeMarkdown(out.resolve("tradeoff.md"), all, header(size, study.references()));
        }
        System.err.println("wrote " + out.resolve("tradeoff.csv") + ", " + out.resolve("tradeoff.md") + " and charts");
        return Main.OK;
    }

    private String header(int[] size, Map<String, Reference> references) {
        return String.format(Locale.ROOT, "# Speed against accuracy%n%n%dx%d, %d threads; reference: %dx%d grid, %s, "
                + "%s. Time: median of %d in-process renders after a warm-up, settings interleaved. PSNR after "
                + "a 2x2 box filter; \"off\": some channel differs by more than 2/255.%n", size[0], size[1],
                threads != null ? threads : Runtime.getRuntime().availableProcessors(), referenceLevel, referenceLevel,
                depths(references), TradeoffStudy.accuracyLabel(referenceAccuracy), repeats);
    }

    /**
     * The reference depths of the header: "depth 16" when every scene used the requested depth,
     * else each scene's, and why they are lower.
     */
    private String depths(Map<String, Reference> references) {
        Set<Integer> used = new TreeSet<>();
        references.values().forEach(r -> used.add(r.getDepth()));
        boolean lowered = references.values().stream().anyMatch(r -> r.getDepth() != r.getRequestedDepth());
        if (!lowered) {
            return "depth " + referenceDepth;
        }
        String why = String.format(Locale.ROOT, " (lowered from %d by the cost guard: estimated over "
                + "--reference-budget %s s)", referenceDepth, Numbers.plain(referenceBudget));
        if (used.size() == 1) {
            return "depth " + used.iterator().next() + why;
        }
        StringBuilder b = new StringBuilder("depth");
        references.forEach((name, r) -> b.append(b.length() > 5 ? ", " : " ").append(r.getDepth()).append(" for ")
                .append(name));
        return b.append(why).toString();
    }
}
