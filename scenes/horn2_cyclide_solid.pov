// horn2_cyclide_solid.pov - what one would print of the 2-horn Dupin cyclide: its offset solid,
// every point within 0.4 of the surface ('toricgen stl scenes/horn2_cyclide.toric
// --thickness 0.8' writes it; the surface crosses or touches itself, so no
// normal-offset shell can be printed), as POV-Ray reads it from 'toricgen
// pov --thickness 0.8' (Toric_horn2_cyclide_Solid, a closed mesh2).  A box takes away
// the quarter nearest the camera; the cut faces, dark red, show the solid's
// walls and the cavities the closed surface bounds.  Rendered from the top
// directory by "make gallery": it includes build/solids/horn2_cyclide.inc (made by
// the Makefile) and templates/toric.inc.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
#include "build/solids/horn2_cyclide.inc"
#include "templates/toric.inc"

#declare Azimuth = -62;
#declare Elevation = 28;
#declare D = Toric_View_Dir(Azimuth, Elevation);

// the solid stands on the floor y = 0 (the paper's z is y here)
#declare Pad = 0.8;
#declare Lift = <0, -Toric_horn2_cyclide_Min.y + Pad, 0>;
#declare Min = Toric_horn2_cyclide_Min + Lift - Pad;
#declare Max = Toric_horn2_cyclide_Max + Lift + Pad;

Toric_Frame_Camera(Min, Max, Azimuth, Elevation, 32, image_width / image_height, 1.04)
Toric_Studio_Lights(Min, Max, D)
Toric_Floor(Min, Max)

#declare Print = texture {
  pigment { srgb <235, 150, 60> / 255 }
  finish { ambient 0 diffuse 0.75 specular 0.25 roughness 0.03 }
}
#declare Cut_Face = texture {
  pigment { srgb <170, 40, 35> / 255 }
  finish { ambient 0 diffuse 0.8 specular 0.1 roughness 0.05 }
}

// the quarter x > 0, z < 0 (POV-Ray's axes) is taken away
#declare Big = 2 * (Toric_horn2_cyclide_Max - Toric_horn2_cyclide_Min) + 1;
difference {
  object { Toric_horn2_cyclide_Solid texture { Print } }
  box { <0, -Big.y, -Big.z>, <Big.x, Big.y, 0> texture { Cut_Face } }
  translate Lift
}
