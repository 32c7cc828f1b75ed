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
 * singular points, with walls on open rims.
 *
 * Points are numbered on the whole mesh: v is pos[v] + h/2 vnormal[v],
 * nverts + v is pos[v] - h/2 vnormal[v], and 2 nverts + j is rim_base[j] +
 * h/2 rim_lift[j], a point of the wall on an open rim (an edge of one face
 * of the whole mesh).  That wall quad (a+, a-, b-, b+), split along a
 * diagonal, would stand (h/4)|n_a - n_b| off the exact wall (the normal
 * lines along the rim) where the normals twist; its points lie on the
 * quad's bilinear patch instead, at (s, t): s from the edge's lower
 * vertex to its higher one, t in units of h/2 along the normal
 * interpolated between theirs (the higher one's turned to agree, which a
 * one-sided surface's need not).  Four triangles around (1/2, 0) (a fan)
 * stand up to (h/16)|n_a - n_b| off; where the normals twist by more than
 * 0.15, twelve around it and (1/2, -1/2), (1/4, 0), (3/4, 0), (1/2, 1/2)
 * (a diamond) half that, except in a piece whose slab the diamonds would
 * make cross itself (a coarse mesh's long rim chords), which keeps the
 * fans.  Every t is lifted by 1/TG_PIECES_LIFT: a patch's straight or
 * flat rim lies in a plane, often a coordinate plane, and a cut along that
 * plane would meet a point on the rim at the saddle of a twisted wall,
 * leaving a point where the solid only touches itself.  Two pieces that
 * share a cut share its points, and their walls there are the same
 * triangles (each such quad is split along the diagonal through its
 * lower-numbered vertex's + point), so union() removes them exactly. */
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
    TG_PIECES_LIFT = 16,        /* rim wall points stand 1/16 of h/2 off the rim */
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
    uint32_t nrims;
    uint32_t *rim;          /* 2 per rim edge: its vertices lo < hi, by (lo, hi) */
    uint32_t *rim_first;    /* nrims + 1: edge k's wall points are first[k] .. first[k+1]-1 */
    uint32_t nrimpts;
    double *rim_base;       /* 3 per wall point (scale 1) */
    double *rim_lift;       /* 3 per wall point: its offset per h/2 */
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
