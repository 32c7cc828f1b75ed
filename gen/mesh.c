/* mesh.c - meshing a toric surface with the identifications it really has.
 *
 * The domain (domain.c) knows the identifications; the base triangulation
 * is a grid of its nodes (two triangles per cell, a fan next to a row that
 * is one point) or, on a polygon, the fan of the centroid subdivided into
 * rings.  A uniform mesh is the base at the requested resolution; an
 * adaptive one starts from a coarse base and is refined (refine.c) until
 * its chord error is within the tolerance.  assemble.c turns the result
 * into a tg_mesh with exact normals and uv. */
#include "bigmem.h"
#include "mesh.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "assemble.h"
#include "diag.h"
#include "domain.h"
#include "geom.h"
#include "refine.h"
#include "stats.h"

enum { MAX_NODES = 1 << 22 };
static const double DEFAULT_TOLERANCE = 1e-4;

/* ---- base triangulations --------------------------------------------------- */

static tg_dpt at(double u0, double u1, int chart)
{
    tg_dpt p = {{u0, u1}, chart};
    return p;
}

/* The vertices of corners p[0..2], from memo[k] (UINT32_MAX: not asked
 * yet), in corner order as tg_wmesh_face would create them.  Returns 0, or
 * -1 with d set. */
static int corner_vertices(tg_wmesh *w, const tg_dpt p[3], uint32_t *memo[3], uint32_t v[3])
{
    for (int k = 0; k < 3; k++) {
        if (*memo[k] == UINT32_MAX && (*memo[k] = tg_wmesh_vertex(w, &p[k])) == UINT32_MAX)
            return -1;
        v[k] = *memo[k];
    }
    return 0;
}

/* Two triangles per cell, split along the (i+1, j) - (i, j+1) diagonal;
 * next to a collapsed row only the triangle that does not lie in it.  The
 * vertex of each node is looked up once, not once per face around it
 * (six), and remembered for the two rows of nodes a row of cells spans:
 * the canonical point and its table are the cost of a lookup. */
static int grid_faces(tg_wmesh *w, const tg_domain *dm)
{
    size_t n1 = (size_t)dm->n[1] + 1;
    uint32_t *memo = malloc(2 * n1 * sizeof *memo), *lo = memo, *hi = memo + n1;
    if (!memo) {
        tg_diag_plain(w->d, "out of memory");
        return -1;
    }
    memset(memo, 0xff, 2 * n1 * sizeof *memo);
    int rc = 0;
    for (int i = 0; i < dm->n[0] && !rc; i++) {
        int pt0 = dm->row[i] == TG_EDGE_POINT, pt1 = dm->row[i + 1] == TG_EDGE_POINT;
        for (int j = 0; j < dm->n[1] && !rc; j++) {
            tg_dpt c00 = at(i, j, 0), c10 = at(i + 1, j, 0), c01 = at(i, j + 1, 0),
                   c11 = at(i + 1, j + 1, 0);
            tg_dpt lower[3] = {c00, c10, c01}, upper[3] = {c01, c10, c11};
            uint32_t *ml[3] = {&lo[j], &hi[j], &lo[j + 1]}, *mu[3] = {&lo[j + 1], &hi[j], &hi[j + 1]};
            uint32_t v[3];
            if (pt0) {
                upper[0] = c00;
                mu[0] = &lo[j];
            }
            if (!pt0)
                rc = corner_vertices(w, lower, ml, v) || tg_wmesh_face_v(w, lower, v);
            if (!rc && !pt1)
                rc = corner_vertices(w, upper, mu, v) || tg_wmesh_face_v(w, upper, v);
        }
        /* the next row of cells starts at this one's upper nodes */
        uint32_t *t = lo;
        lo = hi;
        hi = t;
        memset(hi, 0xff, n1 * sizeof *hi);
    }
    free(memo);
    return rc ? -1 : 0;
}

/* The fan of the centroid C over the polygon's edges, each sector C A B cut
 * into n^2 triangles: points C + (a (A - C) + b (B - C)) / n.  In domain
 * coordinates (u = n * nv * (x, y)) these are integers. */
static int polygon_faces(tg_wmesh *w, const tg_domain *dm, int chart)
{
    const tg_polygon *P = &dm->s->poly;
    int n = dm->n[0], nv = P->n;
    double sx = 0, sy = 0;
    for (int k = 0; k < nv; k++)
        sx += P->v[k].x, sy += P->v[k].y;
    for (int k = 0; k < nv; k++) {
        tg_lpt A = P->v[k], B = P->v[(k + 1) % nv];
        double ax = nv * A.x - sx, ay = nv * A.y - sy, bx = nv * B.x - sx, by = nv * B.y - sy;
        for (int a = 0; a < n; a++)
            for (int b = 0; a + b < n; b++) {
                tg_dpt p00 = at(n * sx + a * ax + b * bx, n * sy + a * ay + b * by, chart);
                tg_dpt p10 = at(p00.u[0] + ax, p00.u[1] + ay, chart);
                tg_dpt p01 = at(p00.u[0] + bx, p00.u[1] + by, chart);
                tg_dpt t1[3] = {p00, p10, p01};
                if (tg_wmesh_face(w, t1))
                    return -1;
                if (a + b + 1 < n) {
                    tg_dpt p11 = at(p10.u[0] + bx, p10.u[1] + by, chart);
                    tg_dpt t2[3] = {p10, p11, p01};
                    if (tg_wmesh_face(w, t2))
                        return -1;
                }
            }
    }
    return 0;
}

static int base_faces(tg_wmesh *w, const tg_domain *dm)
{
    if (!dm->polygon)
        return grid_faces(w, dm);
    for (int c = 0; c < 4; c++)
        if ((dm->charts & (1 << c)) && polygon_faces(w, dm, c))
            return -1;
    return 0;
}

/* ---- resolution and tolerance ------------------------------------------------ */

/* Segments of a uniform grid: the options' or, for a single N, the spec's
 * ratio (an even count on a periodic angle, so folds still fit). */
static void uniform_resolution(const tg_surface *s, const tg_mesh_options *opt, int res[2])
{
    res[0] = opt->res[0];
    res[1] = opt->res[1];
    if (res[1])
        return;
    long r1 = ((long)s->res[1] * opt->res[0] + s->res[0] / 2) / s->res[0];
    res[1] = (int)(r1 < 2 ? 2 : r1 > TG_MAX_RES ? TG_MAX_RES : r1);
    if (s->param[1].periodic && res[1] % 2)
        res[1]++;
}

/* The coarse grid an adaptive mesh starts from: an eighth of the spec's
 * resolution, enough to see the surface's shape, which refinement then
 * follows. */
static void base_resolution(const tg_surface *s, int res[2])
{
    res[0] = s->res[0] / 8 < 2 ? 2 : s->res[0] / 8;
    res[1] = s->res[1] / 8 < 4 ? 4 : s->res[1] / 8;
    if (s->standard)
        res[0] = 2;
    if (res[1] % 2)
        res[1]++;
}

static int check_options(const tg_surface *s, const tg_mesh_options *opt, tg_diag *d)
{
    if (!s || !opt) {
        tg_diag_plain(d, "tg_mesh_build: no surface or no options");
        return -1;
    }
    int r0 = opt->res[0], r1 = opt->res[1];
    if (r0 < 0 || r1 < 0 || (r0 && (r0 < 2 || r0 > TG_MAX_RES || (r1 && r1 < 2) || r1 > TG_MAX_RES)) ||
        (!r0 && r1)) {
        tg_diag_plain(d, "resolution must be 2..%d segments per parameter", TG_MAX_RES);
        return -1;
    }
    if (!(opt->tolerance >= 0 && opt->tolerance < 1) || !(opt->tolerance_abs >= 0) ||
        !isfinite(opt->tolerance_abs)) {
        tg_diag_plain(d, "the tolerance must be a number in [0, 1) (relative) or >= 0 (absolute)");
        return -1;
    }
    if (opt->spacing != TG_SPACING_ARC && opt->spacing != TG_SPACING_PARAM) {
        tg_diag_plain(d, "the spacing must be TG_SPACING_ARC or TG_SPACING_PARAM");
        return -1;
    }
    if (opt->spacing == TG_SPACING_PARAM && !r0) {
        tg_diag_plain(d, "spacing 'param' places the rows of a uniform grid: it needs a resolution");
        return -1;
    }
    if (opt->spacing == TG_SPACING_PARAM && s->standard) {
        tg_diag_plain(d, "spacing 'param' does not apply to the standard structure: its polygon "
                         "domain is cut into rings even in the polygon's coordinates, never by "
                         "arc length");
        return -1;
    }
    return 0;
}

/* Faces without area (repeated vertex, or all three corners within
 * 1e-10 of the size of one another) over a quarter of the mesh mean the
 * control points are degenerate - they coincide or lie on a line - and
 * the mesh is refused rather than written as a surface or a solid.  A few
 * are not: next to a singular vertex of high index the surface runs into
 * the corner like a high power, and the faces there are that small. */
static int refuse_degenerate(const tg_mesh *m, const tg_surface *s, tg_diag *d)
{
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (uint32_t v = 0; v < m->nverts; v++)
        for (int k = 0; k < 3; k++) {
            lo[k] = tg_fmin(lo[k], m->pos[3 * (size_t)v + k]);
            hi[k] = tg_fmax(hi[k], m->pos[3 * (size_t)v + k]);
        }
    double ext[3] = {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]}, diag = norm3(ext);
    uint32_t bad = 0, first = 0;
    for (uint32_t f = 0; f < m->nfaces; f++) {
        const uint32_t *t = &m->tri[3 * (size_t)f];
        double a = tri_area(&m->pos[3 * (size_t)t[0]], &m->pos[3 * (size_t)t[1]], &m->pos[3 * (size_t)t[2]]);
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || !(a > 1e-20 * diag * diag)) {
            if (!bad++)
                first = f;
        }
    }
    if (diag > 0 && diag < 1e150 && diag > 1e-150 && bad <= m->nfaces / 4)
        return 0;
    if (!(diag > 1e-150 && diag < 1e150) && diag > 0) {
        tg_diag_plain(d, "the surface's size %g is out of the range double precision can mesh "
                         "(1e-150 .. 1e150): rescale the control points", diag);
        return -1;
    }
    const double *q = &m->vparam[2 * (size_t)m->tri[3 * (size_t)first]];
    tg_diag_plain(d, "the surface is degenerate: %u of %u triangles have no area (the first at "
                     "%s = %.6g, %s = %.6g): the control points coincide or lie on a line",
                  bad ? bad : m->nfaces, m->nfaces, s->param[0].name, q[0], s->param[1].name, q[1]);
    return -1;
}

tg_mesh *tg_mesh_build(const tg_surface *s, const tg_mesh_options *opt, tg_diag *d)
{
    if (check_options(s, opt, d))
        return NULL;
    /* a surface through infinity: its topology on a uniform grid */
    int uniform = opt->res[0] > 0 || s->at_infinity, res[2];
    tg_mesh_options spec_res = *opt;
    if (!opt->res[0]) {
        spec_res.res[0] = s->res[0];
        spec_res.res[1] = s->res[1];
    }
    if (uniform)
        uniform_resolution(s, &spec_res, res);
    else
        base_resolution(s, res);
    if ((size_t)(res[0] + 1) * (size_t)(res[1] + 1) > MAX_NODES) {
        tg_diag_plain(d, "resolution %dx%d has more than %d nodes", res[0], res[1], MAX_NODES);
        return NULL;
    }
    tg_stage_ran(TG_STAGE_MESH);
    tg_domain dm;
    tg_wmesh w;
    tg_mesh *m = NULL;
    if (tg_domain_init(&dm, s, res[0], res[1], uniform && opt->spacing == TG_SPACING_PARAM, d))
        return NULL;
    uint32_t cap = opt->max_faces > 0 && opt->max_faces < TG_MAX_FACES ? opt->max_faces : TG_MAX_FACES;
    int ready = tg_wmesh_init(&w, &dm, cap, d) == 0;
    if (ready) {
        /* before the first vertex: rough[] depends on isotropic */
        w.uv_exact = opt->uv_exact;
        w.isotropic = opt->isotropic;
    }
    if (ready && base_faces(&w, &dm) == 0) {
        double tol = 0;
        if (!uniform) {
            double rel = opt->tolerance > 0 ? opt->tolerance
                         : s->tolerance > 0 ? s->tolerance : DEFAULT_TOLERANCE;
            tol = opt->tolerance_abs > 0 ? opt->tolerance_abs : rel * tg_box_diagonal(w.pos, w.nv);
        }
        if (uniform || tg_refine(&w, tol) == 0)
            m = tg_assemble(&w, d);
        if (m && !s->at_infinity && refuse_degenerate(m, s, d)) {
            tg_mesh_free(m);
            m = NULL;
        }
        if (m && uniform) {
            m->res[0] = res[0];
            m->res[1] = res[1];
            m->projective = s->at_infinity != 0;
        } else if (m) {
            double diag = tg_box_diagonal(m->pos, m->nverts);
            m->tolerance = diag > 0 ? tol / diag : 0;
        }
    }
    tg_wmesh_free(&w);
    tg_domain_free(&dm);
    return m;
}

tg_mesh *tg_mesh_new(uint32_t nverts, uint32_t nattrs, uint32_t nfaces)
{
    tg_mesh *m = calloc(1, sizeof *m);
    if (!m)
        return NULL;
    size_t nv = nverts ? nverts : 1, na = nattrs ? nattrs : 1, nf = nfaces ? nfaces : 1;
    m->pos = tg_big_alloc(3 * nv * sizeof *m->pos);
    m->vnormal = tg_big_alloc(3 * nv * sizeof *m->vnormal);
    m->vparam = tg_big_alloc(2 * nv * sizeof *m->vparam);
    m->vflags = tg_big_alloc(nv);
    m->vchart = tg_big_alloc(nv);
    m->uv = tg_big_alloc(2 * na * sizeof *m->uv);
    m->normal = tg_big_alloc(3 * na * sizeof *m->normal);
    m->tri = tg_big_alloc(3 * nf * sizeof *m->tri);
    m->tri_attr = tg_big_alloc(3 * nf * sizeof *m->tri_attr);
    m->fchart = tg_big_alloc(nf);
    if (!m->pos || !m->vnormal || !m->vparam || !m->vflags || !m->vchart || !m->uv ||
        !m->normal || !m->tri || !m->tri_attr || !m->fchart) {
        tg_mesh_free(m);
        return NULL;
    }
    m->nverts = nverts;
    m->nattrs = nattrs;
    m->nfaces = nfaces;
    return m;
}

void tg_mesh_free(tg_mesh *m)
{
    if (!m)
        return;
    tg_big_free(m->pos);
    tg_big_free(m->vnormal);
    tg_big_free(m->vparam);
    tg_big_free(m->vflags);
    tg_big_free(m->vchart);
    tg_big_free(m->uv);
    tg_big_free(m->normal);
    tg_big_free(m->tri);
    tg_big_free(m->tri_attr);
    tg_big_free(m->fchart);
    free(m);
}
