// cross_cap_print.scad - a printable cross-cap (paper section 4.1).
//
// Open in OpenSCAD; the Customizer (Window > Customizer) sets the size, the
// wall thickness and the balls at the two pinch points.  The cross-cap
// crosses itself along a segment that ends in two pinch points, so no
// offset of the whole surface is a solid: toric_cross_cap_print() is the
// union() of pieces of the surface, each thickened into a valid slab (the
// two sheets that cross lie in different pieces), and a ball at each pinch
// point that holds the part cut away there (README.md, "Printable unions in
// OpenSCAD").  A thicker wall needs a larger cut, so larger balls.
// lib/cross_cap.scad is written by `make`
// (toricgen scad scenes/cross_cap.toric -o lib/cross_cap.scad).
// CGAL (OpenSCAD 2021) takes about a minute for the full render;
// OpenSCAD 2025 with --backend=Manifold a few seconds.
use <../lib/cross_cap.scad>

/* [Size] */
// factor on the paper's coordinates (the cross-cap is 2 x scale across)
scale = 30; // [15:1:80]
// wall thickness in mm; must stay below toric_cross_cap_print_max_thickness(scale)
thickness = 1.2; // [0.4:0.1:2.7]
// radius of the balls at the pinch points in mm; 0: the smallest that holds the cut
// (a larger one must stay below toric_cross_cap_print_max_ball, where it would change the topology)
ball = 0; // [0:0.5:25]

toric_cross_cap_print(scale = scale, thickness = thickness, ball = ball);
echo(str("thickness below ", toric_cross_cap_print_max_thickness(scale), " mm; ball radius at least ",
         toric_cross_cap_print_min_ball(scale, thickness), " mm and below ",
         toric_cross_cap_print_max_ball(scale, thickness), " mm"));
