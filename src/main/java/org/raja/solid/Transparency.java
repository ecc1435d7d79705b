package org.raja.solid;

import java.util.ArrayDeque;
import java.util.Collections;
import java.util.Deque;
import java.util.IdentityHashMap;
import java.util.Set;
import org.raja.texture.DamierTexture;
import org.raja.texture.PlainTexture;
import org.raja.texture.Texture;
import org.raja.texturedform.BasicTexturedForm;
import org.raja.texturedform.Complement;
import org.raja.texturedform.CompositeForm;
import org.raja.texturedform.TexturedForm;

/**
 * Whether a textured form may let light through, as far as its textures tell when it is built:
 * for the rule on refractive indices ({@code BasicSolid}) and for the analysis of priorities
 * (only a solid light may enter needs priorities over the solids it overlaps).
 */
public final class Transparency {
    private Transparency() {
    }

    /**
     * Walks the form's graph, each shared part once (a graph of shared parts is walked in the
     * number of its objects, not of its uses).
     *
     * @param form a textured form
     * @return false only when every leaf's textures are known to have no global transmission
     */
    public static boolean mayTransmit(TexturedForm form) {
        Set<TexturedForm> seen = Collections.newSetFromMap(new IdentityHashMap<>());
        Deque<TexturedForm> todo = new ArrayDeque<>();
        todo.push(form);
        while (!todo.isEmpty()) {
            TexturedForm f = todo.pop();
            if (!seen.add(f)) {
                continue;
            }
            if (f instanceof BasicTexturedForm) {
                BasicTexturedForm b = (BasicTexturedForm) f;
                if (mayTransmit(b.getTextureIn()) || mayTransmit(b.getTextureOut())) {
                    return true;
                }
            } else if (f instanceof Complement) {
                todo.push(((Complement) f).getTexturedForm());
            } else if (f instanceof CompositeForm) {
                for (TexturedForm m : ((CompositeForm) f).getTexturedForms()) {
                    todo.push(m);
                }
            } else {
                return true;
            }
        }
        return false;
    }

    private static boolean mayTransmit(Texture t) {
        if (t instanceof PlainTexture) {
            return !((PlainTexture) t).getLocalTexture().getKtg().isBlack();
        }
        if (t instanceof DamierTexture) {
            return !((DamierTexture) t).getKt().isBlack();
        }
        return true;
    }
}
