package org.raja.texturedform;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Collections;
import java.util.Deque;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Set;
import org.raja.form.BasicForm;
import org.raja.form.Form;

/** The distinct basic forms a textured form is built on. */
public final class BasicForms {
    private BasicForms() {
    }

    /**
     * Walks the form's graph through unions, intersections and complements, each shared part
     * once (a graph of shared parts is walked in the number of its objects, not its uses).
     *
     * @param root a textured form
     * @return its basic forms, each once, in the order met; null when the graph holds a
     *         textured form of another kind, whose forms are not known
     */
    public static List<BasicForm> of(TexturedForm root) {
        if (root instanceof BasicTexturedForm) {
            // the common member, a leaf: no walk (an aggregate of millions asks for each)
            Form f = ((BasicTexturedForm) root).getForm();
            return f instanceof BasicForm ? List.of((BasicForm) f) : List.of();
        }
        List<BasicForm> out = new ArrayList<>();
        Set<Object> seen = Collections.newSetFromMap(new IdentityHashMap<>());
        Deque<TexturedForm> todo = new ArrayDeque<>();
        todo.push(root);
        while (!todo.isEmpty()) {
            TexturedForm f = todo.pop();
            if (!seen.add(f)) {
                continue;
            }
            if (f instanceof CompositeForm) {
                ((CompositeForm) f).getTexturedForms().forEach(todo::push);
            } else if (f instanceof Complement) {
                todo.push(((Complement) f).getTexturedForm());
            } else if (f instanceof BasicTexturedForm) {
                if (((BasicTexturedForm) f).getForm() instanceof BasicForm && seen.add(((BasicTexturedForm) f).getForm())) {
                    out.add((BasicForm) ((BasicTexturedForm) f).getForm());
                }
            } else {
                return null;
            }
        }
        return out;
    }
}
