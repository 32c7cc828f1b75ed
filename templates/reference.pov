// @NAME@.pov - image-test scene of the toric surface @NAME@, written by
// toricgen from the template reference.pov.  @TITLE@
//
// Renders the mesh2 with a fixed camera, one light and one plain pigment on
// black, for pixel comparison with POV-Ray's own rendering of the same
// surface (tests/pov.sh).  A wrapper scene may declare, before including
// this file:
//   Toric_Reference    an object to render instead of the mesh
//   Toric_Frame_Min, Toric_Frame_Max   the box the camera frames (default:
//                      the mesh's bounding box)
//   Toric_Azimuth, Toric_Elevation     the view direction, degrees
// No shadows: the light is shadowless, so the comparison sees the surface
// and its normals, not how a faceted shadow edge falls.  No uv texture: the
// reference objects have none.
#version 3.7;
global_settings { assumed_gamma 1.0 }

#ifndef (Toric_Frame_Min) #declare Toric_Frame_Min = @MIN@; #end
#ifndef (Toric_Frame_Max) #declare Toric_Frame_Max = @MAX@; #end
#ifndef (Toric_Azimuth)   #declare Toric_Azimuth = -62; #end
#ifndef (Toric_Elevation) #declare Toric_Elevation = 28; #end

@FILE:toric.inc@

#declare Toric_D = Toric_View_Dir(Toric_Azimuth, Toric_Elevation);
Toric_Frame_Camera(Toric_Frame_Min, Toric_Frame_Max, Toric_Azimuth, Toric_Elevation,
                   32, image_width / image_height, 1.06)
#declare Toric_S = vlength(Toric_Frame_Max - Toric_Frame_Min);
#declare Toric_F = -Toric_D;
#declare Toric_R = vnormalize(vcross(y, Toric_F));
light_source {
  (Toric_Frame_Min + Toric_Frame_Max) / 2 + Toric_S * (2.5 * y - 1.8 * Toric_R - 2.2 * Toric_F)
  color rgb 1
  shadowless
}
background { rgb 0 }

#declare Toric_Test_Texture = texture {
  pigment { rgb <0.85, 0.85, 0.85> }
  finish { ambient 0.15 diffuse 0.85 }
}

#ifdef (Toric_Reference)
  object { Toric_Reference texture { Toric_Test_Texture } }
#else
@MESH@
  object { @OBJECT@ texture { Toric_Test_Texture } }
#end
