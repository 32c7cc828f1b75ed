/* thickness.c - how thick a shell may be: the curvature limit from the
 * exact surface and the flip limit from the mesh (see shell.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "bigmem.h"
#include "offset.h"
#include "shell.h"
#include "geom.h"
#include "stats.h"
#include "toric.h"

/* ---- validity limits ---------------------------------------------------- */

double tg_shell_flip_limit(const tg_shell *sh, const tg_mesh *m)
{
    double lim = HUGE_VAL;
    for (uint32_t f = 0; f < sh->nsheet; f++) {
        const uint32_t *t = &sh->tri[3 * (size_t)f];
        double p[3][3], a[3][3];
        for (int k = 0; k < 3; k++) {
            memcpy(p[k], &m->pos[3 * (size_t)(t[k] % sh->nverts)], sizeof p[k]);
            memcpy(a[k], &sh->dir[3 * (size_t)t[k]], sizeof a[k]);
        }
        double r = tg_offset_flip(p, a);
        if (r < lim)
            lim = r;
    }
    return lim;
}

/* The quantity whose maximum limits the thickness, from the principal
 * curvatures k1, k2 at a point: the largest |k| for sheets on both sides,
 * the largest k against the outward normal for a hollow shell.  sign
 * orients the surface normal. */
static double bend_of(double k1, double k2, double sign, int hollow)
{
    if (hollow) {
        k1 *= sign;
        k2 *= sign;
        return k1 > k2 ? k1 : k2;
    }
    return fabs(k1) > fabs(k2) ? fabs(k1) : fabs(k2);
}

/* bend_of at domain point q; 0 when the curvature does not exist there. */
static int bend(const tg_surface *s, const double q[2], int chart, double sign,
                int hollow, double *out)
{
    double k1, k2;
    if (!tg_surface_curvatures_c(s, q, chart, &k1, &k2))
        return 0;
    *out = bend_of(k1, k2, sign, hollow);
    return 1;
}

/* How close the search may come to a row that is one point (a pole):
 * there p_q1 vanishes and the curvature formula divides its rounding
 * errors by the squared distance, so nearer than this the values are
 * noise.  At 1e-4 of the range the error is ~1e-8, and a smooth pole's
 * curvature differs from its limit by the square of the distance. */
static const double POLE_MARGIN = 1e-4;

/* Whether q lies in the surface's domain (angles wrapped into it), keeping
 * POLE_MARGIN away from collapsed rows. */
static int in_domain(const tg_surface *s, double q[2])
{
    for (int i = 0; i < 2; i++) {
        const tg_param *p = &s->param[i];
        double len = p->hi - p->lo, lo = p->lo, hi = p->hi;
        if (p->periodic && len > 0) {
            q[i] = p->lo + fmod(fmod(q[i] - p->lo, len) + len, len);
            continue;
        }
        if (i == 0 && !s->standard) {
            if (tg_surface_edge(s, lo) == TG_EDGE_POINT)
                lo += POLE_MARGIN * len;
            if (tg_surface_edge(s, hi) == TG_EDGE_POINT)
                hi -= POLE_MARGIN * len;
        }
        if (q[i] < lo || q[i] > hi)
            return 0;
    }
    if (s->standard) {
        const tg_polygon *g = &s->poly;
        for (int i = 0; i < g->n; i++) {
            tg_lpt a = g->v[i], b = g->v[(i + 1) % g->n];
            double c = (double)(b.x - a.x) * (q[1] - a.y) -
                       (double)(b.y - a.y) * (q[0] - a.x);
            if (c < 0)
                return 0;
        }
    }
    return 1;
}

/* Pattern search for a local maximum of bend() from q0 (value v0) with
 * initial steps h0[2]; returns the maximum found. */
static double refine(const tg_surface *s, const double q0[2], int chart, double v0,
                     const double h0[2], double sign, int hollow)
{
    static const int dirs[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1},
                                   {1, 1}, {-1, -1}, {1, -1}, {-1, 1}};
    double q[2] = {q0[0], q0[1]}, h[2] = {h0[0], h0[1]}, best = v0;
    for (int iter = 0; iter < 2000 && (h[0] > 1e-13 || h[1] > 1e-13); iter++) {
        int moved = 0;
        for (int k = 0; k < 8 && !moved; k++) {
            double t[2] = {q[0] + dirs[k][0] * h[0], q[1] + dirs[k][1] * h[1]}, v;
            if (in_domain(s, t) && bend(s, t, chart, sign, hollow, &v) && v > best) {
                best = v;
                q[0] = t[0];
                q[1] = t[1];
                moved = 1;
            }
        }
        if (!moved) {
            h[0] *= 0.5;
            h[1] *= 0.5;
        }
    }
    return best;
}

/* The bend of one ruling through a smooth pole at angle phi: its normal
 * curvature, oriented by sign (hollow), or its size. */
static double ruling_bend(const tg_surface *s, double q0, double phi, const double n[3],
                          double sign, int hollow)
{
    double q[2] = {q0, phi}, k;
    if (!tg_surface_ruling_curvature(s, q, n, &k))
        return 0;
    return hollow ? sign * k : fabs(k);
}

/* The largest bend at a smooth pole (a collapsed vertex with one normal):
 * the rulings q1 = const through it point in every tangent direction, so
 * their normal curvatures, maximized over the angle (samples, then golden
 * section), give the largest principal curvature there - which the
 * surface's own formula cannot, as p_q1 vanishes at the pole. */
static double pole_bend(const tg_surface *s, const tg_mesh *m, uint32_t v, const double *u,
                        int hollow)
{
    enum { SAMPLES = 256 };
    const double *n = &m->vnormal[3 * (size_t)v];
    if (!(norm3(n) > 0.5))
        return 0;
    double sign = dot3(n, &u[3 * (size_t)v]) >= 0 ? 1 : -1, q0 = m->vparam[2 * (size_t)v];
    const tg_param *p = &s->param[1];
    double step = (p->hi - p->lo) / SAMPLES, best = -HUGE_VAL, at = p->lo;
    for (int k = 0; k < SAMPLES; k++) {
        double phi = p->lo + (k + 0.5) * step, b = ruling_bend(s, q0, phi, n, sign, hollow);
        if (b > best)
            best = b, at = phi;
    }
    double a = at - step, c = at + step, g = 0.5 * (sqrt(5.0) - 1);
    for (int it = 0; it < 80 && c - a > 1e-13; it++) {
        double x1 = c - g * (c - a), x2 = a + g * (c - a);
        if (ruling_bend(s, q0, x1, n, sign, hollow) > ruling_bend(s, q0, x2, n, sign, hollow))
            c = x2;
        else
            a = x1;
    }
    return fmax(best, ruling_bend(s, q0, 0.5 * (a + c), n, sign, hollow));
}

enum { TG_REFINE_SEEDS = 16 };

typedef struct {
    uint32_t v;
    int chart;
    double value, sign;
} seed;

/* Keeps the n best seeds (n <= TG_REFINE_SEEDS), sorted descending. */
static int add_seed(seed *s, int n, seed x)
{
    int i;
    if (n == TG_REFINE_SEEDS && !(x.value > s[n - 1].value))
        return n;
    if (n < TG_REFINE_SEEDS)
        n++;
    for (i = n - 1; i > 0 && s[i - 1].value < x.value; i--)
        s[i] = s[i - 1];
    s[i] = x;
    return n;
}

/* Largest bend over the mesh vertices and, on surfaces without singular
 * vertices, refined on the exact surface from the best vertices.  u: an
 * outward (or just consistent) direction per vertex, to orient the exact
 * normal. */
static double max_bend(const tg_surface *s, const tg_mesh *m, const int res[2],
                       const double *u, int hollow, int refine_it)
{
    seed seeds[TG_REFINE_SEEDS];
    double best = 0, h[2];
    int ns = 0;
    for (uint32_t v = 0; v < m->nverts; v++) {
        double n[3], k1, k2;
        seed x;
        const double *q = &m->vparam[2 * (size_t)v];
        int chart = m->vchart ? m->vchart[v] : 0;
        if ((m->vflags[v] & TG_VERT_SINGULAR)) 
            continue;
        if (m->vflags[v] & TG_VERT_COLLAPSED) {
            best = fmax(best, pole_bend(s, m, v, u, hollow));
            continue;
        }
        /* one evaluation for the curvatures and the normal that orients
         * them: this loop runs at every vertex */
        if (!tg_surface_curvatures_n(s, q, chart, &k1, &k2, n))
            continue;
        x.v = v;
        x.chart = chart;
        x.sign = dot3(n, &u[3 * (size_t)v]) >= 0 ? 1 : -1;
        x.value = bend_of(k1, k2, x.sign, hollow);
        if (x.value > best)
            best = x.value;
        ns = add_seed(seeds, ns, x);
    }
    if (!refine_it)
        return best;
    for (int i = 0; i < 2; i++) {
        double len = s->param[i].hi - s->param[i].lo;
        int r = res[i] > 0 ? res[i] : s->res[i] > 0 ? s->res[i] : 64;
        h[i] = (len > 0 ? len : 1) / r;
    }
    for (int i = 0; i < ns; i++) {
        double b = refine(s, &m->vparam[2 * (size_t)seeds[i].v], seeds[i].chart, seeds[i].value,
                          h, seeds[i].sign, hollow);
        if (b > best)
            best = b;
    }
    return best;
}

/* Size of the mesh's bounding box: the limit of a flat, unbending sheet. */
static double extent(const tg_topology *t)
{
    double ext = 0;
    for (int k = 0; k < 3; k++)
        if (t->bbox[3 + k] - t->bbox[k] > ext)
            ext = t->bbox[3 + k] - t->bbox[k];
    return ext;
}

/* tg_thickness_limits; refine_it: search the exact surface beyond the
 * vertices where the surface has no singular vertex. */
static int limits(const tg_surface *s, const tg_mesh *m, const tg_topology *t,
                  const tg_shell *sh, int refine_it, tg_thickness *th)
{
    double *u, b;
    int hollow;

    memset(th, 0, sizeof *th);
    tg_stage_ran(TG_STAGE_THICKNESS);
    th->kind = TG_SHELL_DISPLAY;
    if (!m || !sh)
        return -1;
    th->kind = sh->kind;
    th->why = sh->why;
    th->mesh_dependent = t->singular_vertices > 0;
    /* a direction on the (v,+) side of each vertex, outward for HOLLOW */
    u = tg_big_alloc((size_t)m->nverts * 3 * sizeof *u);   /* huge pages: bigmem.h */
    if (!u)
        return -1;
    for (uint32_t v = 0; v < m->nverts; v++)
        for (int k = 0; k < 3; k++)
            u[3 * (size_t)v + (size_t)k] = -sh->dir[3 * ((size_t)m->nverts + v) + (size_t)k];
    hollow = sh->kind == TG_SHELL_HOLLOW;
    b = max_bend(s, m, m->res, u, hollow, refine_it && !th->mesh_dependent);
    th->curvature = b > 0 ? (hollow ? 1 : 2) / b : HUGE_VAL;
    th->flip = tg_shell_flip_limit(sh, m);
    th->limit = th->flip < th->curvature ? th->flip : th->curvature;
    if (!isfinite(th->limit))
        th->limit = extent(t);     /* a plane: nothing bends */
    tg_big_free(u);
    return 0;
}

int tg_thickness_limits(const tg_surface *s, const tg_mesh *m, const tg_topology *t,
                        const tg_shell *sh, tg_thickness *th)
{
    return limits(s, m, t, sh, 1, th);
}

int tg_thickness_limits_sampled(const tg_surface *s, const tg_mesh *m, const tg_topology *t,
                                const tg_shell *sh, tg_thickness *th)
{
    return limits(s, m, t, sh, 0, th);
}
