/* lattice.h - lattice polygons: checks, lattice points, Vol2, Theorem 2.6.
 *
 * Pure integer geometry on Z^2; no floating point.  Vol2 is twice the
 * Euclidean area (Vol2 of the unit triangle is 1). */
#ifndef TG_LATTICE_H
#define TG_LATTICE_H

#include "spec.h"

typedef struct {
    int n;                      /* vertices, counter-clockwise */
    tg_lpt v[TG_MAX_POLY];
    int src[TG_MAX_POLY];       /* index of each vertex in the spec's list */
} tg_polygon;

/* Why a vertex list is not a lattice polygon we accept. */
typedef enum {
    TG_POLY_OK,
    TG_POLY_TOO_FEW,            /* fewer than 3 vertices */
    TG_POLY_DUPLICATE,          /* vertex listed twice (*bad) */
    TG_POLY_COLLINEAR,          /* vertex *bad lies on the segment of its neighbours */
    TG_POLY_NOT_CONVEX,         /* turn at vertex *bad has the wrong sign */
    TG_POLY_TOO_LARGE,          /* coordinate beyond TG_MAX_COORD */
} tg_poly_status;

/* Orders the vertices counter-clockwise and checks convexity.  *bad receives
 * the index (in the input list) of the offending vertex. */
tg_poly_status tg_polygon_make(const tg_lpt *v, int n, tg_polygon *out,
                               int *bad);

int tg_polygon_vol2(const tg_polygon *p);

/* Whether m lies in the closed polygon. */
int tg_polygon_contains(const tg_polygon *p, tg_lpt m);

/* All lattice points of the polygon in row order (y, then x); returns the
 * count, which is at most (2*TG_MAX_COORD+1)^2.  pts may be NULL to count. */
int tg_polygon_points(const tg_polygon *p, tg_lpt *pts);

/* Primitive inward normal of edge i (from v[i] to v[i+1]). */
tg_lpt tg_polygon_edge_normal(const tg_polygon *p, int i);

/* a = -min over the polygon of <n, m>: the offset that makes <n,m> + a >= 0
 * with equality on the supporting line. */
int tg_polygon_support(const tg_polygon *p, tg_lpt n);

/* Vol2 of Theta_m at vertex i: the triangle of the vertex and the nearest
 * lattice points on its two edges.  Vertex i is smooth on the normal toric
 * surface iff this is 1 (Theorem 2.6). */
int tg_polygon_theta_vol2(const tg_polygon *p, int i);

int tg_lpt_eq(tg_lpt a, tg_lpt b);
int tg_gcd(int a, int b);       /* gcd(|a|, |b|), gcd(0,0) = 0 */

#endif
