package org.raja.solid;

import org.raja.texture.DamierTexture;
import org.raja.texture.PlainTexture;
import org.raja.texture.Texture;
import org.raja.texturedform.BasicTexturedForm;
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
     * Walks the form's graph ({@link SceneGraph}), each shared part once.
     *
     * @param form a textured form
     * @return false only when every leaf's textures are known to have no global transmission
     */
    public static boolean mayTransmit(TexturedForm form) {
        if (form instanceof BasicTexturedForm) {
            // the common member, a leaf: answered without a walk (an aggregate of millions asks)
            BasicTexturedForm leaf = (BasicTexturedForm) form;
            return mayTransmit(leaf.getTextureIn()) || mayTransmit(leaf.getTextureOut());
        }
        return !SceneGraph.walk(form, new SceneGraph.Visitor() {
            @Override
            public boolean leaf(BasicTexturedForm leaf, BasicSolid in) {
                return !(mayTransmit(leaf.getTextureIn()) || mayTransmit(leaf.getTextureOut()));
            }

            @Override
            public boolean otherForm(TexturedForm other, BasicSolid in) {
                return false;
            }
        });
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
