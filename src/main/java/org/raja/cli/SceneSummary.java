package org.raja.cli;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.IdentityHashMap;
import java.util.Map;
import java.util.TreeMap;
import org.raja.io.SceneAnalysis;
import org.raja.light.DirectionalLightSource;
import org.raja.light.LightSource;
import org.raja.light.PointLightSource;
import org.raja.scene.Camera;
import org.raja.scene.HorizontalCamera;
import org.raja.scene.Scene;
import org.raja.solid.Aggregate;
import org.raja.solid.BasicSolid;
import org.raja.solid.Solid;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.texturedform.Complement;
import org.raja.texturedform.CompositeForm;
import org.raja.texturedform.TexturedForm;

/**
 * Counts what a scene holds, for {@code raja check}, and prints what the library's
 * {@link SceneAnalysis} can tell of it without rendering (depth, copies of one form, priorities).
 */
final class SceneSummary {
    private int solids;
    private int aggregates;
    private int priorities;
    private final Map<String, Integer> forms = new TreeMap<>();
    private int formCount;
    private int pointLights;
    private int directionalLights;
    private int otherLights;
    private String camera;
    private SceneAnalysis analysis;

    static SceneSummary of(Scene scene) {
        SceneSummary s = new SceneSummary();
        s.analysis = SceneAnalysis.of(scene);
        Map<Object, Boolean> seen = new IdentityHashMap<>();
        Deque<Object> todo = new ArrayDeque<>();
        todo.push(scene.getWorld().getSolid());
        while (!todo.isEmpty()) {
            Object o = todo.pop();
            if (seen.put(o, Boolean.TRUE) != null) {
                continue;
            }
            if (o instanceof Aggregate) {
                Aggregate a = (Aggregate) o;
                s.aggregates++;
                s.priorities += a.getPriorities().getEdges().size();
                for (Solid m : a.getSolids()) {
                    todo.push(m);
                }
            } else if (o instanceof BasicSolid) {
                s.solids++;
                todo.push(((BasicSolid) o).getTexturedForm());
            } else if (o instanceof CompositeForm) {
                for (TexturedForm m : ((CompositeForm) o).getTexturedForms()) {
                    todo.push(m);
                }
            } else if (o instanceof Complement) {
                todo.push(((Complement) o).getTexturedForm());
            } else if (o instanceof BasicTexturedForm) {
                Object f = ((BasicTexturedForm) o).getForm();
                if (seen.put(f, Boolean.TRUE) == null) {
                    s.formCount++;
                    s.forms.merge(f.getClass().getSimpleName(), 1, Integer::sum);
                }
            } else if (o instanceof Solid) {
                s.solids++;
            }
        }
        for (LightSource l : scene.getWorld().getLights()) {
            if (l instanceof PointLightSource) {
                s.pointLights++;
            } else if (l instanceof DirectionalLightSource) {
                s.directionalLights++;
            } else {
                s.otherLights++;
            }
        }
        Camera c = scene.getCamera();
        if (c instanceof HorizontalCamera) {
            HorizontalCamera h = (HorizontalCamera) c;
            s.camera = "HorizontalCamera at " + h.getOrigin() + " looking along " + h.getDirection() + ", focal "
                    + h.getFocal() + ", screen " + h.getScreenWidth() + " x " + h.getScreenHeight();
        } else if (c instanceof org.raja.scene.CameraPath) {
            org.raja.scene.CameraPath p = (org.raja.scene.CameraPath) c;
            s.camera = "CameraPath of " + p.getKeys().size() + " keys, times " + plain(p.getStart())
                    + " to " + plain(p.getEnd()) + (p.isLoop() ? " (a loop)" : "")
                    + " (raja render --frames A..B)";
        } else {
            s.camera = c.getClass().getSimpleName();
        }
        return s;
    }

    private static String plain(double v) {
        return java.math.BigDecimal.valueOf(v).stripTrailingZeros().toPlainString();
    }

    int getSolids() {
        return solids;
    }

    int getForms() {
        return formCount;
    }

    String describe() {
        StringBuilder b = new StringBuilder();
        b.append("  solids: ").append(solids);
        if (aggregates > 0) {
            b.append(" in ").append(aggregates).append(aggregates == 1 ? " aggregate" : " aggregates")
                    .append(", ").append(priorities).append(priorities == 1 ? " priority" : " priorities");
        }
        b.append('\n');
        b.append("  forms: ").append(formCount);
        if (!forms.isEmpty()) {
            b.append(" (");
            String sep = "";
            for (Map.Entry<String, Integer> e : forms.entrySet()) {
                b.append(sep).append(e.getValue()).append(' ').append(e.getKey());
                sep = ", ";
            }
            b.append(')');
        }
        b.append('\n');
        int lights = pointLights + directionalLights + otherLights;
        b.append("  lights: ").append(lights);
        if (lights > 0) {
            b.append(" (").append(pointLights).append(" point, ").append(directionalLights).append(" directional");
            if (otherLights > 0) {
                b.append(", ").append(otherLights).append(" other");
            }
            b.append(')');
        }
        b.append('\n');
        b.append("  camera: ").append(camera).append('\n');
        b.append("  depth: ").append(analysis.getDepth()).append(analysis.getDepth() == 1 ? " level" : " levels")
                .append(" of solids and textured forms (at most ").append(analysis.getMaxDepth()).append(")\n");
        for (SceneAnalysis.Copies c : analysis.getCopies()) {
            b.append("  acne: ").append(c.form()).append(" is written ").append(c.objects())
                    .append(" times, as different objects: where the copies coincide, a ray leaving one meets"
                            + " another at once (acne, as in the original); write it once with a label and refer"
                            + " to it\n");
        }
        for (SceneAnalysis.Contact c : analysis.getContacts()) {
            b.append("  contact: ").append(c.first()).append(" and ").append(c.second()).append(" touch along ")
                    .append(c.form()).append(": one boundary between them, no priority needed\n");
        }
        if (analysis.isContactSearchIncomplete()) {
            b.append("  contact: the search for contacts stopped early (too many forms): some may not be listed\n");
        }
        for (SceneAnalysis.Overlap o : analysis.getOverlaps()) {
            b.append("  priority: ").append(o.first()).append(" and ").append(o.second()).append(" overlap")
                    .append(o.at() == null ? "" : " (at " + o.at() + ")")
                    .append(" with no priority between them: a ray meeting the overlap stops the render (")
                    .append(o.first().startsWith("@") && o.second().startsWith("@") ? "add " + o.first() + " >> "
                            + o.second() + " or the reverse" : "label them and state a priority").append(")\n");
        }
        if (analysis.hasMoreOverlaps()) {
            b.append("  priority: and more such pairs (").append(SceneAnalysis.MAX_OVERLAPS)
                    .append(" are listed per aggregate)\n");
        }
        if (analysis.isSearchIncomplete()) {
            b.append("  priority: the search for overlaps stopped early (more than ").append(SceneAnalysis.MAX_PAIRS)
                    .append(" pairs of solids in an aggregate): some may not be listed\n");
        }
        for (SceneAnalysis.Cycle c : analysis.getCycles()) {
            b.append("  priority: the priorities of ").append(String.join(", ", c.solids()))
                    .append(" form a cycle: a ray meeting a point all of them contain stops the render\n");
        }
        return b.toString();
    }
}
