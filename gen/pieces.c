/* pieces.c - a thickened surface as a union of slabs and balls (pieces.h).
 *
 * Each level aims at a thickness t: the faces whose own slab would not be
 * valid at t (their flip limit, or the curvature limit at a corner, is
 * below t) and that reach a singular point through such faces are cut, to
 * be covered by that point's ball.  The rest is cut into pieces: each is a
 * sub-mesh that goes through the same shell builder and limits as a whole
 * surface, and one whose slab is not a valid solid (a self-touching fan, a
 * crossing, a closed part) is split in two at the median of its faces'
 * texture coordinates along the longer side, until every piece is valid. */
#include "pieces.h"

#include "crossing.h"
#include "diag.h"
#include "geom.h"
#include "offset.h"
#include "shell.h"
#include "toric.h"
#include "unionfind.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The thicknesses the levels aim at, relative to the diagonal (the last
 * is TG_PIECES_TARGET): a thicker wall cuts more of the bending near a
 * singular point, for a larger ball. */
static const double AIMS[TG_PIECES_LEVELS] = {0.0025, 0.005, 0.01, 0.02, 0.04, 0.08};

/* A piece's slab is checked for crossings, and taken to be valid, up to
 * this share of its limit. */
static const double CHECK_SHARE = 0.9;

/* A level whose balls would reach farther than this share of the diagonal
 * is left out: the cut would be most of the surface. */
static const double MAX_REACH = 0.25;

/* The curvature limit is sampled at the vertices; the exact maximum
 * between them is a little higher, which this margin covers. */
static const double SAMPLED_MARGIN = 0.9;

typedef struct {
    const tg_surface *s;
    const tg_mesh *m;
    double diag;
    uint32_t nballs;
    double *centre;         /* 3 per ball */
    double *key;            /* 2 per face: its corners' mean uv */
    double *flim;           /* per face: the thickness its own slab is valid to */
    uint8_t *seed;          /* per vertex: a cut grows from here (singular) */
    uint32_t *vlocal, *alocal;   /* global -> local index, UINT32_MAX: unused */
    uint32_t *verts;        /* local -> global vertex of the current piece */
    uint32_t nrims;
    uint32_t *rim;          /* 2 per rim edge (pieces.h), by (lo, hi) */
    uint32_t *rim_first, nrimpts;   /* the rim walls' points (pieces.h) */
    double *rim_base, *rim_lift;
} ctx;

static void level_free(tg_piece_level *l)
{
    free(l->first);
    free(l->tri);
    free(l->reach);
    memset(l, 0, sizeof *l);
}

void tg_pieces_free(tg_pieces *pc)
{
    for (int i = 0; i < pc->nlevels; i++)
        level_free(&pc->level[i]);
    free(pc->centre);
    free(pc->rim);
    free(pc->rim_first);
    free(pc->rim_base);
    free(pc->rim_lift);
    memset(pc, 0, sizeof *pc);
}

/* ---- output -------------------------------------------------------------- */

static int add_piece(tg_piece_level *pc, const uint32_t *tri, uint32_t nf)
{
    uint32_t *f = realloc(pc->first, ((size_t)pc->npieces + 2) * sizeof *f);
    if (!f)
        return -1;
    pc->first = f;
    uint32_t *t = realloc(pc->tri, 3 * ((size_t)pc->nfaces + nf) * sizeof *t);
    if (!t)
        return -1;
    pc->tri = t;
    if (pc->npieces == 0)
        pc->first[0] = 0;
    memcpy(&pc->tri[3 * (size_t)pc->nfaces], tri, 3 * (size_t)nf * sizeof *tri);
    pc->nfaces += nf;
    pc->first[++pc->npieces] = pc->nfaces;
    return 0;
}

/* ---- singular points ----------------------------------------------------- */

static int is_singular(const tg_mesh *m, uint32_t v)
{
    const double *n = &m->vnormal[3 * (size_t)v];
    return (m->vflags[v] & TG_VERT_SINGULAR) || !(dot3(n, n) > 0.25);
}

/* The distinct positions of singular vertices; -1 when there are more
 * than TG_PIECES_MAX_BALLS. */
static int find_balls(ctx *c)
{
    const tg_mesh *m = c->m;
    c->centre = malloc(3 * TG_PIECES_MAX_BALLS * sizeof *c->centre);
    if (!c->centre)
        return -1;
    for (uint32_t v = 0; v < m->nverts; v++) {
        const double *p = &m->pos[3 * (size_t)v];
        uint32_t b = 0;
        if (!is_singular(m, v))
            continue;
        while (b < c->nballs && !(dist3(p, &c->centre[3 * b]) <= 1e-9 * c->diag))
            b++;
        if (b < c->nballs)
            continue;
        c->seed[v] = 1;
        if (c->nballs == TG_PIECES_MAX_BALLS)
            return -1;
        memcpy(&c->centre[3 * c->nballs++], p, 3 * sizeof *p);
    }
    return 0;
}

/* The ball nearest to p and its distance. */
static uint32_t nearest_ball(const ctx *c, const double *p, double *dist)
{
    uint32_t best = 0;
    *dist = HUGE_VAL;
    for (uint32_t b = 0; b < c->nballs; b++) {
        double r = dist3(p, &c->centre[3 * b]);
        if (r < *dist)
            *dist = r, best = b;
    }
    return best;
}

/* ---- open rims -------------------------------------------------------------- */

/* Above this twist |n_a - n_b| of a rim edge's normals, its wall is a
 * diamond (pieces.h): a fan of four would stand more than 1 % of h off. */
static const double DIAMOND_TWIST = 0.15;

/* The wall points (s, t) of a diamond (pieces.h): the centre (a fan's
 * one point), below, near the lower vertex, near the higher, above. */
static const double DIAMOND[5][2] = {{0.5, 0}, {0.5, -0.5}, {0.25, 0}, {0.75, 0}, {0.5, 0.5}};

/* The vertex normal at end j (0: lower, 1: higher) of rim edge k. */
static const double *rim_normal(const ctx *c, uint32_t k, int j)
{
    return &c->m->vnormal[3 * (size_t)c->rim[2 * (size_t)k + (size_t)j]];
}

/* -1 when rim edge k's higher vertex's normal is turned against its lower
 * one's, 1 otherwise. */
static double rim_turn(const ctx *c, uint32_t k)
{
    return dot3(rim_normal(c, k, 0), rim_normal(c, k, 1)) < 0 ? -1 : 1;
}

/* The number of wall points of rim edge k: a diamond's 5 where its
 * normals twist much, else a fan's 1 (also at a singular end, whose faces
 * no piece holds). */
static uint32_t rim_count(const ctx *c, uint32_t k)
{
    const double *a = rim_normal(c, k, 0), *b = rim_normal(c, k, 1);
    if (is_singular(c->m, c->rim[2 * (size_t)k]) || is_singular(c->m, c->rim[2 * (size_t)k + 1]))
        return 1;
    double turn = rim_turn(c, k), d[3];
    for (int i = 0; i < 3; i++)
        d[i] = a[i] - turn * b[i];
    return norm3(d) > DIAMOND_TWIST ? 5 : 1;
}

/* Rim edge k's wall points into rim_base and rim_lift from
 * rim_first[k] on, at (s, t + 1/TG_PIECES_LIFT) of its bilinear patch. */
static void rim_points(ctx *c, uint32_t k)
{
    const tg_mesh *m = c->m;
    size_t a = 3 * (size_t)c->rim[2 * (size_t)k], b = 3 * (size_t)c->rim[2 * (size_t)k + 1];
    uint32_t first = c->rim_first[k], n = c->rim_first[k + 1] - first;
    double turn = rim_turn(c, k);
    for (uint32_t j = 0; j < n; j++) {
        double s = DIAMOND[j][0], t = DIAMOND[j][1] + 1.0 / TG_PIECES_LIFT;
        for (int i = 0; i < 3; i++) {
            c->rim_base[3 * (size_t)(first + j) + i] = (1 - s) * m->pos[a + i] + s * m->pos[b + i];
            c->rim_lift[3 * (size_t)(first + j) + i] =
                t * ((1 - s) * m->vnormal[a + i] + s * turn * m->vnormal[b + i]);
        }
    }
}

/* The edges of one face of the whole mesh, by (lo, hi) as the adjacency
 * sorts them, into c->rim.  -1 when memory runs out. */
static int rim_edges(ctx *c)
{
    tg_adjacency *a = tg_adjacency_build(c->m);
    uint32_t n = 0;
    for (uint32_t e = 0; a && e < a->nedges; e++)
        n += tg_edge_faces(a, e) == 1;
    c->rim = malloc(2 * ((size_t)n + 1) * sizeof *c->rim);
    if (!a || !c->rim) {
        tg_adjacency_free(a);
        return -1;
    }
    for (uint32_t e = 0; e < a->nedges; e++)
        if (tg_edge_faces(a, e) == 1) {
            const tg_edge_use *u = &a->use[a->first[e]];
            c->rim[2 * (size_t)c->nrims] = u->lo;
            c->rim[2 * (size_t)c->nrims++ + 1] = u->hi;
        }
    tg_adjacency_free(a);
    return 0;
}

/* The open rims and their walls' points (pieces.h).  -1 when memory runs
 * out or the points would not fit 32-bit numbers. */
static int find_rims(ctx *c)
{
    if (rim_edges(c) != 0)
        return -1;
    c->rim_first = malloc(((size_t)c->nrims + 1) * sizeof *c->rim_first);
    if (!c->rim_first)
        return -1;
    uint64_t n = 0;
    for (uint32_t k = 0; k < c->nrims; k++) {
        c->rim_first[k] = (uint32_t)n;
        n += rim_count(c, k);
        if (n > UINT32_MAX - 2 * (uint64_t)c->m->nverts)
            return -1;
    }
    c->rim_first[c->nrims] = c->nrimpts = (uint32_t)n;
    c->rim_base = malloc(3 * ((size_t)n + 1) * sizeof *c->rim_base);
    c->rim_lift = malloc(3 * ((size_t)n + 1) * sizeof *c->rim_lift);
    if (!c->rim_base || !c->rim_lift)
        return -1;
    for (uint32_t k = 0; k < c->nrims; k++)
        rim_points(c, k);
    return 0;
}

static int cmp_edge(const void *pa, const void *pb)
{
    const uint32_t *a = pa, *b = pb;
    if (a[0] != b[0])
        return a[0] < b[0] ? -1 : 1;
    return a[1] < b[1] ? -1 : a[1] > b[1];
}

/* The rim edge number of the edge between vertices a and b, UINT32_MAX
 * when it is no open rim of the whole mesh (a cut between pieces). */
static uint32_t rim_index(const ctx *c, uint32_t a, uint32_t b)
{
    uint32_t key[2] = {a < b ? a : b, a < b ? b : a};
    const uint32_t *r = bsearch(key, c->rim, c->nrims, 2 * sizeof *c->rim, cmp_edge);
    return r ? (uint32_t)((r - c->rim) / 2) : UINT32_MAX;
}

/* ---- what each face allows ------------------------------------------------ */

/* The thickness each face's own slab is valid to, at scale 1: the flip
 * limit of its two offset triangles and the curvature limit (2 over the
 * largest |principal curvature|, with SAMPLED_MARGIN) at its corners; 0
 * at a singular corner.  A corner on a collapsed row (a smooth pole) has
 * no curvature of its own there: its faces' other corners speak for it. */
static void face_limits(ctx *c)
{
    const tg_mesh *m = c->m;
    for (uint32_t f = 0; f < m->nfaces; f++) {
        double p[3][3], a[3][3], b[3][3], lim = HUGE_VAL;
        for (int k = 0; k < 3; k++) {
            size_t corner = 3 * (size_t)f + (size_t)k;
            uint32_t v = m->tri[corner];
            const double *n = &m->vnormal[3 * (size_t)v], *q = &m->vparam[2 * (size_t)v];
            double side = dot3(&m->normal[3 * (size_t)m->tri_attr[corner]], n) < 0 ? -1 : 1;
            double k1, k2;
            if (is_singular(m, v)) {
                lim = 0;
                continue;
            }
            memcpy(p[k], &m->pos[3 * (size_t)v], sizeof p[k]);
            for (int i = 0; i < 3; i++)
                a[k][i] = 0.5 * side * n[i], b[k][i] = -a[k][i];
            if (!(m->vflags[v] & TG_VERT_COLLAPSED) &&
                tg_surface_curvatures_c(c->s, q, m->vchart ? m->vchart[v] : 0, &k1, &k2)) {
                double big = fmax(fabs(k1), fabs(k2));
                if (big > 0)
                    lim = fmin(lim, SAMPLED_MARGIN * 2 / big);
            }
        }
        if (lim > 0)
            lim = fmin(lim, fmin(tg_offset_flip(p, a), tg_offset_flip(p, b)));
        c->flim[f] = lim;
    }
}

/* ---- the cut around singular points --------------------------------------- */

/* Joins the vertex sets of the faces whose limit is below t (by shared
 * vertices) in up, a union-find over the vertices. */
static void join_low(const ctx *c, double t, uint32_t *up)
{
    const tg_mesh *m = c->m;
    tg_uf_init(up, m->nverts);
    for (uint32_t f = 0; f < m->nfaces; f++)
        if (c->flim[f] < t)
            for (int k = 1; k < 3; k++)
                tg_uf_join(up, m->tri[3 * (size_t)f], m->tri[3 * (size_t)f + k]);
}

/* Singular points between the vertices: a pinch point whose parameters are
 * no mesh vertex's has faces around it that allow no slab even at a
 * quarter of the thinnest level.  Each group of such faces (by shared
 * vertices) that holds no singular vertex gets a ball at the centroid of
 * its lowest face, and its vertices seed the cuts.  Returns 0, or -1 when
 * there would be more than TG_PIECES_MAX_BALLS balls or no memory. */
static int find_hidden(ctx *c)
{
    const tg_mesh *m = c->m;
    double t = 0.25 * AIMS[0] * c->diag;
    uint32_t *up = malloc(((size_t)m->nverts + 1) * sizeof *up), *low = NULL;
    int rc = -1;
    if (!up || !(low = malloc(((size_t)m->nverts + 1) * sizeof *low)))
        goto out;
    join_low(c, t, up);
    for (uint32_t v = 0; v < m->nverts; v++)
        low[v] = UINT32_MAX;    /* per group root: its lowest face */
    for (uint32_t v = 0; v < m->nverts; v++)
        if (c->seed[v])
            low[tg_uf_root(up, v)] = UINT32_MAX - 1;    /* a singular vertex's group */
    for (uint32_t f = 0; f < m->nfaces; f++) {
        uint32_t r = tg_uf_root(up, m->tri[3 * (size_t)f]);
        if (c->flim[f] < t && low[r] != UINT32_MAX - 1 &&
            (low[r] == UINT32_MAX || c->flim[f] < c->flim[low[r]]))
            low[r] = f;
    }
    for (uint32_t v = 0; v < m->nverts; v++) {
        uint32_t f = low[v];
        if (tg_uf_root(up, v) != v || f >= UINT32_MAX - 1)
            continue;
        if (c->nballs == TG_PIECES_MAX_BALLS)
            goto out;
        double *p = &c->centre[3 * c->nballs++];
        p[0] = p[1] = p[2] = 0;
        for (int k = 0; k < 3; k++)
            for (int i = 0; i < 3; i++)
                p[i] += m->pos[3 * (size_t)m->tri[3 * (size_t)f + k] + i] / 3;
    }
    for (uint32_t f = 0; f < m->nfaces; f++) {
        uint32_t r = tg_uf_root(up, m->tri[3 * (size_t)f]);
        if (c->flim[f] < t && low[r] < UINT32_MAX - 1)
            for (int k = 0; k < 3; k++)
                c->seed[m->tri[3 * (size_t)f + k]] = 1;
    }
    rc = 0;
out:
    free(up);
    free(low);
    return rc;
}

/* The faces kept when aiming at thickness t, in face order, into order:
 * the others are the faces below t that reach a singular vertex through
 * faces below t (by shared vertices), and each sets its nearest ball's
 * reach to its farthest corner.  Returns the count kept, or UINT32_MAX
 * when memory runs out. */
static uint32_t cut_faces(ctx *c, double t, uint32_t *order, double *reach)
{
    const tg_mesh *m = c->m;
    uint32_t *up = malloc(((size_t)m->nverts + 1) * sizeof *up), n = 0;
    uint8_t *hit = calloc((size_t)m->nverts + 1, 1);
    if (!up || !hit) {
        free(up);
        free(hit);
        return UINT32_MAX;
    }
    join_low(c, t, up);
    for (uint32_t v = 0; v < m->nverts; v++)
        if (c->seed[v])
            hit[tg_uf_root(up, v)] = 1;
    for (uint32_t b = 0; b < c->nballs; b++)
        reach[b] = 0;
    for (uint32_t f = 0; f < m->nfaces; f++) {
        if (!(c->flim[f] < t && hit[tg_uf_root(up, m->tri[3 * (size_t)f])])) {
            order[n++] = f;
            continue;
        }
        for (int k = 0; k < 3; k++) {
            const double *p = &m->pos[3 * (size_t)m->tri[3 * (size_t)f + k]];
            double r;
            uint32_t b = nearest_ball(c, p, &r);
            reach[b] = fmax(reach[b], r);
        }
    }
    free(up);
    free(hit);
    return n;
}

/* ---- one piece as a mesh of its own -------------------------------------- */

static uint32_t local(uint32_t *map, uint32_t g, uint32_t *count)
{
    if (map[g] == UINT32_MAX)
        map[g] = (*count)++;
    return map[g];
}

static int cmp_u32(const void *a, const void *b)
{
    uint32_t x = *(const uint32_t *)a, y = *(const uint32_t *)b;
    return x < y ? -1 : x > y;
}

/* The sub-mesh of faces f[0 .. nf), its vertices numbered in the order of
 * the whole mesh's (so that wall diagonals agree between pieces); c->verts
 * gets their global numbers.  NULL when memory runs out. */
static tg_mesh *sub_mesh(ctx *c, const uint32_t *f, uint32_t nf)
{
    const tg_mesh *m = c->m;
    uint32_t nv = 0, na = 0;
    for (uint32_t i = 0; i < nf; i++)
        for (int k = 0; k < 3; k++) {
            uint32_t v = m->tri[3 * (size_t)f[i] + k];
            if (c->vlocal[v] == UINT32_MAX)
                c->vlocal[v] = 0, c->verts[nv++] = v;
        }
    qsort(c->verts, nv, sizeof *c->verts, cmp_u32);
    for (uint32_t i = 0; i < nv; i++)
        c->vlocal[c->verts[i]] = i;
    tg_mesh *s = tg_mesh_new(nv, 3 * nf, nf);
    if (s) {
        for (uint32_t i = 0; i < nv; i++) {
            uint32_t v = c->verts[i];
            memcpy(&s->pos[3 * (size_t)i], &m->pos[3 * (size_t)v], 3 * sizeof *s->pos);
            memcpy(&s->vnormal[3 * (size_t)i], &m->vnormal[3 * (size_t)v], 3 * sizeof *s->vnormal);
            memcpy(&s->vparam[2 * (size_t)i], &m->vparam[2 * (size_t)v], 2 * sizeof *s->vparam);
            s->vflags[i] = m->vflags[v];
            s->vchart[i] = m->vchart ? m->vchart[v] : 0;
        }
        for (uint32_t i = 0; i < nf; i++) {
            s->fchart[i] = m->fchart ? m->fchart[f[i]] : 0;
            for (int k = 0; k < 3; k++) {
                size_t g = 3 * (size_t)f[i] + (size_t)k, l = 3 * (size_t)i + (size_t)k;
                uint32_t a = m->tri_attr[g], la = local(c->alocal, a, &na);
                s->tri[l] = c->vlocal[m->tri[g]];
                s->tri_attr[l] = la;
                memcpy(&s->uv[2 * (size_t)la], &m->uv[2 * (size_t)a], 2 * sizeof *s->uv);
                memcpy(&s->normal[3 * (size_t)la], &m->normal[3 * (size_t)a], 3 * sizeof *s->normal);
            }
        }
        s->nattrs = na;
        s->res[0] = m->res[0];
        s->res[1] = m->res[1];
    }
    for (uint32_t i = 0; i < nf; i++)
        for (int k = 0; k < 3; k++) {
            c->vlocal[m->tri[3 * (size_t)f[i] + k]] = UINT32_MAX;
            c->alocal[m->tri_attr[3 * (size_t)f[i] + k]] = UINT32_MAX;
        }
    return s;
}

/* ---- a piece's slab: valid, and in whole-mesh points --------------------- */

/* A piece's slab as written, in shell points (below 2 nverts) and rim
 * wall points (2 nverts + j): the shell's sheets, each wall quad on an
 * open rim as a fan or a diamond around its points, the other walls as
 * two triangles. */
typedef struct {
    uint32_t nfaces, npts, ndiamonds;
    uint32_t *tri;          /* 3 per face */
    uint32_t *pt;           /* per rim wall point: its number in pieces.h */
} slab;

static void slab_free(slab *sl)
{
    free(sl->tri);
    free(sl->pt);
    *sl = (slab){0};
}

/* Whole-mesh point of shell point i: v or nverts + v by the side of the
 * vertex normal its offset goes to. */
static uint32_t global_point(const ctx *c, const tg_shell *sh, uint32_t i)
{
    uint32_t v = c->verts[i % sh->nverts];
    int up = dot3(&sh->dir[3 * (size_t)i], &c->m->vnormal[3 * (size_t)v]) >= 0;
    return up ? v : c->m->nverts + v;
}

/* The wall quad q = (a+, a-, b-, b+) as two triangles along the diagonal
 * through the + point of its lower-numbered vertex in the whole mesh, so
 * that a neighbouring piece makes the same two; the end of o's faces. */
static uint32_t *split_wall(const ctx *c, const tg_shell *sh, const uint32_t q[4], uint32_t *o)
{
    uint32_t n = c->m->nverts, ap = global_point(c, sh, q[0]), bp = global_point(c, sh, q[3]);
    int first = ap % n < bp % n ? ap < n : bp >= n;   /* diagonal a+ b- */
    if (first) {
        o[0] = q[0], o[1] = q[1], o[2] = q[2];
        o[3] = q[0], o[4] = q[2], o[5] = q[3];
    } else {
        o[0] = q[0], o[1] = q[1], o[2] = q[3];
        o[3] = q[1], o[4] = q[2], o[5] = q[3];
    }
    return o + 6;
}

/* The wall quad q as four triangles around its centre m, each on one of
 * its sides and turning as the quad does; the end of o's faces. */
static uint32_t *fan_wall(const uint32_t q[4], uint32_t m, uint32_t *o)
{
    for (int k = 0; k < 4; k++)
        o[3 * k] = q[k], o[3 * k + 1] = q[(k + 1) % 4], o[3 * k + 2] = m;
    return o + 12;
}

/* The wall quad q as twelve triangles around the diamond d and its
 * centre m: d[k] inside the quad's side q[k] -> q[k+1] (beside a+ a-,
 * below, beside b- b+, above); a triangle on each side, one at each
 * corner, four around m, all turning as the quad does; the end of o's
 * faces. */
static uint32_t *diamond_wall(const uint32_t q[4], const uint32_t d[4], uint32_t m, uint32_t *o)
{
    for (int k = 0; k < 4; k++) {
        uint32_t *t = &o[9 * k], next = q[(k + 1) % 4];
        t[0] = q[k], t[1] = next, t[2] = d[k];                  /* on the side */
        t[3] = next, t[4] = d[(k + 1) % 4], t[5] = d[k];        /* at its end */
        t[6] = d[k], t[7] = d[(k + 1) % 4], t[8] = m;           /* inside */
    }
    return o + 36;
}

/* Rim edge r's wall quad q in shell sh as a diamond of its points from
 * shell point base on (DIAMOND's order); the end of o's faces.  The
 * quad's a may be either end of the edge, its + side either side. */
static uint32_t *rim_diamond(const ctx *c, const tg_shell *sh, const uint32_t q[4], uint32_t r,
                             uint32_t base, uint32_t *o)
{
    int a_lo = c->verts[q[0] % sh->nverts] == c->rim[2 * (size_t)r];
    int plus = global_point(c, sh, q[0]) < c->m->nverts;    /* a+ on vnormal's side */
    int up = plus == (a_lo || rim_turn(c, r) > 0);          /* a+ on the points' t > 0 */
    uint32_t below = base + (up ? 1 : 4), above = base + (up ? 4 : 1);
    uint32_t near_a = base + (a_lo ? 2 : 3), near_b = base + (a_lo ? 3 : 2);
    const uint32_t d[4] = {near_a, below, near_b, above};
    return diamond_wall(q, d, base, o);
}

/* The slab of shell sh into *sl: walls on the whole mesh's open rims
 * around their points (where the normals twist along a rim edge, a
 * diagonal would stand off the exact wall), as diamonds where their edges
 * have them and diamonds is set, else as fans; the cut walls, written,
 * split as their neighbours split them, else (for the crossing check) as
 * the shell splits them, which is what the check takes there: the
 * written diagonal would change which pieces pass.  -1 when memory runs
 * out. */
static int build_slab(const ctx *c, const tg_shell *sh, int written, int diamonds, slab *sl)
{
    size_t nw = (sh->nfaces - sh->nsheet) / 2;
    sl->nfaces = sh->nsheet, sl->npts = sl->ndiamonds = 0;
    sl->tri = malloc(3 * ((size_t)sh->nsheet + 12 * nw) * sizeof *sl->tri);
    sl->pt = malloc((5 * nw + 1) * sizeof *sl->pt);
    if (!sl->tri || !sl->pt)
        return -1;
    memcpy(sl->tri, sh->tri, 3 * (size_t)sh->nsheet * sizeof *sl->tri);
    uint32_t *o = &sl->tri[3 * (size_t)sh->nsheet];
    for (uint32_t f = sh->nsheet; f + 1 < sh->nfaces; f += 2) {
        const uint32_t *w = &sh->tri[3 * (size_t)f];   /* (a+ a- b-) (a+ b- b+) */
        const uint32_t q[4] = {w[0], w[1], w[2], w[5]};
        uint32_t r = rim_index(c, c->verts[q[0] % sh->nverts], c->verts[q[2] % sh->nverts]);
        if (r == UINT32_MAX) {
            if (written)
                o = split_wall(c, sh, q, o);
            else
                o = (uint32_t *)memcpy(o, w, 6 * sizeof *w) + 6;
            sl->nfaces += 2;
            continue;
        }
        uint32_t first = c->rim_first[r], n = diamonds ? c->rim_first[r + 1] - first : 1;
        uint32_t base = 2 * sh->nverts + sl->npts;
        for (uint32_t j = 0; j < n; j++)
            sl->pt[sl->npts++] = first + j;
        o = n == 1 ? fan_wall(q, base, o) : rim_diamond(c, sh, q, r, base, o);
        sl->nfaces += n == 1 ? 4 : 12;
        sl->ndiamonds += n > 1;
    }
    return 0;
}

/* Whether slab sl of sh at thickness h has crossing faces; the rim wall
 * points are placed as pieces.h says. */
static int slab_crosses(const ctx *c, const tg_shell *sh, const tg_mesh *s, const slab *sl,
                        double h, double cell)
{
    size_t np = 2 * (size_t)sh->nverts;
    double *p = malloc(3 * (np + sl->npts) * sizeof *p);
    if (!p)
        return 1;
    for (uint32_t i = 0; i < np; i++)
        tg_shell_point(sh, s, i, 1, h, &p[3 * (size_t)i]);
    for (uint32_t j = 0; j < sl->npts; j++)
        for (int i = 0; i < 3; i++) {
            size_t k = 3 * (size_t)sl->pt[j] + (size_t)i;
            p[3 * (np + j) + i] = c->rim_base[k] + h / 2 * c->rim_lift[k];
        }
    uint64_t n = tg_count_crossings(p, sl->tri, sl->nfaces, cell, 1);
    free(p);
    return n != 0;
}

/* The slab's faces in whole-mesh points (pieces.h): a rim wall point is
 * 2 nverts + its number, the same in every level. */
static void map_faces(const ctx *c, const tg_shell *sh, const slab *sl, uint32_t *out)
{
    uint32_t np = 2 * sh->nverts;
    for (size_t i = 0; i < 3 * (size_t)sl->nfaces; i++) {
        uint32_t q = sl->tri[i];
        out[i] = q < np ? global_point(c, sh, q) : 2 * c->m->nverts + sl->pt[q - np];
    }
}

/* Whether a slab of sh is valid at thickness h and h/4, into *sl and
 * *diamonds: with diamonds on the rims that have them or, where those
 * cross (on a coarse mesh, whose long rim chords pass near other sheet
 * faces), with fans.  1 when one is, 0 when neither, -1 when memory runs
 * out. */
static int valid_slab(const ctx *c, const tg_shell *sh, const tg_mesh *s, double h, double cell,
                      slab *sl, int *diamonds)
{
    for (*diamonds = 1; *diamonds >= 0; --*diamonds) {
        slab_free(sl);
        if (build_slab(c, sh, 0, *diamonds, sl) != 0)
            return -1;
        if (!slab_crosses(c, sh, s, sl, h, cell) && !slab_crosses(c, sh, s, sl, h / 4, cell))
            return 1;
        if (!sl->ndiamonds)
            break;
    }
    return 0;
}

/* Adds slab sl of sh, in whole-mesh points, to pc.  1, or -1 when memory
 * runs out. */
static int write_piece(const ctx *c, const tg_shell *sh, const slab *sl, tg_piece_level *pc)
{
    uint32_t *tri = malloc(3 * (size_t)sl->nfaces * sizeof *tri);
    int rc = tri && add_piece(pc, (map_faces(c, sh, sl, tri), tri), sl->nfaces) == 0 ? 1 : -1;
    free(tri);
    return rc;
}

/* Checks the piece of faces f[0 .. nf); when its slab is valid up to
 * min(its limit, target) adds it to pc and lowers pc->limit.  Returns 1
 * when added, 0 when it must be split, -1 when memory runs out. */
static int try_piece(ctx *c, const uint32_t *f, uint32_t nf, double target, tg_piece_level *pc)
{
    tg_mesh *s = sub_mesh(c, f, nf);
    tg_adjacency *a = s ? tg_adjacency_build(s) : NULL;
    tg_topology t;
    tg_shell sh;
    tg_thickness th;
    tg_diag d = {0};
    slab sl = {0};
    int rc = -1;
    if (!a || tg_topology_compute(s, a, &t) != 0)
        goto out;
    rc = 0;
    if (tg_shell_build(s, a, &t, &sh, &d) != 0)
        goto out;   /* not oriented alike: split */
    if ((sh.kind == TG_SHELL_SLAB || sh.kind == TG_SHELL_ONESIDED) &&
        tg_thickness_limits_sampled(c->s, s, &t, &sh, &th) == 0) {
        /* at its own limit an offset face has no area left, and its walls
         * touch it: the slab is checked, and valid, a little below */
        double lim = fmin(SAMPLED_MARGIN * th.curvature, th.flip);
        double h = fmin(CHECK_SHARE * lim, target);
        double cell = fmax(h, 2 * sqrt(t.area / nf));
        int diamonds, ok = lim > 0 ? valid_slab(c, &sh, s, h, cell, &sl, &diamonds) : 0;
        if (ok < 0)
            rc = -1;
        else if (ok) {
            slab_free(&sl);
            rc = build_slab(c, &sh, 1, diamonds, &sl) == 0 ? write_piece(c, &sh, &sl, pc) : -1;
            pc->limit = fmin(pc->limit, h);
        }
    }
    slab_free(&sl);
    tg_shell_free(&sh);
out:
    tg_adjacency_free(a);
    tg_mesh_free(s);
    return rc;
}

/* ---- splitting ------------------------------------------------------------ */

typedef struct {
    double key;
    uint32_t f;
} keyed;

static int cmp_keyed(const void *pa, const void *pb)
{
    const keyed *a = pa, *b = pb;
    if (a->key != b->key)
        return a->key < b->key ? -1 : 1;
    return a->f < b->f ? -1 : a->f > b->f;
}

/* Sorts f[0 .. n) along the longer side of their uv box.  -1: no memory. */
static int sort_along(const ctx *c, uint32_t *f, uint32_t n)
{
    double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
    keyed *k = malloc(n * sizeof *k);
    if (!k)
        return -1;
    for (uint32_t i = 0; i < n; i++)
        for (int j = 0; j < 2; j++) {
            lo[j] = fmin(lo[j], c->key[2 * (size_t)f[i] + j]);
            hi[j] = fmax(hi[j], c->key[2 * (size_t)f[i] + j]);
        }
    int axis = hi[1] - lo[1] > hi[0] - lo[0];
    for (uint32_t i = 0; i < n; i++)
        k[i] = (keyed){c->key[2 * (size_t)f[i] + axis], f[i]};
    qsort(k, n, sizeof *k, cmp_keyed);
    for (uint32_t i = 0; i < n; i++)
        f[i] = k[i].f;
    free(k);
    return 0;
}

/* Whether face f, alone and still no valid slab, may join the cut: when it
 * lies within twice the reach of its nearest ball (a sliver on the cut's
 * ragged edge), which then reaches over it. */
static int drop_into_cut(const ctx *c, uint32_t f, tg_piece_level *l)
{
    double far = 0, r;
    uint32_t b = 0;
    for (int k = 0; k < 3; k++) {
        uint32_t nb = nearest_ball(c, &c->m->pos[3 * (size_t)c->m->tri[3 * (size_t)f + k]], &r);
        if (k == 0 || r > far)
            far = r, b = nb;
    }
    if (c->nballs == 0 || !(far <= 2 * l->reach[b]))
        return 0;
    l->reach[b] = fmax(l->reach[b], far);
    return 1;
}

/* Splits the faces order[0 .. n) into valid pieces, depth first.  Returns
 * 0, 1 when more than TG_PIECES_MAX pieces would be needed, -1 when memory
 * runs out. */
static int split_all(ctx *c, uint32_t *order, uint32_t n, double target, tg_piece_level *pc)
{
    enum { STACK = 64 };
    uint32_t lo[STACK], hi[STACK];
    int top = 0;
    lo[0] = 0, hi[0] = n;
    while (top >= 0) {
        uint32_t a = lo[top], b = hi[top--];
        int r = try_piece(c, order + a, b - a, target, pc);
        if (r < 0)
            return -1;
        if (r == 1 || (b - a == 1 && drop_into_cut(c, order[a], pc)))
            continue;
        if (b - a < 2 || pc->npieces + (uint32_t)top + 3 > TG_PIECES_MAX || top + 2 >= STACK)
            return 1;
        if (sort_along(c, order + a, b - a) != 0)
            return -1;
        uint32_t mid = a + (b - a) / 2;
        lo[++top] = mid, hi[top] = b;       /* the second half waits */
        lo[++top] = a, hi[top] = mid;
    }
    return 0;
}

/* ---- the whole -------------------------------------------------------------- */

static void face_keys(ctx *c)
{
    const tg_mesh *m = c->m;
    for (uint32_t f = 0; f < m->nfaces; f++)
        for (int j = 0; j < 2; j++) {
            double sum = 0;
            for (int k = 0; k < 3; k++)
                sum += m->uv[2 * (size_t)m->tri_attr[3 * (size_t)f + k] + j];
            c->key[2 * (size_t)f + j] = sum / 3;
        }
}

/* One level aiming at thickness t: the pieces into *l.  Returns
 * split_all's code, 2 when nothing is left after the cut or the balls
 * would reach too far. */
static int build_at(ctx *c, double t, uint32_t *order, tg_piece_level *l)
{
    /* the slabs are checked up to twice the aim: the next level takes over
     * beyond (a sliver on a rim can make its walls cross far above that) */
    double check = fmin(2 * t, TG_PIECES_TARGET * c->diag);
    memset(l, 0, sizeof *l);
    l->aim = t;
    l->limit = check;
    l->reach = malloc(((size_t)c->nballs + 1) * sizeof *l->reach);
    if (!l->reach)
        return -1;
    uint32_t n = cut_faces(c, t, order, l->reach);
    if (n == UINT32_MAX)
        return -1;
    for (uint32_t b = 0; b < c->nballs; b++)
        if (l->reach[b] > MAX_REACH * c->diag)
            return 2;
    return n ? split_all(c, order, n, check, l) : 2;
}

/* Every level whose limit is above the last one's; the first that falls
 * short of its aim is the last (the bending that stops it is not at a
 * singular point, so no larger cut can help). */
static int build_levels(ctx *c, uint32_t *order, tg_pieces *pc, tg_diag *d)
{
    int first = c->nballs ? 0 : TG_PIECES_LEVELS - 1, why = 0;
    for (int i = first; i < TG_PIECES_LEVELS; i++) {
        tg_piece_level *l = &pc->level[pc->nlevels];
        int rc = build_at(c, AIMS[i] * c->diag, order, l);
        if (rc < 0) {
            level_free(l);
            tg_diag_plain(d, "pieces: out of memory");
            return -1;
        }
        if (rc != 0 || (pc->nlevels && !(l->limit > pc->level[pc->nlevels - 1].limit))) {
            why = why ? why : rc;
            level_free(l);
            continue;
        }
        pc->nlevels++;
        if (l->limit < CHECK_SHARE * l->aim * (1 - 1e-9))
            break;
    }
    if (pc->nlevels == 0 && why == 2)
        tg_diag_plain(d, "where no slab is valid even at %g of its size, the surface reaches "
                         "farther than %g of its size from a singular point (a whole curve of "
                         "them, or bending that never eases)", AIMS[0], MAX_REACH);
    else if (pc->nlevels == 0)
        tg_diag_plain(d, "no slab of a piece of it is valid even at %g of its size, however "
                         "small the pieces (at most %d): it folds or bends sharply along a "
                         "curve, not only at singular points", AIMS[0], TG_PIECES_MAX);
    return pc->nlevels ? 0 : -1;
}

int tg_pieces_build(const tg_surface *s, const tg_mesh *m, tg_pieces *pc, tg_diag *d)
{
    ctx c = {0};
    uint32_t *order = NULL;
    int rc = -1;
    memset(pc, 0, sizeof *pc);
    if (!m || m->nverts == 0 || m->nfaces == 0) {
        tg_diag_plain(d, "pieces: empty mesh");
        return -1;
    }
    c.s = s, c.m = m, c.diag = tg_box_diagonal(m->pos, m->nverts);
    c.key = malloc(2 * (size_t)m->nfaces * sizeof *c.key);
    c.flim = malloc((size_t)m->nfaces * sizeof *c.flim);
    c.seed = calloc((size_t)m->nverts + 1, 1);
    c.vlocal = malloc((size_t)m->nverts * sizeof *c.vlocal);
    c.alocal = malloc(((size_t)m->nattrs + 1) * sizeof *c.alocal);
    c.verts = malloc((size_t)m->nverts * sizeof *c.verts);
    order = malloc((size_t)m->nfaces * sizeof *order);
    if (!c.key || !c.flim || !c.seed || !c.vlocal || !c.alocal || !c.verts || !order) {
        tg_diag_plain(d, "pieces: out of memory");
        goto out;
    }
    memset(c.vlocal, 0xff, (size_t)m->nverts * sizeof *c.vlocal);
    memset(c.alocal, 0xff, ((size_t)m->nattrs + 1) * sizeof *c.alocal);
    if (find_rims(&c) != 0) {
        tg_diag_plain(d, "pieces: out of memory, or more points than 32 bits number");
        goto out;
    }
    if (find_balls(&c) != 0) {
        tg_diag_plain(d, c.centre ? "pieces: more than %d singular points" : "pieces: out of memory",
                      TG_PIECES_MAX_BALLS);
        goto out;
    }
    face_keys(&c);
    face_limits(&c);
    if (find_hidden(&c) != 0) {
        tg_diag_plain(d, "more than %d singular points (pinch points between the mesh's "
                         "vertices count too)", TG_PIECES_MAX_BALLS);
        goto out;
    }
    rc = build_levels(&c, order, pc, d);
    if (rc == 0) {
        pc->nballs = c.nballs, pc->centre = c.centre;
        pc->nrims = c.nrims, pc->rim = c.rim, pc->rim_first = c.rim_first;
        pc->nrimpts = c.nrimpts, pc->rim_base = c.rim_base, pc->rim_lift = c.rim_lift;
        c.centre = NULL, c.rim = c.rim_first = NULL, c.rim_base = c.rim_lift = NULL;
    }
out:
    free(c.centre);
    free(c.rim);
    free(c.rim_first);
    free(c.rim_base);
    free(c.rim_lift);
    free(c.key);
    free(c.flim);
    free(c.seed);
    free(c.vlocal);
    free(c.alocal);
    free(c.verts);
    free(order);
    return rc;
}
