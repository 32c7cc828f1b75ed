/* marching.c - see marching.h. */
#include "marching.h"

#include "bigmem.h"
#include "diag.h"
#include "geom.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Cube corners are numbered by their offset bits: x 1, y 2, z 4.  The six
 * tetrahedra (0, a, a|b, 7) for the orders of the axes, each listed so that
 * it is positively oriented (det(v1 - v0, v2 - v0, v3 - v0) > 0). */
static const int TETS[6][4] = {
    {0, 1, 3, 7}, {0, 2, 7, 3}, {0, 2, 6, 7},
    {0, 4, 7, 6}, {0, 4, 5, 7}, {0, 1, 7, 5},
};

/* For a lone corner i of a tetrahedron, the other three so that (i, j, k, l)
 * is an even permutation of (0, 1, 2, 3). */
static const int EVEN_FROM[4][4] = {
    {0, 1, 2, 3}, {1, 0, 3, 2}, {2, 0, 1, 3}, {3, 0, 2, 1},
};

typedef struct {
    const tg_field *f;
    double level;
    tg_soup *out;
    tg_u64map edges;        /* (lower grid point, direction) -> vertex */
    tg_diag *d;
    /* the cube being cut */
    int32_t base[3];
    float val[8];
} march;

static int permutation_is_even(const int p[4])
{
    int inv = 0;
    for (int i = 0; i < 4; i++)
        for (int j = i + 1; j < 4; j++)
            inv += p[i] > p[j];
    return inv % 2 == 0;
}

/* Room for one item more in *arr (n used of *cap, each `per` elements of
 * size elem): doubles the capacity, starting at first. */
static int make_room(void **arr, uint32_t n, uint32_t *cap, size_t per, size_t elem,
                     uint32_t first)
{
    if (n < *cap)
        return 0;
    uint32_t c = *cap ? 2 * *cap : first;
    void *p = tg_big_realloc(*arr, (size_t)c * per * elem);
    if (!p)
        return -1;
    *arr = p;
    *cap = c;
    return 0;
}

/* The crossing x on the edge from grid point p (value fp, measured from
 * the level) to q (fq, the other sign) and its foot on the surface: the
 * Illinois variant of regula falsi on the exact distance, until it is
 * within 1e-4 of the level's size (at most 10 steps), kept 1/100 of the
 * edge from the ends. */
static void crossing(const march *m, const double p[3], const double q[3], double fp,
                     double fq, double x[3], double foot[3])
{
    double t0 = 0, t1 = 1, f0 = fp, f1 = fq, t = fp / (fp - fq);
    int side = 0;
    for (int it = 0; it < 10; it++) {
        t = fmin(fmax(t, 0.01), 0.99);
        for (int k = 0; k < 3; k++)
            x[k] = p[k] + t * (q[k] - p[k]);
        double ft = tg_field_nearest(m->f, x, foot, NULL) - m->level;
        if (fabs(ft) <= 1e-4 * m->level)
            return;
        if ((ft < 0) == (f0 < 0)) {
            t0 = t;
            f0 = ft;
            if (side == -1)
                f1 /= 2;
            side = -1;
        } else {
            t1 = t;
            f1 = ft;
            if (side == 1)
                f0 /= 2;
            side = 1;
        }
        t = t0 + (t1 - t0) * f0 / (f0 - f1);
    }
    t = fmin(fmax(t, 0.01), 0.99);
    for (int k = 0; k < 3; k++)
        x[k] = p[k] + t * (q[k] - p[k]);
    tg_field_nearest(m->f, x, foot, NULL);
}

static void corner_point(const march *m, int c, double x[3])
{
    int32_t g[3] = {m->base[0] + (c & 1), m->base[1] + (c >> 1 & 1), m->base[2] + (c >> 2 & 1)};
    tg_field_point(m->f, g, x);
}

/* The vertex on the edge between cube corners a and b (one bit set of the
 * other's), made on first use. */
static uint32_t edge_vertex(march *m, int a, int b)
{
    int lo = a & b, hi = a | b;   /* the corners are nested: lo is a or b */
    const int32_t *n = m->f->n;
    int32_t g[3] = {m->base[0] + (lo & 1), m->base[1] + (lo >> 1 & 1),
                    m->base[2] + (lo >> 2 & 1)};
    uint64_t lin = ((uint64_t)g[2] * (uint64_t)n[1] + (uint64_t)g[1]) * (uint64_t)n[0] + (uint64_t)g[0];
    uint64_t key = lin * 8 + (uint64_t)(hi ^ lo);
    tg_soup *s = m->out;
    uint32_t v = tg_u64map_put(&m->edges, key, s->nverts);
    if (v != s->nverts)
        return v;
    double p[3], q[3], x[3], foot[3];
    corner_point(m, lo, p);
    corner_point(m, hi, q);
    double fp = m->val[lo] - m->level, fq = m->val[hi] - m->level;
    crossing(m, p, q, fp, fq, x, foot);
    return tg_soup_add_vertex(s, x, foot, 0);
}

uint32_t tg_soup_add_vertex(tg_soup *s, const double x[3], const double q[3], int apex)
{
    if (s->nverts == s->capverts) {
        uint32_t cap = s->capverts, c = cap;
        if (make_room((void **)&s->pos, s->nverts, &c, 3, sizeof *s->pos, 4096))
            return UINT32_MAX;
        c = cap;
        if (make_room((void **)&s->foot, s->nverts, &c, 3, sizeof *s->foot, 4096))
            return UINT32_MAX;
        c = cap;
        if (make_room((void **)&s->apex, s->nverts, &c, 1, 1, 4096))
            return UINT32_MAX;
        s->capverts = c;
    }
    memcpy(&s->pos[3 * (size_t)s->nverts], x, 3 * sizeof *x);
    memcpy(&s->foot[3 * (size_t)s->nverts], q, 3 * sizeof *q);
    s->apex[s->nverts] = (uint8_t)apex;
    return s->nverts++;
}

uint32_t tg_soup_add_face(tg_soup *s, const uint32_t t[3])
{
    if (make_room((void **)&s->tri, s->nfaces, &s->capfaces, 3, sizeof *s->tri, 8192))
        return UINT32_MAX;
    memcpy(&s->tri[3 * (size_t)s->nfaces], t, 3 * sizeof *t);
    return s->nfaces++;
}

static int add_face(march *m, uint32_t a, uint32_t b, uint32_t c)
{
    tg_soup *s = m->out;
    if (a == UINT32_MAX || b == UINT32_MAX || c == UINT32_MAX ||
        make_room((void **)&s->tri, s->nfaces, &s->capfaces, 3, sizeof *s->tri, 8192))
        return -1;
    if (s->nfaces >= TG_MAX_FACES) {
        tg_diag_plain(m->d, "the sampled solid would have more than %d triangles: the "
                            "thickness is too small for the surface's size", TG_MAX_FACES);
        return -2;
    }
    uint32_t *t = &s->tri[3 * (size_t)s->nfaces++];
    t[0] = a;
    t[1] = b;
    t[2] = c;
    return 0;
}

/* Cuts tetrahedron TETS[k] of the current cube. */
static int cut_tet(march *m, int k)
{
    const int *v = TETS[k];
    int in[4], nin = 0;
    for (int i = 0; i < 4; i++)
        nin += in[i] = m->val[v[i]] < m->level;
    if (nin == 0 || nin == 4)
        return 0;
    if (nin == 1 || nin == 3) {
        int lone = 0;
        while ((in[lone] != 0) != (nin == 1))
            lone++;
        const int *o = EVEN_FROM[lone];
        uint32_t a = edge_vertex(m, v[o[0]], v[o[1]]), b = edge_vertex(m, v[o[0]], v[o[2]]),
                 c = edge_vertex(m, v[o[0]], v[o[3]]);
        /* normal away from a lone inside corner, towards a lone outside one */
        return nin == 1 ? add_face(m, a, b, c) : add_face(m, a, c, b);
    }
    int p[4], np = 0;
    for (int i = 0; i < 4; i++)
        if (in[i])
            p[np++] = i;
    for (int i = 0; i < 4; i++)
        if (!in[i])
            p[np++] = i;
    if (!permutation_is_even(p)) {
        int t = p[2];
        p[2] = p[3];
        p[3] = t;
    }
    /* inside a = p0, b = p1, outside c = p2, d = p3: the quad ac ad bd bc
     * winds around the normal from a b towards c d */
    uint32_t ac = edge_vertex(m, v[p[0]], v[p[2]]), ad = edge_vertex(m, v[p[0]], v[p[3]]),
             bd = edge_vertex(m, v[p[1]], v[p[3]]), bc = edge_vertex(m, v[p[1]], v[p[2]]);
    int rc = add_face(m, ac, ad, bd);
    return rc ? rc : add_face(m, ac, bd, bc);
}

/* Loads the corners of the cube at grid point base from the brick and its
 * upper neighbours nb[c] (NULL: far); 1 when the cube crosses the level. */
static int load_cube(march *m, const tg_brick *const nb[8], const int32_t local[3])
{
    int below = 0;
    for (int c = 0; c < 8; c++) {
        int32_t l[3] = {local[0] + (c & 1), local[1] + (c >> 1 & 1), local[2] + (c >> 2 & 1)};
        int which = (l[0] >= TG_BRICK) | (l[1] >= TG_BRICK) << 1 | (l[2] >= TG_BRICK) << 2;
        const tg_brick *br = nb[which];
        int i = (l[0] % TG_BRICK) + TG_BRICK * (l[1] % TG_BRICK) +
                TG_BRICK * TG_BRICK * (l[2] % TG_BRICK);
        m->val[c] = br ? br->dist[i] : INFINITY;
        below += m->val[c] < m->level;
    }
    return below > 0 && below < 8;
}

static int march_brick(march *m, const tg_brick *br)
{
    const tg_field *f = m->f;
    const tg_brick *nb[8];
    for (int c = 0; c < 8; c++)
        nb[c] = c ? tg_field_brick(f, br->b[0] + (c & 1), br->b[1] + (c >> 1 & 1),
                                   br->b[2] + (c >> 2 & 1))
                  : br;
    int32_t l[3];
    for (l[2] = 0; l[2] < TG_BRICK; l[2]++)
        for (l[1] = 0; l[1] < TG_BRICK; l[1]++)
            for (l[0] = 0; l[0] < TG_BRICK; l[0]++) {
                int skip = 0;
                for (int k = 0; k < 3; k++) {
                    m->base[k] = br->b[k] * TG_BRICK + l[k];
                    skip |= m->base[k] + 1 >= f->n[k];
                }
                if (skip || !load_cube(m, nb, l))
                    continue;
                for (int k = 0; k < 6; k++) {
                    int rc = cut_tet(m, k);
                    if (rc)
                        return rc;
                }
            }
    return 0;
}

int tg_march(const tg_field *f, double level, tg_soup *out, tg_diag *d)
{
    memset(out, 0, sizeof *out);
    march m = {.f = f, .level = level, .out = out, .d = d};
    if (tg_u64map_init(&m.edges, 4096)) {
        tg_diag_plain(d, "out of memory");
        return -1;
    }
    int rc = 0;
    for (uint32_t b = 0; b < f->nbricks && !rc; b++)
        rc = march_brick(&m, &f->brick[b]);
    tg_u64map_free(&m.edges);
    if (rc) {
        if (rc == -1)
            tg_diag_plain(d, "out of memory");
        tg_soup_free(out);
        return -1;
    }
    return 0;
}

void tg_soup_free(tg_soup *s)
{
    tg_big_free(s->pos);
    tg_big_free(s->foot);
    tg_big_free(s->apex);
    tg_big_free(s->tri);
    memset(s, 0, sizeof *s);
}
