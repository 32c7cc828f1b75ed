/* refine.c - working triangulation, vertex lookup by canonical point,
 * chord errors, longest-edge bisection. */
#include "bigmem.h"
#include "refine.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "diag.h"
#include "edgemap.h"
#include "geom.h"
#include "offset.h"

/* ---- canonical point -> vertex: open addressing ------------------------- */

struct tg_vhash {
    size_t cap;             /* power of two */
    size_t n;               /* vertices held */
    uint32_t *slot;         /* vertex + 1, 0 empty */
};

static int same_point(const tg_dpt *a, const tg_dpt *b)
{
    return a->chart == b->chart && a->u[0] == b->u[0] && a->u[1] == b->u[1];
}

/* The slot of canonical point p in the grid table, or NULL if p is not a
 * node of the base grid. */
static uint32_t *grid_slot(const tg_wmesh *w, const tg_dpt *p)
{
    if (!w->gridv)
        return NULL;
    double a = p->u[0], b = p->u[1];
    if (a != floor(a) || b != floor(b) || a < 0 || b < 0 || a > w->dm->n[0] || b > w->dm->n[1])
        return NULL;
    return &w->gridv[(size_t)a * (size_t)(w->dm->n[1] + 1) + (size_t)b];
}

static int vhash_grow(tg_wmesh *w)
{
    tg_vhash *h = w->vh;
    size_t cap = h->cap ? 2 * h->cap : 1024;
    uint32_t *slot = tg_big_alloc(cap * sizeof *slot);
    if (!slot)
        return -1;
    for (uint32_t v = 0; v < w->nv; v++) {
        if (grid_slot(w, &w->vpt[v]))
            continue;       /* in the grid table */
        size_t i = tg_dpt_hash(&w->vpt[v]) & (cap - 1);
        while (slot[i])
            i = (i + 1) & (cap - 1);
        slot[i] = v + 1;
    }
    tg_big_free(h->slot);
    h->slot = slot;
    h->cap = cap;
    return 0;
}

/* Slot of canonical point p: holds its vertex + 1, or 0 where it would go. */
static size_t vhash_find(const tg_wmesh *w, const tg_dpt *p)
{
    const tg_vhash *h = w->vh;
    size_t i = tg_dpt_hash(p) & (h->cap - 1);
    while (h->slot[i] && !same_point(&w->vpt[h->slot[i] - 1], p))
        i = (i + 1) & (h->cap - 1);
    return i;
}

/* ---- storage -------------------------------------------------------------- */

/* The capacity that holds `need` records: doubled from cap. */
static uint32_t next_cap(uint32_t cap, uint32_t need)
{
    uint32_t c = cap ? cap : 256;
    while (c < need)
        c = c > UINT32_MAX / 2 ? UINT32_MAX : 2 * c;
    return c;
}

/* Resizes array *a to cap records of elem bytes. */
static int resize(void **a, size_t elem, uint32_t cap)
{
    void *q = tg_big_realloc(*a, (size_t)cap * elem);
    if (!q)
        return -1;
    *a = q;
    return 0;
}

/* The grid of a surface through infinity: projective stand-ins (as
 * surface_at gives them), no normals. */
static void projective_grid(tg_wmesh *w)
{
    const tg_domain *dm = w->dm;
    for (int i = 0; i <= dm->n[0]; i++)
        for (int j = 0; j <= dm->n[1]; j++) {
            size_t k = (size_t)i * (size_t)(dm->n[1] + 1) + (size_t)j;
            double q[2] = {dm->node[0][i], dm->node[1][j]};
            tg_surface_point_projective(w->s, q, 0, &w->gpos[3 * k]);
            w->gkind[k] = 2;
        }
}

static int surface_at(const tg_wmesh *w, const tg_dpt *p, double x[3], double n[3]);

/* Whether the collapsed row u0 = i is a singular point (an apex, a horn
 * point): the normals just off it, around the angle, disagree.  At a pole
 * they agree. */
static int singular_row(const tg_wmesh *w, int i)
{
    const tg_domain *dm = w->dm;
    double n0[3] = {0, 0, 0};
    for (int k = 0; k < 8; k++) {
        tg_dpt p = {{i + (i == 0 ? 1e-3 : -1e-3), dm->n[1] * (k + 0.5) / 8}, 0};
        double x[3], n[3];
        if (!surface_at(w, &p, x, n) || !(n[0] || n[1] || n[2]))
            return 1;
        if (k == 0)
            memcpy(n0, n, sizeof n0);
        else if (dist3(n, n0) > 0.01)
            return 1;
    }
    return 0;
}

int tg_wmesh_init(tg_wmesh *w, const tg_domain *dm, uint32_t max_faces, tg_diag *d)
{
    memset(w, 0, sizeof *w);
    w->dm = dm;
    w->s = dm->s;
    w->d = d;
    w->max_faces = max_faces;
    w->vh = calloc(1, sizeof *w->vh);
    if (!w->vh || vhash_grow(w))
        goto oom;
    if (!dm->polygon) {
        size_t n = (size_t)(dm->n[0] + 1) * (size_t)(dm->n[1] + 1);
        w->gridv = tg_big_alloc(n * sizeof *w->gridv);
        w->gpos = tg_big_alloc(3 * n * sizeof *w->gpos);
        w->gnrm = tg_big_alloc(3 * n * sizeof *w->gnrm);
        w->gkind = tg_big_alloc(n);
        if (!w->gridv || !w->gpos || !w->gnrm || !w->gkind ||
            tg_surface_eval_grid(w->s, dm->node[0], dm->n[0] + 1, dm->node[1], dm->n[1] + 1,
                                 w->gpos, w->gnrm, w->gkind))
            goto oom;
        memset(w->gridv, 0xff, n * sizeof *w->gridv);
        if (w->s->at_infinity)
            projective_grid(w);
        for (int e = 0; e < 2; e++) {
            int i = e ? dm->n[0] : 0;
            w->rough_row[e] = dm->row[i] == TG_EDGE_POINT && !w->s->at_infinity && singular_row(w, i);
        }
    }
    return 0;
oom:
    tg_diag_plain(d, "out of memory");
    return -1;
}

void tg_wmesh_release_vertices(tg_wmesh *w)
{
    if (w->vh)
        tg_big_free(w->vh->slot);
    free(w->vh);
    tg_big_free(w->pos);
    tg_big_free(w->gpos);
    w->vh = NULL;
    w->pos = w->gpos = NULL;
}

void tg_wmesh_free(tg_wmesh *w)
{
    tg_wmesh_release_vertices(w);
    tg_big_free(w->vpt);
    tg_big_free(w->coll);
    tg_big_free(w->rough);
    tg_big_free(w->tri);
    tg_big_free(w->fcu);
    tg_big_free(w->xcu);
    tg_big_free(w->xfree);
    tg_big_free(w->fchart);
    tg_big_free(w->gridv);
    tg_big_free(w->gnrm);
    tg_big_free(w->gkind);
    memset(w, 0, sizeof *w);
}

/* The surface point and unit normal at domain point p (n zeroed where there
 * is none).  Returns 0 at infinity.  A surface that meets infinity is
 * meshed for its topology only, on its projective points. */
static int surface_at(const tg_wmesh *w, const tg_dpt *p, double x[3], double n[3])
{
    double q[2];
    tg_domain_param(w->dm, p, q);
    if (w->s->at_infinity) {
        tg_surface_point_projective(w->s, q, p->chart, x);
        n[0] = n[1] = n[2] = 0;
        return 1;
    }
    return tg_surface_eval(w->s, q, p->chart, x, n) != 0;
}

uint32_t tg_wmesh_vertex(tg_wmesh *w, const tg_dpt *corner)
{
    tg_dpt p = tg_domain_canon(w->dm, *corner);
    uint32_t *gs = grid_slot(w, &p);
    if (gs && *gs != UINT32_MAX)
        return *gs;
    size_t i = gs ? 0 : vhash_find(w, &p);
    if (!gs && w->vh->slot[i])
        return w->vh->slot[i] - 1;
    uint32_t v = w->nv;
    double n[3];
    if (v + 1 > w->capv) {
        uint32_t cap = next_cap(w->capv, v + 1);
        if (resize((void **)&w->vpt, sizeof *w->vpt, cap) ||
            resize((void **)&w->pos, 3 * sizeof *w->pos, cap) ||
            resize((void **)&w->coll, 1, cap) || resize((void **)&w->rough, 1, cap)) {
            tg_diag_plain(w->d, "out of memory");
            return UINT32_MAX;
        }
        w->capv = cap;
    }
    w->vpt[v] = p;
    long node = tg_wmesh_node(w, &p);
    int finite = node >= 0 ? w->gkind[node] != 0 : surface_at(w, &p, &w->pos[3 * (size_t)v], n);
    if (node >= 0 && finite)
        memcpy(&w->pos[3 * (size_t)v], &w->gpos[3 * (size_t)node], 3 * sizeof(double));
    if (!finite) {
        double q[2];
        char where[128];
        tg_domain_param(w->dm, &p, q);
        tg_point_text(w->s, q, p.chart, where, sizeof where);
        tg_diag_plain(w->d, "the surface goes through infinity (x0 = 0) at %s: restrict the domain",
                      where);
        return UINT32_MAX;
    }
    w->coll[v] = (uint8_t)tg_domain_collapsed(w->dm, &p);
    const double *nv = node >= 0 ? &w->gnrm[3 * (size_t)node] : n;
    /* a polygon domain's singular corners are left to the normal part:
     * there the surface runs into the corner like a high power, sideways
     * too, and the whole distance would not shrink with the faces.  So are
     * isotropic meshes': the print pieces of the cross-cap cut from a mesh
     * refined that way at its pinch points make CGAL's union fail an
     * assertion */
    w->rough[v] = !w->dm->polygon && !w->isotropic &&
                  (w->coll[v] ? w->rough_row[p.u[0] != 0] : !(nv[0] || nv[1] || nv[2]));
    w->nv++;
    if (gs) {
        *gs = v;
        return v;
    }
    if (2 * (size_t)w->vh->n + 2 > w->vh->cap && vhash_grow(w)) {
        tg_diag_plain(w->d, "out of memory");
        return UINT32_MAX;
    }
    w->vh->slot[vhash_find(w, &p)] = v + 1;
    w->vh->n++;
    return v;
}

/* A corner on a collapsed row keeps the middle of its face's angle range. */
static void settle_collapsed(const tg_wmesh *w, tg_dpt c[3], const uint32_t v[3])
{
    for (int k = 0; k < 3; k++)
        if (w->coll[v[k]])
            c[k].u[1] = 0.5 * (c[(k + 1) % 3].u[1] + c[(k + 2) % 3].u[1]);
}

/* Whether corner c is vertex v's canonical point, to the bit (-0 is not
 * 0: the corner's own coordinates are what the writers see). */
static int is_canonical(const tg_wmesh *w, const tg_dpt *c, uint32_t v, int chart)
{
    const tg_dpt *p = &w->vpt[v];
    return p->chart == chart && memcmp(&p->u[0], &c->u[0], sizeof c->u[0]) == 0 &&
           memcmp(&p->u[1], &c->u[1], sizeof c->u[1]) == 0;
}

/* A record for a face's own corner coordinates, or UINT32_MAX (no memory). */
static uint32_t new_record(tg_wmesh *w)
{
    if (w->nfree)
        return w->xfree[--w->nfree];
    if (w->nx == w->capx) {
        uint32_t cap = next_cap(w->capx, w->nx + 1);
        if (resize((void **)&w->xcu, 6 * sizeof *w->xcu, cap) ||
            resize((void **)&w->xfree, sizeof *w->xfree, cap))
            return UINT32_MAX;
        w->capx = cap;
    }
    return w->nx++;
}

/* Sets face f (new, or replaced by one of its halves).  Its corners are
 * kept only where they are not its vertices' canonical points: a record
 * of 48 bytes was most of a working mesh's memory. */
static int set_face(tg_wmesh *w, uint32_t f, const uint32_t v[3], const tg_dpt c[3])
{
    tg_dpt s[3] = {c[0], c[1], c[2]};
    settle_collapsed(w, s, v);
    memcpy(&w->tri[3 * (size_t)f], v, 3 * sizeof *v);
    w->fchart[f] = (uint8_t)c[0].chart;
    int own = 0;
    for (int k = 0; k < 3; k++)
        own |= !is_canonical(w, &s[k], v[k], c[0].chart);
    uint32_t x = w->fcu[f];
    if (!own) {
        if (x != UINT32_MAX)
            w->xfree[w->nfree++] = x;
        w->fcu[f] = UINT32_MAX;
        return 0;
    }
    if (x == UINT32_MAX && (x = new_record(w)) == UINT32_MAX) {
        tg_diag_plain(w->d, "out of memory");
        return -1;
    }
    w->fcu[f] = x;
    for (int k = 0; k < 3; k++) {
        w->xcu[6 * (size_t)x + 2 * k] = s[k].u[0];
        w->xcu[6 * (size_t)x + 2 * k + 1] = s[k].u[1];
    }
    return 0;
}

static int new_face_slot(tg_wmesh *w, uint32_t *f)
{
    if (w->nf >= w->max_faces) {
        tg_diag_plain(w->d, "the mesh would need more than %u triangles: raise the tolerance",
                      w->max_faces);
        return -1;
    }
    if (w->nf + 1 > w->capf) {
        uint32_t cap = next_cap(w->capf, w->nf + 1);
        if (resize((void **)&w->tri, 3 * sizeof *w->tri, cap) ||
            resize((void **)&w->fcu, sizeof *w->fcu, cap) ||
            resize((void **)&w->fchart, 1, cap)) {
            tg_diag_plain(w->d, "out of memory");
            return -1;
        }
        w->capf = cap;
    }
    *f = w->nf++;
    w->fcu[*f] = UINT32_MAX;
    return 0;
}

int tg_wmesh_face_v(tg_wmesh *w, const tg_dpt c[3], const uint32_t v[3])
{
    uint32_t f;
    if (new_face_slot(w, &f))
        return -1;
    return set_face(w, f, v, c);
}

int tg_wmesh_face(tg_wmesh *w, const tg_dpt c[3])
{
    uint32_t v[3];
    for (int k = 0; k < 3; k++)
        if ((v[k] = tg_wmesh_vertex(w, &c[k])) == UINT32_MAX)
            return -1;
    return tg_wmesh_face_v(w, c, v);
}

/* ---- chord error ---------------------------------------------------------- */

/* Distance from the point of the flat face at barycentric b to the surface
 * point at the same barycentric domain point, measured along the surface's
 * normal there (the distance to its tangent plane: the chord error to
 * second order; where the surface point lies far to the side, also at
 * steps towards the foot point: tg_point_deviation, reach2 the face's
 * chord_side_reach2), or the full distance where there is no normal.  On a
 * boundary edge (edge k of the face, b[(k+2)%3] = 0) the in-plane gap
 * counts too: the distance from the surface point to the edge's line, so
 * a flat surface's curved boundary is followed as well. */
static double deviation_at(const tg_wmesh *w, uint32_t f, const double b[3], int boundary_edge,
                           double reach2, double x[3])
{
    const uint32_t *v = &w->tri[3 * (size_t)f];
    tg_dpt c[3];
    tg_wmesh_corners(w, f, c);
    double flat[3] = {0, 0, 0};
    for (int k = 0; k < 3; k++)
        for (int i = 0; i < 3; i++)
            flat[i] += b[k] * w->pos[3 * (size_t)v[k] + i];
    /* next to a singular point the normal part misses what the
     * parametrization's sideways drift adds */
    int normal_only = !w->uv_exact && !w->rough[v[0]] && !w->rough[v[1]] && !w->rough[v[2]];
    const double *ea = boundary_edge >= 0 ? &w->pos[3 * (size_t)v[boundary_edge]] : NULL;
    const double *eb = boundary_edge >= 0 ? &w->pos[3 * (size_t)v[(boundary_edge + 1) % 3]] : NULL;
    if (w->s->at_infinity) {
        tg_dpt p = c[0];
        double n[3];
        p.u[0] = b[0] * c[0].u[0] + b[1] * c[1].u[0] + b[2] * c[2].u[0];
        p.u[1] = b[0] * c[0].u[1] + b[1] * c[1].u[1] + b[2] * c[2].u[1];
        if (!surface_at(w, &p, x, n))
            return INFINITY;
        return chord_gap(x, flat, n, normal_only, ea, eb);
    }
    /* the domain point between the corners' parameters, as the finished
     * mesh's uv give it (chord.c), not between their grid coordinates: a
     * face across rows of unequal spacing would otherwise be measured at
     * another surface point than the one `info` measures */
    double q[2] = {0, 0};
    for (int k = 0; k < 3; k++) {
        double qk[2];
        tg_domain_param(w->dm, &c[k], qk);
        q[0] += b[k] * qk[0];
        q[1] += b[k] * qk[1];
    }
    return tg_point_deviation(w->s, q, c[0].chart, flat, normal_only, ea, eb, reach2, x);
}

static double deviation(const tg_wmesh *w, uint32_t f, const double b[3], int boundary_edge,
                        double reach2)
{
    double x[3];
    return deviation_at(w, f, b, boundary_edge, reach2, x);
}

/* ---- edges ---------------------------------------------------------------- */

typedef tg_edge_rec edge_rec;

/* The deviation at edge r's midpoint (r measured). */
static double edge_err(const edge_rec *r)
{
    return r->len > 0 ? r->err_rel * r->len : 0;
}

typedef struct {
    tg_edge_map m;
    double tol;
    double floor;           /* curvature below which edges are sized by length */
    int by_length;          /* bisect longest edges (isotropic), not by size */
} edge_map;

/* Replaces face `from` by `to` on edge (a, b). */
static void edge_swap_face(edge_map *em, uint32_t a, uint32_t b, uint32_t from, uint32_t to)
{
    edge_rec *r = tg_edge_find(&em->m, a, b);
    if (r && r->f[0] == from)
        r->f[0] = to;
    else if (r && r->f[1] == from)
        r->f[1] = to;
}

/* The other face on edge (a, b), or UINT32_MAX. */
static uint32_t edge_other(const edge_map *em, uint32_t a, uint32_t b, uint32_t f)
{
    const edge_rec *r = tg_edge_find(&em->m, a, b);
    if (!r)
        return UINT32_MAX;
    return r->f[0] == f ? r->f[1] : r->f[0];
}

static int edge_add(edge_map *em, uint32_t a, uint32_t b, uint32_t f)
{
    return tg_edge_add(&em->m, a, b, f);
}

/* The edge of face f at corner k lies on the surface's boundary. */
static int on_boundary(const edge_map *em, const tg_wmesh *w, uint32_t f, int k)
{
    return edge_other(em, w->tri[3 * (size_t)f + k], w->tri[3 * (size_t)f + (k + 1) % 3], f) ==
           UINT32_MAX;
}

/* x rounded up to a float, so a stored error is never below the measured
 * one. */
static float float_up(double x)
{
    float f = (float)x;
    return f < x ? nextafterf(f, INFINITY) : f;
}

/* The record of the edge of face f at corner k, its midpoint measured
 * (once per edge: both faces see the same midpoint). */
static const edge_rec *measured_edge(const tg_wmesh *w, edge_map *em, uint32_t f, int k)
{
    uint32_t a = w->tri[3 * (size_t)f + k], b = w->tri[3 * (size_t)f + (k + 1) % 3];
    edge_rec *r = tg_edge_find(&em->m, a, b);
    if (r->err_rel < 0) {
        double bc[3] = {0, 0, 0}, x[3], da[3], db[3];
        bc[k] = bc[(k + 1) % 3] = 0.5;
        double err = deviation_at(w, f, bc, r->f[1] == UINT32_MAX ? k : -1,
                                  chord_side_reach2(w->pos, &w->tri[3 * (size_t)f]), x);
        sub3(x, &w->pos[3 * (size_t)a], da);
        sub3(x, &w->pos[3 * (size_t)b], db);
        double len = isfinite(err) ? norm3(da) + norm3(db) : INFINITY;
        r->len = len;
        r->err_rel = !isfinite(err) ? INFINITY : len > 0 ? float_up(err / len) : 0;
        for (int i = 0; i < 3; i++)
            r->gap_rel[i] = isfinite(err) && len > 0
                                ? (float)((x[i] - 0.5 * (w->pos[3 * (size_t)a + i] +
                                                         w->pos[3 * (size_t)b + i])) / len)
                                : 0;
    }
    return r;
}

/* The edge midpoints and the centroid: what the refinement looks at. */
static double face_error(const tg_wmesh *w, edge_map *em, uint32_t f)
{
    double e = 0;
    for (int k = 0; k < 3; k++)
        e = fmax(e, edge_err(measured_edge(w, em, f, k)));
    double c[3] = {1.0 / 3, 1.0 / 3, 1.0 / 3};
    return fmax(e, deviation(w, f, c, -1, chord_side_reach2(w->pos, &w->tri[3 * (size_t)f])));
}

/* The largest deviation at the points (i, j, k) / n of face f's
 * barycentric lattice that are not corners, and with skip > 0 not on the
 * lattice of step skip / n either (boundary[c]: edge c is on the
 * surface's boundary). */
static double lattice_error(const tg_wmesh *w, const int boundary[3], double reach2, uint32_t f,
                            int n, int skip)
{
    double b[LATTICE_MAX][3], e = 0;
    int edge[LATTICE_MAX], np = lattice_points(n, skip, b, edge);
    for (int p = 0; p < np; p++)
        e = fmax(e, deviation(w, f, b[p], edge[p] >= 0 && boundary[edge[p]] ? edge[p] : -1,
                              reach2));
    return e;
}

/* The measurement, which a face must pass to stay: the points of the
 * barycentric lattice of step 1/5 that are not corners and the centroid;
 * where those come within TG_CHORD_FINE_MARGIN of the tolerance, also the
 * lattice of step 1/10 (toric.h). */
static int face_fails_dense(const tg_wmesh *w, const edge_map *em, uint32_t f, double tol)
{
    int boundary[3]; /* looked up once per edge, not per lattice point */
    for (int c = 0; c < 3; c++)
        boundary[c] = on_boundary(em, w, f, c);
    double c[3] = {1.0 / 3, 1.0 / 3, 1.0 / 3};
    double reach2 = chord_side_reach2(w->pos, &w->tri[3 * (size_t)f]); /* once, not per point */
    double e = fmax(lattice_error(w, boundary, reach2, f, 5, 0), deviation(w, f, c, -1, reach2));
    if (e > tol)
        return 1;
    return e * TG_CHORD_FINE_MARGIN > tol && lattice_error(w, boundary, reach2, f, 10, 2) > tol;
}

/* ---- bisection -------------------------------------------------------------- */

static double len2(const tg_wmesh *w, uint32_t a, uint32_t b)
{
    double e[3];
    sub3(&w->pos[3 * (size_t)a], &w->pos[3 * (size_t)b], e);
    return dot3(e, e);
}

/* The determinant of the 3 x 3 matrix m. */
static double det3(const double m[3][3])
{
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

/* The sizes of face f's edges in the metric of its chord error: |H|(e, e)
 * / 8, where H is the second fundamental form that the edges' signed
 * midpoint gaps give (H(e, e) = 8 gap for each edge, three equations in
 * the face's plane) and |H| is H with its eigenvalues made positive.  An
 * edge of size s has a chord error of about s, except that along an
 * asymptotic direction of a saddle H(e, e) vanishes while |H|(e, e) still
 * counts the twist that the face's interior sees.  r[k] is edge k's
 * measured record.  Returns 0 where the face or a midpoint is degenerate. */
static int metric_sizes(const tg_wmesh *w, uint32_t f, const edge_rec *const r[3], double size[3])
{
    const uint32_t *v = &w->tri[3 * (size_t)f];
    double e[3][3], n[3], u[3], t[3], m[3][3], g[3], len2e[3];
    /* edges in units of the first, so the equations stay in range at any
     * size (the sizes do not depend on the unit) */
    double unit = dist3(&w->pos[3 * (size_t)v[1]], &w->pos[3 * (size_t)v[0]]);
    if (!(unit > 0))
        return 0;
    for (int k = 0; k < 3; k++) {
        sub3(&w->pos[3 * (size_t)v[(k + 1) % 3]], &w->pos[3 * (size_t)v[k]], e[k]);
        for (int i = 0; i < 3; i++)
            e[k][i] /= unit;
    }
    cross3(e[0], e[1], n);
    memcpy(u, e[0], sizeof u);
    if (!normalize3(n) || !normalize3(u))
        return 0;
    cross3(n, u, t);
    for (int k = 0; k < 3; k++) {
        if (!isfinite(r[k]->len))
            return 0;
        double x = dot3(e[k], u), y = dot3(e[k], t), len = r[k]->len;
        double gap[3] = {r[k]->gap_rel[0] * len, r[k]->gap_rel[1] * len, r[k]->gap_rel[2] * len};
        m[k][0] = x * x, m[k][1] = 2 * x * y, m[k][2] = y * y;
        g[k] = 8 * dot3(gap, n);
        len2e[k] = x * x + y * y;
    }
    /* H = [a b; b c] from a x^2 + 2 b x y + c y^2 = g, by Cramer's rule */
    double det = det3(m), h[3];
    if (!(fabs(det) > 0))
        return 0;
    for (int c = 0; c < 3; c++) {
        double mc[3][3];
        memcpy(mc, m, sizeof mc);
        for (int k = 0; k < 3; k++)
            mc[k][c] = g[k];
        h[c] = det3(mc) / det;
    }
    double mean = (h[0] + h[2]) / 2, rad = hypot((h[0] - h[2]) / 2, h[1]);
    double l1 = mean + rad, l2 = mean - rad;
    for (int k = 0; k < 3; k++) {
        double q;
        if (l2 >= 0)
            q = g[k];
        else if (l1 <= 0)
            q = -g[k];
        else    /* |H| = (l1 + l2) P1 - l2 I with P1 = (H - l2 I) / (l1 - l2) */
            q = (l1 + l2) * (g[k] - l2 * len2e[k]) / (l1 - l2) - l2 * len2e[k];
        size[k] = q / 8;
    }
    return 1;
}

/* Whether face f has next to no area in the domain (twice its area under
 * 1e-3 of its longest edge squared: an aspect ratio of some 1000).  Such a
 * face, which a fold can make, maps onto a curve of the surface, so its
 * error does not fall as it is split across: sized by its error it would
 * be split that way for ever, by length it shrinks below the tolerance. */
static int flat_in_domain(const tg_wmesh *w, uint32_t f)
{
    tg_dpt c[3];
    tg_wmesh_corners(w, f, c);
    double e[3][2], l2 = 0;
    for (int k = 0; k < 3; k++) {
        e[k][0] = c[(k + 1) % 3].u[0] - c[k].u[0];
        e[k][1] = c[(k + 1) % 3].u[1] - c[k].u[1];
        l2 = fmax(l2, e[k][0] * e[k][0] + e[k][1] * e[k][1]);
    }
    return !(fabs(e[0][0] * e[1][1] - e[0][1] * e[1][0]) > 1e-3 * l2);
}

/* Corner k such that edge (k, k+1) is the largest of face f: by length,
 * or by its size in the metric of the chord error (metric_sizes, at least
 * the midpoint's own deviation, and a length on a sphere of curvature
 * em->floor where the surface is flatter than that), which makes faces
 * long where the surface is straight and short across its bends.  Ties go
 * to the edge with the smaller vertex pair, so both faces of an edge agree.
 * The length is taken through the edge's surface midpoint: a surface that
 * crosses itself can bring an edge's ends together while the surface
 * between them bulges, and the straight length would never pick it. */
static int largest(const tg_wmesh *w, edge_map *em, uint32_t f, int by_length)
{
    const uint32_t *v = &w->tri[3 * (size_t)f];
    const edge_rec *r[3];
    for (int k = 0; k < 3; k++)
        r[k] = measured_edge(w, em, f, k);
    double ms[3];
    by_length = by_length || flat_in_domain(w, f);
    int metric = !by_length && metric_sizes(w, f, r, ms);
    int best = 0;
    double bl = -1;
    uint32_t blo = 0, bhi = 0;
    for (int k = 0; k < 3; k++) {
        uint32_t a = v[k], b = v[(k + 1) % 3], lo = a < b ? a : b, hi = a < b ? b : a;
        double l = r[k]->len;
        if (!by_length)
            l = fmax(fmax(edge_err(r[k]), em->floor * l * l / 8), metric ? ms[k] : 0);
        if (l > bl || (l == bl && (lo < blo || (lo == blo && hi < bhi)))) {
            bl = l, best = k, blo = lo, bhi = hi;
        }
    }
    return best;
}

/* Faces at a singular point stay isotropic: a fan of long faces there
 * would bring the shell's mesh-dependent limit down (7 times on the
 * cone's apex). */
static int longest(const tg_wmesh *w, edge_map *em, uint32_t f)
{
    const uint32_t *v = &w->tri[3 * (size_t)f];
    int at_singular = w->rough[v[0]] || w->rough[v[1]] || w->rough[v[2]];
    return largest(w, em, f, em->by_length || at_singular);
}

/* Splits face f at the midpoint m (vertex vm, at cm in f's frame) of its
 * edge at corner k: f becomes (v_k, m, v_k+2), a new face (m, v_k+1, v_k+2). */
static int split_face_at(tg_wmesh *w, edge_map *em, uint32_t f, int k, uint32_t vm,
                         const tg_dpt *cm, uint32_t *child)
{
    uint32_t v[3], g;
    tg_dpt c[3];
    memcpy(v, &w->tri[3 * (size_t)f], sizeof v);
    tg_wmesh_corners(w, f, c);
    int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    if (new_face_slot(w, &g))
        return -1;
    uint32_t va[3] = {v[k], vm, v[k2]}, vb[3] = {vm, v[k1], v[k2]};
    tg_dpt ca[3] = {c[k], *cm, c[k2]}, cb[3] = {*cm, c[k1], c[k2]};
    if (set_face(w, f, va, ca) || set_face(w, g, vb, cb))
        return -1;
    edge_swap_face(em, v[k1], v[k2], f, g);
    if (edge_add(em, v[k], vm, f) || edge_add(em, vm, v[k1], g) || edge_add(em, vm, v[k2], f) ||
        edge_add(em, vm, v[k2], g)) {
        tg_diag_plain(w->d, "out of memory");
        return -1;
    }
    *child = g;
    return 0;
}

/* Corner of face f where edge (a, b) starts, in either direction. */
static int corner_of_edge(const tg_wmesh *w, uint32_t f, uint32_t a, uint32_t b)
{
    const uint32_t *v = &w->tri[3 * (size_t)f];
    for (int k = 0; k < 3; k++) {
        uint32_t x = v[k], y = v[(k + 1) % 3];
        if ((x == a && y == b) || (x == b && y == a))
            return k;
    }
    return -1;
}

typedef struct {
    uint32_t *f;
    size_t n, cap;
} face_list;

static int push(face_list *q, uint32_t f)
{
    if (q->n == q->cap) {
        size_t cap = q->cap ? 2 * q->cap : 1024;
        uint32_t *p = tg_big_realloc(q->f, cap * sizeof *p);
        if (!p)
            return -1;
        q->f = p;
        q->cap = cap;
    }
    q->f[q->n++] = f;
    return 0;
}

/* Bisects edge k of face f and the same edge of its neighbour; the four
 * faces that result go on the queue. */
static int split_edge(tg_wmesh *w, edge_map *em, uint32_t f, int k, face_list *q)
{
    uint32_t a = w->tri[3 * (size_t)f + k], b = w->tri[3 * (size_t)f + (k + 1) % 3];
    uint32_t g = edge_other(em, a, b, f);
    tg_dpt c[3];
    tg_wmesh_corners(w, f, c);
    tg_dpt cm = tg_domain_mid(w->dm, &c[k], &c[(k + 1) % 3]);
    uint32_t vm = tg_wmesh_vertex(w, &cm), child;
    if (vm == UINT32_MAX)
        return -1;
    tg_edge_remove(&em->m, a, b);
    if (split_face_at(w, em, f, k, vm, &cm, &child) || push(q, f) || push(q, child))
        return -1;
    if (g == UINT32_MAX)
        return 0;
    int kg = corner_of_edge(w, g, a, b);
    if (kg < 0)
        return 0;
    tg_dpt cg[3];
    tg_wmesh_corners(w, g, cg);
    tg_dpt cgm = tg_domain_mid(w->dm, &cg[kg], &cg[(kg + 1) % 3]);
    return split_face_at(w, em, g, kg, vm, &cgm, &child) || push(q, g) || push(q, child) ? -1 : 0;
}

/* Rivara's longest-edge propagation: follow the longest edges until two
 * faces share their longest edge (or it is on the boundary), split there,
 * and repeat until f itself is split. */
static int bisect(tg_wmesh *w, edge_map *em, uint32_t f0, face_list *q)
{
    for (int round = 0; round < 4096; round++) {
        uint32_t f = f0;
        int k = longest(w, em, f);
        /* a face whose largest edge is within the tolerance is off in its
         * interior (or along an edge that crosses its chord at the middle):
         * halve its longest */
        if (edge_err(measured_edge(w, em, f, k)) <= em->tol)
            k = largest(w, em, f, 1);
        for (int step = 0; step < 4096; step++) {
            uint32_t a = w->tri[3 * (size_t)f + k], b = w->tri[3 * (size_t)f + (k + 1) % 3];
            uint32_t g = edge_other(em, a, b, f);
            if (g == UINT32_MAX)
                break;
            int kg = longest(w, em, g), eg = corner_of_edge(w, g, a, b);
            if (kg == eg)
                break;
            f = g;
            k = kg;
        }
        int done = f == f0 || edge_other(em, w->tri[3 * (size_t)f + k],
                                         w->tri[3 * (size_t)f + (k + 1) % 3], f) == f0;
        if (split_edge(w, em, f, k, q))
            return -1;
        if (done)
            return 0;
    }
    return 0;
}

static int build_edges(const tg_wmesh *w, edge_map *em)
{
    if (tg_edge_map_init(&em->m, 3 * (size_t)w->nf / 2 + 1))
        return -1;
    for (uint32_t f = 0; f < w->nf; f++)
        for (int k = 0; k < 3; k++)
            if (edge_add(em, w->tri[3 * (size_t)f + k], w->tri[3 * (size_t)f + (k + 1) % 3], f))
                return -1;
    return 0;
}


/* A face is split when its error is above the tolerance and it is larger
 * than the tolerance. */
static int needs_split(const tg_wmesh *w, edge_map *em, uint32_t f, int dense)
{
    double tol = em->tol;
    const uint32_t *v = &w->tri[3 * (size_t)f];
    double l = fmax(len2(w, v[0], v[1]), fmax(len2(w, v[1], v[2]), len2(w, v[2], v[0])));
    if (!(l > tol * tol))
        return 0;
    /* the dense sample for every face, not only for those whose sparse
     * one is near the tolerance: where the surface bends sharply inside
     * a face (near a pinch of the parametrization) the deviation is far
     * from quadratic, and the midpoints missed up to 4.5 times the
     * tolerance on 12 of 38 random specs */
    return face_error(w, em, f) > tol || (dense && face_fails_dense(w, em, f, tol));
}

static int refine_queue(tg_wmesh *w, edge_map *em, face_list *q, int dense)
{
    while (q->n) {
        uint32_t f = q->f[--q->n];
        if (f < w->nf && needs_split(w, em, f, dense) && bisect(w, em, f, q))
            return -1;
    }
    return 0;
}

/* ---- faces that would turn over before the curvature limit --------------- */

/* The curvature limits on the two sides of the surface, from the exact
 * principal curvatures at the vertices: offsets along -n may not pass
 * 1 / max k2, along +n 1 / max(-k1) (k > 0 where the surface bends away
 * from n).  Collapsed and singular vertices do not count (thickness.c
 * treats those surfaces as mesh-dependent). */
static void curvature_limits(const tg_wmesh *w, double *plus, double *minus)
{
    double kmax = 0, kneg = 0;
    for (uint32_t v = 0; v < w->nv; v++) {
        double q[2], k1, k2;
        if (w->coll[v])
            continue;
        tg_domain_param(w->dm, &w->vpt[v], q);
        if (!tg_surface_curvatures_c(w->s, q, w->vpt[v].chart, &k1, &k2))
            continue;
        kmax = fmax(kmax, k2);
        kneg = fmax(kneg, -k1);
    }
    *minus = kmax > 0 ? 1 / kmax : HUGE_VAL;
    *plus = kneg > 0 ? 1 / kneg : HUGE_VAL;
}

/* Whether every interior edge is run in opposite directions by its two
 * faces: then the normals of the parametrization are one side throughout. */
static int oriented(const tg_wmesh *w, const edge_map *em)
{
    for (size_t i = 0; i < em->m.n; i++) {
        const edge_rec *r = &em->m.e[i];
        if (r->f[0] == UINT32_MAX || r->f[1] == UINT32_MAX)
            continue;
        int k0 = corner_of_edge(w, r->f[0], r->lo, r->hi), k1 = corner_of_edge(w, r->f[1], r->lo, r->hi);
        if (k0 < 0 || k1 < 0 || (w->tri[3 * (size_t)r->f[0] + k0] == w->tri[3 * (size_t)r->f[1] + k1]))
            return 0;
    }
    return 1;
}

/* Vertex normals for the flip test, computed once each. */
typedef struct {
    double *n;              /* 3 per vertex */
    uint8_t *state;         /* 0 not yet, 1 known, 2 none */
    uint32_t cap;
} normal_cache;

static int cache_room(normal_cache *nc, uint32_t nv)
{
    if (nv <= nc->cap)
        return 0;
    uint32_t cap = next_cap(nc->cap, nv);
    double *n = tg_big_realloc(nc->n, 3 * (size_t)cap * sizeof *n);
    if (!n)
        return -1;
    nc->n = n;
    uint8_t *st = tg_big_realloc(nc->state, cap);
    if (!st)
        return -1;
    memset(st + nc->cap, 0, cap - nc->cap);
    nc->state = st;
    nc->cap = cap;
    return 0;
}

/* The normal at corner k of face f: the vertex's (cached), or on a
 * collapsed row the limit from the face's side.  0 where there is none. */
static int corner_normal(const tg_wmesh *w, normal_cache *nc, uint32_t f, int k, double n[3])
{
    uint32_t v = w->tri[3 * (size_t)f + k];
    if (w->coll[v]) {
        tg_dpt c[3];
        double q[2];
        tg_wmesh_corners(w, f, c);
        tg_domain_param(w->dm, &c[k], q);
        return tg_surface_normal_limit(w->s, q, c[(k + 1) % 3].u[0] > c[k].u[0] ? 1 : -1, n);
    }
    if (cache_room(nc, v + 1))
        return 0;
    if (!nc->state[v]) {
        double q[2];
        tg_domain_param(w->dm, &w->vpt[v], q);
        nc->state[v] = tg_surface_normal_c(w->s, q, w->vpt[v].chart, &nc->n[3 * (size_t)v]) ? 1 : 2;
    }
    memcpy(n, &nc->n[3 * (size_t)v], 3 * sizeof *n);
    return nc->state[v] == 1;
}

/* Whether face f, offset along +n or -n of its corners, turns over before
 * FLIP_SHARE of that side's limit.  Not at the limit itself: a face not
 * aligned with the principal directions turns over a distance of the order
 * of its size before the focal distance (its corners' focal points are not
 * one point), so demanding the exact limit would refine without end.  A
 * grid aligned with the principal directions (a surface of revolution's
 * uniform grid) reaches the exact limit.  On a one-sided mesh (both limits
 * equal) the corner normals are first turned to the face's own side. */
enum { FLIP_ROUNDS = 16 };
static const double FLIP_SHARE = 0.95;

static int flips_early(const tg_wmesh *w, normal_cache *nc, uint32_t f, double plus,
                       double minus)
{
    double p[3][3], a[3][3], fn[3];
    for (int k = 0; k < 3; k++) {
        memcpy(p[k], &w->pos[3 * (size_t)w->tri[3 * (size_t)f + k]], sizeof p[k]);
        if (!corner_normal(w, nc, f, k, a[k]))
            return 0;
    }
    if (plus == minus) {
        tri_cross(p[0], p[1], p[2], fn);
        for (int k = 0; k < 3; k++)
            if (dot3(a[k], fn) < 0)
                a[k][0] = -a[k][0], a[k][1] = -a[k][1], a[k][2] = -a[k][2];
    }
    for (int side = 0; side < 2; side++) {
        double limit = side ? minus : plus;
        if (side)
            for (int k = 0; k < 3; k++)
                a[k][0] = -a[k][0], a[k][1] = -a[k][1], a[k][2] = -a[k][2];
        if (limit > 0 && limit < HUGE_VAL && tg_offset_flip(p, a) < limit * FLIP_SHARE)
            return 1;
    }
    return 0;
}

/* Whether some edge has one face. */
static int has_boundary(const edge_map *em)
{
    for (size_t i = 0; i < em->m.n; i++)
        if (em->m.e[i].f[0] != UINT32_MAX && em->m.e[i].f[1] == UINT32_MAX)
            return 1;
    return 0;
}

static double signed_volume(const tg_wmesh *w)
{
    double vol = 0;
    for (uint32_t f = 0; f < w->nf; f++) {
        const uint32_t *v = &w->tri[3 * (size_t)f];
        vol += tri_volume(&w->pos[3 * (size_t)v[0]], &w->pos[3 * (size_t)v[1]], &w->pos[3 * (size_t)v[2]]);
    }
    return vol;
}

/* How far the faces must offset without turning over, on the side of +n
 * and of -n, the way shells use them (shell.h): an open surface gets a
 * sheet on each side, each up to half the limit 2 / max |k| = the smaller
 * side's limit; a closed two-sided one a wall on its inner side only, up
 * to that side's limit; a closed one-sided one is never a solid. */
static void needed_offsets(const tg_wmesh *w, const edge_map *em, double *plus, double *minus)
{
    double lp, lm;
    curvature_limits(w, &lp, &lm);
    int orient = oriented(w, em);
    if (!has_boundary(em)) {
        double vol = orient ? signed_volume(w) : 0;
        *plus = orient && vol < 0 ? lp : 0;     /* faces clockwise: +n points inward */
        *minus = orient && vol > 0 ? lm : 0;
        return;
    }
    *plus = *minus = fmin(lp, lm);
}

/* Splits the faces that would turn over before FLIP_SHARE of the offset
 * their shell needs (needed_offsets), so a shell of this mesh is valid to
 * 95 % of the exact curvature limit or better; at most FLIP_ROUNDS rounds
 * and a doubling of the face count (near a singular point no mesh gets
 * there: the limit then depends on the mesh, as info says). */
static int refine_flips(tg_wmesh *w, edge_map *em, face_list *q)
{
    double tol = em->tol;
    double plus, minus;
    normal_cache nc = {NULL, NULL, 0};
    int rc = 0;
    needed_offsets(w, em, &plus, &minus);
    /* a face that turns over is too long across the bend, whichever way
     * its error points: halve longest edges */
    em->by_length = 1;
    uint32_t budget = w->nf < w->max_faces / 2 ? 2 * w->nf : w->max_faces;
    for (int round = 0; round < FLIP_ROUNDS && w->nf < budget; round++) {
        for (uint32_t f = w->nf; f-- > 0 && !rc;)
            rc = push(q, f);
        int split = 0;
        while (q->n && !rc) {
            uint32_t f = q->f[--q->n];
            const uint32_t *v = &w->tri[3 * (size_t)f];
            double l = fmax(len2(w, v[0], v[1]), fmax(len2(w, v[1], v[2]), len2(w, v[2], v[0])));
            if (f >= w->nf || w->nf >= budget || !(l > tol * tol) ||
                !flips_early(w, &nc, f, plus, minus))
                continue;
            rc = bisect(w, em, f, q);
            split = 1;
        }
        if (!split || rc)
            break;
    }
    tg_big_free(nc.n);
    tg_big_free(nc.state);
    return rc;
}

/* The curvature floor of edge sizes, over the base mesh's diagonal.  Of
 * 0.25, 0.5, 1, 2 and 8, 0.5 took the fewest triangles on the Moebius strip
 * (ruled), the pear and the ring cyclide together; lower floors stretch
 * faces along straight lines so far that the checks near them miss. */
static const double FLOOR_SHARE = 0.5;

int tg_refine(tg_wmesh *w, double tol)
{
    /* sizing by the chord error's metric where the surface bends more
     * than a sphere of twice the size (FLOOR_SHARE): flatter directions
     * get isotropic faces */
    double diag = tg_box_diagonal(w->pos, w->nv);
    edge_map em = {{0}, tol, diag > 0 ? FLOOR_SHARE / diag : 0, w->isotropic};
    face_list q = {NULL, 0, 0};
    int rc = -1;
    if (build_edges(w, &em))
        goto oom;
    for (int dense = 0; dense < 2; dense++) {
        for (uint32_t f = w->nf; f-- > 0;)
            if (push(&q, f))
                goto oom;
        if (refine_queue(w, &em, &q, dense)) {
            if (!w->d->set)
                goto oom;
            goto out;
        }
    }
    if (refine_flips(w, &em, &q)) {
        if (!w->d->set)
            goto oom;
        goto out;
    }
    rc = 0;
    goto out;
oom:
    tg_diag_plain(w->d, "out of memory");
out:
    tg_edge_map_free(&em.m);
    tg_big_free(q.f);
    return rc;
}
