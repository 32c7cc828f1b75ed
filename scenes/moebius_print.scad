// moebius_print.scad - a printable Moebius strip (paper section 3.4).
//
// Open in OpenSCAD; the Customizer (Window > Customizer) sets the size and
// the wall thickness.  The strip is one solid whose boundary is a torus: its
// two offset sheets are glued across the core, and one wall runs along its
// single boundary curve.  lib/moebius.scad is written by `make`
// (toricgen scad scenes/moebius.toric -o lib/moebius.scad).
use <../lib/moebius.scad>

/* [Size] */
// factor on the paper's coordinates (the strip is about 2.1 x scale across)
scale = 30; // [26:1:60]
// wall thickness in mm; must stay below toric_moebius_max_thickness(scale)
thickness = 1.2; // [0.4:0.1:4]

/* [Hidden] */
$fn = 32;

toric_moebius(scale = scale, thickness = thickness);
echo(str("max thickness at this scale: ", toric_moebius_max_thickness(scale), " mm"));
