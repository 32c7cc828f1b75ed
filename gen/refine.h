/* refine.h - the working triangulation of a domain, and its refinement to a
 * chord-error tolerance by longest-edge bisection.
 *
 * Faces keep the domain coordinates of their corners in their own frame
 * (across a seam the two faces see the same vertex at different
 * coordinates); a vertex is its canonical point (domain.h), so a midpoint
 * made from either side is the same vertex and the mesh stays conforming
 * across every identification.  A corner on a collapsed row has no angle of
 * its own: it keeps the middle of its face's angular range, which is where
 * its face approaches the point from (its limit normal is taken there). */
#ifndef TG_REFINE_H
#define TG_REFINE_H

#include <stdint.h>

#include "domain.h"

typedef struct tg_vhash tg_vhash;

typedef struct {
    const tg_domain *dm;
    const tg_surface *s;
    tg_diag *d;
    uint32_t nv, capv;
    tg_dpt *vpt;            /* canonical point of each vertex */
    double *pos;            /* 3 per vertex */
    uint8_t *coll;          /* on a collapsed row */
    uint8_t *rough;         /* on a collapsed row or without a normal (a
                               singular point): the chord error of a face
                               there is the whole distance, not the normal
                               part */
    uint8_t rough_row[2];   /* the collapsed row u0 = 0, u0 = n0 is a singular
                               point */
    tg_vhash *vh;           /* canonical point -> vertex */
    uint32_t *gridv;        /* grid domains: vertex of integer point (i, j), or
                               UINT32_MAX; the hash serves the others */
    double *gpos, *gnrm;    /* grid domains: point and unit normal at every node */
    uint8_t *gkind;         /* ... tg_surface_eval's code there (0: infinity) */
    uint32_t nf, capf;
    uint32_t *tri;          /* 3 vertices per face, counter-clockwise in the domain */
    uint32_t *fcu;          /* per face: UINT32_MAX when its corners are its
                               vertices' canonical points (most faces), else
                               its record in xcu */
    double *xcu;            /* 6 per record: the corners' domain coordinates
                               in the face's own frame (across a seam, on a
                               collapsed row) */
    uint32_t nx, capx;      /* records in use or free, room for them */
    uint32_t *xfree, nfree; /* free records (capx room) */
    uint8_t *fchart;        /* the chart of each face */
    uint32_t max_faces;
    int uv_exact;           /* error: the whole distance to the surface point of
                               the same parameters (tg_mesh_options) */
    int isotropic;          /* split longest edges only (tg_mesh_options) */
} tg_wmesh;

/* The three corner points of face f. */
static inline void tg_wmesh_corners(const tg_wmesh *w, uint32_t f, tg_dpt c[3])
{
    uint32_t x = w->fcu[f];
    for (int k = 0; k < 3; k++) {
        if (x == UINT32_MAX) {
            c[k] = w->vpt[w->tri[3 * (size_t)f + k]];
        } else {
            c[k].u[0] = w->xcu[6 * (size_t)x + 2 * k];
            c[k].u[1] = w->xcu[6 * (size_t)x + 2 * k + 1];
        }
        c[k].chart = w->fchart[f];
    }
}

/* The node (i, j) of a grid domain's table, or -1 if p is none. */
static inline long tg_wmesh_node(const tg_wmesh *w, const tg_dpt *p)
{
    double a = p->u[0], b = p->u[1];
    if (!w->gkind || a != (double)(long)a || b != (double)(long)b || a < 0 || b < 0 ||
        a > w->dm->n[0] || b > w->dm->n[1])
        return -1;
    return (long)a * (w->dm->n[1] + 1) + (long)b;
}

/* An empty working mesh of dm; on a grid domain every node is evaluated
 * at once (tg_surface_eval_grid).  Returns 0, or -1 (no memory, d set). */
int tg_wmesh_init(tg_wmesh *w, const tg_domain *dm, uint32_t max_faces, tg_diag *d);
/* Frees everything and zeroes *w (so freeing twice is harmless). */
void tg_wmesh_free(tg_wmesh *w);
/* Frees the vertices' positions, the vertex lookup and the grid's points,
 * which tg_assemble has copied: w keeps its faces and their corners, the
 * vertices' flags and the grid's normals and codes (tg_wmesh_node still
 * answers), and no vertex can be added any more. */
void tg_wmesh_release_vertices(tg_wmesh *w);

/* Adds the face with corners c[3] (counter-clockwise in the domain),
 * creating the vertices it needs.  Returns 0, or -1 with d set (a point at
 * infinity, too many faces, no memory). */
int tg_wmesh_face(tg_wmesh *w, const tg_dpt c[3]);
/* The vertex of corner point p (its canonical point's), created if new;
 * UINT32_MAX with d set on failure.  The same p always gives the same
 * vertex, so a caller may remember it. */
uint32_t tg_wmesh_vertex(tg_wmesh *w, const tg_dpt *p);
/* tg_wmesh_face with the corners' vertices v[k] = tg_wmesh_vertex(c[k])
 * known already. */
int tg_wmesh_face_v(tg_wmesh *w, const tg_dpt c[3], const uint32_t v[3]);

/* Refines until every face is within tol of the surface (tol absolute, in
 * the surface's units): faces whose sampled chord error is larger are
 * bisected on their longest edge (Rivara's LEPP, so no T-junction is ever
 * made), then every face is measured on a denser sample and the loop
 * repeats where needed.  A face whose longest edge is below tol is not
 * split (its chord error cannot exceed its size).  Returns 0, or -1 with d
 * set (the face limit reached, a point at infinity, no memory). */
int tg_refine(tg_wmesh *w, double tol);

#endif
