/* levelsplit.h - edge splits that bring a marched level set onto its level.
 *
 * Marching tetrahedra put every vertex on the level, but a face can stand
 * well off it in two places:
 *
 * - across a concave crease.  Where two sheets of a surface compete for a
 *   point (the offsets of the two sheets of a self-crossing meet along its
 *   double curve), the level set is the bottom of a valley between the
 *   two offsets, which marching bridges with faces whose corners lie on
 *   both sheets, up to half a grid cell above it.  Such an edge shows in
 *   the feet (nearest surface points) of its ends: they lie farther apart
 *   than the ends do by more than half a cell, which a smooth but tightly
 *   curved level set (the round of an open rim, whose feet are all one rim
 *   point) does not give.  It is split at the crease: the point of the
 *   crease line of its ends' tangent planes nearest its middle, moved
 *   onto the level along the mean of the two normals.
 * - where the level set curves on the grid's scale (the round of an open
 *   rim has radius h/2 and the grid h/5; the inside of a torus's hole).
 *   An edge whose middle is off the level is split at the middle moved
 *   onto the level along the distance's gradient, in a few rounds.
 *
 * A face is split with its edges (one, two or three: two, three or four
 * faces), so the mesh stays conforming and closed.  A split is kept only
 * where its point is on the level (by the exact distance) and near the
 * edge, and every face it makes turns the way the offsets at its corners
 * point; where no split of a face does, two crease points closer than a
 * quarter of a cell are merged (the sliver between them turns either
 * way), or else the face's splits are undone, which can undo others.
 * What this cannot rule out is a new face passing through a face
 * elsewhere: the caller checks, and can ask for a second try that leaves
 * the places where faces crossed as marched.
 *
 * Deterministic: edges are taken in the order of the faces. */
#ifndef TG_LEVELSPLIT_H
#define TG_LEVELSPLIT_H

#include <stdint.h>

#include "distfield.h"
#include "marching.h"

/* Places around which no edge is split: an edge whose middle is within
 * radius of one of the n points at (3 each). */
typedef struct {
    const double *at;
    uint32_t n;
    double radius;
} tg_level_avoid;

/* Whether x is within radius of one of a's points (a may be NULL). */
int tg_level_avoided(const tg_level_avoid *a, const double x[3]);

/* Puts vertices at the cone points of s, the level set distance = level
 * of f (tg_cone_points, conepoint.h), then splits its edges as above: one
 * round across creases, then rounds where the middles are off; none near
 * avoid (may be NULL).  Returns the number of vertices put and edges
 * split, or -1 when memory runs out (s is then a valid mesh, with the
 * rounds before). */
long tg_level_split(tg_soup *s, const tg_field *f, double level, const tg_level_avoid *avoid);

#endif
