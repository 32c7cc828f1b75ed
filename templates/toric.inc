// toric.inc - macros shared by the toricgen scene templates and the figure
// scenes: camera framing, studio lights, floor, the iso-parameter texture,
// control points and net.  The scene writer inlines this file where a
// template names it in a FILE placeholder; hand-written scenes #include it.
// Coordinates are POV-Ray's (left-handed, y up); the paper's z is y here.

#ifndef (Toric_Inc_Temp)
#declare Toric_Inc_Temp = 1;

// Unit vector from the target towards the camera: Azimuth (degrees) around
// the vertical axis from the paper's x axis towards its y axis, Elevation
// above the paper's xy plane (kept below 89 so "up" stays defined).
#macro Toric_View_Dir(Azimuth, Elevation)
  #local El = radians(min(89, max(-89, Elevation)));
  #local Az = radians(Azimuth);
  <cos(El) * cos(Az), sin(El), cos(El) * sin(Az)>
#end

// Distance from the box centre at which a camera looking along -D with
// horizontal field of view Angle (degrees) and the given aspect sees all
// eight corners of the box, enlarged by Margin.
#macro Toric_Frame_Dist(Min, Max, D, Angle, Aspect, Margin)
  #local C = (Min + Max) / 2;
  #local F = -vnormalize(D);
  #local R = vnormalize(vcross(y, F));
  #local U = vcross(F, R);
  #local Th = tan(radians(Angle) / 2);
  #local Tv = Th / Aspect;
  #local Dist = 0;
  #for (I, 0, 7)
    #local P = <select(mod(I, 2) - 0.5, Min.x, Max.x),
                select(mod(div(I, 2), 2) - 0.5, Min.y, Max.y),
                select(div(I, 4) - 0.5, Min.z, Max.z)> - C;
    #local Dist = max(Dist, abs(vdot(P, R)) * Margin / Th - vdot(P, F),
                            abs(vdot(P, U)) * Margin / Tv - vdot(P, F));
  #end
  Dist
#end

// A perspective camera that frames the box [Min, Max], seen from direction
// Toric_View_Dir(Azimuth, Elevation).
#macro Toric_Frame_Camera(Min, Max, Azimuth, Elevation, Angle, Aspect, Margin)
  #local D = Toric_View_Dir(Azimuth, Elevation);
  #local C = (Min + Max) / 2;
  #local Dist = Toric_Frame_Dist(Min, Max, D, Angle, Aspect, Margin);
  camera {
    perspective
    location C + Dist * D
    right x * Aspect
    up y
    angle Angle
    look_at C
  }
#end

// Studio lighting scaled to the box: a soft key light above the camera's
// left, a dim fill from the right, a rim light from behind.  Camera and
// lights are placed relative to the view direction D.
#macro Toric_Studio_Lights(Min, Max, D)
  #local C = (Min + Max) / 2;
  #local S = vlength(Max - Min) + 1e-9;
  #local F = -vnormalize(D);
  #local R = vnormalize(vcross(y, F));
  light_source {
    C + S * (2.5 * y - 1.8 * R - 2.2 * F)
    color rgb 0.85
    area_light 0.6 * S * R, 0.6 * S * vnormalize(vcross(R, y)), 4, 4
    adaptive 1 jitter circular orient
  }
  light_source { C + S * (0.6 * y + 2.5 * R - 1.5 * F) color rgb 0.28 shadowless }
  light_source { C + S * (1.5 * y + 0.4 * R + 2.5 * F) color rgb 0.30 shadowless }
#end

// A light floor just below the box and a pale backdrop.
#macro Toric_Floor(Min, Max)
  #local S = vlength(Max - Min);
  plane {
    y, Min.y - 0.02 * S
    texture {
      pigment { rgb <0.93, 0.93, 0.91> }
      finish { diffuse 0.75 ambient 0.18 }
    }
  }
  background { rgb <0.96, 0.96, 0.95> }
  sky_sphere {
    pigment { gradient y color_map { [0 rgb <0.95, 0.95, 0.94>] [1 rgb <0.80, 0.84, 0.90>] } }
  }
#end

// 1 on the iso-parameter lines u = i/N0, v = j/N1 (half widths W0, W1 in
// cells), 0 elsewhere; x and y are u and v under uv_mapping.
#declare Toric_Iso_Fn = function(U, V, N0, N1, W0, W1) {
  max(select(abs(U * N0 - floor(U * N0 + 0.5)) - W0, 1, 0),
      select(abs(V * N1 - floor(V * N1 + 0.5)) - W1, 1, 0))
}

// The texture of the paper's figures: a light surface with the
// iso-parameter lines of the toric parametrization drawn from its uv:
// N0, N1 cells along u and v, lines of half width W0, W1 cells.
#macro Toric_Isolines(N0, N1, W0, W1)
  texture {
    pigment {
      uv_mapping
      function { Toric_Iso_Fn(x, y, N0, N1, W0, W1) }
      color_map { [0.5 rgb <0.86, 0.80, 0.68>] [0.5 rgb <0.16, 0.20, 0.34>] }
    }
    finish { ambient 0.10 diffuse 0.80 specular 0.25 roughness 0.03 }
  }
#end

// Finite control points as small spheres (radius R) and the control net as
// thinner cylinders.  Pts: array of points, Net: array[][2] of indices.
#macro Toric_Control_Net(Pts, NPts, Net, NNet, R)
  #for (I, 0, NPts - 1)
    sphere { Pts[I], R texture { pigment { rgb <0.75, 0.10, 0.08> } finish { specular 0.4 } } }
  #end
  #for (I, 0, NNet - 1)
    #local A = Pts[Net[I][0]];
    #local B = Pts[Net[I][1]];
    #if (vlength(B - A) > R * 1e-3)
      cylinder { A, B, 0.4 * R texture { pigment { rgb <0.30, 0.30, 0.32> } } }
    #end
  #end
#end

// The box [Min, Max] grown to contain the NPts points of Pts.
#macro Toric_Box_With(Min, Max, Pts, NPts, Grow_Max)
  #local B0 = Min;
  #local B1 = Max;
  #for (I, 0, NPts - 1)
    #local B0 = <min(B0.x, Pts[I].x), min(B0.y, Pts[I].y), min(B0.z, Pts[I].z)>;
    #local B1 = <max(B1.x, Pts[I].x), max(B1.y, Pts[I].y), max(B1.z, Pts[I].z)>;
  #end
  (B0 + (Grow_Max ? 1 : 0) * (B1 - B0))
#end

#end // Toric_Inc_Temp
