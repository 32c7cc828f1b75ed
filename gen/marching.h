/* marching.h - the surface where a distance field equals a level, by
 * marching tetrahedra.
 *
 * Every grid cube is cut into the six tetrahedra around its main diagonal
 * (the same in every cube, so neighbours share their faces), and each
 * tetrahedron whose corners lie on both sides of the level gets one or two
 * triangles through its edges' crossings.  Corners at exactly the level
 * count as outside, so no crossing is ever at a grid point.  The result is
 * a closed, oriented 2-manifold without self-intersections for any
 * crossing positions on the edges: each piece lies inside its own
 * tetrahedron and meets its neighbours only in shared edge points.  Its
 * faces wind counter-clockwise seen from outside (the side farther than
 * the level). */
#ifndef TG_MARCHING_H
#define TG_MARCHING_H

#include <stdint.h>

#include "distfield.h"

typedef struct {
    double *pos;            /* 3 per vertex */
    double *foot;           /* 3 per vertex: its nearest point of the surface */
    uint8_t *apex;          /* per vertex: 1 on a crease (levelsplit.h) */
    uint32_t nverts, capverts;
    uint32_t *tri;          /* 3 per face */
    uint32_t nfaces, capfaces;
} tg_soup;

/* Builds the level set distance = level of f into *out (zeroed first).
 * Crossings are placed by the exact distance along each edge (regula
 * falsi to 1e-4 of the level), at least 1/100 of the edge from either end.  Returns 0, or -1 with d set when memory runs out or the
 * result would have more than TG_MAX_FACES faces. */
int tg_march(const tg_field *f, double level, tg_soup *out, tg_diag *d);

/* Appends a vertex at x with foot q; its index, or UINT32_MAX when memory
 * runs out. */
uint32_t tg_soup_add_vertex(tg_soup *s, const double x[3], const double q[3], int apex);

/* Appends face t; its index, or UINT32_MAX when memory runs out. */
uint32_t tg_soup_add_face(tg_soup *s, const uint32_t t[3]);
void tg_soup_free(tg_soup *s);

#endif
