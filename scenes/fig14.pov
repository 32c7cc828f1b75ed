// fig14.pov - paper Fig. 14, "pear shape" modelling.  Left: the two
// ellipsoids of the two sub-squares of the lattice hexagon
// (templates/parts/pear_lower.toric, pear_upper.toric), inside a
// see-through rendering of the symmetric pear they blend into
// (scenes/pear.toric).  Right: the pear with its middle point moved to
// P2 = 2(E0 - 0.2 E1 + 0.35 E3), the inclined "axis" (scenes/pear_inclined.toric).
// Rendered from the top directory by "make gallery": it includes lib/*.inc,
// build/parts/*.inc and templates/toric.inc.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 12 }
#include "lib/pear.inc"
#include "lib/pear_inclined.inc"
#include "build/parts/pear_lower.inc"
#include "build/parts/pear_upper.inc"
#include "templates/toric.inc"

#declare Shift = 1.3;
#declare Min = <Toric_pear_lower_Min.x - Shift, Toric_pear_Min.y, Toric_pear_lower_Min.z>;
#declare Max = <Toric_pear_inclined_Max.x + Shift, Toric_pear_Max.y, Toric_pear_lower_Max.z>;
#declare Azimuth = -90;
#declare Elevation = 18;

Toric_Frame_Camera(Min, Max, Azimuth, Elevation, 32, image_width / image_height, 1.05)
Toric_Studio_Lights(Min, Max, Toric_View_Dir(Azimuth, Elevation))
Toric_Floor(Min, Max)

union {
  object { Toric_pear_lower Toric_Isolines(8, 24, 0.02, 0.035) }
  object { Toric_pear_upper Toric_Isolines(8, 24, 0.02, 0.035) }
  object {
    Toric_pear
    texture { pigment { rgbf <0.75, 0.82, 0.95, 0.8> } finish { ambient 0.05 diffuse 0.3 specular 0.5 roughness 0.01 } }
  }
  translate -Shift * x
}
object { Toric_pear_inclined Toric_Isolines(8, 24, 0.02, 0.035) translate Shift * x }
