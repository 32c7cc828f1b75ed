/* unionfind.h - disjoint sets over 0 .. n-1 in one array: up[x] == x for a
 * set's root, which is its smallest member (solid.c, pieces.c). */
#ifndef TG_UNIONFIND_H
#define TG_UNIONFIND_H

#include <stdint.h>

static inline void tg_uf_init(uint32_t *up, uint32_t n)
{
    for (uint32_t x = 0; x < n; x++)
        up[x] = x;
}

/* The root of x's set, halving the path on the way. */
static inline uint32_t tg_uf_root(uint32_t *up, uint32_t x)
{
    while (up[x] != x)
        x = up[x] = up[up[x]];
    return x;
}

/* Joins the sets of x and y; 1 when they were apart. */
static inline int tg_uf_join(uint32_t *up, uint32_t x, uint32_t y)
{
    x = tg_uf_root(up, x);
    y = tg_uf_root(up, y);
    if (x == y)
        return 0;
    up[x > y ? x : y] = x > y ? y : x;
    return 1;
}

#endif
