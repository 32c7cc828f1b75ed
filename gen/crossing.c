/* crossing.c - see crossing.h. */
#include "crossing.h"

#include "bigmem.h"
#include "geom.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    uint64_t cell;
    uint32_t face;
} binned;

static int by_cell(const void *a, const void *b)
{
    const binned *x = a, *y = b;
    if (x->cell != y->cell)
        return x->cell < y->cell ? -1 : 1;
    return (x->face > y->face) - (x->face < y->face);
}

/* Whether segment pq passes through the inside of triangle abc. */
static int pierces(const double p[3], const double q[3], const double a[3], const double b[3],
                   const double c[3])
{
    double n[3], ap[3], aq[3];
    tri_cross(a, b, c, n);
    sub3(p, a, ap);
    sub3(q, a, aq);
    double sp = dot3(n, ap), sq = dot3(n, aq);
    if (sp == 0 || sq == 0 || (sp > 0) == (sq > 0))
        return 0;
    double x[3], e[3];
    for (int k = 0; k < 3; k++)
        x[k] = p[k] + (q[k] - p[k]) * (sp / (sp - sq));
    const double *v[3] = {a, b, c};
    int pos = 0, neg = 0;
    for (int k = 0; k < 3; k++) {
        double d[3], w[3];
        sub3(v[(k + 1) % 3], v[k], d);
        sub3(x, v[k], e);
        cross3(d, e, w);
        double s = dot3(w, n);
        pos += s > 0;
        neg += s < 0;
    }
    return pos == 3 || neg == 3;
}

static int faces_cross(const double *pos, const uint32_t *f, const uint32_t *g)
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            if (f[i] == g[j])
                return 0;
    for (int k = 0; k < 3; k++) {
        const double *fp = &pos[3 * (size_t)f[k]], *fq = &pos[3 * (size_t)f[(k + 1) % 3]];
        const double *gp = &pos[3 * (size_t)g[k]], *gq = &pos[3 * (size_t)g[(k + 1) % 3]];
        if (pierces(fp, fq, &pos[3 * (size_t)g[0]], &pos[3 * (size_t)g[1]], &pos[3 * (size_t)g[2]]) ||
            pierces(gp, gq, &pos[3 * (size_t)f[0]], &pos[3 * (size_t)f[1]], &pos[3 * (size_t)f[2]]))
            return 1;
    }
    return 0;
}

static void face_box(const double *pos, const uint32_t *t, double lo[3], double hi[3])
{
    for (int k = 0; k < 3; k++) {
        lo[k] = fmin(pos[3 * (size_t)t[0] + k], fmin(pos[3 * (size_t)t[1] + k], pos[3 * (size_t)t[2] + k]));
        hi[k] = fmax(pos[3 * (size_t)t[0] + k], fmax(pos[3 * (size_t)t[1] + k], pos[3 * (size_t)t[2] + k]));
    }
}

/* Grid cell (x, y, z), 21 bits each, as one key. */
static uint64_t pack(int64_t x, int64_t y, int64_t z)
{
    return (uint64_t)z << 42 | (uint64_t)y << 21 | (uint64_t)x;
}

static uint64_t cell_key(const double x[3], const double origin[3], double cell)
{
    return pack((int64_t)floor((x[0] - origin[0]) / cell), (int64_t)floor((x[1] - origin[1]) / cell),
                (int64_t)floor((x[2] - origin[2]) / cell));
}

uint64_t tg_mark_crossings(const double *pos, const uint32_t *tri, uint32_t nfaces, double cell,
                           uint64_t stop, uint8_t *mark)
{
    if (!nfaces)
        return 0;
    double origin[3] = {INFINITY, INFINITY, INFINITY}, extent = 0;
    for (uint32_t f = 0; f < nfaces; f++) {
        double lo[3], hi[3];
        face_box(pos, &tri[3 * (size_t)f], lo, hi);
        for (int k = 0; k < 3; k++)
            origin[k] = fmin(origin[k], lo[k]);
    }
    for (uint32_t f = 0; f < nfaces; f++) {
        double lo[3], hi[3];
        face_box(pos, &tri[3 * (size_t)f], lo, hi);
        for (int k = 0; k < 3; k++)
            extent = fmax(extent, hi[k] - origin[k]);
    }
    /* keys hold 21 bits per axis */
    cell = fmax(cell, extent / 2000000.0);
    size_t n = 0, cap = 2 * (size_t)nfaces;
    binned *b = tg_big_alloc(cap * sizeof *b);
    if (!b)
        return UINT64_MAX;
    for (uint32_t f = 0; f < nfaces; f++) {
        double lo[3], hi[3];
        face_box(pos, &tri[3 * (size_t)f], lo, hi);
        int64_t l[3], h[3];
        for (int k = 0; k < 3; k++) {
            l[k] = (int64_t)floor((lo[k] - origin[k]) / cell);
            h[k] = (int64_t)floor((hi[k] - origin[k]) / cell);
        }
        for (int64_t z = l[2]; z <= h[2]; z++)
            for (int64_t y = l[1]; y <= h[1]; y++)
                for (int64_t x = l[0]; x <= h[0]; x++) {
                    if (n == cap) {
                        binned *nb = tg_big_realloc(b, 2 * cap * sizeof *b);
                        if (!nb) {
                            tg_big_free(b);
                            return UINT64_MAX;
                        }
                        b = nb;
                        cap *= 2;
                    }
                    b[n++] = (binned){pack(x, y, z), f};
                }
    }
    qsort(b, n, sizeof *b, by_cell);
    uint64_t count = 0;
    for (size_t i = 0; i < n && (!stop || count < stop);) {
        size_t j = i;
        while (j < n && b[j].cell == b[i].cell)
            j++;
        for (size_t p = i; p < j; p++)
            for (size_t q = p + 1; q < j; q++) {
                const uint32_t *f = &tri[3 * (size_t)b[p].face], *g = &tri[3 * (size_t)b[q].face];
                if (!faces_cross(pos, f, g))
                    continue;
                /* counted once: in the cell of the lower corner both boxes share */
                double fl[3], fh[3], gl[3], gh[3], low[3];
                face_box(pos, f, fl, fh);
                face_box(pos, g, gl, gh);
                for (int k = 0; k < 3; k++)
                    low[k] = fmax(fl[k], gl[k]);
                if (cell_key(low, origin, cell) != b[i].cell)
                    continue;
                count++;
                if (mark)
                    mark[b[p].face] = mark[b[q].face] = 1;
            }
        i = j;
    }
    tg_big_free(b);
    return count;
}

uint64_t tg_count_crossings(const double *pos, const uint32_t *tri, uint32_t nfaces, double cell,
                            uint64_t stop)
{
    return tg_mark_crossings(pos, tri, nfaces, cell, stop, NULL);
}
