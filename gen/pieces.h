/* pieces.h - a thickened surface as a union of slabs and balls, for a
 * parametric OpenSCAD module (write_scad.c) of a surface that has no single
 * normal-offset solid: one that crosses or touches itself, or has singular
 * points (pinch points, horns, cusps, singular patch corners).
 *
 * The mesh minus the faces near each singular point is cut into pieces
 * whose own slabs (sheets at +-h/2 along the vertex normals, a wall along
 * the piece's rim) are each a closed solid without crossing faces for every
 * thickness 0 < h < limit; where the surface crosses itself, the crossing
 * sheets lie in different pieces.  Each singular point gets a ball of
 * radius at least R + h/2 (R: the farthest vertex of a face cut there),
 * which holds every point within h/2 of the cut faces.  The union of the
 * slabs and balls, made by a real boolean engine (OpenSCAD's union()), is
 * the printable solid: the points within h/2 of the surface away from the
 * singular points, with flat walls on open rims.
 *
 * Points are numbered on the whole mesh: v is pos[v] + h/2 vnormal[v], and
 * nverts + v is pos[v] - h/2 vnormal[v].  Two pieces that share a rim share
 * its points, and their walls there are the same triangles (each wall
 * quad is split along the diagonal through its lower-numbered vertex's +
 * point), so union() removes them exactly. */
#ifndef TG_PIECES_H
#define TG_PIECES_H

#include "toricgen.h"

/* Thickness the pieces are checked for, at most, relative to the diagonal
 * of the mesh's bounding box. */
#define TG_PIECES_TARGET 0.08
enum {
    TG_PIECES_MAX = 256,        /* pieces per level */
    TG_PIECES_MAX_BALLS = 64,
    TG_PIECES_LEVELS = 6,       /* thicknesses aimed at (pieces.c) */
};

/* The pieces of one level. */
typedef struct {
    double aim;             /* the thickness the cut aims at (scale 1) */
    double limit;           /* every slab is valid for 0 < h < limit (scale 1) */
    double *reach;          /* per ball: R, its farthest cut vertex (scale 1) */
    uint32_t npieces;
    uint32_t *first;        /* npieces + 1: piece k is faces first[k] .. first[k+1]-1 */
    uint32_t nfaces;
    uint32_t *tri;          /* 3 points per face, counter-clockwise from outside */
} tg_piece_level;

/* Levels by growing aim and limit: a thicker wall needs more of the
 * bending near a singular point cut, so larger balls.  Without singular
 * points, one level. */
struct tg_pieces {
    uint32_t nballs;
    double *centre;         /* 3 per ball: a singular point (scale 1) */
    int nlevels;
    tg_piece_level level[TG_PIECES_LEVELS];
};

/* Cuts m, a mesh of s with exact vertex normals, into pieces at every
 * level that gives a higher limit than the one before.  Returns 0, or -1
 * with d set when the mesh is empty, has more than TG_PIECES_MAX_BALLS
 * singular points, no level can be cut into at most TG_PIECES_MAX pieces,
 * or memory runs out.  Free with tg_pieces_free. */
int tg_pieces_build(const tg_surface *s, const tg_mesh *m, tg_pieces *pc, tg_diag *d);
void tg_pieces_free(tg_pieces *pc);

#endif
