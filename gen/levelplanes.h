/* levelplanes.h - the tangent planes of a marched level set, which the
 * edge splits (levelsplit.h) and the cone points (conepoint.h) place their
 * new vertices by.
 *
 * Every vertex of a marched level set lies on the level and knows its foot
 * (its nearest surface point, marching.h); the offset's normal there is
 * the direction from the foot to the vertex, and its tangent plane the
 * plane through the vertex across that direction.  Where the level set
 * has a crease or a cone point, the tangent planes of the vertices around
 * it meet there: two planes in the crease line, three or more in the
 * cone's tip. */
#ifndef TG_LEVELPLANES_H
#define TG_LEVELPLANES_H

#include <stdint.h>

#include "distfield.h"
#include "marching.h"

/* The unit direction from v's foot to v: the normal of the level set. */
void tg_level_normal(const tg_soup *s, uint32_t v, double g[3]);

/* Whether the feet of a and b lie farther apart than a and b do by more
 * than half of cell: the two are nearest to different sheets (a smooth but
 * tightly curved level set, such as an open rim's round, whose feet are
 * all one rim point, does not give that). */
int tg_level_jumps(const tg_soup *s, uint32_t a, uint32_t b, double cell);

/* The unit mean of the normals of v[0 .. n) in u; 0 when they cancel. */
int tg_level_mean_normal(const tg_soup *s, const uint32_t *v, int n, double u[3]);

/* The most planes tg_level_planes_meet takes. */
enum { TG_PLANES_MAX = 128 };

/* The least-squares common point c of the planes through x[i] across the
 * unit normals g[i], i < n, pulled slightly towards the points' centroid,
 * which fixes it along a crease line (two planes: the point of the line
 * nearest the middle of the two points); 0 when the system is singular
 * (as with no planes). */
int tg_planes_meet(const double (*x)[3], const double (*g)[3], int n, double c[3]);

/* tg_planes_meet of the tangent planes of v[0 .. n), n <= TG_PLANES_MAX
 * (else 0). */
int tg_level_planes_meet(const tg_soup *s, const uint32_t *v, int n, double c[3]);

/* Moves c (near the level, from tg_level_planes_meet of v[0 .. n)) onto
 * the level of f along the mean of the normals of v, to first order (the
 * tangent planes lie up to a cell away, where the offsets curve); 1 when
 * it is then within share of the level from it, its foot in foot. */
int tg_level_onto(const tg_soup *s, const tg_field *f, double level, double share,
                  const uint32_t *v, int n, double c[3], double foot[3]);

/* Whether face t turns the way the offsets at its corners point; corners
 * on a crease or at a cone point (s->apex) are not asked, and a face of
 * such corners only is compared with the face `was` it comes from. */
int tg_level_face_out(const tg_soup *s, const uint32_t t[3], const uint32_t was[3]);

#endif
