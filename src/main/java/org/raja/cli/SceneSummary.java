package org.raja.cli;

import java.util.Collections;
import java.util.IdentityHashMap;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import org.raja.check.Contact;
import org.raja.check.Copies;
import org.raja.check.Cycle;
import org.raja.check.Overlap;
import org.raja.check.SceneCheck;
import org.raja.form.Form;
import org.raja.light.DirectionalLightSource;
import org.raja.light.LightSource;
import org.raja.light.PointLightSource;
import org.raja.scene.Camera;
import org.raja.scene.HorizontalCamera;
import org.raja.scene.Scene;
import org.raja.solid.Aggregate;
import org.raja.solid.BasicSolid;
import org.raja.solid.SceneGraph;
import org.raja.solid.Solid;
import org.raja.texturedform.BasicTexturedForm;

/**
 * Counts what a scene holds, for {@code raja check}, in one walk ({@link SceneGraph}), and prints
 * what {@link SceneCheck} tells of it without rendering (depth, copies of one form, priorities).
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
    private SceneCheck analysis;

    static SceneSummary of(Scene scene) {
        SceneSummary s = new SceneSummary();
        s.analysis = SceneCheck.of(scene);
        Set<Form> seen = Collections.newSetFromMap(new IdentityHashMap<>());
        SceneGraph.walk(scene.getWorld().getSolid(), new SceneGraph.Visitor() {
            @Override
            public boolean aggregate(Aggregate a) {
                s.aggregates++;
                s.priorities += a.getPriorities().getEdges().size();
                return true;
            }

            @Override
            public boolean basicSolid(BasicSolid solid) {
                s.solids++;
                return true;
            }

            @Override
            public boolean otherSolid(Solid solid) {
                s.solids++;
                return true;
            }

            @Override
            public boolean leaf(BasicTexturedForm leaf, BasicSolid in) {
                Form f = leaf.getForm();
                if (seen.add(f)) {
                    s.formCount++;
                    s.forms.merge(f.getClass().getSimpleName(), 1, Integer::sum);
                }
                return true;
            }
        });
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
        for (Copies c : analysis.getCopies()) {
            b.append("  acne: ").append(c.form()).append(" is written ").append(c.objects())
                    .append(" times, as different objects: where the copies coincide, a ray leaving one meets"
                            + " another at once (acne, as in the original); write it once with a label and refer"
                            + " to it\n");
        }
        for (Contact c : analysis.getContacts()) {
            b.append("  contact: ").append(c.first()).append(" and ").append(c.second()).append(" touch along ")
                    .append(c.form()).append(": one boundary between them, no priority needed\n");
        }
        if (analysis.isContactSearchIncomplete()) {
            b.append("  contact: the search for contacts stopped early (too many forms): some may not be listed\n");
        }
        for (Overlap o : analysis.getOverlaps()) {
            b.append("  priority: ").append(o.first()).append(" and ").append(o.second()).append(" overlap")
                    .append(o.at() == null ? "" : " (at " + o.at() + ")")
                    .append(" with no priority between them: a ray meeting the overlap stops the render (")
                    .append(o.first().startsWith("@") && o.second().startsWith("@") ? "add " + o.first() + " >> "
                            + o.second() + " or the reverse" : "label them and state a priority").append(")\n");
        }
        if (analysis.hasMoreOverlaps()) {
            b.append("  priority: and more such pairs (").append(SceneCheck.MAX_OVERLAPS)
                    .append(" are listed per aggregate)\n");
        }
        if (analysis.isSearchIncomplete()) {
            b.append("  priority: the search for overlaps stopped early (more than ").append(SceneCheck.MAX_PAIRS)
                    .append(" pairs of solids in an aggregate): some may not be listed\n");
        }
        for (Cycle c : analysis.getCycles()) {
            b.append("  priority: the priorities of ").append(String.join(", ", c.solids()))
                    .append(" form a cycle: a ray meeting a point all of them contain stops the render\n");
        }
        return b.toString();
    }
}
