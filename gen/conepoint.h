/* conepoint.h - vertices at the cone points of a marched level set.
 *
 * Where a whole curve of the surface is nearest to one point of the level
 * set (a point on the axis of a surface of revolution, or on a focal conic
 * of a Dupin cyclide, whose circle of curvature lies at the level's
 * distance: the cubic of revolution's axis, the horn cyclides' focal
 * points near the horn), the level set has a cone point: a pit, whose tip
 * marching bridges with faces up to a cell above it.  Neither split of
 * levelsplit.h reaches the tip: a crease split puts its point on the line
 * where two tangent planes meet, not at the tip, and splits at the middles
 * of edges move towards it by half an edge per round.
 *
 * Such a face shows in its corners: their feet lie far apart pairwise
 * (three parts of the circle), and their three tangent planes meet in a
 * point, not along a line as at a crease.  The faces that meet near one
 * point (within a cell) are taken together; the tip is where the tangent
 * planes of all their corners meet, then where the tangent planes of
 * points a quarter of the way from it to the corners meet (the corners'
 * own planes miss the tip by about cell^2 over twice the offset's radius
 * of curvature), moved onto the level.  A vertex is put there, splitting
 * in three the face above it along the cone's axis (or, when it lies over
 * an edge of that face, the edge and its two faces; else the nearest
 * face that takes it), or a corner within a cell is moved there when no
 * face takes it; the edges around
 * it are flipped to it while that brings the faces nearer the level: on a
 * cone, a fan of faces along its straight generators lies on it.
 *
 * A new face must turn the way the offsets at its corners point
 * (levelplanes.h), else the split or the flip is not made.  New faces can
 * still pass through others; the caller checks, as for the edge splits.
 * Deterministic: faces are taken in their order. */
#ifndef TG_CONEPOINT_H
#define TG_CONEPOINT_H

#include "distfield.h"
#include "levelsplit.h"
#include "marching.h"

/* Puts vertices (apex set) at the cone points of s, the level set
 * distance = level of f, as above; none near avoid (may be NULL).  Returns
 * the number of vertices put, or -1 when memory runs out (s is then a
 * valid mesh, with some of them). */
long tg_cone_points(tg_soup *s, const tg_field *f, double level, const tg_level_avoid *avoid);

#endif
