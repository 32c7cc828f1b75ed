/* edgemap.c - see edgemap.h. */
#include "edgemap.h"

#include "bigmem.h"
#include "domain.h"

/* The smallest table that holds `expect` edges at most half full. */
static size_t table_cap(size_t expect)
{
    size_t cap = 1024;
    while (cap < 2 * expect)
        cap *= 2;
    return cap;
}

int tg_edge_map_init(tg_edge_map *m, size_t expect)
{
    m->e = NULL;
    m->n = m->cape = 0;
    m->cap = table_cap(expect);
    m->slot = tg_big_alloc(m->cap * sizeof *m->slot); /* zero-filled: empty */
    if (!m->slot) {
        m->cap = 0;
        return -1;
    }
    return 0;
}

void tg_edge_map_free(tg_edge_map *m)
{
    tg_big_free(m->e);
    tg_big_free(m->slot);
    m->e = NULL;
    m->slot = NULL;
    m->n = m->cape = m->cap = 0;
}

/* Where the probe for edge (lo, hi) starts in a table of cap slots. */
static size_t home(size_t cap, uint32_t lo, uint32_t hi)
{
    return (size_t)tg_mix64(((uint64_t)lo << 32) | hi) & (cap - 1);
}

/* The slot that holds edge (lo, hi), or the empty one where it would go. */
static size_t slot_of(const tg_edge_map *m, uint32_t lo, uint32_t hi)
{
    size_t mask = m->cap - 1, i = home(m->cap, lo, hi);
    for (uint32_t s; (s = m->slot[i]) != 0; i = (i + 1) & mask)
        if (m->e[s - 1].lo == lo && m->e[s - 1].hi == hi)
            break;
    return i;
}

tg_edge_rec *tg_edge_find(const tg_edge_map *m, uint32_t a, uint32_t b)
{
    uint32_t lo = a < b ? a : b, hi = a < b ? b : a;
    uint32_t s = m->slot[slot_of(m, lo, hi)];
    return s ? &m->e[s - 1] : NULL;
}

/* Doubles the table; the records stay where they are. */
static int grow_table(tg_edge_map *m)
{
    size_t cap = 2 * m->cap, mask = cap - 1;
    uint32_t *slot = tg_big_alloc(cap * sizeof *slot);
    if (!slot)
        return -1;
    for (size_t r = 0; r < m->n; r++) {
        size_t i = home(cap, m->e[r].lo, m->e[r].hi);
        while (slot[i])
            i = (i + 1) & mask;
        slot[i] = (uint32_t)(r + 1);
    }
    tg_big_free(m->slot);
    m->slot = slot;
    m->cap = cap;
    return 0;
}

/* Room for one more record. */
static int record_room(tg_edge_map *m)
{
    if (m->n < m->cape)
        return 0;
    size_t cape = m->cape ? 2 * m->cape : 1024;
    tg_edge_rec *e = tg_big_realloc(m->e, cape * sizeof *e);
    if (!e)
        return -1;
    m->e = e;
    m->cape = cape;
    return 0;
}

int tg_edge_add(tg_edge_map *m, uint32_t a, uint32_t b, uint32_t f)
{
    uint32_t lo = a < b ? a : b, hi = a < b ? b : a;
    size_t i = slot_of(m, lo, hi);
    if (m->slot[i]) {
        tg_edge_rec *r = &m->e[m->slot[i] - 1];
        if (r->f[1] == UINT32_MAX)
            r->f[1] = f;
        return 0;
    }
    if (m->n >= UINT32_MAX - 1 || record_room(m))
        return -1;
    if (2 * (m->n + 1) > m->cap) {
        if (grow_table(m))
            return -1;
        i = slot_of(m, lo, hi);
    }
    m->e[m->n] = (tg_edge_rec){lo, hi, {f, UINT32_MAX}, 0, -1, {0, 0, 0}};
    m->slot[i] = (uint32_t)++m->n;
    return 0;
}

void tg_edge_remove(tg_edge_map *m, uint32_t a, uint32_t b)
{
    uint32_t lo = a < b ? a : b, hi = a < b ? b : a;
    size_t mask = m->cap - 1, i = slot_of(m, lo, hi);
    uint32_t gone = m->slot[i];
    if (!gone)
        return;
    /* backward shift: the entries after the hole that probed past it move
     * up, so every probe still finds its edge */
    for (size_t j = (i + 1) & mask; m->slot[j]; j = (j + 1) & mask) {
        const tg_edge_rec *r = &m->e[m->slot[j] - 1];
        if (((j - home(m->cap, r->lo, r->hi)) & mask) >= ((j - i) & mask)) {
            m->slot[i] = m->slot[j];
            i = j;
        }
    }
    m->slot[i] = 0;
    /* the last record fills the hole; its slot follows it */
    size_t last = --m->n;
    if (gone - 1 != last) {
        m->e[gone - 1] = m->e[last];
        m->slot[slot_of(m, m->e[last].lo, m->e[last].hi)] = gone;
    }
}
