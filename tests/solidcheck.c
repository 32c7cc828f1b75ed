/* solidcheck.c - test helper for tests/offset.sh: checks a binary STL
 * against the set of points within h/2 of the exact surface, with code of
 * its own (only the surface's points come from the library).
 *
 *   solidcheck SPEC THICKNESS SCALE FILE.stl [EXCLUDE]
 *
 * The surface is a dense mesh of SPEC (chord error h/250, so its
 * vertices are exact surface points and its triangles within 0.4 % of h
 * of the surface), scaled.  Prints key: value lines:
 *   facets, vertices, edges      of FILE welded by exact coordinates
 *   bad_edges                    edges not used once in each direction by
 *                                two facets (0: closed, oriented, manifold)
 *   shells, euler                connected components, V - E + F
 *   volume                       FILE's signed volume
 *   self_intersections           pairs of facets without a common corner
 *                                where an edge of one passes through the
 *                                other (by the signs of exact-enough
 *                                triple products)
 *   volume_mc, volume_mc_sigma   Monte Carlo: the share of 176k random
 *                                points of FILE's box (stratified on a
 *                                grid) whose distance to the surface is
 *                                below h/2, times the box volume; its
 *                                standard error
 *   dev_out                      max over points of FILE (every facet's
 *                                centroid; vertices and edge midpoints
 *                                sampled) of |dist - h/2| / h
 *   dev_in                       max over points of the exact offsets
 *                                (p +- h/2 n at the dense mesh's vertices,
 *                                where no other sheet is nearer) of their
 *                                distance to FILE's facets / h
 * each also as KEY_p99, the 99th percentile, and KEY_at, where the
 * largest is; both leave out points within EXCLUDE * h (default 2) of a
 * singular point of the surface (a vertex the mesh flags singular), and
 * look at about 12000 faces and vertices (all with SOLIDCHECK_ALL=1).
 *
 * With BALL (solidcheck SPEC THICKNESS SCALE FILE.stl EXCLUDE BALL), FILE
 * is taken for a slab with flat walls on the rims and balls of radius BALL
 * at the singular points (OpenSCAD's printable unions): the Monte Carlo
 * count takes the points within h/2 of the surface whose nearest surface
 * point is not on its rim (the boundary edges of the dense mesh), and the
 * points in a ball; dev_out leaves out the walls (points nearer than
 * 0.45 h to the surface, and those nearest to its rim within 5 % of h),
 * whose distance from the exact wall (the normal line through the nearest
 * point of the exact rim, found on the exact surface: wall_gap) is
 * rim_inset, and both leave out the points within BALL + EXCLUDE * h of a
 * singular point.
 * SOLIDCHECK_VOXELS=0 leaves out the grid count (voxel_shells,
 * voxel_euler: shells and Euler characteristic of the sampled shape on
 * cells of h/4, or h/SOLIDCHECK_CELLS; where that differs from FILE's, also
 * on cells 1.5 times finer: voxel_ambiguous with both counts where the two
 * grids disagree).
 *
 *   solidcheck --topology SPEC THICKNESS SCALE [SHELLS EULER]
 *
 * prints only the grid count of the exact set (no STL): voxel_shells and
 * voxel_euler where cells of h/4 and h/6 agree, else voxel_ambiguous;
 * single-cell voids are filled first (fill_specks).  Given SHELLS EULER,
 * the finer grid is counted only when the first does not give them (to
 * tell a real difference from an ambiguous count).  The check of the
 * generator's thickening limits (tests/thickening.sh, tests/print.sh). */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "toricgen.h"

typedef struct { double x, y, z; } vec;

static vec vsub(vec a, vec b) { return (vec){a.x - b.x, a.y - b.y, a.z - b.z}; }
static vec vadd(vec a, vec b) { return (vec){a.x + b.x, a.y + b.y, a.z + b.z}; }
static vec vmul(vec a, double s) { return (vec){a.x * s, a.y * s, a.z * s}; }
static double vdot(vec a, vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static vec vcross(vec a, vec b)
{
    return (vec){a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

/* Distance from p to segment ab. */
static double seg_dist(vec p, vec a, vec b)
{
    vec ab = vsub(b, a);
    double l2 = vdot(ab, ab), t = l2 > 0 ? vdot(vsub(p, a), ab) / l2 : 0;
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    vec q = vsub(p, vadd(a, vmul(ab, t)));
    return sqrt(vdot(q, q));
}

/* Distance from p to triangle abc: to its plane when the foot is inside
 * (by the signs of the three edge tests), else to the nearest edge. */
static double tri_dist(vec p, vec a, vec b, vec c)
{
    vec n = vcross(vsub(b, a), vsub(c, a));
    double nn = vdot(n, n);
    if (nn > 0) {
        double s = vdot(vsub(p, a), n) / nn;
        vec f = vsub(p, vmul(n, s));
        double u = vdot(vcross(vsub(b, a), vsub(f, a)), n), v = vdot(vcross(vsub(c, b), vsub(f, b)), n),
               w = vdot(vcross(vsub(a, c), vsub(f, c)), n);
        if (u >= 0 && v >= 0 && w >= 0)
            return fabs(s) * sqrt(nn);
    }
    double d = seg_dist(p, a, b), e = seg_dist(p, b, c), g = seg_dist(p, c, a);
    return d < e ? (d < g ? d : g) : (e < g ? e : g);
}

/* ---- a uniform grid of triangles ----------------------------------------- */

typedef struct {
    const vec *v;
    const uint32_t *t;
    double cell;
    vec lo;
    int n[3];
    uint32_t *start, *list;    /* CSR over cells */
    vec *cen;                  /* per triangle: a bounding sphere's centre, */
    double *rad;               /* and its radius (to skip far triangles) */
} tgrid;

static long cell_of(const tgrid *g, int i, int j, int k)
{
    return ((long)k * g->n[1] + j) * g->n[0] + i;
}

static void cell_range(const tgrid *g, vec lo, vec hi, int a[3], int b[3])
{
    double l[3] = {lo.x - g->lo.x, lo.y - g->lo.y, lo.z - g->lo.z};
    double h[3] = {hi.x - g->lo.x, hi.y - g->lo.y, hi.z - g->lo.z};
    for (int k = 0; k < 3; k++) {
        a[k] = (int)floor(l[k] / g->cell);
        b[k] = (int)floor(h[k] / g->cell);
        a[k] = a[k] < 0 ? 0 : a[k];
        b[k] = b[k] >= g->n[k] ? g->n[k] - 1 : b[k];
    }
}

static vec vmin(vec a, vec b) { return (vec){fmin(a.x, b.x), fmin(a.y, b.y), fmin(a.z, b.z)}; }
static vec vmax(vec a, vec b) { return (vec){fmax(a.x, b.x), fmax(a.y, b.y), fmax(a.z, b.z)}; }

static void tgrid_build(tgrid *g, const vec *v, uint32_t nv, const uint32_t *t, uint32_t nt,
                        double cell)
{
    vec lo = v[0], hi = v[0];
    for (uint32_t i = 1; i < nv; i++) {
        lo = vmin(lo, v[i]);
        hi = vmax(hi, v[i]);
    }
    g->v = v;
    g->t = t;
    g->cell = cell;
    g->lo = lo;
    g->n[0] = (int)((hi.x - lo.x) / cell) + 1;
    g->n[1] = (int)((hi.y - lo.y) / cell) + 1;
    g->n[2] = (int)((hi.z - lo.z) / cell) + 1;
    long ncell = (long)g->n[0] * g->n[1] * g->n[2];
    g->start = calloc((size_t)ncell + 1, sizeof *g->start);
    g->cen = malloc((size_t)nt * sizeof *g->cen + 1);
    g->rad = malloc((size_t)nt * sizeof *g->rad + 1);
    for (uint32_t f = 0; f < nt; f++) {
        vec a = v[t[3 * f]], b = v[t[3 * f + 1]], c = v[t[3 * f + 2]];
        vec m = vmul(vadd(a, vadd(b, c)), 1.0 / 3), da = vsub(a, m), db = vsub(b, m), dc = vsub(c, m);
        g->cen[f] = m;
        g->rad[f] = sqrt(fmax(vdot(da, da), fmax(vdot(db, db), vdot(dc, dc))));
    }
    for (int pass = 0; pass < 2; pass++) {
        for (uint32_t f = 0; f < nt; f++) {
            vec a = v[t[3 * f]], b = v[t[3 * f + 1]], c = v[t[3 * f + 2]];
            int l[3], h[3];
            cell_range(g, vmin(a, vmin(b, c)), vmax(a, vmax(b, c)), l, h);
            for (int k = l[2]; k <= h[2]; k++)
                for (int j = l[1]; j <= h[1]; j++)
                    for (int i = l[0]; i <= h[0]; i++) {
                        long cc = cell_of(g, i, j, k);
                        if (pass == 0)
                            g->start[cc + 1]++;
                        else
                            g->list[g->start[cc]++] = f;
                    }
        }
        if (pass == 0) {
            for (long c = 0; c < ncell; c++)
                g->start[c + 1] += g->start[c];
            g->list = malloc((size_t)g->start[ncell] * sizeof *g->list + 1);
        } else {
            for (long c = ncell; c > 0; c--)
                g->start[c] = g->start[c - 1];
            g->start[0] = 0;
        }
    }
}

/* The squared distance from p to cell (i, j, k) of g. */
static double cell_dist2(const tgrid *g, vec p, int i, int j, int k)
{
    double q[3] = {p.x - g->lo.x, p.y - g->lo.y, p.z - g->lo.z}, d2 = 0;
    int c[3] = {i, j, k};
    for (int a = 0; a < 3; a++) {
        double lo = c[a] * g->cell, hi = lo + g->cell;
        double d = q[a] < lo ? lo - q[a] : q[a] > hi ? q[a] - hi : 0;
        d2 += d * d;
    }
    return d2;
}

/* The triangles of cell c against p: best lowered to the nearest nearer
 * than it; returns 1 as soon as one is nearer than stop. */
static int cell_scan(const tgrid *g, long c, vec p, double *best, double stop)
{
    for (uint32_t q = g->start[c]; q < g->start[c + 1]; q++) {
        uint32_t f = g->list[q];
        vec dc = vsub(p, g->cen[f]);
        double far = *best + g->rad[f];
        if (vdot(dc, dc) >= far * far)
            continue;   /* its bounding sphere is no nearer than best */
        const uint32_t *t = &g->t[3 * f];
        double d = tri_dist(p, g->v[t[0]], g->v[t[1]], g->v[t[2]]);
        if (d < *best) {
            *best = d;
            if (d < stop)
                return 1;
        }
    }
    return 0;
}

/* Distance from p to the nearest triangle within r; r when there is none.
 * With stop > 0, returns as soon as one is nearer than stop.  (The cell of
 * p first, so that cells and triangles farther than the nearest so far are
 * skipped: the result is the same as trying all.) */
static double tgrid_dist(const tgrid *g, vec p, double r, double stop)
{
    int l[3], h[3];
    cell_range(g, vsub(p, (vec){r, r, r}), vadd(p, (vec){r, r, r}), l, h);
    double best = r;
    int ci = (int)floor((p.x - g->lo.x) / g->cell), cj = (int)floor((p.y - g->lo.y) / g->cell),
        ck = (int)floor((p.z - g->lo.z) / g->cell);
    int own = ci >= l[0] && ci <= h[0] && cj >= l[1] && cj <= h[1] && ck >= l[2] && ck <= h[2];
    if (own && cell_scan(g, cell_of(g, ci, cj, ck), p, &best, stop))
        return best;
    for (int k = l[2]; k <= h[2]; k++)
        for (int j = l[1]; j <= h[1]; j++)
            for (int i = l[0]; i <= h[0]; i++) {
                long c = cell_of(g, i, j, k);
                if (g->start[c] == g->start[c + 1] || (own && i == ci && j == cj && k == ck) ||
                    cell_dist2(g, p, i, j, k) >= best * best)
                    continue;
                if (cell_scan(g, c, p, &best, stop))
                    return best;
            }
    return best;
}

/* ---- the STL ------------------------------------------------------------- */

typedef struct {
    vec *v;
    uint32_t nv, nf, *t;
} solid;

static uint64_t mix(uint64_t x)
{
    x ^= x >> 31;
    x *= 0x7fb5d329728ea185ULL;
    x ^= x >> 27;
    x *= 0x81dadef4bc2dd44dULL;
    return x ^ (x >> 33);
}

static int read_stl(const char *path, solid *s)
{
    FILE *f = fopen(path, "rb");
    unsigned char h[84];
    if (!f || fread(h, 1, 84, f) != 84)
        return -1;
    uint32_t n = h[80] | h[81] << 8 | h[82] << 16 | (uint32_t)h[83] << 24;
    s->nf = n;
    s->t = malloc(3 * (size_t)n * sizeof *s->t + 1);
    s->v = malloc(3 * (size_t)n * sizeof *s->v + 1);
    size_t cap = 1;
    while (cap < 6 * (size_t)n)
        cap *= 2;
    float (*key)[3] = calloc(cap, sizeof *key);
    uint32_t *slot = malloc(cap * sizeof *slot);
    memset(slot, 0xff, cap * sizeof *slot);
    s->nv = 0;
    for (uint32_t i = 0; i < n; i++) {
        unsigned char b[50];
        if (fread(b, 1, 50, f) != 50)
            return -1;
        for (int k = 0; k < 3; k++) {
            float p[3];
            memcpy(p, b + 12 + 12 * k, 12);
            uint32_t bits[3];
            memcpy(bits, p, 12);
            size_t at = mix(bits[0] ^ mix(bits[1] ^ mix(bits[2]))) & (cap - 1);
            while (slot[at] != UINT32_MAX && memcmp(key[at], p, 12))
                at = (at + 1) & (cap - 1);
            if (slot[at] == UINT32_MAX) {
                memcpy(key[at], p, 12);
                slot[at] = s->nv;
                s->v[s->nv++] = (vec){p[0], p[1], p[2]};
            }
            s->t[3 * i + k] = slot[at];
        }
    }
    fclose(f);
    free(key);
    free(slot);
    return 0;
}

/* Edges (each directed edge once, its reverse once), shells, Euler. */
static void stl_topology(const solid *s, long *edges, long *bad, long *shells)
{
    size_t cap = 1;
    while (cap < 8 * (size_t)s->nf)
        cap *= 2;
    uint64_t *k = calloc(cap, sizeof *k);
    uint32_t *cnt = calloc(cap, sizeof *cnt);
    uint32_t *up = malloc((size_t)s->nv * sizeof *up + 1);
    for (uint32_t v = 0; v < s->nv; v++)
        up[v] = v;
    for (uint32_t f = 0; f < s->nf; f++)
        for (int j = 0; j < 3; j++) {
            uint32_t a = s->t[3 * f + j], b = s->t[3 * f + (j + 1) % 3];
            uint64_t key = ((uint64_t)a << 32 | b) + 1;
            size_t at = mix(key) & (cap - 1);
            while (k[at] && k[at] != key)
                at = (at + 1) & (cap - 1);
            k[at] = key;
            cnt[at]++;
            while (up[a] != a)
                a = up[a] = up[up[a]];
            while (up[b] != b)
                b = up[b] = up[up[b]];
            if (a != b)
                up[a > b ? a : b] = a > b ? b : a;
        }
    long directed = 0, badn = 0;
    for (size_t i = 0; i < cap; i++) {
        if (!k[i])
            continue;
        directed++;
        uint64_t e = k[i] - 1, rev = ((e & 0xffffffffu) << 32 | e >> 32) + 1;
        size_t at = mix(rev) & (cap - 1);
        while (k[at] && k[at] != rev)
            at = (at + 1) & (cap - 1);
        badn += cnt[i] != 1 || !k[at];
    }
    long sh = 0;
    for (uint32_t v = 0; v < s->nv; v++)
        sh += up[v] == v;
    *edges = directed / 2;
    *bad = badn;
    *shells = sh;
    free(k);
    free(cnt);
    free(up);
}

/* ---- self-intersections ------------------------------------------------- */

/* Whether segment pq passes through the inside of triangle abc: p and q on
 * strictly opposite sides of its plane, and the crossing point strictly
 * inside its three edges. */
static int seg_through_tri(vec p, vec q, vec a, vec b, vec c)
{
    vec n = vcross(vsub(b, a), vsub(c, a));
    double sp = vdot(n, vsub(p, a)), sq = vdot(n, vsub(q, a));
    if ((sp > 0) == (sq > 0) || sp == 0 || sq == 0)
        return 0;
    vec x = vadd(p, vmul(vsub(q, p), sp / (sp - sq)));
    double u = vdot(vcross(vsub(b, a), vsub(x, a)), n), v = vdot(vcross(vsub(c, b), vsub(x, b)), n),
           w = vdot(vcross(vsub(a, c), vsub(x, c)), n);
    return (u > 0 && v > 0 && w > 0) || (u < 0 && v < 0 && w < 0);
}

static int tris_cross(const solid *s, uint32_t f, uint32_t g)
{
    const uint32_t *a = &s->t[3 * f], *b = &s->t[3 * g];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            if (a[i] == b[j])
                return 0;
    for (int k = 0; k < 3; k++) {
        if (seg_through_tri(s->v[a[k]], s->v[a[(k + 1) % 3]], s->v[b[0]], s->v[b[1]], s->v[b[2]]) ||
            seg_through_tri(s->v[b[k]], s->v[b[(k + 1) % 3]], s->v[a[0]], s->v[a[1]], s->v[a[2]]))
            return 1;
    }
    return 0;
}

/* Pairs of facets that cross, found through the cells of g (a grid of s's
 * own facets): each pair is tested in the cell of its first common corner
 * of bounding boxes only once (the lower cell wins). */
static long self_intersections(const solid *s, const tgrid *g)
{
    long n = 0;
    long ncell = (long)g->n[0] * g->n[1] * g->n[2];
    for (long c = 0; c < ncell; c++)
        for (uint32_t i = g->start[c]; i < g->start[c + 1]; i++)
            for (uint32_t j = i + 1; j < g->start[c + 1]; j++) {
                uint32_t f = g->list[i], h = g->list[j];
                if (tris_cross(s, f, h)) {
                    /* count a pair in the lowest cell both share */
                    const uint32_t *a = &s->t[3 * f], *b = &s->t[3 * h];
                    vec lo = vmax(vmin(s->v[a[0]], vmin(s->v[a[1]], s->v[a[2]])),
                                  vmin(s->v[b[0]], vmin(s->v[b[1]], s->v[b[2]])));
                    int l[3], hh[3];
                    cell_range(g, lo, lo, l, hh);
                    n += cell_of(g, l[0], l[1], l[2]) == c;
                }
            }
    return n;
}

/* ---- the rim of the dense mesh -------------------------------------------- */

static int by_pair(const void *a, const void *b)
{
    const uint32_t *x = a, *y = b;
    return x[0] != y[0] ? (x[0] > y[0]) - (x[0] < y[0]) : (x[1] > y[1]) - (x[1] < y[1]);
}

/* The edges of tri used by one face, as degenerate triangles (a, b, b)
 * that tri_dist measures as segments; returns their count. */
static uint32_t rim_segments(const uint32_t *tri, uint32_t nf, uint32_t **out)
{
    uint32_t *e = malloc(6 * (size_t)nf * sizeof *e + 1), n = 0;
    *out = malloc(9 * (size_t)nf * sizeof **out + 1);
    for (uint32_t f = 0; f < nf; f++)
        for (int k = 0; k < 3; k++) {
            uint32_t a = tri[3 * f + k], b = tri[3 * f + (k + 1) % 3];
            e[2 * (3 * f + k)] = a < b ? a : b;
            e[2 * (3 * f + k) + 1] = a < b ? b : a;
        }
    qsort(e, 3 * (size_t)nf, 2 * sizeof *e, by_pair);
    for (size_t i = 0; i < 3 * (size_t)nf;) {
        size_t j = i + 1;
        while (j < 3 * (size_t)nf && !by_pair(&e[2 * i], &e[2 * j]))
            j++;
        if (j - i == 1) {
            (*out)[3 * n] = e[2 * i];
            (*out)[3 * n + 1] = (*out)[3 * n + 2] = e[2 * i + 1];
            n++;
        }
        i = j;
    }
    free(e);
    return n;
}

/* The distance from p to the exact slab's wall: the normal line through
 * the exact rim point nearest to p.  That point lies on the rim segment of
 * the dense mesh nearest to p, between its ends' parameters; it is found
 * by golden-section search on the exact surface (the dense mesh's own
 * normals, interpolated, are no reference near a polygon corner, where the
 * parameters crowd and the normal turns fast); across a periodic seam the
 * far end's parameter is taken a period over.  Rims of sign copies of a
 * whole surface (vchart != 0) fall back to the dense mesh's segment. */
static double wall_gap(const tg_surface *s, const tg_mesh *m, const uint32_t *rimt, uint32_t nrim,
                       vec p, double scale)
{
    double best = INFINITY;
    uint32_t seg = 0;
    for (uint32_t e = 0; e < nrim; e++) {
        vec a = vmul((vec){m->pos[3 * rimt[3 * e]], m->pos[3 * rimt[3 * e] + 1], m->pos[3 * rimt[3 * e] + 2]}, scale);
        vec b = vmul((vec){m->pos[3 * rimt[3 * e + 1]], m->pos[3 * rimt[3 * e + 1] + 1], m->pos[3 * rimt[3 * e + 1] + 2]}, scale);
        double d = seg_dist(p, a, b);
        if (d < best) {
            best = d;
            seg = e;
        }
    }
    uint32_t ia = rimt[3 * seg], ib = rimt[3 * seg + 1];
    if (!nrim || m->vchart[ia] || m->vchart[ib])
        return best;
    const double *qa = &m->vparam[2 * ia];
    double qb[2] = {m->vparam[2 * ib], m->vparam[2 * ib + 1]};
    for (int k = 0; k < 2; k++) {   /* a segment across a periodic seam */
        const char *name;
        double dlo, dhi;
        int periodic;
        if (tg_surface_domain(s, k, &name, &dlo, &dhi, &periodic) == 0 && periodic) {
            double period = dhi - dlo;
            while (qb[k] - qa[k] > period / 2)
                qb[k] -= period;
            while (qa[k] - qb[k] > period / 2)
                qb[k] += period;
        }
    }
    double lo = 0, hi = 1, r[3], n[3];
    for (int it = 0; it < 40; it++) {
        double t1 = lo + 0.382 * (hi - lo), t2 = lo + 0.618 * (hi - lo), d[2];
        for (int k = 0; k < 2; k++) {
            double t = k ? t2 : t1, q[2] = {qa[0] + t * (qb[0] - qa[0]), qa[1] + t * (qb[1] - qa[1])};
            tg_surface_point(s, q, r, NULL, NULL);
            vec x = vsub(p, vmul((vec){r[0], r[1], r[2]}, scale));
            d[k] = vdot(x, x);
        }
        if (d[0] < d[1])
            hi = t2;
        else
            lo = t1;
    }
    double t = 0.5 * (lo + hi), q[2] = {qa[0] + t * (qb[0] - qa[0]), qa[1] + t * (qb[1] - qa[1])};
    if (!tg_surface_point(s, q, r, NULL, NULL) || !tg_surface_normal(s, q, n))
        return best;
    vec x = vsub(p, vmul((vec){r[0], r[1], r[2]}, scale)), nn = {n[0], n[1], n[2]};
    vec off = vsub(x, vmul(nn, vdot(x, nn)));
    return sqrt(vdot(off, off));
}

/* Whether the nearest surface point to p, at distance dist, is on the rim,
 * within slack * h (the dense mesh's rim is a chord of the exact one). */
static int nearest_on_rim(const tgrid *rim, uint32_t nrim, vec p, double dist, double h,
                          double slack)
{
    return nrim && tgrid_dist(rim, p, dist + 2 * slack * h, 0) <= dist + slack * h;
}

/* ---- the solid's topology from a voxel grid -------------------------------- */

static int near_singular(vec p, const vec *sing, uint32_t ns, double r)
{
    for (uint32_t i = 0; i < ns; i++) {
        vec d = vsub(p, sing[i]);
        if (vdot(d, d) < r * r)
            return 1;
    }
    return 0;
}


/* What the solid should be, sampled: the points within h/2 of the surface
 * (in slab mode: those whose nearest surface point is not on the rim, and
 * the balls). */
typedef struct {
    const tgrid *surf, *rim;
    uint32_t nrim;
    const vec *sing;
    uint32_t ns;
    double h, ball;         /* ball < 0: the exact offset */
} shape;

static int inside(const shape *a, vec p)
{
    if (a->ball < 0)
        return tgrid_dist(a->surf, p, a->h / 2, a->h / 2) < a->h / 2;
    if (near_singular(p, a->sing, a->ns, a->ball))
        return 1;
    double dist = tgrid_dist(a->surf, p, a->h / 2, 0);
    return dist < a->h / 2 && !nearest_on_rim(a->rim, a->nrim, p, dist, a->h, 0.01);
}

/* Labels the components of cells whose occupancy is want (6 neighbours,
 * or 26 with diag), by flood fill; returns their count. */
static int32_t label(const uint8_t *occ, int32_t *lab, const int n[3], int want, int diag)
{
    long total = (long)n[0] * n[1] * n[2];
    long *stack = malloc((size_t)total * sizeof *stack);
    int32_t count = 0;
    for (long i = 0; i < total; i++)
        lab[i] = -1;
    for (long s = 0; s < total; s++) {
        if (occ[s] != want || lab[s] >= 0)
            continue;
        long top = 0;
        stack[top++] = s;
        lab[s] = count;
        while (top) {
            long c = stack[--top];
            int x = (int)(c % n[0]), y = (int)(c / n[0] % n[1]), z = (int)(c / ((long)n[0] * n[1]));
            for (int dz = -1; dz <= 1; dz++)
                for (int dy = -1; dy <= 1; dy++)
                    for (int dx = -1; dx <= 1; dx++) {
                        int k = abs(dx) + abs(dy) + abs(dz);
                        if (k == 0 || (!diag && k > 1))
                            continue;
                        int X = x + dx, Y = y + dy, Z = z + dz;
                        if (X < 0 || Y < 0 || Z < 0 || X >= n[0] || Y >= n[1] || Z >= n[2])
                            continue;
                        long q = ((long)Z * n[1] + Y) * n[0] + X;
                        if (occ[q] == want && lab[q] < 0) {
                            lab[q] = count;
                            stack[top++] = q;
                        }
                    }
        }
        count++;
    }
    free(stack);
    return count;
}

/* The Euler characteristic of the union of the closed occupied cells:
 * vertices, edges and faces of the grid that touch an occupied cell, less
 * the cells (V - E + F - C). */
static long cubical_euler(const uint8_t *occ, const int n[3])
{
    long chi = 0;
    /* element (i, j, k) with extents e = 0 or 1 per axis is in the union
     * when one of the cells around it is occupied */
    for (int e = 0; e < 8; e++) {
        int ex = e & 1, ey = (e >> 1) & 1, ez = (e >> 2) & 1, dim = ex + ey + ez;
        for (int k = 0; k <= n[2] - ez; k++)
            for (int j = 0; j <= n[1] - ey; j++)
                for (int i = 0; i <= n[0] - ex; i++) {
                    int hit = 0;
                    /* cells (i - 1 + a, ...) with a in 0..1 along the axes the element is thin in */
                    for (int c = 0; c < 8 && !hit; c++) {
                        int a = c & 1, b = (c >> 1) & 1, d = (c >> 2) & 1;
                        if ((ex && a) || (ey && b) || (ez && d))
                            continue;
                        int X = i - (ex ? 0 : 1 - a), Y = j - (ey ? 0 : 1 - b), Z = k - (ez ? 0 : 1 - d);
                        if (X < 0 || Y < 0 || Z < 0 || X >= n[0] || Y >= n[1] || Z >= n[2])
                            continue;
                        hit = occ[((long)Z * n[1] + Y) * n[0] + X];
                    }
                    if (hit)
                        chi += (dim % 2) ? -1 : 1;
                }
    }
    return chi;
}

/* Shells (boundary components: pairs of a solid and an empty component
 * that touch) and Euler characteristic (2 chi of the solid) of the shape
 * sampled on a grid of cells about h/4 across. */
/* Fills the empty components (6 neighbours) of fewer than SPECK_CELLS
 * cells that do not reach the border: single-cell voids, which the grid
 * samples no better than the marching does (the tip of a cavity that
 * narrows to a horn point comes out as such specks: the 1-horn cyclide's
 * at H/6 on a 2 % wall). */
enum { SPECK_CELLS = 2 };
static void fill_specks(uint8_t *occ, int32_t *lab, const int n[3])
{
    long total = (long)n[0] * n[1] * n[2];
    int32_t ne = label(occ, lab, n, 0, 0);
    long *size = calloc((size_t)ne + 1, sizeof *size);
    uint8_t *border = calloc((size_t)ne + 1, 1);
    for (long c = 0; c < total; c++) {
        if (lab[c] < 0)
            continue;
        int x = (int)(c % n[0]), y = (int)(c / n[0] % n[1]), z = (int)(c / ((long)n[0] * n[1]));
        size[lab[c]]++;
        border[lab[c]] |= x == 0 || y == 0 || z == 0 || x == n[0] - 1 || y == n[1] - 1 || z == n[2] - 1;
    }
    for (long c = 0; c < total; c++)
        if (lab[c] >= 0 && !border[lab[c]] && size[lab[c]] < SPECK_CELLS)
            occ[c] = 1;
    free(size);
    free(border);
}

static void voxel_topology(const shape *a, vec lo, vec hi, double cells, int specks, long *shells,
                           long *euler)
{
    double g = a->h / cells;
    int n[3];
    vec ext;
    for (;;) {
        lo = vsub(lo, (vec){2 * g, 2 * g, 2 * g});
        hi = vadd(hi, (vec){2 * g, 2 * g, 2 * g});
        ext = vsub(hi, lo);
        n[0] = (int)(ext.x / g) + 1, n[1] = (int)(ext.y / g) + 1, n[2] = (int)(ext.z / g) + 1;
        if ((double)n[0] * n[1] * n[2] <= 2.4e7)
            break;
        g *= 1.2;
    }
    long total = (long)n[0] * n[1] * n[2];
    uint8_t *occ = malloc((size_t)total);
    int32_t *ls = malloc((size_t)total * sizeof *ls), *le = malloc((size_t)total * sizeof *le);
    for (int z = 0; z < n[2]; z++)
        for (int y = 0; y < n[1]; y++)
            for (int x = 0; x < n[0]; x++) {
                vec p = {lo.x + (x + 0.5) * g, lo.y + (y + 0.5) * g, lo.z + (z + 0.5) * g};
                occ[((long)z * n[1] + y) * n[0] + x] = (uint8_t)inside(a, p);
            }
    if (specks)
        fill_specks(occ, le, n);
    int32_t ns = label(occ, ls, n, 1, 1), ne = label(occ, le, n, 0, 0);
    uint8_t *pair = calloc((size_t)ns * (size_t)ne + 1, 1);
    for (long c = 0; c < total; c++)
        for (int ax = 0; ax < 3; ax++) {
            long step = ax == 0 ? 1 : ax == 1 ? n[0] : (long)n[0] * n[1];
            int coord = (int)(ax == 0 ? c % n[0] : ax == 1 ? c / n[0] % n[1] : c / ((long)n[0] * n[1]));
            if (coord + 1 >= n[ax] || occ[c] == occ[c + step])
                continue;
            long sc = occ[c] ? c : c + step, ec = occ[c] ? c + step : c;
            pair[(size_t)ls[sc] * (size_t)ne + (size_t)le[ec]] = 1;
        }
    *shells = 0;
    for (size_t i = 0; i < (size_t)ns * (size_t)ne; i++)
        *shells += pair[i];
    *euler = 2 * cubical_euler(occ, n);
    free(pair);
    free(occ);
    free(ls);
    free(le);
}

/* ---- main ---------------------------------------------------------------- */

static uint64_t rng = 0x2545f4914f6cdd1dULL;
static double uniform(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) / 9007199254740992.0;
}

static int by_value(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* KEY: the largest deviation, KEY_p99: the 99th percentile. */
static void report(const char *key, double *v, size_t n)
{
    qsort(v, n, sizeof *v, by_value);
    printf("%s: %.6g\n%s_p99: %.6g\n", key, n ? v[n - 1] : 0, key, n ? v[(size_t)(0.99 * (n - 1))] : 0);
}

/* Shells and Euler characteristic of the points within h/2 of the surface
 * (sv, the dense mesh's nv vertices; surf its triangles), on two grids. */
static int topology_only(const tgrid *surf, const vec *sv, uint32_t nv, double h,
                         const long *expect)
{
    vec lo = sv[0], hi = sv[0];
    for (uint32_t i = 0; i < nv; i++) {
        lo = vmin(lo, sv[i]);
        hi = vmax(hi, sv[i]);
    }
    lo = vsub(lo, (vec){0.55 * h, 0.55 * h, 0.55 * h});
    hi = vadd(hi, (vec){0.55 * h, 0.55 * h, 0.55 * h});
    shape a = {surf, NULL, 0, NULL, 0, h, -1};
    long vs, ve, ws, we;
    voxel_topology(&a, lo, hi, 4, 1, &vs, &ve);
    ws = vs, we = ve;   /* with an expectation met, the finer grid is not needed */
    if (!expect || vs != expect[0] || ve != expect[1])
        voxel_topology(&a, lo, hi, 6, 1, &ws, &we);
    if (vs == ws && ve == we)
        printf("voxel_shells: %ld\nvoxel_euler: %ld\n", vs, ve);
    else
        printf("voxel_ambiguous: %ld %ld at h/4, %ld %ld at h/6\n", vs, ve, ws, we);
    return 0;
}

int main(int argc, char **argv)
{
    int topo = argc > 1 && !strcmp(argv[1], "--topology");
    if (topo) {
        argv++;
        argc--;
    }
    if (argc < (topo ? 4 : 5)) {
        fprintf(stderr, "usage: solidcheck SPEC THICKNESS SCALE FILE.stl [EXCLUDE [BALL]]\n"
                        "       solidcheck --topology SPEC THICKNESS SCALE [SHELLS EULER]\n");
        return 2;
    }
    double h = atof(argv[2]), scale = atof(argv[3]), excl = argc > 5 ? atof(argv[5]) : 2;
    double ball = argc > 6 ? atof(argv[6]) : -1;     /* < 0: the exact offset */
    tg_diag d = {0};
    tg_job *job = tg_job_from_file(argv[1], NULL, 0, &d);
    tg_mesh_options mo = {.tolerance_abs = h / 250 / scale, .isotropic = 1};
    if (!job || tg_job_mesh(job, &mo, &d)) {
        fprintf(stderr, "%s\n", d.msg);
        return 1;
    }
    const tg_mesh *m = tg_job_get_mesh(job);
    vec *sv = malloc((size_t)m->nverts * sizeof *sv), *sing = malloc((size_t)m->nverts * sizeof *sing);
    uint32_t ns = 0;
    for (uint32_t i = 0; i < m->nverts; i++) {
        sv[i] = vmul((vec){m->pos[3 * i], m->pos[3 * i + 1], m->pos[3 * i + 2]}, scale);
        if (m->vflags[i] & TG_VERT_SINGULAR)
            sing[ns++] = sv[i];
    }
    tgrid surf, rim;
    tgrid_build(&surf, sv, m->nverts, m->tri, m->nfaces, h / 4);
    long expect[2] = {argc > 5 ? atol(argv[4]) : 0, argc > 5 ? atol(argv[5]) : 0};
    if (topo)
        return topology_only(&surf, sv, m->nverts, h, argc > 5 ? expect : NULL);
    uint32_t *rimt = NULL, nrim = ball >= 0 ? rim_segments(m->tri, m->nfaces, &rimt) : 0;
    if (nrim)
        tgrid_build(&rim, sv, m->nverts, rimt, nrim, h / 4);
    double skip = (ball > 0 ? ball : 0) + excl * h;   /* around singular points */

    solid s;
    if (read_stl(argv[4], &s)) {
        fprintf(stderr, "%s: not a binary STL\n", argv[4]);
        return 1;
    }
    long edges, bad, shells;
    stl_topology(&s, &edges, &bad, &shells);
    double vol = 0;
    vec lo = s.v[0], hi = s.v[0];
    for (uint32_t i = 0; i < s.nv; i++) {
        lo = vmin(lo, s.v[i]);
        hi = vmax(hi, s.v[i]);
    }
    for (uint32_t f = 0; f < s.nf; f++)
        vol += vdot(s.v[s.t[3 * f]], vcross(s.v[s.t[3 * f + 1]], s.v[s.t[3 * f + 2]])) / 6;
    printf("facets: %u\nvertices: %u\nedges: %ld\nbad_edges: %ld\nshells: %ld\neuler: %ld\n"
           "volume: %.6g\n", s.nf, s.nv, edges, bad, shells, (long)s.nv - edges + (long)s.nf, vol);

    /* Monte Carlo, stratified: one point in each cell of a 56^3 grid */
    lo = vsub(lo, (vec){0.05 * h, 0.05 * h, 0.05 * h});
    hi = vadd(hi, (vec){0.05 * h, 0.05 * h, 0.05 * h});
    const int N = 56;
    long in = 0, total = 0;
    vec ext = vsub(hi, lo);
    for (int k = 0; k < N; k++)
        for (int j = 0; j < N; j++)
            for (int i = 0; i < N; i++) {
                vec p = {lo.x + ext.x * (i + uniform()) / N, lo.y + ext.y * (j + uniform()) / N,
                         lo.z + ext.z * (k + uniform()) / N};
                if (ball >= 0) {
                    double dist = tgrid_dist(&surf, p, h / 2, 0);
                    in += (dist < h / 2 && !nearest_on_rim(&rim, nrim, p, dist, h, 0.01)) ||
                          near_singular(p, sing, ns, ball);
                } else {
                    in += tgrid_dist(&surf, p, h / 2, h / 2) < h / 2;
                }
                total++;
            }
    double box = ext.x * ext.y * ext.z, frac = (double)in / total;
    printf("volume_mc: %.6g\nvolume_mc_sigma: %.6g\n", frac * box,
           box * sqrt(frac * (1 - frac) / total));
    if (getenv("SOLIDCHECK_VOXELS") == NULL || atoi(getenv("SOLIDCHECK_VOXELS"))) {
        /* at two cell sizes: where a feature is about as thin as a cell
         * (a ball nearly tangent to a cavity's wall), they can disagree,
         * and then the sampled count is no reference */
        shape a = {&surf, &rim, nrim, sing, ns, h, ball};
        long vs, ve, ws, we;
        double cells = getenv("SOLIDCHECK_CELLS") ? atof(getenv("SOLIDCHECK_CELLS")) : 4;
        voxel_topology(&a, lo, hi, cells, 0, &vs, &ve);
        ws = vs, we = ve;   /* the finer grid only to confirm a disagreement */
        if (vs != shells || ve != (long)s.nv - edges + (long)s.nf)
            voxel_topology(&a, lo, hi, 1.5 * cells, 0, &ws, &we);
        if (vs == ws && ve == we)
            printf("voxel_shells: %ld\nvoxel_euler: %ld\n", vs, ve);
        else
            printf("voxel_ambiguous: %ld %ld at h/%g, %ld %ld at h/%g\n", vs, ve, cells, ws, we,
                   1.5 * cells);
    }

    /* the boundary against the exact offset */
    double *devs = malloc(4 * (size_t)(s.nf + 2 * m->nverts + 8) * sizeof *devs);
    size_t ndev = 0, nrimdev = 0;
    double worst = 0;
    vec worst_at = {0, 0, 0};
    double *rims = malloc(4 * (size_t)(s.nf + 8) * sizeof *rims);
    uint32_t step = getenv("SOLIDCHECK_ALL") ? 1 : s.nf / 12000 + 1;
    for (uint32_t f = 0; f < s.nf; f++) {
        vec a = s.v[s.t[3 * f]], b = s.v[s.t[3 * f + 1]], c = s.v[s.t[3 * f + 2]];
        vec pts[4] = {vmul(vadd(a, vadd(b, c)), 1.0 / 3), a, vmul(vadd(a, b), 0.5),
                      vmul(vadd(a, c), 0.5)};
        /* every face's centroid (a face off the offset is farthest off
         * there: the largest needs all of them), the others sampled */
        for (int q = 0; q < (f % step ? 1 : 4); q++) {
            double dist = tgrid_dist(&surf, pts[q], h, 0);
            if (near_singular(pts[q], sing, ns, skip))
                continue;
            if (ball >= 0 && dist < 0.45 * h) {
                /* on a wall: how far from the exact wall (the normal lines
                 * of the exact rim) it stands */
                rims[nrimdev++] = wall_gap(tg_job_surface(job), m, rimt, nrim, pts[q], scale) / h;
            } else if (!(ball >= 0 && nearest_on_rim(&rim, nrim, pts[q], dist, h, 0.05))) {
                devs[ndev] = fabs(dist - h / 2) / h;
                if (ndev == 0 || devs[ndev] > worst)
                    worst = devs[ndev], worst_at = pts[q];
                ndev++;
            }
        }
    }
    report("dev_out", devs, ndev);
    if (ndev)
        printf("dev_out_at: %g %g %g\n", worst_at.x, worst_at.y, worst_at.z);
    if (ball >= 0)
        report("rim_inset", rims, nrimdev);

    tgrid bnd;
    tgrid_build(&bnd, s.v, s.nv, s.t, s.nf, h / 4);
    printf("self_intersections: %ld\n", self_intersections(&s, &bnd));
    ndev = 0;
    step = getenv("SOLIDCHECK_ALL") ? 1 : m->nverts / 12000 + 1;
    for (uint32_t i = 0; i < m->nverts; i += step) {
        vec n = {m->vnormal[3 * i], m->vnormal[3 * i + 1], m->vnormal[3 * i + 2]};
        if (vdot(n, n) < 0.5 || near_singular(sv[i], sing, ns, skip))
            continue;
        for (int side = -1; side <= 1; side += 2) {
            vec p = vadd(sv[i], vmul(n, side * h / 2));
            if (tgrid_dist(&surf, p, h / 2, 0) < h / 2 * (1 - 1e-3))
                continue;   /* inside another sheet's reach */
            devs[ndev] = tgrid_dist(&bnd, p, h, 0) / h;
            if (ndev == 0 || devs[ndev] > worst)
                worst = devs[ndev], worst_at = p;
            ndev++;
        }
    }
    report("dev_in", devs, ndev);
    if (ndev)
        printf("dev_in_at: %g %g %g\n", worst_at.x, worst_at.y, worst_at.z);
    tg_job_free(job);
    return 0;
}
