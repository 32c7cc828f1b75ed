/* topology.h - what a mesh is: counts, Euler characteristic, boundary,
 * orientability, area, enclosed volume.  Computed from the face list alone,
 * so it checks the builder rather than trusting it. */
#ifndef TG_TOPOLOGY_H
#define TG_TOPOLOGY_H

#include "mesh.h"

typedef struct {
    uint32_t vertices, edges, faces;
    long euler;
    int boundary_components;
    int orientable;             /* faces can be oriented consistently */
    int oriented;               /* ... and already are */
    int closed;                 /* no boundary edge */
    int manifold_edges;         /* every edge in one or two faces */
    uint32_t degenerate_faces;  /* repeated index or zero area */
    uint32_t unused_vertices;
    double area;
    double volume;              /* signed; meaningful when closed & oriented */
    double bbox[6];             /* min x y z, max x y z */
} tg_topology;

/* One use of an edge by a face: corner k of face f is the edge from
 * tri[3f+k] to tri[3f+(k+1)%3]; lo < hi are its vertices. */
typedef struct {
    uint32_t lo, hi, face, corner;
} tg_edge_use;

/* All 3*nfaces edge uses sorted by (lo, hi, face, corner), so the faces of
 * one edge are adjacent.  NULL when memory runs out; free with free(). */
tg_edge_use *tg_mesh_sorted_edges(const tg_mesh *m);

/* Whether edge use e runs from lo to hi in its face. */
static inline int tg_edge_forward(const tg_mesh *m, const tg_edge_use *e)
{
    return m->tri[3 * e->face + e->corner] == e->lo;
}

/* Returns 0, or -1 when memory runs out. */
int tg_mesh_topology(const tg_mesh *m, tg_topology *t);

/* Boundary curves as closed vertex loops, following each boundary edge in
 * the direction its face gives it.  On return *loops holds the vertices of
 * all loops back to back and *starts[k] .. *starts[k+1] delimits loop k.
 * Returns the number of loops, or -1 when the boundary is not a union of
 * simple loops or memory runs out.  Free both arrays with free(). */
int tg_mesh_boundary_loops(const tg_mesh *m, uint32_t **loops,
                           uint32_t **starts);

#endif
