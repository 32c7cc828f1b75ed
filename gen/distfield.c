/* distfield.c - see distfield.h. */
#include "distfield.h"

#include "bigmem.h"
#include "diag.h"
#include "geom.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The grid may have at most this many points along an axis (brick
 * coordinates fit in 21 bits of a key; memory is what really limits). */
enum { MAX_AXIS_POINTS = 1 << 16 };

static double dist2_face(const tg_field *f, const double x[3], uint32_t t, double q[3])
{
    const uint32_t *v = &f->tri[3 * (size_t)t];
    return tg_closest_on_tri(x, &f->pos[3 * (size_t)v[0]], &f->pos[3 * (size_t)v[1]],
                          &f->pos[3 * (size_t)v[2]], q);
}

static uint64_t brick_key(int32_t bx, int32_t by, int32_t bz)
{
    return (uint64_t)bx | (uint64_t)by << 21 | (uint64_t)bz << 42;
}

const tg_brick *tg_field_brick(const tg_field *f, int32_t bx, int32_t by, int32_t bz)
{
    if (bx < 0 || by < 0 || bz < 0)
        return NULL;
    uint32_t i = tg_u64map_get(&f->where, brick_key(bx, by, bz));
    return i == UINT32_MAX ? NULL : &f->brick[i];
}

void tg_field_point(const tg_field *f, const int32_t i[3], double x[3])
{
    for (int k = 0; k < 3; k++)
        x[k] = f->origin[k] + f->spacing * i[k];
}

/* The brick at b, made (all points far) when it is new; NULL with d set
 * when there may be no more. */
static tg_brick *brick_at(tg_field *f, const int32_t b[3], tg_diag *d)
{
    uint32_t i = tg_u64map_put(&f->where, brick_key(b[0], b[1], b[2]), f->nbricks);
    if (i == UINT32_MAX)
        goto oom;
    if (i < f->nbricks)
        return &f->brick[i];
    if (f->nbricks == TG_FIELD_MAX_BRICKS) {
        tg_diag_plain(d, "the sampled solid would need more than %d grid bricks: the "
                         "thickness is too small for the surface's size",
                      TG_FIELD_MAX_BRICKS);
        return NULL;
    }
    if (f->nbricks == f->capbricks) {
        uint32_t cap = f->capbricks ? 2 * f->capbricks : 64;
        tg_brick *nb = tg_big_realloc(f->brick, (size_t)cap * sizeof *nb);
        if (!nb)
            goto oom;
        f->brick = nb;
        f->capbricks = cap;
    }
    tg_brick *br = &f->brick[f->nbricks++];
    for (int k = 0; k < TG_BRICK_POINTS; k++) {
        br->dist[k] = INFINITY;
        br->tri[k] = UINT32_MAX;
    }
    memcpy(br->b, b, sizeof br->b);
    return br;
oom:
    tg_diag_plain(d, "out of memory");
    return NULL;
}

/* Updates the points of grid range [lo, hi] (inclusive) with triangle t. */
static int scatter(tg_field *f, uint32_t t, const int32_t lo[3], const int32_t hi[3],
                   tg_diag *d)
{
    int32_t b[3];
    for (b[2] = lo[2] / TG_BRICK; b[2] <= hi[2] / TG_BRICK; b[2]++)
        for (b[1] = lo[1] / TG_BRICK; b[1] <= hi[1] / TG_BRICK; b[1]++)
            for (b[0] = lo[0] / TG_BRICK; b[0] <= hi[0] / TG_BRICK; b[0]++) {
                tg_brick *br = brick_at(f, b, d);
                if (!br)
                    return -1;
                int32_t l[3], h[3], i[3];
                for (int k = 0; k < 3; k++) {
                    l[k] = lo[k] > b[k] * TG_BRICK ? lo[k] - b[k] * TG_BRICK : 0;
                    h[k] = hi[k] < b[k] * TG_BRICK + TG_BRICK - 1 ? hi[k] - b[k] * TG_BRICK
                                                                  : TG_BRICK - 1;
                }
                for (i[2] = l[2]; i[2] <= h[2]; i[2]++)
                    for (i[1] = l[1]; i[1] <= h[1]; i[1]++)
                        for (i[0] = l[0]; i[0] <= h[0]; i[0]++) {
                            int32_t g[3] = {b[0] * TG_BRICK + i[0], b[1] * TG_BRICK + i[1],
                                            b[2] * TG_BRICK + i[2]};
                            double x[3];
                            tg_field_point(f, g, x);
                            int k = i[0] + TG_BRICK * i[1] + TG_BRICK * TG_BRICK * i[2];
                            double q[3], cur = br->dist[k], d2 = dist2_face(f, x, t, q);
                            if (d2 < cur * cur) {
                                br->dist[k] = (float)sqrt(d2);
                                br->tri[k] = t;
                            }
                        }
            }
    return 0;
}

/* fnext from the adjacency: the other face of every two-face edge. */
static int link_faces(tg_field *f, const tg_adjacency *a)
{
    f->fnext = malloc(3 * (size_t)f->nfaces * sizeof *f->fnext);
    if (!f->fnext)
        return -1;
    for (size_t c = 0; c < 3 * (size_t)f->nfaces; c++)
        f->fnext[c] = UINT32_MAX;
    for (uint32_t e = 0; e < a->nedges; e++) {
        if (tg_edge_faces(a, e) != 2)
            continue;
        const tg_edge_use *u = &a->use[a->first[e]];
        f->fnext[3 * (size_t)u[0].face + u[0].corner] = u[1].face;
        f->fnext[3 * (size_t)u[1].face + u[1].corner] = u[0].face;
    }
    return 0;
}

int tg_field_build(tg_field *f, const double *pos, const uint32_t *tri, uint32_t nfaces,
                   const tg_adjacency *a, double spacing, double radius, tg_diag *d)
{
    memset(f, 0, sizeof *f);
    f->pos = pos;
    f->tri = tri;
    f->nfaces = nfaces;
    f->spacing = spacing;
    f->radius = radius;
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (size_t c = 0; c < 3 * (size_t)nfaces; c++)
        for (int k = 0; k < 3; k++) {
            lo[k] = fmin(lo[k], pos[3 * (size_t)tri[c] + k]);
            hi[k] = fmax(hi[k], pos[3 * (size_t)tri[c] + k]);
        }
    double grow = radius + 2 * spacing;
    for (int k = 0; k < 3; k++) {
        double n = ceil((hi[k] - lo[k] + 2 * grow) / spacing) + 1;
        if (!(nfaces > 0 && n < MAX_AXIS_POINTS)) {
            tg_diag_plain(d, "the sampled solid's grid would have %.0f points along an axis "
                             "(at most %d): the thickness is too small for the surface's size",
                          n, MAX_AXIS_POINTS - 1);
            return -1;
        }
        f->n[k] = (int32_t)n;
        f->origin[k] = lo[k] - grow;
    }
    if (tg_u64map_init(&f->where, 1024) || link_faces(f, a)) {
        tg_field_free(f);
        tg_diag_plain(d, "out of memory");
        return -1;
    }
    for (uint32_t t = 0; t < nfaces; t++) {
        int32_t l[3], h[3];
        for (int k = 0; k < 3; k++) {
            double mn = INFINITY, mx = -INFINITY;
            for (int j = 0; j < 3; j++) {
                mn = fmin(mn, pos[3 * (size_t)tri[3 * (size_t)t + j] + k]);
                mx = fmax(mx, pos[3 * (size_t)tri[3 * (size_t)t + j] + k]);
            }
            /* one point more below: every cube touching the band has its
             * lowest corner stored */
            l[k] = (int32_t)floor((mn - radius - f->origin[k]) / spacing) - 1;
            h[k] = (int32_t)ceil((mx + radius - f->origin[k]) / spacing);
            l[k] = l[k] < 0 ? 0 : l[k];
            h[k] = h[k] > f->n[k] - 1 ? f->n[k] - 1 : h[k];
        }
        if (scatter(f, t, l, h, d)) {
            tg_field_free(f);
            return -1;
        }
    }
    return 0;
}

void tg_field_free(tg_field *f)
{
    tg_big_free(f->brick);
    free(f->fnext);
    tg_u64map_free(&f->where);
    memset(f, 0, sizeof *f);
}

/* The distance from x to the mesh and its nearest point q, found by
 * walking from triangle hint to neighbours while they are nearer: exact
 * when x is nearer to the mesh than its local feature size, an upper bound
 * otherwise.  *tri gets the triangle reached. */
static double walk_closest(const tg_field *f, const double x[3], uint32_t hint, double q[3],
                           uint32_t *tri)
{
    uint32_t cur = hint;
    double best = dist2_face(f, x, cur, q), p[3];
    for (int step = 0; step < 1000; step++) {
        uint32_t next = UINT32_MAX;
        for (int k = 0; k < 3; k++) {
            uint32_t g = f->fnext[3 * (size_t)cur + k];
            if (g == UINT32_MAX)
                continue;
            double d2 = dist2_face(f, x, g, p);
            if (d2 < best) {
                best = d2;
                next = g;
                memcpy(q, p, sizeof p);
            }
        }
        if (next == UINT32_MAX)
            break;
        cur = next;
    }
    if (tri)
        *tri = cur;
    return sqrt(best);
}

double tg_field_nearest(const tg_field *f, const double x[3], double q[3], uint32_t *tri)
{
    int32_t base[3];
    for (int k = 0; k < 3; k++) {
        double t = floor((x[k] - f->origin[k]) / f->spacing);
        base[k] = (int32_t)fmin(fmax(t, -1), f->n[k]);
    }
    uint32_t seen[8], nseen = 0, best_tri = UINT32_MAX;
    double best = INFINITY;
    for (int c = 0; c < 8; c++) {
        int32_t i[3] = {base[0] + (c & 1), base[1] + (c >> 1 & 1), base[2] + (c >> 2 & 1)};
        if (i[0] < 0 || i[1] < 0 || i[2] < 0 || i[0] >= f->n[0] || i[1] >= f->n[1] ||
            i[2] >= f->n[2])
            continue;
        const tg_brick *br = tg_field_brick(f, i[0] / TG_BRICK, i[1] / TG_BRICK, i[2] / TG_BRICK);
        uint32_t t = br ? br->tri[i[0] % TG_BRICK + TG_BRICK * (i[1] % TG_BRICK) +
                                  TG_BRICK * TG_BRICK * (i[2] % TG_BRICK)]
                        : UINT32_MAX;
        uint32_t j = 0;
        while (j < nseen && seen[j] != t)
            j++;
        if (t == UINT32_MAX || j < nseen)
            continue;
        seen[nseen++] = t;
        double p[3], d = walk_closest(f, x, t, p, &t);
        if (d < best) {
            best = d;
            best_tri = t;
            memcpy(q, p, sizeof p);
        }
    }
    if (tri)
        *tri = best_tri;
    return best;
}
