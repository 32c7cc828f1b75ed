/* thickening.c - the topology of the thickened surface (the points within
 * h/2 of it) at every thickness h at once, and the first h at which it
 * changes (toricgen.h, tg_thickening_compute).
 *
 * The thickened surface at h is the sublevel set {d <= h/2} of the
 * distance d to the surface.  Its topology changes only where h/2 passes
 * a critical value of d - a point whose nearest surface points surround
 * it, such as the centre of a cavity or the middle of a hole - so the
 * first such value above zero is the limit.  It is found on a grid: d at
 * every grid point (exact near the surface, carried outward by the
 * nearest points of the neighbours), then one sweep over the points in
 * the order of d, which gives the Betti numbers of the grid's sublevel
 * complex for every threshold:
 *   - the complex K_t holds every grid cell (point, edge, square, cube)
 *     whose corners all have d <= t;
 *   - b0 (parts) by a union-find over the points in rising d, joined along
 *     grid edges;
 *   - b2 (cavities) by a union-find over the points in falling d, joined
 *     across every cube they share (the complement of K_t is connected
 *     that way), with one node for the outside that the grid's border
 *     points join: moving outward from the bounding box only increases d,
 *     so a border point of the complement reaches infinity;
 *   - the Euler characteristic from the cells, each counted at its last
 *     corner; b1 = b0 + b2 - chi, since K_t lies in space (b3 = 0).
 * Below about a grid cell the complex samples the surface too coarsely to
 * be trusted, so the topology is read at REF_CELLS cells and the limit is
 * the first threshold above that where it changes and does not come back
 * within AFTER_CELLS (first_change).  The printable unions' balls
 * (tg_thickening_balls) are one more field on the same grid, the smaller
 * of the distance to the surface and to each ball, swept alike per level;
 * a larger ball than the smallest, one more: the distance to the nearest
 * centre outside the thickened surface, swept over the ball's radius.
 * Both sweeps are deterministic: the points sort by value, ties by index. */
#include "diag.h"
#include "geom.h"
#include "toricgen.h"
#include "unionfind.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

/* The most grid points per point aimed at that the bounding box's shape
 * may ask for (a flat patch needs more along its plane). */
enum { MAX_POINTS_PER_TARGET = 3 };

/* The finest cell per bounding-box diagonal, and the chord error of the
 * surface mesh the distances are measured to, per cell. */
#define MAX_CELLS_PER_DIAGONAL 400.0

/* The sizes (bounding-box diagonals) whose squared distances, kept as
 * floats, stay normal numbers down to a thousandth of a cell. */
#define MIN_SIZE 1e-13
#define MAX_SIZE 1e18
#define MESH_ERROR_PER_CELL 0.05

/* Where the sampled topology is read (in cells of distance), and below
 * which distance a change counts as unresolved by the grid. */
#define REF_CELLS 1.5
#define RESOLVED_CELLS 3.0
#define AFTER_CELLS 2.0

typedef struct {
    int32_t n[3];
    size_t count;
    double origin[3], cell;
    float *dist;            /* distance to the mesh, per point */
    float *near;            /* 3 per point: the nearest mesh point found */
} grid;

static size_t point_index(const grid *g, int32_t i, int32_t j, int32_t k)
{
    return (size_t)i + (size_t)g->n[0] * ((size_t)j + (size_t)g->n[1] * (size_t)k);
}

/* The grid over the box lo..hi grown by two cells: about target points,
 * never more than MAX_POINTS_PER_TARGET times that.  -1 when memory runs
 * out, -2 when its diagonal is outside [MIN_SIZE, MAX_SIZE]. */
static int grid_init(grid *g, const double lo[3], const double hi[3], size_t target)
{
    double e[3] = {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
    double diag = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    if (!(diag >= MIN_SIZE && diag <= MAX_SIZE))
        return -2;          /* squared distances would leave float's range */
    double c = fmax(diag / MAX_CELLS_PER_DIAGONAL,
                    cbrt(fmax(e[0], 0) * fmax(e[1], 0) * fmax(e[2], 0) / (double)target));
    for (;; c *= 1.1) {
        size_t count = 1;
        for (int a = 0; a < 3; a++) {
            g->n[a] = (int32_t)ceil(e[a] / c) + 5;
            g->origin[a] = lo[a] + 0.5 * (e[a] - c * (g->n[a] - 1));
            count *= (size_t)g->n[a];
        }
        if (count <= MAX_POINTS_PER_TARGET * target) {
            g->count = count;
            break;
        }
    }
    g->cell = c;
    g->dist = malloc(g->count * sizeof *g->dist);
    g->near = malloc(3 * g->count * sizeof *g->near);
    if (!g->dist || !g->near)
        return -1;
    for (size_t p = 0; p < g->count; p++)
        g->dist[p] = INFINITY;
    return 0;
}

static void grid_point(const grid *g, int32_t i, int32_t j, int32_t k, double x[3])
{
    x[0] = g->origin[0] + g->cell * i;
    x[1] = g->origin[1] + g->cell * j;
    x[2] = g->origin[2] + g->cell * k;
}

/* Exact squared distances at the points within a cell of each triangle's
 * box (dist holds squares until distance_grid takes their roots). */
static void seed(grid *g, const tg_mesh *m)
{
    for (uint32_t f = 0; f < m->nfaces; f++) {
        const double *p[3];
        int32_t lo[3], hi[3];
        for (int c = 0; c < 3; c++)
            p[c] = &m->pos[3 * (size_t)m->tri[3 * (size_t)f + c]];
        for (int a = 0; a < 3; a++) {
            double mn = fmin(p[0][a], fmin(p[1][a], p[2][a])) - g->cell - g->origin[a];
            double mx = fmax(p[0][a], fmax(p[1][a], p[2][a])) + g->cell - g->origin[a];
            lo[a] = (int32_t)fmax(0, floor(mn / g->cell));
            hi[a] = (int32_t)fmin(g->n[a] - 1, ceil(mx / g->cell));
        }
        for (int32_t k = lo[2]; k <= hi[2]; k++)
            for (int32_t j = lo[1]; j <= hi[1]; j++)
                for (int32_t i = lo[0]; i <= hi[0]; i++) {
                    double x[3], q[3];
                    grid_point(g, i, j, k, x);
                    double d = tg_closest_on_tri(x, p[0], p[1], p[2], q);
                    size_t at = point_index(g, i, j, k);
                    if (d < g->dist[at]) {
                        g->dist[at] = (float)d;
                        for (int a = 0; a < 3; a++)
                            g->near[3 * at + a] = (float)q[a];
                    }
                }
    }
}

/* One raster pass (dir +1 or -1) offering each point its 13 already
 * visited neighbours' nearest points. */
static void propagate(grid *g, int dir)
{
    int32_t n0 = g->n[0], n1 = g->n[1], n2 = g->n[2];
    for (int32_t s2 = 0; s2 < n2; s2++)
        for (int32_t s1 = 0; s1 < n1; s1++)
            for (int32_t s0 = 0; s0 < n0; s0++) {
                int32_t i = dir > 0 ? s0 : n0 - 1 - s0, j = dir > 0 ? s1 : n1 - 1 - s1,
                        k = dir > 0 ? s2 : n2 - 1 - s2;
                size_t at = point_index(g, i, j, k);
                double x[3];
                grid_point(g, i, j, k, x);
                for (int o = 0; o < 13; o++) {
                    /* the offsets before (0,0,0) in z-major order, times dir */
                    int dk = o < 9 ? -1 : 0, dj = o < 9 ? o / 3 - 1 : (o < 12 ? -1 : 0);
                    int di = o < 9 ? o % 3 - 1 : (o < 12 ? o - 10 : -1);
                    int32_t a = i + dir * di, b = j + dir * dj, c = k + dir * dk;
                    if (a < 0 || b < 0 || c < 0 || a >= n0 || b >= n1 || c >= n2)
                        continue;
                    size_t from = point_index(g, a, b, c);
                    if (!isfinite(g->dist[from]))
                        continue;
                    const float *q = &g->near[3 * from];
                    double v[3] = {x[0] - q[0], x[1] - q[1], x[2] - q[2]};
                    double d = dot3(v, v);
                    if (d < g->dist[at]) {
                        g->dist[at] = (float)d;
                        memcpy(&g->near[3 * at], q, 3 * sizeof *q);
                    }
                }
            }
}

/* order: the points by rising value (ties by index), rank its inverse; a
 * stable radix sort on the float bits (non-negative, so they sort as
 * integers).  -1 when memory runs out. */
static int sort_points(const grid *g, const float *value, uint32_t *order, uint32_t *rank)
{
    uint32_t *count = calloc(65536, sizeof *count);
    if (!count)
        return -1;
    for (size_t p = 0; p < g->count; p++) {
        uint32_t key;
        memcpy(&key, &value[p], sizeof key);
        rank[p] = key;      /* the key, for now */
    }
    for (int pass = 0; pass < 2; pass++) {
        int shift = 16 * pass;
        memset(count, 0, 65536 * sizeof *count);
        for (size_t p = 0; p < g->count; p++)
            count[(rank[p] >> shift) & 0xffff]++;
        uint32_t sum = 0;
        for (uint32_t b = 0; b < 65536; b++) {
            uint32_t c = count[b];
            count[b] = sum;
            sum += c;
        }
        /* pass 0 scatters points by index; pass 1 the order of pass 0 */
        uint32_t *src = pass ? order : NULL, *tmp = NULL;
        if (pass) {
            tmp = malloc(g->count * sizeof *tmp);
            if (!tmp) {
                free(count);
                return -1;
            }
            memcpy(tmp, order, g->count * sizeof *tmp);
            src = tmp;
        }
        for (size_t s = 0; s < g->count; s++) {
            uint32_t p = src ? src[s] : (uint32_t)s;
            order[count[(rank[p] >> shift) & 0xffff]++] = p;
        }
        free(tmp);
    }
    for (size_t r = 0; r < g->count; r++)
        rank[order[r]] = (uint32_t)r;
    free(count);
    return 0;
}

static uint32_t max2(uint32_t a, uint32_t b) { return a > b ? a : b; }

/* Adds to dchi the cells spanned by corner 0 of the cube of ranks r and a
 * subset of its axes (bit a of corner c: a step along axis a), each at its
 * last corner, +1 for even dimension and -1 for odd; axes lists which of
 * the three axes stay inside the grid. */
static void cube_cells(const uint32_t r[8], int axes, int8_t *dchi)
{
    if (axes == 7) {        /* inside: all 8 cells, the maxima shared */
        uint32_t e1 = max2(r[0], r[1]), e2 = max2(r[0], r[2]), e4 = max2(r[0], r[4]);
        uint32_t s3 = max2(e1, max2(r[2], r[3])), s5 = max2(e1, max2(r[4], r[5]));
        uint32_t s6 = max2(e2, max2(r[4], r[6]));
        uint32_t c7 = max2(max2(s3, s5), max2(r[6], r[7]));
        dchi[r[0]]++;
        dchi[e1]--, dchi[e2]--, dchi[e4]--;
        dchi[s3]++, dchi[s5]++, dchi[s6]++;
        dchi[c7]--;
        return;
    }
    for (int cell = 0; cell < 8; cell++) {
        if (cell & ~axes)
            continue;
        uint32_t last = 0;
        for (int c = 0; c < 8; c++)
            if ((c & ~cell) == 0)
                last = max2(last, r[c]);
        int dim = (cell & 1) + (cell >> 1 & 1) + (cell >> 2);
        dchi[last] = (int8_t)(dchi[last] + (dim % 2 ? -1 : 1));
    }
}

/* dchi[r]: the cells (point, edges, squares, cube with that lowest corner)
 * whose last corner is the point of rank r, signed by dimension. */
static void euler_steps(const grid *g, const uint32_t *rank, int8_t *dchi)
{
    for (int32_t k = 0; k < g->n[2]; k++)
        for (int32_t j = 0; j < g->n[1]; j++)
            for (int32_t i = 0; i < g->n[0]; i++) {
                int axes = (i + 1 < g->n[0]) | (j + 1 < g->n[1]) << 1 | (k + 1 < g->n[2]) << 2;
                uint32_t r[8] = {0};
                for (int c = 0; c < 8; c++)
                    if ((c & ~axes) == 0)
                        r[c] = rank[point_index(g, i + (c & 1), j + (c >> 1 & 1), k + (c >> 2))];
                cube_cells(r, axes, dchi);
            }
}

/* Joins the set of root *rp with q's set; 1 when they were apart.  The
 * smaller root stays (tg_uf_join's rule), *rp follows it. */
static int join_root(uint32_t *up, uint32_t *rp, uint32_t q)
{
    uint32_t rq = tg_uf_root(up, q);
    if (rq == *rp)
        return 0;
    if (rq < *rp) {
        up[*rp] = rq;
        *rp = rq;
    } else {
        up[rq] = *rp;
    }
    return 1;
}

/* db0[r]: how adding the point of rank r (rising) changes the number of
 * parts of K; joined along grid edges. */
static void part_steps(const grid *g, const uint32_t *order, const uint32_t *rank, uint32_t *up,
                       int8_t *db0)
{
    tg_uf_init(up, (uint32_t)g->count);
    size_t stride[3] = {1, (size_t)g->n[0], (size_t)g->n[0] * g->n[1]};
    for (size_t r = 0; r < g->count; r++) {
        uint32_t p = order[r];
        int32_t c[3] = {(int32_t)(p % g->n[0]), (int32_t)(p / g->n[0] % g->n[1]),
                        (int32_t)(p / stride[2])};
        uint32_t rp = p;
        int delta = 1;
        for (int a = 0; a < 3; a++)
            for (int s = -1; s <= 1; s += 2) {
                if (c[a] + s < 0 || c[a] + s >= g->n[a])
                    continue;
                uint32_t q = (uint32_t)(s > 0 ? p + stride[a] : p - stride[a]);
                if (rank[q] < r)
                    delta -= join_root(up, &rp, q);
            }
        db0[r] = (int8_t)delta;
    }
}

/* db2[r]: how adding the point of rank r to the complement (falling
 * rank) changes its number of bounded components; joined across cubes,
 * the border joined to the outside (node count). */
static void cavity_steps(const grid *g, const uint32_t *order, const uint32_t *rank,
                         uint32_t *up, int8_t *db2)
{
    uint32_t outside = (uint32_t)g->count;
    tg_uf_init(up, outside + 1);
    ptrdiff_t step[27];
    for (int o = 0; o < 27; o++)
        step[o] = (o % 3 - 1) + (ptrdiff_t)g->n[0] * ((o / 3 % 3 - 1) + (ptrdiff_t)g->n[1] * (o / 9 - 1));
    for (size_t r = g->count; r-- > 0;) {
        uint32_t p = order[r], rp = p;
        int32_t c[3] = {(int32_t)(p % g->n[0]), (int32_t)(p / g->n[0] % g->n[1]),
                        (int32_t)(p / ((size_t)g->n[0] * g->n[1]))};
        int delta = 1, border = 0;
        for (int a = 0; a < 3; a++)
            border |= c[a] == 0 || c[a] == g->n[a] - 1;
        for (int o = 0; o < 27; o++) {
            if (o == 13 || (border && (c[0] + o % 3 - 1 < 0 || c[0] + o % 3 - 1 >= g->n[0] ||
                                       c[1] + o / 3 % 3 - 1 < 0 || c[1] + o / 3 % 3 - 1 >= g->n[1] ||
                                       c[2] + o / 9 - 1 < 0 || c[2] + o / 9 - 1 >= g->n[2])))
                continue;
            uint32_t q = (uint32_t)((ptrdiff_t)p + step[o]);
            if (rank[q] > r)
                delta -= join_root(up, &rp, q);
        }
        if (border)
            delta -= join_root(up, &rp, outside);
        db2[r] = (int8_t)delta;
    }
}

/* What the change from b to after does to the solid, in words. */
static const char *change_words(const long b[3], const long after[3])
{
    if (after[2] < b[2])
        return "a cavity fills";
    if (after[0] < b[0])
        return "separate parts merge";
    if (after[1] < b[1])
        return "a hole closes";
    if (after[2] > b[2])
        return "a new cavity closes off";
    return "a new loop forms";
}

/* The points in the order of a field and how each changes the Betti
 * numbers of the sublevel complex. */
typedef struct {
    const float *value;     /* per point, >= 0 */
    uint32_t *order;        /* the points by rising value */
    int8_t *steps;          /* per rank: chi, then b0, then b2 changes (count each) */
} sweep;

static void sweep_free(sweep *sw)
{
    free(sw->order);
    free(sw->steps);
}

static int sweep_build(const grid *g, const float *value, sweep *sw)
{
    uint32_t *rank = malloc(g->count * sizeof *rank);
    uint32_t *up = malloc((g->count + 1) * sizeof *up);
    sw->value = value;
    sw->order = malloc(g->count * sizeof *sw->order);
    sw->steps = calloc(3 * g->count, 1);
    int rc = -1;
    if (sw->order && rank && up && sw->steps && sort_points(g, value, sw->order, rank) == 0) {
        euler_steps(g, rank, sw->steps);
        part_steps(g, sw->order, rank, up, sw->steps + g->count);
        cavity_steps(g, sw->order, rank, up, sw->steps + 2 * g->count);
        rc = 0;
    }
    free(rank);
    free(up);
    if (rc)
        sweep_free(sw);
    return rc;
}

/* Walks the thresholds in rising order: after each tie group (value at),
 * b holds the Betti numbers of the complex of the points <= at. */
typedef struct {
    const grid *g;
    const sweep *sw;
    size_t k;               /* points taken */
    long b[3], chi;
    double at;
} walk;

static int walk_next(walk *w)
{
    const grid *g = w->g;
    const sweep *sw = w->sw;
    if (w->k == g->count)
        return 0;
    do {
        size_t r = w->k++;
        w->chi += sw->steps[r];
        w->b[0] += sw->steps[g->count + r];
        w->b[2] -= sw->steps[2 * g->count + r];
        w->at = sw->value[sw->order[r]];
    } while (w->k < g->count && sw->value[sw->order[w->k]] == w->at);
    w->b[1] = w->b[0] + w->b[2] - w->chi;
    return 1;
}

static int same_betti(const long a[3], const long b[3])
{
    return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

/* The Betti numbers of the complex of the points with value <= t. */
static void betti_at(const grid *g, const sweep *sw, double t, long b[3])
{
    walk w = {g, sw, 0, {0, 0, 0}, 0, 0};
    memset(b, 0, 3 * sizeof *b);
    while (w.k < g->count && sw->value[sw->order[w.k]] <= t && walk_next(&w))
        memcpy(b, w.b, 3 * sizeof *b);
}

/* The first threshold >= from whose Betti numbers differ from ref, or
 * HUGE_VAL; after gets the first numbers after it that hold for
 * AFTER_CELLS.  A change that comes back to ref and stays there that long
 * is the grid's, not the shape's, and is passed over: the thin tip of a
 * cavity that narrows to a singular point breaks off as a speck of a cell
 * or two and fills at once.  Right at a real change the grid can show
 * passing states (a thin cavity is punctured and breaks up before it
 * fills), hence the wait for numbers that hold. */
static double first_change(const grid *g, const sweep *sw, double from, const long ref[3],
                           long after[3])
{
    walk w = {g, sw, 0, {0, 0, 0}, 0, 0};
    double change = HUGE_VAL, since = 0;
    long cur[3] = {0, 0, 0};
    while (walk_next(&w)) {
        if (isinf(change)) {
            if (w.at >= from && !same_betti(w.b, ref)) {
                change = since = w.at;
                memcpy(cur, w.b, sizeof cur);
            }
            continue;
        }
        if (!same_betti(w.b, cur)) {
            memcpy(cur, w.b, sizeof cur);
            since = w.at;
        }
        if (w.at >= since + AFTER_CELLS * g->cell) {
            if (!same_betti(cur, ref))
                break;
            change = HUGE_VAL;      /* undone: look on */
        }
    }
    memcpy(after, isinf(change) ? w.b : cur, sizeof cur);
    return change;
}

/* The surface's own sweep: its topology at REF_CELLS and the first change. */
static void read_surface(const grid *g, const sweep *sw, tg_thickening *t)
{
    long ref[3], after[3];
    betti_at(g, sw, REF_CELLS * g->cell, ref);
    double at = first_change(g, sw, REF_CELLS * g->cell, ref, after);
    t->limit = 2 * at;
    t->resolved = isinf(at) || at >= RESOLVED_CELLS * g->cell;
    t->change = isinf(at) ? NULL : change_words(ref, after);
    for (int a = 0; a < 3; a++)
        t->after[a] = isinf(at) ? 0 : (uint32_t)after[a];
    t->parts = (uint32_t)ref[0];
    t->holes = (uint32_t)ref[1];
    t->cavities = (uint32_t)ref[2];
    t->shells = t->parts + t->cavities;
    t->euler = 2 * (ref[0] - ref[1] + ref[2]);
    t->cell = g->cell;
}

/* The distance from x to the nearest of the balls' centres (HUGE_VAL
 * when there are none). */
static double nearest_centre(const tg_thickening_balls *bl, const double x[3])
{
    double v = HUGE_VAL;
    for (uint32_t b = 0; b < bl->nballs; b++)
        v = fmin(v, dist3(x, &bl->centre[3 * (size_t)b]));
    return v;
}

/* The distance to the union of the balls of radius reach at the centres
 * and the surface, clamped at 0 (inside a ball). */
static void union_field(const grid *g, const tg_thickening_balls *bl, double reach, float *f)
{
    for (int32_t k = 0; k < g->n[2]; k++)
        for (int32_t j = 0; j < g->n[1]; j++)
            for (int32_t i = 0; i < g->n[0]; i++) {
                size_t p = point_index(g, i, j, k);
                double x[3];
                grid_point(g, i, j, k, x);
                f[p] = (float)fmax(fmin(g->dist[p], nearest_centre(bl, x) - reach), 0);
            }
}

/* The ball radius from which the union of the thickened surface at h and
 * balls of that radius at the centres has other Betti numbers than ref,
 * by one sweep over the radius: the field is 0 within h/2 of the surface,
 * elsewhere the distance to the nearest centre.  One cell less than the
 * sampled change, which is known to about a cell; HUGE_VAL when there is
 * none; -1 when memory runs out. */
static double ball_max_at(const grid *g, const tg_thickening_balls *bl, double h,
                          const long ref[3], float *f)
{
    for (int32_t k = 0; k < g->n[2]; k++)
        for (int32_t j = 0; j < g->n[1]; j++)
            for (int32_t i = 0; i < g->n[0]; i++) {
                size_t p = point_index(g, i, j, k);
                double x[3];
                grid_point(g, i, j, k, x);
                f[p] = g->dist[p] <= h / 2 ? 0 : (float)nearest_centre(bl, x);
            }
    sweep sw;
    if (sweep_build(g, f, &sw))
        return -1;
    long after[3];
    double at = first_change(g, &sw, 0, ref, after);
    sweep_free(&sw);
    return fmax(0, at - g->cell);
}

/* Each level's first thickness (in its range, below the surface's limit)
 * at which the union with its balls changes the surface's topology; then
 * the largest ball, at the thickest any level is used at. */
static int read_balls(const grid *g, const tg_thickening *t, const tg_thickening_balls *bl)
{
    long ref[3] = {t->parts, t->holes, t->cavities}, b[3], after[3];
    float *f = malloc(g->count * sizeof *f);
    if (!f)
        return -1;
    double top = 0; /* the thickest any level is used at */
    for (int l = 0; l < bl->nlevels; l++) {
        double lo = bl->lo[l], hi = fmin(bl->hi[l], t->limit);
        bl->first[l] = bl->hi[l];
        if (!(lo < hi))
            continue;       /* past the surface's own limit */
        sweep sw;
        union_field(g, bl, bl->reach[l], f);
        if (sweep_build(g, f, &sw)) {
            free(f);
            return -1;
        }
        double from = fmax(lo / 2, REF_CELLS * g->cell);
        betti_at(g, &sw, from, b);
        double at = same_betti(b, ref) ? first_change(g, &sw, from, ref, after) : from;
        if (2 * at < hi)
            bl->first[l] = fmax(lo, 2 * at);
        sweep_free(&sw);
        if (bl->first[l] > lo)
            top = fmax(top, fmin(hi, bl->first[l]));
    }
    if (bl->ball_max) {
        /* one sweep, at that thickness or the thinnest the grid resolves
         * (REF_CELLS), whichever is thicker: a thicker wall leaves the
         * balls less room, so the bound holds for the thinner levels */
        double r = HUGE_VAL, resolved = 2 * REF_CELLS * g->cell;
        if (top > 0 && (r = ball_max_at(g, bl, resolved < t->limit ? fmax(top, resolved) : top,
                                        ref, f)) < 0) {
            free(f);
            return -1;
        }
        for (int l = 0; l < bl->nlevels; l++) /* past the limit: no bound */
            bl->ball_max[l] = bl->lo[l] < fmin(bl->hi[l], t->limit) ? r : HUGE_VAL;
    }
    free(f);
    return 0;
}

/* The distance grid of s: exact near a fine mesh, carried outward. */
static int distance_grid(const tg_surface *s, size_t target, grid *g, tg_diag *d)
{
    tg_mesh_options coarse = {.tolerance = 1e-2};
    tg_mesh *m = tg_mesh_build(s, &coarse, d);
    if (!m)
        return -1;
    if (m->projective) {
        tg_diag_plain(d, "%s meets infinity: it has no bounded thickening", tg_surface_name(s));
        tg_mesh_free(m);
        return -1;
    }
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (size_t i = 0; i < 3 * (size_t)m->nverts; i++) {
        lo[i % 3] = fmin(lo[i % 3], m->pos[i]);
        hi[i % 3] = fmax(hi[i % 3], m->pos[i]);
    }
    tg_mesh_free(m);
    int rc = grid_init(g, lo, hi, target);
    if (rc == -2)
        tg_diag_plain(d, "%s: the thickening limit is computed for sizes (bounding-box "
                         "diagonals) from %g to %g", tg_surface_name(s), MIN_SIZE, MAX_SIZE);
    if (rc)
        return -1;
    tg_mesh_options fine = {.tolerance_abs = MESH_ERROR_PER_CELL * g->cell, .isotropic = 1};
    if (!(m = tg_mesh_build(s, &fine, d)))
        return -1;
    seed(g, m);
    tg_mesh_free(m);
    for (int pass = 0; pass < 2; pass++) {
        propagate(g, 1);
        propagate(g, -1);
    }
    free(g->near);
    g->near = NULL;
    for (size_t p = 0; p < g->count; p++)
        g->dist[p] = sqrtf(g->dist[p]);
    return 0;
}

int tg_thickening_compute(const tg_surface *s, const tg_thickening_balls *balls,
                          uint32_t points, tg_thickening *t, tg_diag *d)
{
    memset(t, 0, sizeof *t);
    grid g = {0};
    sweep sw;
    size_t target = points ? (points < 1000 ? 1000 : points) : TG_THICKENING_POINTS;
    int rc = distance_grid(s, target, &g, d);
    if (rc == 0 && (rc = sweep_build(&g, g.dist, &sw)) == 0) {
        read_surface(&g, &sw, t);
        sweep_free(&sw);
        if (balls)
            rc = read_balls(&g, t, balls);
    }
    if (rc)
        tg_diag_plain(d, "out of memory");   /* unless a stage said why first */
    free(g.dist);
    free(g.near);
    return rc;
}
