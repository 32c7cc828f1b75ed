/* adjacency.c - the edges of a mesh, found once: every edge use sorted by
 * (lo, hi, face, corner), so the faces of one edge are adjacent, and the
 * start of each edge's run.  Topology, boundary loops, vertex fans, shell
 * walls and thickness all query this instead of sorting again. */
#include <stdlib.h>
#include <string.h>

#include "bigmem.h"
#include "stats.h"
#include "toricgen.h"

/* Edge k of face f (from corner k to corner k + 1) as a use. */
static tg_edge_use use_of(const tg_mesh *m, uint32_t f, uint32_t k)
{
    uint32_t p = m->tri[3 * (size_t)f + k], q = m->tri[3 * (size_t)f + (k + 1) % 3];
    tg_edge_use u = {p < q ? p : q, p < q ? q : p, f, k};
    return u;
}

/* Order within one lo: by hi, then face and corner. */
static int cmp_use(const void *pa, const void *pb)
{
    const tg_edge_use *a = pa, *b = pb;
    if (a->hi != b->hi)
        return a->hi < b->hi ? -1 : 1;
    if (a->face != b->face)
        return a->face < b->face ? -1 : 1;
    return (a->corner > b->corner) - (a->corner < b->corner);
}

/* Sorts the n uses of one lo, which arrive in (face, corner) order, by hi,
 * keeping that order among equal ones.  A run is a vertex's edges to
 * higher vertices, a handful but at a pole or a fan centre: insertion
 * sort, qsort (on the whole key, the same order) for the long ones. */
static void sort_run(tg_edge_use *u, size_t n)
{
    if (n > 32) {
        qsort(u, n, sizeof *u, cmp_use);
        return;
    }
    for (size_t i = 1; i < n; i++) {
        tg_edge_use x = u[i];
        size_t j = i;
        for (; j > 0 && u[j - 1].hi > x.hi; j--)
            u[j] = u[j - 1];
        u[j] = x;
    }
}

/* Every edge use, sorted by (lo, hi, face, corner): a counting sort by lo
 * straight from the faces (uses come in face order, so each lo's run is in
 * (face, corner) order), then each run by hi.  One pass over the faces to
 * count, one to place, and no second array of uses: the radix sort by hi
 * and then lo that this replaces wrote them twice more. */
static tg_edge_use *sorted_uses(const tg_mesh *m)
{
    size_t n = (size_t)m->nfaces * 3;
    tg_edge_use *a = tg_big_alloc((n ? n : 1) * sizeof *a);
    uint32_t *start = tg_big_alloc(((size_t)m->nverts + 1) * sizeof *start);
    if (!a || !start) {
        tg_big_free(a);
        tg_big_free(start);
        return NULL;
    }
    for (uint32_t f = 0; f < m->nfaces; f++)
        for (uint32_t k = 0; k < 3; k++)
            start[use_of(m, f, k).lo + 1]++;
    for (uint32_t v = 0; v < m->nverts; v++)
        start[v + 1] += start[v];
    for (uint32_t f = 0; f < m->nfaces; f++)
        for (uint32_t k = 0; k < 3; k++) {
            tg_edge_use u = use_of(m, f, k);
            a[start[u.lo]++] = u;
        }
    /* start[v] is now the end of v's run, the start of v + 1's */
    uint32_t from = 0;
    for (uint32_t v = 0; v < m->nverts; v++) {
        sort_run(a + from, start[v] - from);
        from = start[v];
    }
    tg_big_free(start);
    return a;
}

tg_adjacency *tg_adjacency_build(const tg_mesh *m)
{
    tg_adjacency *a = calloc(1, sizeof *a);
    if (!a)
        return NULL;
    tg_stage_ran(TG_STAGE_ADJACENCY);
    a->nuses = 3 * m->nfaces;
    a->use = sorted_uses(m);
    a->first = tg_big_alloc(((size_t)a->nuses + 1) * sizeof *a->first);
    if (!a->use || !a->first) {
        tg_adjacency_free(a);
        return NULL;
    }
    for (uint32_t i = 0; i < a->nuses; i++)
        if (i == 0 || a->use[i].lo != a->use[i - 1].lo || a->use[i].hi != a->use[i - 1].hi)
            a->first[a->nedges++] = i;
    a->first[a->nedges] = a->nuses;
    return a;
}

void tg_adjacency_free(tg_adjacency *a)
{
    if (!a)
        return;
    tg_big_free(a->use);
    tg_big_free(a->first);
    free(a);
}
