/* topology.c - counts and measures of a mesh, from its face list and edge
 * adjacency alone: it checks the builder rather than trusting it.  The
 * arrays as large as the mesh are tg_big_alloc'ed: huge pages, so filling
 * them does not fault once per 4 KiB. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "bigmem.h"
#include "geom.h"
#include "stats.h"
#include "toricgen.h"

static void measures(const tg_mesh *m, tg_topology *t)
{
    t->area = 0;
    t->volume = 0;
    for (int k = 0; k < 3; k++) {
        t->bbox[k] = m->nverts ? INFINITY : 0;
        t->bbox[k + 3] = m->nverts ? -INFINITY : 0;
    }
    for (uint32_t v = 0; v < m->nverts; v++) {
        for (int k = 0; k < 3; k++) {
            t->bbox[k] = tg_fmin(t->bbox[k], m->pos[3 * v + k]);
            t->bbox[k + 3] = tg_fmax(t->bbox[k + 3], m->pos[3 * v + k]);
        }
        t->singular_vertices += m->vflags && (m->vflags[v] & TG_VERT_SINGULAR);
    }
    for (uint32_t f = 0; f < m->nfaces; f++) {
        const uint32_t *v = m->tri + 3 * f;
        const double *a = m->pos + 3 * v[0], *b = m->pos + 3 * v[1], *c = m->pos + 3 * v[2];
        double ar = tri_area(a, b, c);
        t->area += ar;
        if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2] || !(ar > 0))
            t->degenerate_faces++;
        t->volume += tri_volume(a, b, c);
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

static int orientation(const tg_mesh *m, const tg_adjacency *a, tg_topology *t)
{
    uint32_t *up = tg_big_alloc((m->nfaces ? m->nfaces : 1) * sizeof *up);
    uint8_t *par = tg_big_alloc(m->nfaces ? m->nfaces : 1);
    t->orientable = t->oriented = 1;
    if (!up || !par) {
        tg_big_free(up);
        tg_big_free(par);
        return -1;
    }
    for (uint32_t f = 0; f < m->nfaces; f++)
        up[f] = f;
    const tg_edge_use *h = a->use;
    for (size_t i = 0; i + 1 < a->nuses; i++) {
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
    tg_big_free(up);
    tg_big_free(par);
    return 0;
}

static uint32_t uf_root(uint32_t *parent, uint32_t x)
{
    while (parent[x] != x) {
        parent[x] = parent[parent[x]];
        x = parent[x];
    }
    return x;
}

static void uf_union(uint32_t *parent, uint32_t a, uint32_t b)
{
    a = uf_root(parent, a);
    b = uf_root(parent, b);
    if (a != b)
        parent[a < b ? b : a] = a < b ? a : b;
}

/* Corner of face f at vertex v (f contains v). */
static uint32_t corner_at(const tg_mesh *m, uint32_t f, uint32_t v)
{
    for (uint32_t k = 0; k < 3; k++)
        if (m->tri[3 * f + k] == v)
            return 3 * f + k;
    return 3 * f;
}

/* Whether the corners at each vertex form one edge-connected fan.  A vertex
 * with two fans is a point where the surface touches itself (the horn
 * points of a whole horn cyclide).  Returns 1 yes, 0 no, -1 no memory. */
static int one_fan_per_vertex(const tg_mesh *m, const tg_adjacency *a)
{
    size_t n = a->nuses;
    uint32_t *parent = tg_big_alloc((n ? n : 1) * sizeof *parent);
    uint32_t *root = tg_big_alloc((m->nverts ? m->nverts : 1) * sizeof *root);
    int ok = 1;
    if (!parent || !root) {
        tg_big_free(parent);
        tg_big_free(root);
        return -1;
    }
    for (size_t i = 0; i < n; i++)
        parent[i] = (uint32_t)i;
    for (uint32_t e = 0; e < a->nedges; e++) {
        if (tg_edge_faces(a, e) != 2)
            continue;
        const tg_edge_use *u = &a->use[a->first[e]];
        uint32_t f = u[0].face, g = u[1].face;
        uf_union(parent, corner_at(m, f, u->lo), corner_at(m, g, u->lo));
        uf_union(parent, corner_at(m, f, u->hi), corner_at(m, g, u->hi));
    }
    for (uint32_t v = 0; v < m->nverts; v++)
        root[v] = UINT32_MAX;
    for (size_t c = 0; c < n && ok; c++) {
        uint32_t v = m->tri[c], r = uf_root(parent, (uint32_t)c);
        if (root[v] == UINT32_MAX)
            root[v] = r;
        else if (root[v] != r)
            ok = 0;
    }
    tg_big_free(parent);
    tg_big_free(root);
    return ok;
}

/* The number of boundary curves: components of the boundary edges, each
 * vertex on two of them, whatever direction the faces give them (on a
 * one-sided surface they need not agree); -1 when the boundary is not
 * simple curves, -2 when memory runs out. */
static int boundary_curves(const tg_mesh *m, const tg_adjacency *a)
{
    uint32_t nv = m->nverts ? m->nverts : 1;
    uint32_t *nb = malloc(2 * (size_t)nv * sizeof *nb);
    uint8_t *deg = calloc(nv, 1), *seen = calloc(nv, 1);
    int curves = -2;
    if (!nb || !deg || !seen)
        goto out;
    curves = -1;
    for (uint32_t e = 0; e < a->nedges; e++) {
        if (tg_edge_faces(a, e) != 1)
            continue;
        const tg_edge_use *u = &a->use[a->first[e]];
        uint32_t ends[2] = {u->lo, u->hi};
        for (int k = 0; k < 2; k++) {
            if (deg[ends[k]] == 2)
                goto out;   /* a vertex on more than two boundary edges */
            nb[2 * (size_t)ends[k] + deg[ends[k]]++] = ends[1 - k];
        }
    }
    curves = 0;
    for (uint32_t v = 0; v < m->nverts; v++) {
        if (!deg[v] || seen[v])
            continue;
        if (deg[v] != 2) {
            curves = -1;
            goto out;
        }
        curves++;
        /* walk the curve: from each vertex to the neighbour not yet seen */
        for (uint32_t x = v; !seen[x];) {
            seen[x] = 1;
            uint32_t p = nb[2 * (size_t)x], q = nb[2 * (size_t)x + 1];
            if (deg[p] != 2 || deg[q] != 2) {
                curves = -1;
                goto out;
            }
            x = !seen[p] ? p : q;
        }
    }
out:
    free(nb);
    free(deg);
    free(seen);
    return curves;
}

int tg_topology_compute(const tg_mesh *m, const tg_adjacency *a, tg_topology *t)
{
    memset(t, 0, sizeof *t);
    tg_stage_ran(TG_STAGE_TOPOLOGY);
    t->vertices = m->nverts;
    t->faces = m->nfaces;
    t->edges = a->nedges;
    uint8_t *used = tg_big_alloc(m->nverts ? m->nverts : 1);
    if (!used)
        return -1;
    t->manifold_edges = 1;
    int boundary = 0;
    for (uint32_t e = 0; e < a->nedges; e++) {
        uint32_t k = tg_edge_faces(a, e);
        const tg_edge_use *u = &a->use[a->first[e]];
        boundary |= k == 1;
        if (k > 2)
            t->manifold_edges = 0;
        used[u->lo] = used[u->hi] = 1;
    }
    for (uint32_t v = 0; v < m->nverts; v++)
        t->unused_vertices += !used[v];
    tg_big_free(used);
    t->euler = (long)t->vertices - (long)t->edges + (long)t->faces;
    t->closed = !boundary;
    int fans = one_fan_per_vertex(m, a);
    if (fans < 0 || orientation(m, a, t))
        return -1;
    t->manifold_fans = t->manifold_edges && fans;
    measures(m, t);
    if (!t->closed && (t->boundary_components = boundary_curves(m, a)) == -2)
        return -1;
    return 0;
}

int tg_boundary_loops(const tg_mesh *m, const tg_adjacency *a, uint32_t **loops,
                      uint32_t **starts)
{
    uint32_t ne = 0;
    int nloops = -1;
    uint32_t *from = malloc(((size_t)a->nedges + 1) * sizeof *from);
    uint32_t *to = malloc(((size_t)a->nedges + 1) * sizeof *to);
    uint32_t *next = malloc((m->nverts ? m->nverts : 1) * sizeof *next);
    uint8_t *done = NULL;
    *loops = *starts = NULL;
    if (!from || !to || !next)
        goto out;
    /* boundary edges (one face), directed as their face runs them */
    for (uint32_t e = 0; e < a->nedges; e++) {
        const tg_edge_use *u = &a->use[a->first[e]];
        if (tg_edge_faces(a, e) != 1)
            continue;
        int fwd = tg_edge_forward(m, u);
        from[ne] = fwd ? u->lo : u->hi;
        to[ne] = fwd ? u->hi : u->lo;
        ne++;
    }
    done = calloc(ne ? ne : 1, 1);
    *loops = malloc((ne ? ne : 1) * sizeof **loops);
    *starts = malloc((ne + 1) * sizeof **starts);
    if (!done || !*loops || !*starts)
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
