/* assemble.h - from a working triangulation to a tg_mesh: vertices with
 * their canonical parameters, per-corner attributes (uv and the exact unit
 * normal of that side: seams keep their uv on each side, a fold's two sides
 * have opposite normals, a pole has the limit normal of each face), charts
 * of a whole surface oriented consistently where that is possible, closed
 * surfaces facing outward. */
#ifndef TG_ASSEMBLE_H
#define TG_ASSEMBLE_H

#include "refine.h"

/* Returns the mesh, or NULL with d set (no memory).  Consumes w: its
 * parts are released as the mesh takes them over (w is then as after
 * tg_wmesh_free, whether or not the mesh could be made). */
tg_mesh *tg_assemble(tg_wmesh *w, tg_diag *d);

#endif
