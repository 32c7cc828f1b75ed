// horn_cyclide_print.scad - a printable 2-horn cyclide (paper section 4.2).
//
// Open in OpenSCAD; the Customizer (Window > Customizer) sets the size, the
// wall thickness and the balls at the two horn points.  The 2-horn cyclide
// touches itself at its two horn points, where the surface is singular, so
// no offset of the whole surface is a solid: toric_horn2_cyclide_print() is
// the union() of the surface thickened into a slab away from the horn
// points and a ball at each horn point that holds the part cut away there
// (README.md, "Printable unions in OpenSCAD").  A thicker wall needs a
// larger cut, so larger balls.  The solid has two closed cavities, the
// insides of the two horns.
// lib/horn2_cyclide.scad is written by `make`
// (toricgen scad scenes/horn2_cyclide.toric -o lib/horn2_cyclide.scad).
use <../lib/horn2_cyclide.scad>

/* [Size] */
// factor on the paper's coordinates (the cyclide is 16 x scale across)
scale = 4; // [2:0.5:10]
// wall thickness in mm; must stay below toric_horn2_cyclide_print_max_thickness(scale)
thickness = 1.2; // [0.4:0.1:5]
// radius of the balls at the horn points in mm; 0: the smallest that holds the cut
// (a larger one must stay below toric_horn2_cyclide_print_max_ball, where it would fill a cavity)
ball = 0; // [0:0.5:25]

toric_horn2_cyclide_print(scale = scale, thickness = thickness, ball = ball);
echo(str("thickness below ", toric_horn2_cyclide_print_max_thickness(scale), " mm; ball radius at least ",
         toric_horn2_cyclide_print_min_ball(scale, thickness), " mm and below ",
         toric_horn2_cyclide_print_max_ball(scale, thickness), " mm"));
