/* u64map.c - see u64map.h. */
#include "u64map.h"

#include "bigmem.h"
#include "domain.h"

int tg_u64map_init(tg_u64map *m, size_t expect)
{
    size_t cap = 64;
    while (cap < 2 * expect)
        cap *= 2;
    m->key = tg_big_alloc(cap * sizeof *m->key);
    m->val = tg_big_alloc(cap * sizeof *m->val);
    m->cap = cap;
    m->n = 0;
    if (!m->key || !m->val) {
        tg_u64map_free(m);
        return -1;
    }
    return 0;
}

void tg_u64map_free(tg_u64map *m)
{
    tg_big_free(m->key);
    tg_big_free(m->val);
    m->key = NULL;
    m->val = NULL;
    m->cap = m->n = 0;
}

static size_t slot_of(const tg_u64map *m, uint64_t key)
{
    size_t mask = m->cap - 1, i = (size_t)tg_mix64(key) & mask;
    while (m->key[i] && m->key[i] != key + 1)
        i = (i + 1) & mask;
    return i;
}

uint32_t tg_u64map_get(const tg_u64map *m, uint64_t key)
{
    size_t i = slot_of(m, key);
    return m->key[i] ? m->val[i] : UINT32_MAX;
}

static int grow(tg_u64map *m)
{
    tg_u64map big = {0};
    if (tg_u64map_init(&big, m->cap))
        return -1;
    for (size_t i = 0; i < m->cap; i++)
        if (m->key[i]) {
            size_t j = slot_of(&big, m->key[i] - 1);
            big.key[j] = m->key[i];
            big.val[j] = m->val[i];
        }
    big.n = m->n;
    tg_u64map_free(m);
    *m = big;
    return 0;
}

/* The slot of key in *i, taken for it with value val when it is not
 * there: 1 then, 0 when it was there, -1 when memory runs out. */
static int place(tg_u64map *m, uint64_t key, uint32_t val, size_t *i)
{
    *i = slot_of(m, key);
    if (m->key[*i])
        return 0;
    if (2 * (m->n + 1) > m->cap) {
        if (grow(m))
            return -1;
        *i = slot_of(m, key);
    }
    m->key[*i] = key + 1;
    m->val[*i] = val;
    m->n++;
    return 1;
}

uint32_t tg_u64map_put(tg_u64map *m, uint64_t key, uint32_t val)
{
    size_t i;
    return place(m, key, val, &i) < 0 ? UINT32_MAX : m->val[i];
}

int tg_u64map_set(tg_u64map *m, uint64_t key, uint32_t val)
{
    size_t i;
    if (place(m, key, val, &i) < 0)
        return -1;
    m->val[i] = val;
    return 0;
}
