package org.raja.renderer;

import org.raja.LightRay;
import org.raja.RGB;
import org.raja.Ray;
import org.raja.Vector3D;
import org.raja.geometry.SolidLocalGeometry;
import org.raja.intersection.Hit;
import org.raja.light.DirectionalLightSource;
import org.raja.light.LightSource;
import org.raja.light.PointLightSource;
import org.raja.scene.World;
import org.raja.solid.Solid;
import org.raja.texture.LocalTexture;
import org.raja.volume.Volume;

/**
 * The original's "AdvancedRayTracer": Whitted ray tracing with local Phong lighting,
 * binary shadows, Fresnel-weighted refraction and mirror reflection, to a maximum depth,
 * pruned by a cut level. Immutable and thread-safe; per-thread state lives in a
 * {@link TraceContext}.
 *
 * <p>{@code trace(ray, depth, coeff)} starts at the maximum depth with {@code coeff}
 * white. A ray whose weight {@code coeff} is at or below the cut level in every channel,
 * or whose depth is exhausted, contributes black. The cut level is
 * {@code accuracy / (3·255·maxLight)} per channel, with
 * {@code maxLight = max(ambient, background) + Σ lights}; accuracy 0 is the exact mode. A
 * channel without any light has an infinite cut level, or 0 in exact mode.
 *
 * <p>Fresnel reflectance is the unpolarised average
 * {@code R = ½ sin²(θi−θt)/sin²(θi+θt) · (1 + cos²(θi+θt)/cos²(θi−θt))}; at exactly normal
 * incidence its limit {@code ((nI − nT)/(nI + nT))²} is used. No NaN reaches a pixel.
 *
 * <p>No NaN comes from the colours: they are bounded ({@link RGB#MAX_COMPONENT}) and a
 * ray's weight is kept finite, so that a colour is finite for every scene whose textures do
 * not amplify light, and at worst infinite, never NaN, for one that does (the float raster
 * saturates it; see docs/reliability.md, "Limits").
 *
 * <p>A shadow ray that leaves a hit into a solid (the one behind the surface, or the one
 * the outer side lies in), towards a light outside every solid, is blocked without being
 * cast: it leaves the solids before it reaches the light ({@link LightExterior}). It is
 * counted as cast.
 *
 * <p>Where no solid defines the index of a side of a hit, it is the world's ambient
 * volume's index at the hit point, as the original's
 * {@code World.getAmbiantRefractiveIndex(point)} gave it.
 */
public final class AdvancedRayTracer {
    /** The original's default maximum depth. */
    public static final int DEFAULT_DEPTH = 5;

    private final World world;
    private final Solid solid;
    private final LightSource[] lights;
    /** Per light: whether it lies outside every solid ({@link LightExterior}). */
    private final boolean[] exterior;
    /** Per light: a point light's position, else null. */
    private final double[][] lightPosition;
    /** Per light: a directional light's unit direction towards it, as its rays have it, else null. */
    private final double[][] lightTowards;
    private final int maxDepth;
    private final double accuracy;
    private final double cutR;
    private final double cutG;
    private final double cutB;
    private final Volume ambientVolume;
    private final RGB ambient;
    private final RGB background;

    /**
     * @param world the world to trace
     * @param maxDepth the maximum depth, at least 1 (primary rays only)
     * @param accuracy the cut-level factor, non-negative; 0 is exact
     * @throws IllegalArgumentException on a depth below 1 or a negative or NaN accuracy
     */
    public AdvancedRayTracer(World world, int maxDepth, double accuracy) {
        if (maxDepth < 1) {
            throw new IllegalArgumentException("depth must be at least 1, was " + maxDepth);
        }
        if (!(accuracy >= 0) || accuracy == Double.POSITIVE_INFINITY) {
            throw new IllegalArgumentException("accuracy must be finite and non-negative, was " + accuracy);
        }
        this.world = world;
        this.solid = world.getSolid();
        this.lights = world.getLights().toArray(new LightSource[0]);
        this.exterior = LightExterior.of(solid, lights);
        this.lightPosition = new double[lights.length][];
        this.lightTowards = new double[lights.length][];
        for (int i = 0; i < lights.length; i++) {
            if (lights[i] instanceof PointLightSource p) {
                lightPosition[i] = new double[] {p.getOrigin().getX(), p.getOrigin().getY(), p.getOrigin().getZ()};
            } else if (lights[i] instanceof DirectionalLightSource d) {
                // the negation of its unit direction, normalised again as Ray normalises it
                double tx = -d.getDirection().getX();
                double ty = -d.getDirection().getY();
                double tz = -d.getDirection().getZ();
                double l = Math.sqrt(tx * tx + ty * ty + tz * tz);
                lightTowards[i] = new double[] {tx / l, ty / l, tz / l};
            }
        }
        this.maxDepth = maxDepth;
        this.accuracy = accuracy;
        this.ambient = world.getAmbiantLight();
        this.background = world.getBackgroundLight();
        RGB max = ambient.max(background);
        for (LightSource l : lights) {
            max = max.add(l.getMax());
        }
        this.cutR = cut(accuracy, max.getRed());
        this.cutG = cut(accuracy, max.getGreen());
        this.cutB = cut(accuracy, max.getBlue());
        this.ambientVolume = world.getAmbiantVolume();
    }

    private static double cut(double accuracy, double maxLight) {
        if (maxLight == 0) {
            return accuracy == 0 ? 0 : Double.POSITIVE_INFINITY;
        }
        return accuracy / (3 * 255 * maxLight);
    }

    /** @return the world traced */
    public World getWorld() {
        return world;
    }

    /** @return the maximum depth */
    public int getMaxDepth() {
        return maxDepth;
    }

    /** @return the cut-level factor (0: exact) */
    public double getAccuracy() {
        return accuracy;
    }

    /** @return the cut level of the three channels */
    public RGB getCutLevel() {
        return new RGB(cutR, cutG, cutB);
    }

    /**
     * Traces a primary ray with a fresh context (convenient, not for hot loops).
     *
     * @param ray the ray
     * @return its colour, unclamped
     */
    public RGB trace(Ray ray) {
        double[] c = new double[3];
        trace(ray, new TraceContext(), c);
        return new RGB(c[0], c[1], c[2]);
    }

    /**
     * Traces a primary ray and adds its colour to {@code acc}.
     *
     * @param ray the ray
     * @param context the calling thread's state
     * @param acc three accumulators (red, green, blue)
     */
    public void trace(Ray ray, TraceContext context, double[] acc) {
        if (belowCut(1, 1, 1)) {
            return;
        }
        context.getStatistics().countPrimary();
        trace(ray, maxDepth, 1, 1, 1, context, acc);
    }

    private boolean belowCut(double r, double g, double b) {
        return r <= cutR && g <= cutG && b <= cutB;
    }

    /**
     * The ray tree, depth first, on the context's own stack: each ray popped is shaded and
     * its refracted and reflected rays pushed, so that the refracted subtree is summed before
     * the reflected one, in the order a recursion would sum them.
     */
    private void trace(Ray primary, int depth, double wr, double wg, double wb, TraceContext ctx, double[] acc) {
        TraceContext.RayStack stack = ctx.stack(maxDepth);
        int base = stack.size();
        stack.push(primary, depth, wr, wg, wb);
        while (stack.size() > base) {
            int k = stack.pop();
            shade(stack.ray(k), stack.depth(k), stack.weight(k, 0), stack.weight(k, 1), stack.weight(k, 2), ctx, acc,
                    stack);
        }
    }

    /** Shades one ray of the tree and pushes its children: reflected first, so refracted pops first. */
    private void shade(Ray ray, int depth, double wr, double wg, double wb, TraceContext ctx, double[] acc,
            TraceContext.RayStack stack) {
        ctx.spendRay();
        Hit hit = ctx.hit(depth);
        if (!solid.nearestHit(ray, Double.POSITIVE_INFINITY, ctx.getState(), hit)) {
            acc[0] += background.getRed() * wr;
            acc[1] += background.getGreen() * wg;
            acc[2] += background.getBlue() * wb;
            return;
        }
        if (depth == maxDepth) {
            ctx.countPrimaryHit(); // only primary rays start at the maximum depth
        }
        SolidLocalGeometry g = hit.toSolidLocalGeometry(ray, ambientVolume);
        // the normal, the direction and the mirror direction as components: the same
        // arithmetic as Vector3D's dot, add and scale, without the vectors
        Vector3D fn = g.getFormNormal();
        boolean flip = g.isFlipped();
        double nx = flip ? -fn.getX() : fn.getX();
        double ny = flip ? -fn.getY() : fn.getY();
        double nz = flip ? -fn.getZ() : fn.getZ();
        double dx = ray.getDirectionX();
        double dy = ray.getDirectionY();
        double dz = ray.getDirectionZ();
        double s = nx * dx + ny * dy + nz * dz;
        boolean inside = s > 0;
        // the side the lights are shaded from lies inside a solid: the one behind the
        // surface, or the one the outer side lies in
        boolean lightSideSolid = inside || hit.getOuter() != null;
        double twoS = -2 * s;
        double mx = dx + twoS * nx;
        double my = dy + twoS * ny;
        double mz = dz + twoS * nz;
        LocalTexture tex = inside ? g.getInLocalTexture() : g.getOutLocalTexture();
        RGB kd = tex.getKd();
        RGB krl = tex.getKrl();
        double lr = ambient.getRed() * kd.getRed();
        double lg = ambient.getGreen() * kd.getGreen();
        double lb = ambient.getBlue() * kd.getBlue();
        LightSource[] lights = this.lights;
        double gx = g.getX();
        double gy = g.getY();
        double gz = g.getZ();
        for (int li = 0; li < lights.length; li++) {
            // The direction towards the light, as its shadow ray would have it: for a
            // built-in light computed here, the ray made only if it is cast.
            LightRay toLight = null;
            double[] u = lightTowards[li];
            double[] p = lightPosition[li];
            double lx;
            double ly;
            double lz;
            if (u != null) {
                lx = u[0];
                ly = u[1];
                lz = u[2];
            } else {
                lx = p == null ? 0 : p[0] - gx;
                ly = p == null ? 0 : p[1] - gy;
                lz = p == null ? 0 : p[2] - gz;
                double n2 = lx * lx + ly * ly + lz * lz;
                if (p != null && n2 > 1e-300 && n2 < 1e300) {
                    double l = Math.sqrt(n2);
                    lx /= l;
                    ly /= l;
                    lz /= l;
                } else {
                    // another light, or a point light too near or too far for Ray's common case
                    toLight = lights[li].lightRayFrom(g);
                    if (toLight == null) {
                        continue;
                    }
                    lx = toLight.getDirectionX();
                    ly = toLight.getDirectionY();
                    lz = toLight.getDirectionZ();
                }
            }
            double cos = nx * lx + ny * ly + nz * lz;
            if (inside) {
                cos = -cos;
            }
            if (!(cos >= 0)) {
                continue;
            }
            ctx.getStatistics().countShadow();
            ctx.spendRay();
            // Into a solid, towards a light outside every solid: the ray leaves the solids
            // before the light, so it is blocked (LightExterior).
            if (lightSideSolid && cos > 0 && exterior[li]) {
                continue;
            }
            if (toLight == null) {
                toLight = lights[li].lightRayFrom(g);
            }
            if (solid.anyHit(toLight, toLight.getDistance(), ctx.getState(), ctx.shadowHit())) {
                continue;
            }
            double spec = Math.pow(Math.max(0, lx * mx + ly * my + lz * mz), tex.getNs());
            RGB c = toLight.getLight();
            lr += c.getRed() * (cos * kd.getRed() + spec * krl.getRed());
            lg += c.getGreen() * (cos * kd.getGreen() + spec * krl.getGreen());
            lb += c.getBlue() * (cos * kd.getBlue() + spec * krl.getBlue());
        }
        acc[0] += lr * wr;
        acc[1] += lg * wg;
        acc[2] += lb * wb;
        if (depth <= 1) {
            return; // children would have depth 0: black
        }
        RGB krg = tex.getKrg();
        double rr = krg.getRed();
        double rg = krg.getGreen();
        double rb = krg.getBlue();
        RGB ktg = tex.getKtg();
        double tr = ktg.getRed();
        double tg = ktg.getGreen();
        double tb = ktg.getBlue();
        Ray refracted = null;
        double fr = 0;
        double fg = 0;
        double fb = 0;
        if (!belowCut(tr * wr, tg * wg, tb * wb)) {
            double ni = inside ? g.getInRefractiveIndex() : g.getOutRefractiveIndex();
            double nt = inside ? g.getOutRefractiveIndex() : g.getInRefractiveIndex();
            double k = ni / nt;
            double cosI = Math.min(1, Math.abs(s));
            // cos²θt = 1 - k² sin²θi, written so that it keeps its digits at grazing incidence.
            double cos2T = (1 - k) * (1 + k) + k * k * cosI * cosI;
            double cosT = cos2T >= 0 ? Math.sqrt(cos2T) : 0;
            double r = cos2T >= 0 && Double.isFinite(k) ? fresnel(cosI, cosT, ni, nt) : Double.NaN;
            if (!(r >= 0 && r <= 1)) {
                // Total internal reflection (or an index that admits no refracted ray).
                rr += tr;
                rg += tg;
                rb += tb;
            } else {
                rr += r * tr;
                rg += r * tg;
                rb += r * tb;
                tr *= 1 - r;
                tg *= 1 - r;
                tb *= 1 - r;
                double cr = finite(wr * tr);
                double cg = finite(wg * tg);
                double cb = finite(wb * tb);
                if (!belowCut(cr, cg, cb)) {
                    double a = (inside ? cosT : -cosT) - k * s;
                    double tx = k * dx + a * nx;
                    double ty = k * dy + a * ny;
                    double tz = k * dz + a * nz;
                    if ((tx != 0 || ty != 0 || tz != 0) && Double.isFinite(tx) && Double.isFinite(ty)
                            && Double.isFinite(tz)) {
                        ctx.getStatistics().countRefracted();
                        refracted = g.spawnTransmittedRay(tx, ty, tz);
                        fr = cr;
                        fg = cg;
                        fb = cb;
                    }
                }
            }
        }
        double cr = finite(wr * rr);
        double cg = finite(wg * rg);
        double cb = finite(wb * rb);
        if (!belowCut(cr, cg, cb)) {
            ctx.getStatistics().countReflected();
            stack.push(g.spawnRay(mx, my, mz), depth - 1, cr, cg, cb);
        }
        if (refracted != null) {
            stack.push(refracted, depth - 1, fr, fg, fb);
        }
    }

    /**
     * A ray's weight, at most {@link Double#MAX_VALUE}. Weights are products of coefficients
     * of at most {@link RGB#MAX_COMPONENT}, so textures that return more light than they
     * receive ({@code krg + ktg > 1}) make them grow geometrically with depth; an infinite
     * weight times a zero coefficient would be NaN. Kept finite, a weight makes at worst an
     * infinite sum, which the raster stores as the largest float. Below the bound (every
     * weight of every scene whose textures do not amplify light) this is the identity.
     */
    private static double finite(double w) {
        return w < Double.MAX_VALUE ? w : Double.MAX_VALUE;
    }

    /**
     * The unpolarised Fresnel reflectance {@code (Rs + Rp)/2} from the amplitude
     * coefficients: the same value as the original's
     * {@code ½ sin²(θi−θt)/sin²(θi+θt) · (1 + cos²(θi+θt)/cos²(θi−θt))}, but defined at
     * normal incidence (where it is {@code ((nI − nT)/(nI + nT))²}, the limit of the
     * original's formula) and exactly 0 between equal indices.
     *
     * @param cosI cosine of the incidence angle, in [0, 1]
     * @param cosT cosine of the refraction angle, in [0, 1]
     * @param ni index of the side the ray comes from
     * @param nt index of the other side
     * @return the reflectance, or NaN when it is undefined
     */
    static double fresnel(double cosI, double cosT, double ni, double nt) {
        if (ni == nt) {
            return 0; // no interface, even at grazing incidence
        }
        double a = ni * cosI;
        double b = nt * cosT;
        double c = nt * cosI;
        double d = ni * cosT;
        double rs = (a - b) / (a + b);
        double rp = (c - d) / (c + d);
        if (a + b == 0 || c + d == 0) {
            return 1; // grazing onto a side of index 0: everything is reflected
        }
        return Math.min(1, 0.5 * (rs * rs + rp * rp));
    }

    /**
     * The Fresnel reflectance for a ray meeting a surface, as the tracer computes it.
     *
     * @param cosI cosine of the incidence angle (|direction · normal|)
     * @param ni index of the side the ray comes from
     * @param nt index of the other side
     * @return the reflectance in [0, 1], or 1 under total internal reflection
     */
    public static double reflectance(double cosI, double ni, double nt) {
        double c = Math.min(1, Math.abs(cosI));
        double k = ni / nt;
        double cos2T = (1 - k) * (1 + k) + k * k * c * c;
        if (!(cos2T >= 0) || !Double.isFinite(k)) {
            return 1;
        }
        double r = fresnel(c, Math.sqrt(cos2T), ni, nt);
        return r >= 0 && r <= 1 ? r : 1;
    }
}
