/* decimate.h - fewer triangles for a closed manifold mesh, within an error.
 *
 * Half-edge collapses (a vertex merged into a neighbour, which keeps its
 * position, so every vertex left is one of the input's) in order of the
 * quadric error of Garland and Heckbert (the sum of squared distances to
 * the planes of the input faces merged into the vertex).  A collapse is
 * made only when that error stays at most maxerr^2, when it keeps the
 * mesh a closed oriented 2-manifold (the link condition: the edge's
 * endpoints share exactly the two neighbours of its two faces, and no
 * vertex drops below three neighbours), and when no face it moves turns
 * by more than 60 degrees or loses its area. */
#ifndef TG_DECIMATE_H
#define TG_DECIMATE_H

#include <stdint.h>

/* tri (3 per face, nfaces faces, a closed oriented 2-manifold on pos) is
 * rewritten in place; returns the number of faces left, in their input
 * order, or UINT32_MAX when memory runs out (tri untouched).  fixed
 * (nverts entries, or NULL for none): vertices that take part in no
 * collapse, neither removed nor receiving one, so a face whose three
 * vertices are fixed is left as it is. */
uint32_t tg_decimate(const double *pos, uint32_t nverts, uint32_t *tri, uint32_t nfaces,
                     double maxerr, const uint8_t *fixed);

#endif
