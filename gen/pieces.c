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

/* Whether the slab of sh at thickness h has crossing faces. */
static int slab_crosses(const tg_shell *sh, const tg_mesh *s, double h, double cell)
{
    double *p = malloc(3 * (size_t)(2 * sh->nverts) * sizeof *p);
    if (!p)
        return 1;
    for (uint32_t i = 0; i < 2 * sh->nverts; i++)
        tg_shell_point(sh, s, i, 1, h, &p[3 * (size_t)i]);
    uint64_t n = tg_count_crossings(p, sh->tri, sh->nfaces, cell, 1);
    free(p);
    return n != 0;
}

/* Whole-mesh point of shell point i: v or nverts + v by the side of the
 * vertex normal its offset goes to. */
static uint32_t global_point(const ctx *c, const tg_shell *sh, uint32_t i)
{
    uint32_t v = c->verts[i % sh->nverts];
    int up = dot3(&sh->dir[3 * (size_t)i], &c->m->vnormal[3 * (size_t)v]) >= 0;
    return up ? v : c->m->nverts + v;
}

/* The shell's faces in whole-mesh points, each wall quad (a+, a-, b-, b+)
 * split along the diagonal through the + point of its lower-numbered
 * vertex, so that a neighbouring piece makes the same two triangles. */
static void map_faces(const ctx *c, const tg_shell *sh, uint32_t *out)
{
    uint32_t n = c->m->nverts;
    for (size_t i = 0; i < 3 * (size_t)sh->nsheet; i++)
        out[i] = global_point(c, sh, sh->tri[i]);
    for (uint32_t f = sh->nsheet; f + 1 < sh->nfaces; f += 2) {
        const uint32_t *w = &sh->tri[3 * (size_t)f];   /* (a+ a- b-) (a+ b- b+) */
        uint32_t ap = global_point(c, sh, w[0]), am = global_point(c, sh, w[1]);
        uint32_t bm = global_point(c, sh, w[2]), bp = global_point(c, sh, w[5]);
        uint32_t a = ap % n, b = bm % n;
        int first = a < b ? ap < n : bp >= n;   /* diagonal a+ b- */
        uint32_t *o = &out[3 * (size_t)f];
        if (first) {
            o[0] = ap, o[1] = am, o[2] = bm;
            o[3] = ap, o[4] = bm, o[5] = bp;
        } else {
            o[0] = ap, o[1] = am, o[2] = bp;
            o[3] = am, o[4] = bm, o[5] = bp;
        }
    }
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
        if (lim > 0 && !slab_crosses(&sh, s, h, cell) && !slab_crosses(&sh, s, h / 4, cell)) {
            uint32_t *tri = malloc(3 * (size_t)sh.nfaces * sizeof *tri);
            rc = tri && add_piece(pc, (map_faces(c, &sh, tri), tri), sh.nfaces) == 0 ? 1 : -1;
            free(tri);
            pc->limit = fmin(pc->limit, h);
        }
    }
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
        c.centre = NULL;
    }
out:
    free(c.centre);
    free(c.key);
    free(c.flim);
    free(c.seed);
    free(c.vlocal);
    free(c.alocal);
    free(c.verts);
    free(order);
    return rc;
}
