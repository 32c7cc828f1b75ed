// fig12.pov - paper Fig. 12: the torus Q(4,4,3) and its deformation with
// P1' = P1 - 0.8 E3, side by side (scenes/torus.toric,
// scenes/torus_deformed.toric).  Rendered from the top directory by
// "make gallery": it includes lib/torus.inc, lib/torus_deformed.inc and
// templates/toric.inc.  Iso-parameter lines: every 15 degrees of alpha and
// beta, as in the catalogue scenes.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
#include "lib/torus.inc"
#include "lib/torus_deformed.inc"
#include "templates/toric.inc"

// Both stand on the floor y = 0 (the paper's z is y here).
#declare Gap = 2;
#declare Shift = (Toric_torus_Max.x - Toric_torus_Min.x + Gap) / 2;
#declare Lift_L = -Toric_torus_Min.y;
#declare Lift_R = -Toric_torus_deformed_Min.y;
#declare Left = object { Toric_torus translate <-Shift, Lift_L, 0> };
#declare Right = object { Toric_torus_deformed translate <Shift, Lift_R, 0> };
#declare Min = <min(Toric_torus_Min.x - Shift, Toric_torus_deformed_Min.x + Shift), 0,
                min(Toric_torus_Min.z, Toric_torus_deformed_Min.z)>;
#declare Max = <max(Toric_torus_Max.x - Shift, Toric_torus_deformed_Max.x + Shift),
                max(Toric_torus_Max.y + Lift_L, Toric_torus_deformed_Max.y + Lift_R),
                max(Toric_torus_Max.z, Toric_torus_deformed_Max.z)>;
#declare Azimuth = -90;     // looking along the paper's y axis
#declare Elevation = 32;

Toric_Frame_Camera(Min, Max, Azimuth, Elevation, 32, image_width / image_height, 1.04)
Toric_Studio_Lights(Min, Max, Toric_View_Dir(Azimuth, Elevation))
Toric_Floor(Min, Max)

object { Left Toric_Isolines(24, 24, 0.035, 0.03) }
object { Right Toric_Isolines(24, 24, 0.035, 0.03) }
