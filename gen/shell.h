/* shell.h - printable solids from a surface mesh (the public types and
 * tg_shell_build are in toricgen.h).
 *
 *   open surface (orientable or not): sheets at +-thickness/2, joined by a
 *     wall along every boundary edge; boundary of the solid = double cover;
 *   closed orientable surface: outer sheet on the surface, inner sheet
 *     offset inward by thickness; thickness 0 is the solid itself;
 *   self-crossing or self-touching surface (closed one-sided, non-manifold
 *     vertex or edge), or one with a cusp (corner normals all around a
 *     point, so no offset direction there): built like an open one, for
 *     display only. */
#ifndef TG_SHELL_H
#define TG_SHELL_H

#include "toricgen.h"

/* Smallest positive total thickness (at scale 1) at which some sheet face
 * of the shell turns over; HUGE_VAL if none does.  A mesh-level check of
 * local validity, independent of curvature (thickness.c). */
double tg_shell_flip_limit(const tg_shell *sh, const tg_mesh *m);

/* tg_thickness_limits with the curvature taken at the mesh vertices only,
 * for a mesh that is part of a surface: the search on the exact surface
 * would leave the part (and climb to a singular point it does not hold). */
int tg_thickness_limits_sampled(const tg_surface *s, const tg_mesh *m, const tg_topology *t,
                                const tg_shell *sh, tg_thickness *th);

/* The rules a printable solid at opt->thickness (scaled units) must meet:
 * a shell that is not DISPLAY, 0 < thickness < scale * th->limit (0 <=
 * for HOLLOW).  Returns 0, or -1 with d set (write_stl.c; stl and pov). */
int tg_check_thickness(const tg_surface *s, const tg_shell *sh, const tg_thickness *th,
                       const tg_write_options *opt, tg_diag *d);

#endif
