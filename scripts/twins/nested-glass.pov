// POV-Ray 3.7 twin of scenes/nested-glass.raj, for side-by-side speed figures
// (times and ray counts; pixels are not compared).
//
// Matches: the geometry (every solid, same coordinates: Raja's z-up frame is
// kept and the camera is made right-handed), the camera (HorizontalCamera:
// same origin, direction, focal 2.5 and 2 x 1.5 screen, so the same field of
// view and 4:3 aspect), the two lights (point, and directional as a parallel
// light; no fall-off), background, ambient light, the indices of refraction
// (glass and marble 1.5, water 1.33, ice 1.31, core 1.65, bubbles 1.0) and the
// trace depth: max_trace_level 8 = `raja render`'s default -d 8 (POV-Ray
// traces levels 1..8, Raja depths 8..1; both return black beyond). For the
// -d 5 rows pass Declare=Depth=5 on POV-Ray's command line. The ADC bailout is
// Raja's cut level at accuracy 1, 1 / (3 x 255 x 1.8), 1.8 being the largest
// channel of max(ambient, background) + the lights (Declare=Bailout=... to
// change it; POV-Ray's own default is 1/255).
//
// Does not match:
// - textures are approximated (see RajaTexture below): diffuse, Phong
//   highlight, reflection, filter and Fresnel are POV-Ray's own formulas;
// - shadows: Raja's transparent solids cast full shadows; POV-Ray lets
//   filtered light through them (its shadow rays go on through glass);
// - priorities. POV-Ray has none; it keeps a list of the interiors a ray is
//   in, and gives a region where two objects overlap to the one entered last.
//   Modelled so that each ray sees the surfaces and indices that Raja resolves:
//   * water >> glass: the water overlaps the glass exactly as in Raja (radius
//     0.91 against the bore's 0.9, bottom 0.29 against 0.3); the glass's
//     surfaces inside the water are kept (POV-Ray needs them to leave the
//     glass's interior) but hidden: not shaded, no reflection, no shadow
//     (texture RajaHidden, chosen by an object pattern). The refraction between
//     glass and water happens at the first of the two surfaces a ray meets,
//     so up to 0.01 away from Raja's (the water's); the visible surface there
//     is the water's, as in Raja;
//   * ice >> water: overlap as in Raja; the water's surface inside the ice is
//     hidden the same way. A ray going down through the ice bends by
//     1.31/1.33 at the water's (hidden) level instead of at the ice's lower
//     face: a 1.5% index difference at a slightly wrong place;
//   * bubbles 1 and 2 lie wholly inside the water: plain nesting, exact;
//   * bubble 3 (half out of the water): the water has a spherical hole (a CSG
//     difference, the hole lined with the bubble's texture) and the half above
//     the water is a separate clipped sphere, so the index inside it is air's;
//   * straw >> water: the straw is opaque, so the water's surface inside its
//     wall is never reached; the water's surface there is hidden anyway;
//   * core >> marble: plain nesting, exact.
//   Every hidden surface a ray crosses costs POV-Ray one ray more than Raja
//   (refracted or transmitted), but no extra level of the trace depth: of
//   the two surfaces of an interface, one bends the ray (a level, as in
//   Raja) and the other lets it through unbent (a "transmitted" ray, which
//   POV-Ray does not count as a level).
// - Raja's rays start on the screen plane, POV-Ray's at the camera location
//   (no object lies within the focal distance of the camera).
//
// Statistics: POV-Ray's "Rays" counts camera, reflected, refracted and
// transmitted rays, including those then cut by max_trace_level or the ADC
// bailout ("Saved"); shadow rays are its "Shadow Ray Tests" (one per light
// and shaded point, the continuation through transparent objects included).
//
// Render (as the bench does; +WT2 two threads, -A one ray per pixel):
//   povray -D +WT2 -GA +FN -A +W640 +H480 +Inested-glass.pov +O/tmp/nested-glass.png
// POV-Ray 3.7 writes the PNG sRGB-encoded by default, Raja linear: add
// File_Gamma=1.0 to compare the two images by eye.
#version 3.7;

#ifndef (Depth) #declare Depth = 8; #end
#ifndef (Bailout) #declare Bailout = 1 / (3 * 255 * 1.8); #end

global_settings {
  assumed_gamma 1.0
  max_trace_level Depth
  adc_bailout Bailout
  ambient_light rgb <0.22, 0.22, 0.22>   // Raja's ambiantLight
}

// ---- Raja's notions in POV-Ray (the same block is in each twin of
// scripts/twins/, so that each file stands alone) ----
// Coordinates are Raja's own (z up, right-handed): nothing is converted; the
// camera is given a right vector that makes POV-Ray's frame right-handed, as
// /work/shared/bench/transparency.pov does (sky z, right along -y for a camera
// looking along +x).

// Raja's HorizontalCamera { origin, direction, focal, screenWidth, screenHeight }:
// the screen is perpendicular to the direction, its horizontal axis is
// horizontal (sky z), its vertical axis is direction x horizontal. POV-Ray's
// look_at keeps the lengths of direction, up and right and the handedness, and
// builds right = sky x direction, up = direction x right: the same frame.
// (Raja's rays start on the screen, focal units in front of the origin; POV-Ray's
// start at the location. Nothing in these scenes is that close to the camera.)
#macro RajaCamera(O, Dir, Focal, W, H)
  camera {
    perspective
    location O
    sky <0, 0, 1>
    up <0, 0, H>
    right <0, -W, 0>
    direction <Focal, 0, 0>
    look_at O + Dir
  }
#end

// Raja's PointLightSource: no fall-off with distance, as POV-Ray's default.
#macro RajaPointLight(P, C)
  light_source { P color rgb C }
#end

// Raja's DirectionalLightSource { direction (the way the light travels), light }:
// a parallel POV-Ray light placed far back along the direction.
#macro RajaDirectionalLight(Dir, C)
  light_source { -1000 * vnormalize(Dir) color rgb C parallel point_at <0, 0, 0> }
#end

// Raja's Plane { origin O, normal N }: the half-space n.(p - o) <= 0, which is
// POV-Ray's plane { N, D } (inside: n.p < D, normal normalised) with D = n.o.
#macro RajaPlane(O, N)
  plane { N, vdot(O, vnormalize(N)) }
#end

// Raja's LocalTexture { kd krl krg ktg ns } (ktl is the same as ktg in these
// scenes and has no POV-Ray counterpart). Approximation:
// - kd: pigment x diffuse (and x ambient, with ambient_light = Raja's
//   ambiantLight in global_settings: Raja's ambient term is ambiantLight x kd);
// - krl, ns: phong krl phong_size ns (Raja's highlight is light x (L.m)^ns x krl,
//   m the mirror direction, which is POV-Ray's phong);
// - krg: reflection krg (constant for opaque textures);
// - ktg (transparent textures): filter. Raja adds R x ktg to the reflection and
//   transmits (1 - R) x ktg, R the unpolarised Fresnel reflectance: here
//   reflection { krg, krg + ktg fresnel on }, POV-Ray's unpolarised Fresnel
//   too, but the transmission stays ktg (not (1 - R) x ktg): conserve_energy
//   would scale it, but POV-Ray then also weighs the rays of a total internal
//   reflection by the reduced transmission, and its ADC bailout cuts them off
//   (black patches in the lens of csg-showcase), which Raja does not do. The
//   pigment is ktg / max(ktg) with filter max(ktg), so that the transmitted
//   colour is ktg; POV-Ray 3.7 weights a transparent pigment's own light by
//   1 - filter, so ambient and diffuse are scaled to give about the brightness
//   of kd (the hue of the diffuse part is then ktg's, not kd's).
#macro RajaTexture(Kd, Krl, Krg, Ktg, Ns)
  #local KdV = <1, 1, 1> * Kd;
  #local KtV = <1, 1, 1> * Ktg;
  #local F = max(KtV.x, KtV.y, KtV.z);
  #if (F > 0)
    #local C = KtV / F;
    #local D = (KdV.x + KdV.y + KdV.z) / ((1 - F) * (C.x + C.y + C.z));
    texture {
      pigment { rgbf <C.x, C.y, C.z, F> }
      finish {
        ambient D diffuse D phong Krl phong_size Ns
        reflection { rgb <1, 1, 1> * Krg, rgb <1, 1, 1> * Krg + KtV fresnel on }
      }
    }
  #else
    texture {
      pigment { rgb KdV }
      finish { ambient 1 diffuse 1 phong Krl phong_size Ns reflection rgb <1, 1, 1> * Krg }
    }
  #end
#end

// Raja's DamierTexture { kdUn kdDeux kr ns step } (x = y = 0): kdUn where
// floor(x/step) - floor(y/step) is even, whatever z; kr is both krl and krg.
// POV-Ray's checker is 3-D (floor(x) + floor(y) + floor(z), same parity as the
// difference): its z cells are made 1e6 high, centred on z = 0, so that it
// depends on x and y only in these scenes.
#macro RajaDamier(KdUn, KdDeux, Kr, Ns, Step)
  texture {
    checker
      RajaTexture(KdUn, Kr, Kr, 0, Ns)
      RajaTexture(KdDeux, Kr, Kr, 0, Ns)
    scale <Step, Step, 1e6>
    translate <0, 0, -5e5>
  }
#end

// A surface that Raja hides: the part of a solid's boundary inside a solid of
// higher priority (Aggregate priorities). POV-Ray still finds the surface (it
// needs it to keep its list of the interiors a ray is in) but it neither shades
// it, reflects at it nor stops shadow rays there: the ray goes on through it
// (one "transmitted" or "refracted" ray more than Raja, not counted as a level
// of the trace depth when transmitted).
#declare RajaHidden = texture {
  pigment { rgbt 1 }
  finish { ambient 0 diffuse 0 phong 0 specular 0 reflection 0 }
}

// ---- The scene ----
background { rgb <0.3, 0.4, 0.6> }   // Raja's backgroundLight

RajaCamera(<-7.5, -2.5, 3.1>, <7.8, 2.2, -1.25>, 2.5, 2, 1.5)

RajaPointLight(<-3, -4.5, 15>, <0.9, 0.9, 0.9>)
RajaDirectionalLight(<0.2, 0.5, -1>, <0.25, 0.25, 0.3>)

#declare T_Glassy = RajaTexture(0.01, 0.9, 0.06, 0.92, 120)
#declare T_Watery = RajaTexture(<0, 0.01, 0.02>, 0.6, 0.03, <0.8, 0.92, 0.97>, 60)
#declare T_Icy    = RajaTexture(<0.32, 0.36, 0.4>, 0.7, 0.05, <0.6, 0.66, 0.72>, 90)
#declare T_Airy   = RajaTexture(0, 0.8, 0.08, 0.92, 60)
#declare T_Red    = RajaTexture(<0.85, 0.06, 0.08>, 0.6, 0.1, 0, 50)
#declare T_StrawInside = RajaTexture(<0.95, 0.6, 0.6>, 0.2, 0, 0, 10)
#declare T_Core   = RajaTexture(<0.1, 0.02, 0.08>, 0.5, 0.05, <0.25, 0.5, 0.95>, 60)

// Floor (z <= 0) and the striped back wall (x >= 5).
plane { z, 0 RajaDamier(<0.92, 0.9, 0.85>, <0.2, 0.22, 0.3>, 0.05, 50, 0.75) }
object { RajaPlane(<5, 0, 0>, <-1, 0, 0>) RajaDamier(<0.9, 0.85, 0.7>, <0.2, 0.45, 0.5>, 0, 10, 0.4) }

// The water's region, up to z = 2, wider (0.91) and deeper (0.29) than the bore.
#declare WaterRegion = cylinder { <0, 0, 0.29>, <0, 0, 2>, 0.91 }

// The ice cube: a sphere and six planes.
#declare IceShape = intersection {
  sphere { <-0.15, -0.3, 1.78>, 0.45 }
  RajaPlane(<0.1211, -0.1435, 1.7135>, <0.8471, 0.4891, -0.2079>)
  RajaPlane(<-0.4211, -0.4565, 1.8465>, <-0.8471, -0.4891, 0.2079>)
  RajaPlane(<-0.2844, -0.0262, 1.8767>, <-0.4199, 0.8558, 0.3023>)
  RajaPlane(<-0.0156, -0.5738, 1.6833>, <0.4199, -0.8558, -0.3023>)
  RajaPlane(<-0.0458, -0.3540, 2.0777>, <0.3258, -0.1687, 0.9303>)
  RajaPlane(<-0.2542, -0.2460, 1.4823>, <-0.3258, 0.1687, -0.9303>)
}

// The straw: a tube along StrawAxis from StrawBase, cut square at both ends
// (the top plane passes through StrawTop, on the axis).
#declare StrawBase = <0.45, 0.45, 0.42>;
#declare StrawAxis = <-0.296, 0.037, 0.9545>;
#declare StrawTop = <-0.5671, 0.5771, 3.7>;
#declare StrawEnd = StrawBase + vdot(StrawTop - StrawBase, vnormalize(StrawAxis)) * vnormalize(StrawAxis);
#declare StrawShape = difference {
  cylinder { StrawBase, StrawEnd, 0.08 texture { T_Red } }
  cylinder { StrawBase - 0.1 * vnormalize(StrawAxis), StrawEnd + 0.1 * vnormalize(StrawAxis), 0.065
             texture { T_StrawInside } }
}

// Bubble 3, half out of the water's surface.
#declare Bubble3Centre = <0.55, 0.1, 2.01>;
#declare Bubble3Radius = 0.11;

// The glass: outer cylinder r = 1 from z = 2e-3 to the rim at z = 3, minus the
// bore r = 0.9 above the base at z = 0.3. Its surfaces inside the water are
// hidden (water >> glass).
difference {
  cylinder { <0, 0, 2e-3>, <0, 0, 3>, 1 }
  cylinder { <0, 0, 0.3>, <0, 0, 3.5>, 0.9 }
  texture { object { WaterRegion texture { T_Glassy } texture { RajaHidden } } }
  interior { ior 1.5 }
}

// The water, with the hole of bubble 3; its surfaces inside the ice (and the
// straw) are hidden (ice >> water, straw >> water).
difference {
  object { WaterRegion }
  sphere { Bubble3Centre, Bubble3Radius texture { T_Airy } }
  texture {
    object {
      union { object { IceShape } object { StrawShape } }
      texture { T_Watery } texture { RajaHidden }
    }
  }
  interior { ior 1.33 }
}

// The ice, overlapping the water (it has priority over it).
object { IceShape texture { T_Icy } interior { ior 1.31 } }

// Air bubbles: two under water (nested in it), and the upper half of bubble 3.
sphere { <0.6, -0.45, 0.9>, 0.06 texture { T_Airy } interior { ior 1.0 } }
sphere { <-0.55, 0.05, 1.15>, 0.07 texture { T_Airy } interior { ior 1.0 } }
sphere { Bubble3Centre, Bubble3Radius clipped_by { plane { -z, -2 } } texture { T_Airy } interior { ior 1.0 } }

// The red straw (opaque), leaning across the glass; paler inside.
object { StrawShape }

// The marble (on the floor, lifted by 1e-3) with its coloured glass core.
sphere { <0.7, -1.8, 0.551>, 0.55 texture { T_Glassy } interior { ior 1.5 } }
sphere { <0.7, -1.8, 0.551>, 0.3 texture { T_Core } interior { ior 1.65 } }
