/* mesh.h - a triangle mesh of a toric surface whose topology is known.
 *
 * One plain struct.  Positions are the topology: every surface point is one
 * vertex, and identifications (periodic seams, collapsed edges, the Moebius
 * core and the cross-cap rim glued reversed) are made by the builder from the
 * structure of the surface, never by welding points that happen to be close:
 * the cross-cap's crossing sheets stay apart.
 *
 * Shading data lives in "attributes" (uv + unit normal), referenced per
 * triangle corner like OBJ's v/vt/vn: a seam vertex has a uv on each side, a
 * pole has one attribute per incident triangle, a vertex on the Moebius core
 * has the normal n on one side and -n on the other.  Where the surface has no
 * tangent plane (cone apex, horn points, pinch points) each corner carries
 * the limit normal of its own triangle and the vertex is flagged singular.
 *
 * Triangles are counter-clockwise around the attribute normal; for closed
 * orientable surfaces that normal points outward. */
#ifndef TG_MESH_H
#define TG_MESH_H

#include <stdint.h>

#include "diag.h"
#include "toric.h"

enum {
    TG_VERT_SINGULAR = 1,   /* no tangent plane: corners carry own normals */
    TG_VERT_COLLAPSED = 2,  /* image of a whole domain edge (pole, apex) */
};

typedef struct {
    uint32_t nverts;
    double *pos;            /* 3 per vertex, paper coordinates */
    double *vnormal;        /* 3 per vertex: unit normal, zero where singular;
                               its sign is arbitrary on one-sided surfaces */
    double *vparam;         /* 2 per vertex: one domain point (q0, q1) of it */
    uint8_t *vflags;

    uint32_t nattrs;
    double *uv;             /* 2 per attribute, in [0,1]^2 over the domain */
    double *normal;         /* 3 per attribute, unit */

    uint32_t nfaces;
    uint32_t *tri;          /* 3 vertex indices per face */
    uint32_t *tri_attr;     /* 3 attribute indices per face */
} tg_mesh;

/* Meshes the surface on an n0 x n1 grid of its domain (rows placed by arc
 * length, so sampling follows the shape, not the parametrization).  For the
 * standard structure the polygon itself is triangulated with n0 segments
 * per fan edge.  Returns NULL with d set on bad arguments, when the domain
 * reaches infinity (x0 = 0), or when memory runs out. */
tg_mesh *tg_mesh_build(const tg_surface *s, int n0, int n1, tg_diag *d);
void tg_mesh_free(tg_mesh *m);

#endif
