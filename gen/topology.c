/* topology.c - counts and measures of a mesh, from its face list alone. */
#include "topology.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static int cmp_edge(const void *pa, const void *pb)
{
    const tg_edge_use *a = pa, *b = pb;
    if (a->lo != b->lo) return a->lo < b->lo ? -1 : 1;
    if (a->hi != b->hi) return a->hi < b->hi ? -1 : 1;
    if (a->face != b->face) return a->face < b->face ? -1 : 1;
    return a->corner < b->corner ? -1 : a->corner > b->corner;
}

tg_edge_use *tg_mesh_sorted_edges(const tg_mesh *m)
{
    size_t n = (size_t)m->nfaces * 3;
    tg_edge_use *e = malloc((n ? n : 1) * sizeof *e);
    if (!e)
        return NULL;
    for (uint32_t f = 0; f < m->nfaces; f++)
        for (uint32_t k = 0; k < 3; k++) {
            uint32_t a = m->tri[3 * f + k], b = m->tri[3 * f + (k + 1) % 3];
            tg_edge_use *u = &e[3 * (size_t)f + k];
            u->lo = a < b ? a : b;
            u->hi = a < b ? b : a;
            u->face = f;
            u->corner = k;
        }
    qsort(e, n, sizeof *e, cmp_edge);
    return e;
}

static void measures(const tg_mesh *m, tg_topology *t)
{
    t->area = 0;
    t->volume = 0;
    for (int k = 0; k < 3; k++) {
        t->bbox[k] = m->nverts ? INFINITY : 0;
        t->bbox[k + 3] = m->nverts ? -INFINITY : 0;
    }
    for (uint32_t v = 0; v < m->nverts; v++)
        for (int k = 0; k < 3; k++) {
            t->bbox[k] = fmin(t->bbox[k], m->pos[3 * v + k]);
            t->bbox[k + 3] = fmax(t->bbox[k + 3], m->pos[3 * v + k]);
        }
    for (uint32_t f = 0; f < m->nfaces; f++) {
        const uint32_t *v = m->tri + 3 * f;
        const double *a = m->pos + 3 * v[0], *b = m->pos + 3 * v[1], *c = m->pos + 3 * v[2];
        double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        double e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                       e1[0] * e2[1] - e1[1] * e2[0]};
        double ar = 0.5 * sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        t->area += ar;
        if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2] || !(ar > 0))
            t->degenerate_faces++;
        t->volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                      a[2] * (b[0] * c[1] - b[1] * c[0])) / 6;
    }
}

/* Union-find over faces, with parity: par[f] says whether face f must be
 * flipped relative to its root to agree with its neighbours. */
static uint32_t find(uint32_t *up, uint8_t *par, uint32_t f, uint8_t *p)
{
    uint8_t acc = 0;
    uint32_t r = f;
    while (up[r] != r) {
        acc ^= par[r];
        r = up[r];
    }
    /* path compression keeping parities */
    uint8_t rest = acc;
    while (up[f] != f) {
        uint32_t next = up[f];
        uint8_t pf = par[f];
        up[f] = r;
        par[f] = rest;
        rest ^= pf;
        f = next;
    }
    *p = acc;
    return r;
}

static void orientation(const tg_mesh *m, const tg_edge_use *h, size_t n, tg_topology *t)
{
    uint32_t *up = malloc((m->nfaces ? m->nfaces : 1) * sizeof *up);
    uint8_t *par = calloc(m->nfaces ? m->nfaces : 1, 1);
    t->orientable = t->oriented = 1;
    if (!up || !par) {
        t->orientable = t->oriented = -1;
        goto done;
    }
    for (uint32_t f = 0; f < m->nfaces; f++)
        up[f] = f;
    for (size_t i = 0; i + 1 < n; i++) {
        if (h[i].lo != h[i + 1].lo || h[i].hi != h[i + 1].hi)
            continue;
        /* Two faces sharing an edge agree when they run it in opposite
         * directions; flip = 1 when they run it the same way. */
        uint8_t flipneed = tg_edge_forward(m, &h[i]) == tg_edge_forward(m, &h[i + 1]);
        if (flipneed)
            t->oriented = 0;
        uint8_t pa, pb;
        uint32_t ra = find(up, par, h[i].face, &pa), rb = find(up, par, h[i + 1].face, &pb);
        if (ra == rb) {
            if ((pa ^ pb) != flipneed)
                t->orientable = 0;
        } else {
            up[rb] = ra;
            par[rb] = pa ^ pb ^ flipneed;
        }
    }
    if (!t->orientable)
        t->oriented = 0;
done:
    free(up);
    free(par);
}

int tg_mesh_topology(const tg_mesh *m, tg_topology *t)
{
    memset(t, 0, sizeof *t);
    t->vertices = m->nverts;
    t->faces = m->nfaces;
    tg_edge_use *h = tg_mesh_sorted_edges(m);
    if (!h)
        return -1;
    size_t n = (size_t)m->nfaces * 3;
    uint8_t *used = calloc(m->nverts ? m->nverts : 1, 1);
    if (!used) {
        free(h);
        return -1;
    }
    t->manifold_edges = 1;
    for (size_t i = 0; i < n;) {
        size_t j = i + 1;
        while (j < n && h[j].lo == h[i].lo && h[j].hi == h[i].hi)
            j++;
        t->edges++;
        if (j - i == 1)
            t->boundary_components = -1; /* counted below */
        if (j - i > 2)
            t->manifold_edges = 0;
        used[h[i].lo] = used[h[i].hi] = 1;
        i = j;
    }
    for (uint32_t v = 0; v < m->nverts; v++)
        t->unused_vertices += !used[v];
    t->euler = (long)t->vertices - (long)t->edges + (long)t->faces;
    t->closed = t->boundary_components == 0;
    orientation(m, h, n, t);
    measures(m, t);
    free(used);
    free(h);
    if (!t->closed) {
        uint32_t *loops, *starts;
        int k = tg_mesh_boundary_loops(m, &loops, &starts);
        t->boundary_components = k;
        if (k >= 0) {
            free(loops);
            free(starts);
        }
    }
    return t->orientable < 0 ? -1 : 0;
}

/* Boundary edges (used by one face), directed as their face runs them. */
static int boundary_edges(const tg_mesh *m, uint32_t **from, uint32_t **to, uint32_t *count)
{
    tg_edge_use *h = tg_mesh_sorted_edges(m);
    size_t n = (size_t)m->nfaces * 3;
    *count = 0;
    *from = malloc((n ? n : 1) * sizeof **from);
    *to = malloc((n ? n : 1) * sizeof **to);
    if (!h || !*from || !*to) {
        free(h);
        return -1;
    }
    for (size_t i = 0; i < n;) {
        size_t j = i + 1;
        while (j < n && h[j].lo == h[i].lo && h[j].hi == h[i].hi)
            j++;
        if (j - i == 1) {
            int fwd = tg_edge_forward(m, &h[i]);
            (*from)[*count] = fwd ? h[i].lo : h[i].hi;
            (*to)[*count] = fwd ? h[i].hi : h[i].lo;
            (*count)++;
        }
        i = j;
    }
    free(h);
    return 0;
}

int tg_mesh_boundary_loops(const tg_mesh *m, uint32_t **loops, uint32_t **starts)
{
    uint32_t *from = NULL, *to = NULL, ne = 0;
    int nloops = -1;
    uint32_t *next = NULL;  /* next[v]: boundary edge leaving v, or UINT32_MAX */
    uint8_t *done = NULL;
    *loops = *starts = NULL;
    if (boundary_edges(m, &from, &to, &ne))
        goto out;
    next = malloc((m->nverts ? m->nverts : 1) * sizeof *next);
    done = calloc(ne ? ne : 1, 1);
    *loops = malloc((ne ? ne : 1) * sizeof **loops);
    *starts = malloc((ne + 1) * sizeof **starts);
    if (!next || !done || !*loops || !*starts)
        goto out;
    for (uint32_t v = 0; v < m->nverts; v++)
        next[v] = UINT32_MAX;
    for (uint32_t e = 0; e < ne; e++) {
        if (next[from[e]] != UINT32_MAX)
            goto out; /* two boundary edges leave one vertex: not simple loops */
        next[from[e]] = e;
    }
    uint32_t len = 0;
    nloops = 0;
    for (uint32_t e0 = 0; e0 < ne; e0++) {
        if (done[e0])
            continue;
        (*starts)[nloops++] = len;
        for (uint32_t e = e0; !done[e];) {
            done[e] = 1;
            (*loops)[len++] = from[e];
            e = next[to[e]];
            if (e == UINT32_MAX) {
                nloops = -1;
                goto out;
            }
        }
    }
    (*starts)[nloops] = len;
out:
    free(from);
    free(to);
    free(next);
    free(done);
    if (nloops < 0) {
        free(*loops);
        free(*starts);
        *loops = *starts = NULL;
    }
    return nloops;
}
