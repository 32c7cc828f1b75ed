/* decimate.c - see decimate.h. */
#include "decimate.h"

#include "bigmem.h"
#include "geom.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* A face that a collapse moves may turn by at most this (cosine). */
#define MIN_TURN_COS 0.5

typedef struct {
    double q[10];   /* a2 ab ac ad b2 bc bd c2 cd d2 of sum (a x + b y + c z + d)^2 */
} quadric;

typedef struct {
    uint32_t *f;            /* faces around a vertex */
    uint32_t n, cap;
} fan;

/* Every vertex is in a heap keyed by its cheapest collapse into a
 * neighbour (least first, ties by vertex number); a vertex without one
 * within the error, or whose collapses all fail the checks, waits outside
 * until its neighbourhood changes. */
typedef struct {
    const double *pos;
    uint32_t *tri;
    uint8_t *dead;          /* per face */
    fan *fans;              /* per vertex; n == 0: removed */
    quadric *q;
    double *key;            /* per vertex: cost of its cheapest collapse */
    uint32_t *where;        /* per vertex: its place in heap, or UINT32_MAX */
    uint32_t *heap, nheap;
    double maxcost;
    const uint8_t *fixed;   /* per vertex, or NULL: in no collapse */
} dec;

static void plane_quadric(const double a[3], const double b[3], const double c[3], quadric *q)
{
    double n[3];
    tri_normal(a, b, c, n);
    double d = -dot3(n, a), v[4] = {n[0], n[1], n[2], d};
    int k = 0;
    for (int i = 0; i < 4; i++)
        for (int j = i; j < 4; j++)
            q->q[k++] = v[i] * v[j];
}

/* The error of collapsing from into to: (Q_from + Q_to)(p_to). */
static double cost_of(const dec *s, uint32_t from, uint32_t to)
{
    const double *a = s->q[from].q, *b = s->q[to].q, *p = &s->pos[3 * (size_t)to];
    double q[10], x = p[0], y = p[1], z = p[2];
    for (int i = 0; i < 10; i++)
        q[i] = a[i] + b[i];
    return fmax(0, q[0] * x * x + 2 * q[1] * x * y + 2 * q[2] * x * z + 2 * q[3] * x +
                       q[4] * y * y + 2 * q[5] * y * z + 2 * q[6] * y + q[7] * z * z +
                       2 * q[8] * z + q[9]);
}

/* ---- the heap ------------------------------------------------------------ */

static int before(const dec *s, uint32_t a, uint32_t b)
{
    return s->key[a] != s->key[b] ? s->key[a] < s->key[b] : a < b;
}

static void place(dec *s, uint32_t i, uint32_t v)
{
    s->heap[i] = v;
    s->where[v] = i;
}

static void sift(dec *s, uint32_t i)
{
    uint32_t v = s->heap[i];
    while (i > 0 && before(s, v, s->heap[(i - 1) / 2])) {
        place(s, i, s->heap[(i - 1) / 2]);
        i = (i - 1) / 2;
    }
    for (;;) {
        uint32_t c = 2 * i + 1;
        if (c >= s->nheap)
            break;
        if (c + 1 < s->nheap && before(s, s->heap[c + 1], s->heap[c]))
            c++;
        if (!before(s, s->heap[c], v))
            break;
        place(s, i, s->heap[c]);
        i = c;
    }
    place(s, i, v);
}

static void heap_remove(dec *s, uint32_t v)
{
    uint32_t i = s->where[v];
    if (i == UINT32_MAX)
        return;
    s->where[v] = UINT32_MAX;
    uint32_t last = s->heap[--s->nheap];
    if (last != v) {
        place(s, i, last);
        sift(s, i);
    }
}

/* Puts v in the heap at its key, or out of it when it has none. */
static void heap_set(dec *s, uint32_t v, double key)
{
    if (!(key <= s->maxcost)) {
        heap_remove(s, v);
        return;
    }
    s->key[v] = key;
    if (s->where[v] == UINT32_MAX)
        place(s, s->nheap++, v);
    sift(s, s->where[v]);
}

/* ---- fans ---------------------------------------------------------------- */

static int fan_add(fan *a, uint32_t f)
{
    if (a->n == a->cap) {
        uint32_t cap = a->cap ? 2 * a->cap : 8;
        uint32_t *p = realloc(a->f, cap * sizeof *p);
        if (!p)
            return -1;
        a->f = p;
        a->cap = cap;
    }
    a->f[a->n++] = f;
    return 0;
}

static void fan_remove(fan *a, uint32_t f)
{
    for (uint32_t i = 0; i < a->n; i++)
        if (a->f[i] == f) {
            a->f[i] = a->f[--a->n];
            return;
        }
}

/* The distinct neighbours of v, at most cap (more: returns cap + 1). */
static uint32_t neighbours(const dec *s, uint32_t v, uint32_t *out, uint32_t cap)
{
    uint32_t n = 0;
    const fan *a = &s->fans[v];
    for (uint32_t i = 0; i < a->n; i++)
        for (int k = 0; k < 3; k++) {
            uint32_t w = s->tri[3 * (size_t)a->f[i] + k], j = 0;
            while (j < n && out[j] != w)
                j++;
            if (w == v || j < n)
                continue;
            if (n == cap)
                return cap + 1;
            out[n++] = w;
        }
    return n;
}

static int has_vertex(const uint32_t *t, uint32_t v)
{
    return t[0] == v || t[1] == v || t[2] == v;
}

enum { MAX_FAN = 64 };

/* Whether collapsing from into to keeps the mesh a manifold and its faces
 * unfolded (nf: the a neighbours of from, as neighbours gives them). */
static int can_collapse(const dec *s, uint32_t from, const uint32_t *nf, uint32_t a, uint32_t to)
{
    uint32_t nt[MAX_FAN], shared = 0, both = 0;
    uint32_t b = neighbours(s, to, nt, MAX_FAN);
    if (a > MAX_FAN || b > MAX_FAN || a < 3)
        return 0;
    for (uint32_t i = 0; i < a; i++)
        for (uint32_t j = 0; j < b; j++)
            shared += nf[i] == nt[j];
    const fan *ff = &s->fans[from];
    for (uint32_t i = 0; i < ff->n; i++) {
        const uint32_t *t = &s->tri[3 * (size_t)ff->f[i]];
        if (has_vertex(t, to)) {
            both++;
            /* the third vertex loses a neighbour */
            uint32_t w = t[0] != from && t[0] != to ? t[0] : t[1] != from && t[1] != to ? t[1] : t[2];
            uint32_t tmp[MAX_FAN];
            if (neighbours(s, w, tmp, MAX_FAN) <= 3)
                return 0;
            continue;
        }
        double p[3][3], before_n[3], after_n[3];
        for (int k = 0; k < 3; k++)
            memcpy(p[k], &s->pos[3 * (size_t)t[k]], sizeof p[k]);
        tri_cross(p[0], p[1], p[2], before_n);
        for (int k = 0; k < 3; k++)
            if (t[k] == from)
                memcpy(p[k], &s->pos[3 * (size_t)to], sizeof p[k]);
        tri_cross(p[0], p[1], p[2], after_n);
        double lb = norm3(before_n), la = norm3(after_n);
        if (!(la > 1e-12 * lb) || dot3(before_n, after_n) < MIN_TURN_COS * la * lb)
            return 0;
    }
    return both == 2 && shared == 2 && b + a - 4 >= 3;
}

/* The cheapest collapse of v that passes the checks: its target, or
 * UINT32_MAX; *cost its error.  The checks run cheapest first and stop at
 * the first that passes. */
static uint32_t best_collapse(const dec *s, uint32_t v, double *cost)
{
    uint32_t nb[MAX_FAN + 1], n = neighbours(s, v, nb, MAX_FAN), m = 0;
    double c[MAX_FAN];
    uint32_t w[MAX_FAN];
    *cost = INFINITY;
    if (s->fixed && s->fixed[v])
        return UINT32_MAX;
    for (uint32_t i = 0; n <= MAX_FAN && i < n; i++) {
        if (s->fixed && s->fixed[nb[i]])
            continue;
        double ci = cost_of(s, v, nb[i]);
        if (!(ci <= s->maxcost))
            continue;
        uint32_t j = m++;
        while (j > 0 && (c[j - 1] > ci || (c[j - 1] == ci && w[j - 1] > nb[i]))) {
            c[j] = c[j - 1];
            w[j] = w[j - 1];
            j--;
        }
        c[j] = ci;
        w[j] = nb[i];
    }
    for (uint32_t i = 0; i < m; i++)
        if (can_collapse(s, v, nb, n, w[i])) {
            *cost = c[i];
            return w[i];
        }
    return UINT32_MAX;
}

static void requeue(dec *s, uint32_t v)
{
    double c;
    best_collapse(s, v, &c);
    heap_set(s, v, c);
}

/* Collapses from into to; requeues to and its neighbours. */
static int collapse(dec *s, uint32_t from, uint32_t to)
{
    fan *ff = &s->fans[from];
    for (uint32_t i = 0; i < ff->n; i++) {
        uint32_t f = ff->f[i], *t = &s->tri[3 * (size_t)f];
        if (has_vertex(t, to)) {
            s->dead[f] = 1;
            for (int k = 0; k < 3; k++)
                if (t[k] != from)
                    fan_remove(&s->fans[t[k]], f);
            continue;
        }
        for (int k = 0; k < 3; k++)
            if (t[k] == from)
                t[k] = to;
        if (fan_add(&s->fans[to], f))
            return -1;
    }
    free(ff->f);
    memset(ff, 0, sizeof *ff);
    heap_remove(s, from);
    for (int i = 0; i < 10; i++)
        s->q[to].q[i] += s->q[from].q[i];
    uint32_t nb[MAX_FAN + 1], n = neighbours(s, to, nb, MAX_FAN);
    requeue(s, to);
    for (uint32_t i = 0; n <= MAX_FAN && i < n; i++)
        requeue(s, nb[i]);
    return 0;
}

static int setup(dec *s, uint32_t nverts, uint32_t nfaces)
{
    size_t nv = nverts ? nverts : 1;
    s->dead = calloc(nfaces ? nfaces : 1, 1);
    s->fans = calloc(nv, sizeof *s->fans);
    s->q = calloc(nv, sizeof *s->q);
    s->key = calloc(nv, sizeof *s->key);
    s->where = malloc(nv * sizeof *s->where);
    s->heap = malloc(nv * sizeof *s->heap);
    if (!s->dead || !s->fans || !s->q || !s->key || !s->where || !s->heap)
        return -1;
    for (uint32_t v = 0; v < nverts; v++)
        s->where[v] = UINT32_MAX;
    for (uint32_t f = 0; f < nfaces; f++) {
        const uint32_t *t = &s->tri[3 * (size_t)f];
        quadric fq;
        plane_quadric(&s->pos[3 * (size_t)t[0]], &s->pos[3 * (size_t)t[1]],
                      &s->pos[3 * (size_t)t[2]], &fq);
        for (int k = 0; k < 3; k++) {
            if (fan_add(&s->fans[t[k]], f))
                return -1;
            for (int i = 0; i < 10; i++)
                s->q[t[k]].q[i] += fq.q[i];
        }
    }
    for (uint32_t v = 0; v < nverts; v++)
        if (s->fans[v].n)
            requeue(s, v);
    return 0;
}

static void teardown(dec *s, uint32_t nverts)
{
    for (uint32_t v = 0; s->fans && v < nverts; v++)
        free(s->fans[v].f);
    free(s->fans);
    free(s->dead);
    free(s->q);
    free(s->key);
    free(s->where);
    free(s->heap);
}

uint32_t tg_decimate(const double *pos, uint32_t nverts, uint32_t *tri, uint32_t nfaces,
                     double maxerr, const uint8_t *fixed)
{
    uint32_t *work = malloc(3 * (size_t)(nfaces ? nfaces : 1) * sizeof *work);
    dec s = {.pos = pos, .tri = work, .maxcost = maxerr * maxerr, .fixed = fixed};
    int rc = work ? 0 : -1;
    if (work && nfaces)
        memcpy(work, tri, 3 * (size_t)nfaces * sizeof *work);
    rc = rc ? rc : setup(&s, nverts, nfaces);
    while (!rc && s.nheap) {
        uint32_t v = s.heap[0];
        double c;
        uint32_t to = best_collapse(&s, v, &c);
        if (to == UINT32_MAX)
            heap_remove(&s, v);
        else if (c > s.key[v])
            heap_set(&s, v, c);     /* dearer now: wait its turn */
        else
            rc = collapse(&s, v, to);
    }
    uint32_t n = 0;
    if (!rc) {
        for (uint32_t f = 0; f < nfaces; f++)
            if (!s.dead[f]) {
                memcpy(&tri[3 * (size_t)n], &work[3 * (size_t)f], 3 * sizeof *tri);
                n++;
            }
    }
    teardown(&s, nverts);
    free(work);
    return rc ? UINT32_MAX : n;
}
