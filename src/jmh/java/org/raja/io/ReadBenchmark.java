package org.raja.io;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;

/**
 * Times reading a scene file in one JVM, both ways: streaming ({@link SceneReader#read(Path)}: parse
 * and bind in one pass) and as a tree ({@link SceneParser#parse(Path)} then
 * {@link SceneReader#bind(SceneNode, Class)}), alternating, after warm-up runs. Prints each run
 * and the median MB/s of each way. A plain program, run with
 * {@code scripts/jmh.sh --main org.raja.io.ReadBenchmark FILE [RUNS] [stream|tree|both]}.
 */
public final class ReadBenchmark {

    private ReadBenchmark() {
    }

    /**
     * @param args the file, the count of timed runs of each way (default 5), and which ways
     * @throws Exception if the file cannot be read
     */
    public static void main(String[] args) throws Exception {
        Path file = Path.of(args[0]);
        int runs = args.length > 1 ? Integer.parseInt(args[1]) : 5;
        String ways = args.length > 2 ? args[2] : "both";
        double mb = Files.size(file) / 1e6;
        SceneReader reader = SceneReader.standard();
        boolean stream = !ways.equals("tree");
        boolean tree = !ways.equals("stream");
        double[] s = new double[runs];
        double[] t = new double[runs];
        for (int i = -2; i < runs; i++) {
            if (stream) {
                long t0 = System.nanoTime();
                reader.read(file);
                double sec = (System.nanoTime() - t0) / 1e9;
                System.out.printf("%s stream %.2f s %.1f MB/s%n", i < 0 ? "warm-up" : "run", sec, mb / sec);
                if (i >= 0) {
                    s[i] = mb / sec;
                }
            }
            if (tree) {
                long t0 = System.nanoTime();
                reader.bind(SceneParser.parse(file), org.raja.scene.Scene.class);
                double sec = (System.nanoTime() - t0) / 1e9;
                System.out.printf("%s tree %.2f s %.1f MB/s%n", i < 0 ? "warm-up" : "run", sec, mb / sec);
                if (i >= 0) {
                    t[i] = mb / sec;
                }
            }
        }
        Arrays.sort(s);
        Arrays.sort(t);
        System.out.printf("%s, %.1f MB: median stream %.1f MB/s, tree %.1f MB/s%n", file, mb,
                stream ? s[runs / 2] : Double.NaN, tree ? t[runs / 2] : Double.NaN);
    }
}
