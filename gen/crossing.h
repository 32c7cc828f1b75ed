/* crossing.h - whether a triangle mesh passes through itself.
 *
 * Two faces without a common vertex cross when an edge of one passes
 * through the inside of the other (its ends strictly on both sides of the
 * other's plane, the crossing point strictly inside its three edges).
 * Faces are binned on a uniform grid of the given cell size, and each
 * pair is tested in the lowest cell both bounding boxes share. */
#ifndef TG_CROSSING_H
#define TG_CROSSING_H

#include <stdint.h>

/* The number of crossing pairs of faces (tri, nfaces, on pos), counted up
 * to stop (0: all); UINT64_MAX when memory runs out. */
uint64_t tg_count_crossings(const double *pos, const uint32_t *tri, uint32_t nfaces, double cell,
                            uint64_t stop);

/* Like tg_count_crossings, and sets mark[f] (nfaces entries, may be NULL)
 * for both faces of every pair counted. */
uint64_t tg_mark_crossings(const double *pos, const uint32_t *tri, uint32_t nfaces, double cell,
                           uint64_t stop, uint8_t *mark);

#endif
