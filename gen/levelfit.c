/* levelfit.c - see levelfit.h. */
#include "levelfit.h"

#include "bigmem.h"
#include "geom.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Two sheets meet in a crease when their offsets' normals differ by more
 * than this (cosine); closer normals are one sheet's curvature, where a
 * plain projection converges and the two-plane step would be
 * ill-conditioned. */
#define CREASE_COS 0.9

/* Moves x onto the level.  Each step projects onto the offset of the
 * nearest sheet (the point at the level along the line from its nearest
 * point); when that lands inside another sheet's reach, the next step goes
 * to the nearest point of both offsets' tangent planes, the crease.
 * Returns the final |distance - level|, or INFINITY outside the band. */
static double project(const tg_field *f, double level, double x[3])
{
    double pn[3] = {0, 0, 0}, pp[3] = {0, 0, 0}, err = INFINITY;
    int have = 0;
    for (int it = 0; it < 16; it++) {
        double q[3], n[3], p[3];
        double d = tg_field_nearest(f, x, q, NULL);
        if (!isfinite(d))
            return INFINITY;
        err = fabs(d - level);
        if (err <= 1e-6 * level || !(d > 0))
            break;
        sub3(x, q, n);
        for (int k = 0; k < 3; k++) {
            n[k] /= d;
            p[k] = q[k] + level * n[k];
        }
        double c = dot3(n, pn);
        if (have && d < level && c < CREASE_COS) {
            /* x = x + a pn + b n on both planes: [1 c; c 1] [a b] = [r s] */
            double e[3], g[3];
            sub3(pp, x, e);
            sub3(p, x, g);
            double r = dot3(pn, e), t = dot3(n, g), det = 1 - c * c;
            double al = (r - c * t) / det, be = (t - c * r) / det;
            for (int k = 0; k < 3; k++)
                x[k] += al * pn[k] + be * n[k];
        } else {
            memcpy(x, p, sizeof p);
        }
        memcpy(pn, n, sizeof n);
        memcpy(pp, p, sizeof p);
        have = 1;
    }
    double q[3];
    return fabs(tg_field_nearest(f, x, q, NULL) - level);
}

typedef struct {
    double err;
    uint32_t edge;          /* index into the adjacency's edges */
} off_edge;

static int by_error(const void *a, const void *b)
{
    const off_edge *x = a, *y = b;
    if (x->err != y->err)
        return x->err > y->err ? -1 : 1;
    return (x->edge > y->edge) - (x->edge < y->edge);
}

static int grow(tg_soup *s, uint32_t nv, uint32_t nf)
{
    if (nv > s->capverts) {
        double *p = tg_big_realloc(s->pos, 3 * (size_t)nv * sizeof *p);
        if (!p)
            return -1;
        s->pos = p;
        s->capverts = nv;
    }
    if (nf > s->capfaces) {
        uint32_t *t = tg_big_realloc(s->tri, 3 * (size_t)nf * sizeof *t);
        if (!t)
            return -1;
        s->tri = t;
        s->capfaces = nf;
    }
    return 0;
}

/* Splits edge (a, b) of face f at vertex m: f keeps the part at a, the
 * new face nf the part at b. */
static void split_face(tg_soup *s, uint32_t f, uint32_t a, uint32_t b, uint32_t m, uint32_t nf)
{
    uint32_t *t = &s->tri[3 * (size_t)f], *u = &s->tri[3 * (size_t)nf];
    memcpy(u, t, 3 * sizeof *t);
    for (int k = 0; k < 3; k++) {
        if (t[k] == b)
            t[k] = m;
        if (u[k] == a)
            u[k] = m;
    }
}

/* Whether splitting edge (a, b) of face f at point x leaves both halves
 * with area and not turned over against f (a crease's halves may turn
 * steeply, by up to 90 degrees). */
static int keeps_shape(const tg_soup *s, uint32_t f, uint32_t a, uint32_t b, const double x[3])
{
    const uint32_t *t = &s->tri[3 * (size_t)f];
    double p[3][3], n[3], half[3];
    for (int k = 0; k < 3; k++)
        memcpy(p[k], &s->pos[3 * (size_t)t[k]], sizeof p[k]);
    tri_cross(p[0], p[1], p[2], n);
    double ln = norm3(n);
    for (int side = 0; side < 2; side++) {
        double q[3][3];
        memcpy(q, p, sizeof q);
        for (int k = 0; k < 3; k++)
            if (t[k] == (side ? a : b))
                memcpy(q[k], x, sizeof q[k]);
        tri_cross(q[0], q[1], q[2], half);
        double lh = norm3(half);
        if (!(lh > 1e-6 * ln) || dot3(half, n) <= 0)
            return 0;
    }
    return 1;
}

/* One round; returns the edges split, or -1. */
static long one_round(const tg_field *f, double level, double tol, tg_soup *s)
{
    tg_mesh view;
    memset(&view, 0, sizeof view);
    view.nverts = s->nverts;
    view.pos = s->pos;
    view.nfaces = s->nfaces;
    view.tri = s->tri;
    tg_adjacency *a = tg_adjacency_build(&view);
    off_edge *off = a ? malloc(((size_t)a->nedges + 1) * sizeof *off) : NULL;
    double *mid = off ? malloc(3 * ((size_t)a->nedges + 1) * sizeof *mid) : NULL;
    uint8_t *used = mid ? calloc((size_t)s->nfaces + 1, 1) : NULL;
    long nsplit = -1;
    if (!used)
        goto done;
    size_t noff = 0;
    for (uint32_t e = 0; e < a->nedges; e++) {
        const tg_edge_use *u = &a->use[a->first[e]];
        if (tg_edge_faces(a, e) != 2)
            continue;
        double *x = &mid[3 * (size_t)e];
        for (int k = 0; k < 3; k++)
            x[k] = 0.5 * (s->pos[3 * (size_t)u->lo + k] + s->pos[3 * (size_t)u->hi + k]);
        double q[3], err = fabs(tg_field_nearest(f, x, q, NULL) - level);
        if (!isfinite(err))
            continue;
        if (err > tol)
            off[noff++] = (off_edge){err, e};
    }
    qsort(off, noff, sizeof *off, by_error);
    nsplit = 0;
    for (size_t i = 0; i < noff; i++) {
        const tg_edge_use *u = &a->use[a->first[off[i].edge]];
        uint32_t f0 = u[0].face, f1 = u[1].face;
        if (used[f0] || used[f1])
            continue;
        if (s->nfaces + 2 > TG_MAX_FACES || grow(s, s->nverts + 1, s->nfaces + 2)) {
            nsplit = -1;
            break;
        }
        double x[3];
        memcpy(x, &mid[3 * (size_t)off[i].edge], sizeof x);
        project(f, level, x);
        if (!keeps_shape(s, f0, u->lo, u->hi, x) || !keeps_shape(s, f1, u->lo, u->hi, x))
            continue;
        used[f0] = used[f1] = 1;
        uint32_t m = s->nverts++;
        memcpy(&s->pos[3 * (size_t)m], x, sizeof x);
        split_face(s, f0, u->lo, u->hi, m, s->nfaces++);
        split_face(s, f1, u->lo, u->hi, m, s->nfaces++);
        nsplit++;
    }
done:
    free(used);
    free(mid);
    free(off);
    tg_adjacency_free(a);
    return nsplit;
}

long tg_level_fit(const tg_field *f, double level, double tol, int rounds, tg_soup *s)
{
    long total = 0;
    for (int r = 0; r < rounds; r++) {
        long n = one_round(f, level, tol, s);
        if (n < 0)
            return -1;
        if (n == 0)
            break;
        total += n;
    }
    return total;
}
