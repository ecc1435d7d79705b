package org.raja.form;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.renderer.RenderOptions;
import org.raja.renderer.Renderer;

/**
 * The checking mode of user forms ({@code raja.checkForms=true}): the checks themselves, on a
 * deliberately broken form, and the mode as a user turns it on, in a JVM of its own (the flag
 * is read once, when {@link BasicForm} loads; this JVM runs without it).
 */
class FormCheckTest {
    private static final Ray RAY = new Ray(new Point3D(-8, 0.3, 0.2), new Vector3D(1, 0, 0));

    /** Runs the check on what the ball returns for {@link #RAY}, as {@code intersections} does. */
    private static void check(CrookedBall.Defect defect) {
        CrookedBall ball = new CrookedBall(defect);
        double[] out = new double[4];
        Point3D o = RAY.getOrigin();
        Vector3D d = RAY.getDirection();
        int n = ball.roots(o.getX(), o.getY(), o.getZ(), d.getX(), d.getY(), d.getZ(), out);
        FormCheck.check(ball, RAY, n, out, Double.POSITIVE_INFINITY);
    }

    @Test
    void aCorrectFormAndTheLibrarysOwnPass() {
        check(CrookedBall.Defect.NONE);
        double[] out = new double[4];
        for (BasicForm f : List.of(new Sphere(Point3D.ORIGIN, 2), new Plane(Point3D.ORIGIN, new Vector3D(1, 1, 0)),
                new Cylinder(Point3D.ORIGIN, new Vector3D(0, 1, 1), 1), new Cone(Point3D.ORIGIN, new Vector3D(1, 0.2, 0),
                        0.3), new Torus(Point3D.ORIGIN, new Vector3D(0, 0, 1), 2, 0.5))) {
            int n = f.intersections(RAY, Double.POSITIVE_INFINITY, out);
            assertTrue(n > 0, f::toString);
            FormCheck.check(f, RAY, n, out, Double.POSITIVE_INFINITY);
        }
    }

    @Test
    void eachBrokenRuleIsReportedWithTheFormsClass() {
        String[][] cases = {
            {"UNSORTED_ROOTS", "out of ascending order"},
            {"NAN_ROOT", "NaN as root 2 of 2"},
            {"TOO_MANY_ROOTS", "count of 3 roots, outside 0..2"},
            {"LONG_NORMAL", "of length 1.99"},
        };
        for (String[] c : cases) {
            FormContractException e = assertThrows(FormContractException.class,
                    () -> check(CrookedBall.Defect.valueOf(c[0])), c[0]);
            assertTrue(e.getMessage().startsWith("form org.raja.form.CrookedBall broke the BasicForm contract: "),
                    e.getMessage());
            assertTrue(e.getMessage().contains(c[1]), e.getMessage());
            assertTrue(e.getMessage().contains("raja.checkForms=true"), e.getMessage());
        }
    }

    @Test
    void offByDefaultABrokenNormalIsNotNoticed() {
        assertFalse(BasicForm.CHECK_FORMS, "the suite runs without -Draja.checkForms=true");
        new Renderer(RenderOptions.builder().size(8, 8).build()).render(
                CheckedFormRender.scene(CrookedBall.Defect.LONG_NORMAL));
    }

    @Test
    void turnedOnTheRenderStopsAtTheBrokenFormAndPassesACorrectOne() throws Exception {
        Run ok = run(true, "NONE");
        assertEquals(0, ok.code, ok.out);
        assertTrue(ok.out.contains("RENDERED checkForms=true"), ok.out);
        for (String defect : new String[] {"UNSORTED_ROOTS", "NAN_ROOT", "TOO_MANY_ROOTS", "LONG_NORMAL"}) {
            Run r = run(true, defect);
            assertEquals(3, r.code, defect + ": " + r.out);
            assertTrue(r.out.startsWith("FormContractException: form org.raja.form.CrookedBall broke the BasicForm"
                    + " contract: "), r.out);
        }
        Run off = run(false, "LONG_NORMAL");
        assertEquals(0, off.code, off.out);
        assertTrue(off.out.contains("RENDERED checkForms=false"), off.out);
    }

    private record Run(int code, String out) {
    }

    private static Run run(boolean checking, String defect) throws IOException, InterruptedException {
        List<String> cmd = new java.util.ArrayList<>();
        cmd.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        if (checking) {
            cmd.add("-Draja.checkForms=true");
        }
        cmd.addAll(List.of("-cp", System.getProperty("java.class.path"), CheckedFormRender.class.getName(), defect));
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(p.waitFor(60, TimeUnit.SECONDS), out);
        return new Run(p.exitValue(), out);
    }
}
