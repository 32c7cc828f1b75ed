/* levelfit.h - edge splits that bring a level-set mesh onto its level
 * where marching cut corners: the concave creases where the offsets of
 * two crossing sheets meet, and tight rims.
 *
 * An edge whose midpoint's distance is more than tol from the level is
 * split there (its two faces become four, so the mesh stays a closed
 * oriented manifold), and the new vertex is moved onto the level by
 * alternating projections onto the nearest sheet's offset, which converge
 * to a crease's edge when two sheets compete.  At most one edge per face
 * is split per round, longest error first; rounds repeat until no edge is
 * off or `rounds` have run. */
#ifndef TG_LEVELFIT_H
#define TG_LEVELFIT_H

#include "marching.h"

/* Returns the number of edges split, or -1 when memory runs out or the
 * mesh would pass TG_MAX_FACES (the soup is then unchanged or partly
 * refined, still a closed manifold). */
long tg_level_fit(const tg_field *f, double level, double tol, int rounds, tg_soup *s);

#endif
