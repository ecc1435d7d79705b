// POV-Ray 3.7 twin of scenes/csg-showcase.raj, for side-by-side speed figures
// (times and ray counts; pixels are not compared).
//
// Matches: the geometry (every solid, same coordinates: Raja's z-up frame is
// kept and the camera is made right-handed): the die (a cube of six planes
// intersected with a sphere, minus 21 spherical pips), the bowl, the glass
// lens (intersection of two spheres, index 1.5), the hourglass (the double
// cone, here two cones meeting at the apex, capped by the two planes), the
// dumbbell (a union of two spheres and a capped cylinder) and the bead (a
// sphere minus a cylinder); each piece of a CSG surface keeps its member's
// texture, and the surfaces of holes show the texture Raja shows there (the
// textureIn of the form cut away). Also the camera (HorizontalCamera: same
// origin, direction, focal 2.3 and 2 x 1.5 screen, so the same field of view
// and 4:3 aspect), the two lights (point, and directional as a parallel light;
// no fall-off), background, ambient light and the trace depth: max_trace_level
// 8 = `raja render`'s default -d 8 (POV-Ray traces levels 1..8, Raja depths
// 8..1; both return black beyond). For the -d 5 rows pass Declare=Depth=5 on
// POV-Ray's command line. The ADC bailout is Raja's cut level at accuracy 1,
// 1 / (3 x 255 x 1.9), 1.9 being the largest channel of max(ambient,
// background) + the lights (Declare=Bailout=... to change it; POV-Ray's own
// default is 1/255).
//
// Does not match:
// - textures are approximated (see RajaTexture below): diffuse, Phong
//   highlight, reflection, filter and Fresnel are POV-Ray's own formulas;
// - shadows: Raja's transparent lens casts a full shadow; POV-Ray lets
//   filtered light through it (its shadow rays go on through the glass);
// - there are no priorities in this scene (no solids overlap), so nothing
//   had to be modelled for them; POV-Ray's union keeps the surfaces of the
//   dumbbell's bar inside its weights (never seen: they are opaque), where
//   Raja's Union has none: a few more intersection tests, no more rays;
// - Raja's rays start on the screen plane, POV-Ray's at the camera location
//   (no object lies within the focal distance of the camera).
//
// Statistics: POV-Ray's "Rays" counts camera, reflected, refracted and
// transmitted rays, including those then cut by max_trace_level or the ADC
// bailout ("Saved"); shadow rays are its "Shadow Ray Tests" (one per light
// and shaded point, the continuation through transparent objects included).
//
// Render (as the bench does; +WT2 two threads, -A one ray per pixel):
//   povray -D +WT2 -GA +FN -A +W640 +H480 +Icsg-showcase.pov +O/tmp/csg-showcase.png
// POV-Ray 3.7 writes the PNG sRGB-encoded by default, Raja linear: add
// File_Gamma=1.0 to compare the two images by eye.
#version 3.7;

#ifndef (Depth) #declare Depth = 8; #end
#ifndef (Bailout) #declare Bailout = 1 / (3 * 255 * 1.9); #end

global_settings {
  assumed_gamma 1.0
  max_trace_level Depth
  adc_bailout Bailout
  ambient_light rgb <0.15, 0.15, 0.17>   // Raja's ambiantLight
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
background { rgb <0.45, 0.55, 0.75> }   // Raja's backgroundLight

RajaCamera(<-8, -3.5, 5>, <9.3, 3.9, -4.0>, 2.3, 2, 1.5)

RajaPointLight(<-4, -7, 10>, <0.85, 0.85, 0.85>)
RajaDirectionalLight(<-0.6, 1, -1.2>, <0.25, 0.25, 0.3>)

// The floor (z <= 0).
plane { z, 0 RajaDamier(<0.85, 0.87, 0.9>, <0.35, 0.4, 0.5>, 0.08, 40, 1) }

// The die: half-size 0.8, turned by 70 degrees about z, edges rounded by a
// sphere, minus 21 pips (their pits show the pip texture).
#declare T_Ivory = RajaTexture(<0.92, 0.9, 0.82>, 0.5, 0.08, 0, 60)
#declare T_Pip = RajaTexture(<0.05, 0.05, 0.08>, 0.6, 0.15, 0, 80)
#macro Pip(C) sphere { C, 0.15 inverse texture { T_Pip } } #end
intersection {
  sphere { <-0.4, 0.1, 0.801>, 1.08 }
  RajaPlane(<-0.4, 0.1, 1.601>, <0, 0, 1>)
  RajaPlane(<-0.4, 0.1, 0.001>, <0, 0, -1>)
  RajaPlane(<-0.6736, -0.6518, 0.801>, <-0.342, -0.9397, 0>)
  RajaPlane(<-0.1264, 0.8518, 0.801>, <0.342, 0.9397, 0>)
  RajaPlane(<0.3518, -0.1736, 0.801>, <0.9397, -0.342, 0>)
  RajaPlane(<-1.1518, 0.3736, 0.801>, <-0.9397, 0.342, 0>)
  Pip(<-0.1848, -0.3614, 1.651>)
  Pip(<-0.8614, -0.1152, 1.651>)
  Pip(<-0.4, 0.1, 1.651>)
  Pip(<0.0614, 0.3152, 1.651>)
  Pip(<-0.6152, 0.5614, 1.651>)
  Pip(<-0.8614, -0.1152, -0.049>)
  Pip(<0.0614, 0.3152, -0.049>)
  Pip(<-0.3524, -0.8219, 1.161>)
  Pip(<-0.3524, -0.8219, 0.801>)
  Pip(<-0.3524, -0.8219, 0.441>)
  Pip(<-1.029, -0.5756, 1.161>)
  Pip(<-1.029, -0.5756, 0.801>)
  Pip(<-1.029, -0.5756, 0.441>)
  Pip(<-0.1093, 0.8987, 0.801>)
  Pip(<0.2756, -0.529, 0.441>)
  Pip(<0.2756, -0.529, 1.161>)
  Pip(<0.5219, 0.1476, 0.441>)
  Pip(<0.5219, 0.1476, 1.161>)
  Pip(<-1.3219, 0.0524, 1.161>)
  Pip(<-1.1987, 0.3907, 0.801>)
  Pip(<-1.0756, 0.729, 0.441>)
  texture { T_Ivory }
}

// The bowl: outer radius 1, wall 0.12, the upper half cut away; red outside,
// cream inside, a golden rim.
#declare BowlCentre = <-0.3, 3.2, 1.001>;
intersection {
  sphere { BowlCentre, 1 RajaTexture(<0.7, 0.08, 0.1>, 0.7, 0.2, 0, 70) }
  sphere { BowlCentre, 0.88 inverse RajaTexture(<0.95, 0.88, 0.7>, 0.3, 0.05, 0, 20) }
  plane { z, BowlCentre.z RajaTexture(<0.85, 0.7, 0.2>, 0.6, 0.3, 0, 50) }
}

// The lens: two spheres of radius 2.6, in glass.
intersection {
  sphere { <3.7972, 4.0279, 1.202>, 2.6 }
  sphere { <2.6028, -0.4279, 1.202>, 2.6 }
  RajaTexture(0.01, 0.9, 0.05, 0.93, 150)
  interior { ior 1.5 }
}

// The hourglass: the double cone (apex at z = 1, half-angle 0.42 rad) between
// the planes z = 1e-3 and z = 2; the planes give the caps their texture.
#declare Apex = <2.3, 3.8, 1>;
#declare ConeR = 1.5 * tan(0.42);
intersection {
  union {
    cone { Apex - <0, 0, 1.5>, ConeR, Apex, 0 }
    cone { Apex, 0, Apex + <0, 0, 1.5>, ConeR }
    RajaTexture(<0.55, 0.4, 0.1>, 0.8, 0.35, 0, 90)
  }
  #declare T_Cap = RajaTexture(<0.25, 0.12, 0.05>, 0.4, 0.1, 0, 30)
  plane { z, 2 texture { T_Cap } }
  plane { -z, -1e-3 texture { T_Cap } }
}

// The dumbbell: two spheres and a chrome bar between their centres.
#declare T_Weight = RajaTexture(<0.1, 0.25, 0.7>, 0.7, 0.15, 0, 60)
union {
  sphere { <1.431, -1.8674, 0.401>, 0.4 texture { T_Weight } }
  sphere { <0.569, -3.3326, 0.401>, 0.4 texture { T_Weight } }
  cylinder { <0.569, -3.3326, 0.401>, <1.431, -1.8674, 0.401>, 0.12
             RajaTexture(0.05, 0.9, 0.7, 0, 120) }
}

// The bead: a jade sphere with a cylindrical hole, lined in gold.
#declare BeadCentre = <3.5, -0.8, 0.751>;
#declare BeadAxis = vnormalize(<0.8923, 0.3674, -0.2624>);
difference {
  sphere { BeadCentre, 0.75 RajaTexture(<0.1, 0.55, 0.35>, 0.6, 0.2, 0, 50) }
  cylinder { BeadCentre - 2 * BeadAxis, BeadCentre + 2 * BeadAxis, 0.3
             RajaTexture(<0.95, 0.8, 0.3>, 0.5, 0.2, 0, 40) }
}
