// @NAME@.pov - studio scene of the toric surface @NAME@, written by toricgen
// from the template studio.pov.  @TITLE@
//
//   povray +I@NAME@.pov +W800 +H600 +A0.3
//
// Options (POV-Ray command line, e.g. Declare=Toric_Show_Net=1):
//   Toric_Show_Net     1: show the finite control points and the control net
//   Toric_Azimuth      view direction around the vertical axis, degrees
//   Toric_Elevation    view direction above the paper's xy plane, degrees
//   Toric_Show_Lines   0: plain surface without the iso-parameter lines
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }

@MESH@
@FILE:toric.inc@
#ifndef (Toric_Show_Net)  #declare Toric_Show_Net = 0; #end
#ifndef (Toric_Azimuth)   #declare Toric_Azimuth = -62; #end
#ifndef (Toric_Elevation) #declare Toric_Elevation = 28; #end
#ifndef (Toric_Show_Lines) #declare Toric_Show_Lines = 1; #end

#declare Toric_Points = @POINTS@;
#declare Toric_NPoints = @NPOINTS@;
#declare Toric_Net = @NET@;
#declare Toric_NNet = @NNET@;

#declare Toric_Min = @OBJECT@_Min;
#declare Toric_Max = @OBJECT@_Max;
#if (Toric_Show_Net)
  #declare Toric_Frame_Min = Toric_Box_With(Toric_Min, Toric_Max, Toric_Points, Toric_NPoints, 0);
  #declare Toric_Frame_Max = Toric_Box_With(Toric_Min, Toric_Max, Toric_Points, Toric_NPoints, 1);
#else
  #declare Toric_Frame_Min = Toric_Min;
  #declare Toric_Frame_Max = Toric_Max;
#end
#declare Toric_D = Toric_View_Dir(Toric_Azimuth, Toric_Elevation);

Toric_Frame_Camera(Toric_Frame_Min, Toric_Frame_Max, Toric_Azimuth, Toric_Elevation,
                   32, image_width / image_height, 1.06)
Toric_Studio_Lights(Toric_Frame_Min, Toric_Frame_Max, Toric_D)
Toric_Floor(Toric_Frame_Min, Toric_Frame_Max)

object {
  @OBJECT@
  #if (Toric_Show_Lines)
    Toric_Isolines(@ISO_U@, @ISO_V@, @LINE_U@, @LINE_V@)
  #else
    texture { pigment { rgb <0.86, 0.80, 0.68> } finish { ambient 0.1 diffuse 0.8 specular 0.25 roughness 0.03 } }
  #end
}

#if (Toric_Show_Net)
  Toric_Control_Net(Toric_Points, Toric_NPoints, Toric_Net, Toric_NNet,
                    0.012 * vlength(Toric_Frame_Max - Toric_Frame_Min))
#end
