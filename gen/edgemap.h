/* edgemap.h - the edges of a working triangulation, found by their two
 * vertices, with what the refinement measured at each one's midpoint.
 *
 * The records lie in one dense array; an open-addressing table of record
 * indices (4 bytes a slot, at most half full, linear probing) finds them.
 * So growing the table moves 4 bytes per slot, not whole records, and
 * never holds two copies of the records: the peak memory of a refinement
 * was the old and the doubled table of 40-byte records side by side.
 * Removal shifts the table's entries back (no tombstones) and moves the
 * last record into the hole.  A record pointer stays valid until the next
 * tg_edge_add or tg_edge_remove. */
#ifndef TG_EDGEMAP_H
#define TG_EDGEMAP_H

#include <stddef.h>
#include <stdint.h>

typedef struct {
    uint32_t lo, hi;        /* its vertices, lo < hi */
    uint32_t f[2];          /* its faces; f[1] == UINT32_MAX: only one */
    double len;             /* length of the path end, midpoint, end on the surface */
    float err_rel;          /* its midpoint's deviation / len, < 0: not measured */
    float gap_rel[3];       /* (surface midpoint - the chord's) / len */
} tg_edge_rec;

typedef struct {
    tg_edge_rec *e;         /* n records, in no particular order */
    size_t n, cape;         /* records, room for records */
    uint32_t *slot;         /* cap slots: record index + 1, 0 empty */
    size_t cap;             /* a power of two */
} tg_edge_map;

/* An empty map with table room for `expect` edges.  Returns 0, or -1 when
 * memory runs out (m then empty, safe to free). */
int tg_edge_map_init(tg_edge_map *m, size_t expect);
void tg_edge_map_free(tg_edge_map *m);

/* The record of edge (a, b) (either order), or NULL. */
tg_edge_rec *tg_edge_find(const tg_edge_map *m, uint32_t a, uint32_t b);

/* Records that face f uses edge (a, b): a new edge gets f as its first
 * face and an unmeasured midpoint, a known one f as its second face
 * unless it has two already (a third face on one edge cannot be bisected
 * conformingly; the mesh builders never make one).  Returns 0, or -1 when
 * memory runs out (m unchanged). */
int tg_edge_add(tg_edge_map *m, uint32_t a, uint32_t b, uint32_t f);

/* Forgets edge (a, b); nothing if it is not there. */
void tg_edge_remove(tg_edge_map *m, uint32_t a, uint32_t b);

#endif
