package org.raja.texturedform;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.raja.Point3D;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.form.Plane;
import org.raja.form.Sphere;
import org.raja.intersection.Hit;
import org.raja.intersection.IntersectionState;
import org.raja.texture.LocalTexture;
import org.raja.texture.PlainTexture;

/**
 * A union of many members goes through a hierarchy; its answers must equal those of the
 * same members scanned (nested unions of fewer members than the threshold, which the
 * non-regularised union rule makes the same set with the same boundary).
 */
class UnionIndexTest {

    @Test
    void indexedUnionAnswersAsTheScannedOne() {
        Random r = new Random(20261212);
        PlainTexture tex = new PlainTexture(LocalTexture.diffuse(RGB.WHITE));
        for (int scene = 0; scene < 30; scene++) {
            int n = CompositeForm.INDEX_THRESHOLD + r.nextInt(40);
            List<TexturedForm> members = new ArrayList<>();
            for (int i = 0; i < n; i++) {
                if (r.nextInt(10) == 0) {
                    members.add(new BasicTexturedForm(new Plane(new Point3D(0, 0, -3 - r.nextDouble()),
                            new Vector3D(r.nextGaussian() * 0.1, r.nextGaussian() * 0.1, 1)), tex));
                } else {
                    members.add(new BasicTexturedForm(new Sphere(new Point3D(r.nextGaussian() * 2,
                            r.nextGaussian() * 2, r.nextGaussian() * 2), 0.2 + r.nextDouble()), tex));
                }
            }
            Union flat = new Union(members);
            List<TexturedForm> groups = new ArrayList<>();
            for (int i = 0; i < n; i += CompositeForm.INDEX_THRESHOLD - 1) {
                groups.add(new Union(members.subList(i, Math.min(n, i + CompositeForm.INDEX_THRESHOLD - 1))));
            }
            TexturedForm scanned = groups.size() < CompositeForm.INDEX_THRESHOLD ? new Union(groups) : null;
            if (scanned == null) {
                continue;
            }
            IntersectionState st = new IntersectionState();
            for (int k = 0; k < 300; k++) {
                Point3D o = new Point3D(r.nextGaussian() * 6, r.nextGaussian() * 6, r.nextGaussian() * 6);
                Ray ray = new Ray(o, new Vector3D(r.nextGaussian(), r.nextGaussian(), r.nextGaussian()));
                Hit a = new Hit();
                Hit b = new Hit();
                boolean ha = flat.nearestHit(ray, Double.POSITIVE_INFINITY, st, a);
                boolean hb = scanned.nearestHit(ray, Double.POSITIVE_INFINITY, st, b);
                assertEquals(hb, ha, "hit or miss, scene " + scene + " ray " + k);
                if (ha) {
                    assertEquals(b.getT(), a.getT(), "distance, scene " + scene + " ray " + k);
                    assertSame(b.getForm(), a.getForm());
                    assertEquals(b.isFlipped(), a.isFlipped());
                }
                Point3D p = new Point3D(r.nextGaussian() * 3, r.nextGaussian() * 3, r.nextGaussian() * 3);
                assertEquals(scanned.contains(p), flat.contains(p));
                assertEquals(scanned.strictlyContains(p), flat.strictlyContains(p));
            }
        }
    }
}
