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
 *   dev_out                      max over points of FILE (vertices, edge
 *                                midpoints, centroids) of |dist - h/2| / h
 *   dev_in                       max over points of the exact offsets
 *                                (p +- h/2 n at the dense mesh's vertices,
 *                                where no other sheet is nearer) of their
 *                                distance to FILE's facets / h
 * each also as KEY_p99, the 99th percentile; both leave out points within EXCLUDE * h (default 2) of a
 * singular point of the surface (a vertex the mesh flags singular). */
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

/* Distance from p to the nearest triangle within r; r when there is none.
 * With stop > 0, returns as soon as one is nearer than stop. */
static double tgrid_dist(const tgrid *g, vec p, double r, double stop)
{
    int l[3], h[3];
    cell_range(g, vsub(p, (vec){r, r, r}), vadd(p, (vec){r, r, r}), l, h);
    double best = r;
    for (int k = l[2]; k <= h[2]; k++)
        for (int j = l[1]; j <= h[1]; j++)
            for (int i = l[0]; i <= h[0]; i++) {
                long c = cell_of(g, i, j, k);
                for (uint32_t q = g->start[c]; q < g->start[c + 1]; q++) {
                    const uint32_t *t = &g->t[3 * g->list[q]];
                    double d = tri_dist(p, g->v[t[0]], g->v[t[1]], g->v[t[2]]);
                    if (d < best) {
                        best = d;
                        if (best < stop)
                            return best;
                    }
                }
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

/* ---- main ---------------------------------------------------------------- */

static uint64_t rng = 0x2545f4914f6cdd1dULL;
static double uniform(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) / 9007199254740992.0;
}

static int near_singular(vec p, const vec *sing, uint32_t ns, double r)
{
    for (uint32_t i = 0; i < ns; i++) {
        vec d = vsub(p, sing[i]);
        if (vdot(d, d) < r * r)
            return 1;
    }
    return 0;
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

int main(int argc, char **argv)
{
    if (argc < 5) {
        fprintf(stderr, "usage: solidcheck SPEC THICKNESS SCALE FILE.stl [EXCLUDE]\n");
        return 2;
    }
    double h = atof(argv[2]), scale = atof(argv[3]), excl = argc > 5 ? atof(argv[5]) : 2;
    tg_diag d = {0};
    tg_job *job = tg_job_from_file(argv[1], NULL, 0, &d);
    tg_mesh_options mo = {.tolerance_abs = h / 250 / scale};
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
    tgrid surf;
    tgrid_build(&surf, sv, m->nverts, m->tri, m->nfaces, h / 4);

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
                in += tgrid_dist(&surf, p, h / 2, h / 2) < h / 2;
                total++;
            }
    double box = ext.x * ext.y * ext.z, frac = (double)in / total;
    printf("volume_mc: %.6g\nvolume_mc_sigma: %.6g\n", frac * box,
           box * sqrt(frac * (1 - frac) / total));

    /* the boundary against the exact offset */
    double *devs = malloc(4 * (size_t)(s.nf + 2 * m->nverts + 8) * sizeof *devs);
    size_t ndev = 0;
    uint32_t step = s.nf / 12000 + 1;
    for (uint32_t f = 0; f < s.nf; f += step) {
        vec a = s.v[s.t[3 * f]], b = s.v[s.t[3 * f + 1]], c = s.v[s.t[3 * f + 2]];
        vec pts[4] = {a, vmul(vadd(a, b), 0.5), vmul(vadd(a, c), 0.5),
                      vmul(vadd(a, vadd(b, c)), 1.0 / 3)};
        for (int q = 0; q < 4; q++) {
            double dist = tgrid_dist(&surf, pts[q], h, 0);
            if (!near_singular(pts[q], sing, ns, excl * h))
                devs[ndev++] = fabs(dist - h / 2) / h;
        }
    }
    report("dev_out", devs, ndev);

    tgrid bnd;
    tgrid_build(&bnd, s.v, s.nv, s.t, s.nf, h / 4);
    printf("self_intersections: %ld\n", self_intersections(&s, &bnd));
    ndev = 0;
    step = m->nverts / 12000 + 1;
    for (uint32_t i = 0; i < m->nverts; i += step) {
        vec n = {m->vnormal[3 * i], m->vnormal[3 * i + 1], m->vnormal[3 * i + 2]};
        if (vdot(n, n) < 0.5 || near_singular(sv[i], sing, ns, excl * h))
            continue;
        for (int side = -1; side <= 1; side += 2) {
            vec p = vadd(sv[i], vmul(n, side * h / 2));
            if (tgrid_dist(&surf, p, h / 2, 0) < h / 2 * (1 - 1e-3))
                continue;   /* inside another sheet's reach */
            devs[ndev++] = tgrid_dist(&bnd, p, h, 0) / h;
        }
    }
    report("dev_in", devs, ndev);
    tg_job_free(job);
    return 0;
}
