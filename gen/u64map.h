/* u64map.h - a hash map from 64-bit keys to 32-bit values (open
 * addressing, linear probing), for the sparse grids of the sampled solid. */
#ifndef TG_U64MAP_H
#define TG_U64MAP_H

#include <stddef.h>
#include <stdint.h>

typedef struct {
    uint64_t *key;          /* key + 1; 0 marks an empty slot */
    uint32_t *val;
    size_t cap;             /* a power of two */
    size_t n;
} tg_u64map;

/* Zero *m first.  Returns 0, or -1 when memory runs out. */
int tg_u64map_init(tg_u64map *m, size_t expect);
void tg_u64map_free(tg_u64map *m);

/* The value of key, or UINT32_MAX when it is not there.  key < UINT64_MAX. */
uint32_t tg_u64map_get(const tg_u64map *m, uint64_t key);

/* The value of key; when it is not there, val is stored and returned.
 * UINT32_MAX when memory runs out. */
uint32_t tg_u64map_put(tg_u64map *m, uint64_t key, uint32_t val);

/* Stores val as the value of key, there or not.  Returns 0, or -1 when
 * memory runs out. */
int tg_u64map_set(tg_u64map *m, uint64_t key, uint32_t val);

#endif
