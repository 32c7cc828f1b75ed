/* levelplanes.c - see levelplanes.h. */
#include "levelplanes.h"

#include "geom.h"

#include <math.h>
#include <string.h>

/* The pull of a common point towards the points' centroid, which fixes it
 * along a crease (per plane, against a plane's weight of 1). */
#define PULL 1e-3

static const double *P(const tg_soup *s, uint32_t v)
{
    return &s->pos[3 * (size_t)v];
}

void tg_level_normal(const tg_soup *s, uint32_t v, double g[3])
{
    sub3(P(s, v), &s->foot[3 * (size_t)v], g);
    normalize3(g);
}

int tg_level_jumps(const tg_soup *s, uint32_t a, uint32_t b, double cell)
{
    return dist3(&s->foot[3 * (size_t)a], &s->foot[3 * (size_t)b]) >
           dist3(P(s, a), P(s, b)) + 0.5 * cell;
}

int tg_level_mean_normal(const tg_soup *s, const uint32_t *v, int n, double u[3])
{
    memset(u, 0, 3 * sizeof *u);
    for (int i = 0; i < n; i++) {
        double g[3];
        tg_level_normal(s, v[i], g);
        for (int k = 0; k < 3; k++)
            u[k] += g[k];
    }
    return normalize3(u);
}

int tg_planes_meet(const double (*x)[3], const double (*g)[3], int n, double c[3])
{
    double mid[3] = {0, 0, 0}, m[3][3] = {{0}}, r[3] = {0, 0, 0};
    if (n < 1)
        return 0;
    for (int i = 0; i < n; i++)
        for (int k = 0; k < 3; k++)
            mid[k] += x[i][k];
    for (int k = 0; k < 3; k++)
        mid[k] /= n;
    for (int i = 0; i < n; i++) {
        double y[3];
        sub3(x[i], mid, y);
        double gy = dot3(g[i], y);
        for (int j = 0; j < 3; j++) {
            r[j] += g[i][j] * gy;
            for (int k = 0; k < 3; k++)
                m[j][k] += g[i][j] * g[i][k];
        }
    }
    for (int k = 0; k < 3; k++)
        m[k][k] += n * PULL;
    double inv[3][3];
    cross3(m[1], m[2], inv[0]);
    cross3(m[2], m[0], inv[1]);
    cross3(m[0], m[1], inv[2]);
    double det = dot3(m[0], inv[0]);
    if (!(det > 0))
        return 0;
    /* m is symmetric: the rows of its inverse are inv[k] / det */
    for (int k = 0; k < 3; k++)
        c[k] = mid[k] + dot3(inv[k], r) / det;
    return 1;
}

int tg_level_planes_meet(const tg_soup *s, const uint32_t *v, int n, double c[3])
{
    double x[TG_PLANES_MAX][3], g[TG_PLANES_MAX][3];
    if (n > TG_PLANES_MAX)
        return 0;
    for (int i = 0; i < n; i++) {
        memcpy(x[i], P(s, v[i]), sizeof x[i]);
        tg_level_normal(s, v[i], g[i]);
    }
    return tg_planes_meet((const double (*)[3])x, (const double (*)[3])g, n, c);
}

int tg_level_onto(const tg_soup *s, const tg_field *f, double level, double share,
                  const uint32_t *v, int n, double c[3], double foot[3])
{
    double gc[3], u[3];
    int along = tg_level_mean_normal(s, v, n, u);
    double d = tg_field_nearest(f, c, foot, NULL);
    sub3(c, foot, gc);
    if (along && normalize3(gc) && dot3(gc, u) > 0.3) {
        double step = (level - d) / dot3(gc, u);
        for (int k = 0; k < 3; k++)
            c[k] += step * u[k];
        d = tg_field_nearest(f, c, foot, NULL);
    }
    return fabs(d - level) <= share * level;
}

int tg_level_face_out(const tg_soup *s, const uint32_t t[3], const uint32_t was[3])
{
    double n[3], g[3];
    int checked = 0;
    tri_cross(P(s, t[0]), P(s, t[1]), P(s, t[2]), n);
    for (int k = 0; k < 3; k++) {
        if (s->apex[t[k]])
            continue;
        tg_level_normal(s, t[k], g);
        if (!(dot3(n, g) > 0))
            return 0;
        checked = 1;
    }
    if (!checked) {
        tri_cross(P(s, was[0]), P(s, was[1]), P(s, was[2]), g);
        return dot3(n, g) > 0;
    }
    return 1;
}
