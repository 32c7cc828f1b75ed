/* distfield.h - the distance to a triangle mesh on a narrow band of a
 * regular grid, and exact distance queries near the mesh.
 *
 * The grid has n[0] x n[1] x n[2] points origin + spacing * (i, j, k);
 * only the 8 x 8 x 8 bricks of points within `radius` of a triangle (and
 * one layer below them, so every grid cube touching the band has its
 * lowest corner in a brick) are stored.  Each stored point holds its
 * distance to the nearest triangle (exact for distances below radius,
 * otherwise at least radius) and that triangle; every point not stored is
 * farther than radius. */
#ifndef TG_DISTFIELD_H
#define TG_DISTFIELD_H

#include <stdint.h>

#include "toricgen.h"
#include "u64map.h"

enum { TG_BRICK = 8, TG_BRICK_POINTS = 512 };

typedef struct {
    float dist[TG_BRICK_POINTS];    /* index x + 8 y + 64 z */
    uint32_t tri[TG_BRICK_POINTS];  /* nearest triangle; UINT32_MAX: none within reach */
    int32_t b[3];                   /* brick coordinates (point index / 8) */
} tg_brick;

typedef struct {
    const double *pos;              /* the mesh: 3 per vertex */
    const uint32_t *tri;
    uint32_t nfaces;
    uint32_t *fnext;                /* 3 per face: the face across edge k, or
                                       UINT32_MAX (boundary or non-manifold) */
    double origin[3], spacing, radius;
    int32_t n[3];
    tg_brick *brick;
    uint32_t nbricks, capbricks;
    tg_u64map where;                /* brick key -> index in brick */
} tg_field;

/* The largest number of bricks a field may have (4 KiB each). */
enum { TG_FIELD_MAX_BRICKS = 1 << 18 };

/* Builds the band of mesh (pos, tri, nfaces; adjacency a of it) around its
 * bounding box grown by radius + 2 spacings.  Returns 0, or -1 with d set
 * when the grid would be too fine for the mesh's size or memory runs out.
 * The field keeps pointers into pos and tri: they must outlive it. */
int tg_field_build(tg_field *f, const double *pos, const uint32_t *tri, uint32_t nfaces,
                   const tg_adjacency *a, double spacing, double radius, tg_diag *d);
void tg_field_free(tg_field *f);

/* The brick with coordinates b, or NULL when it is not stored. */
const tg_brick *tg_field_brick(const tg_field *f, int32_t bx, int32_t by, int32_t bz);

/* Grid point i's position. */
void tg_field_point(const tg_field *f, const int32_t i[3], double x[3]);

/* The distance from x to the mesh and its nearest point q, by walks from
 * the nearest triangles of the corners of x's grid cube (so where two
 * sheets compete, both are tried): INFINITY when no corner is in the
 * band.  *tri (may be NULL) gets the triangle of q. */
double tg_field_nearest(const tg_field *f, const double x[3], double q[3], uint32_t *tri);

#endif
