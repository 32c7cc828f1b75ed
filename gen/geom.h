/* geom.h - the constants and 3-vector operations the stages share, and the
 * one definition each of a triangle's normal, area and signed volume. */
#ifndef TG_GEOM_H
#define TG_GEOM_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>

#define TG_PI 3.14159265358979323846
#define TG_TWO_PI 6.283185307179586476925

static inline double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static inline void cross3(const double a[3], const double b[3], double c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

static inline void sub3(const double a[3], const double b[3], double c[3])
{
    c[0] = a[0] - b[0];
    c[1] = a[1] - b[1];
    c[2] = a[2] - b[2];
}

/* fmin and fmax, inline: libm's are calls, and the mesh loops (lengths,
 * bounding boxes) make millions.  The same result for every input: a NaN
 * argument gives the other one, and equal ones (+0, -0) the first, as
 * glibc's do. */
static inline double tg_fmin(double a, double b)
{
    return a <= b || b != b ? a : b;
}

static inline double tg_fmax(double a, double b)
{
    return a >= b || b != b ? a : b;
}

/* Length of a, without underflow or overflow for tiny or huge vectors
 * (where the squares would leave the range of a double). */
static inline double norm3(const double a[3])
{
    double m = tg_fmax(fabs(a[0]), tg_fmax(fabs(a[1]), fabs(a[2])));
    if (m > 1e-150 && m < 1e150)
        return sqrt(dot3(a, a));
    if (!(m > 0) || !isfinite(m))
        return m == 0 ? 0 : m;
    double b[3] = {a[0] / m, a[1] / m, a[2] / m};
    return m * sqrt(dot3(b, b));
}

/* Diagonal of the bounding box of n points (3 doubles each); 0 for none. */
static inline double tg_box_diagonal(const double *pos, uint32_t n)
{
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (uint32_t v = 0; v < n; v++)
        for (int k = 0; k < 3; k++) {
            lo[k] = tg_fmin(lo[k], pos[3 * (size_t)v + k]);
            hi[k] = tg_fmax(hi[k], pos[3 * (size_t)v + k]);
        }
    double e[3] = {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
    return n ? norm3(e) : 0;
}

/* Distance between a and b. */
static inline double dist3(const double a[3], const double b[3])
{
    double d[3];
    sub3(a, b, d);
    return norm3(d);
}

/* Scales a to unit length; returns 0 (a untouched) when it is too short. */
static inline int normalize3(double a[3])
{
    double l = norm3(a);
    if (!(l > 1e-12))
        return 0;
    a[0] /= l;
    a[1] /= l;
    a[2] /= l;
    return 1;
}

/* The distance from x to the line through a and b (to a where b = a). */
static inline double line_gap(const double x[3], const double a[3], const double b[3])
{
    double e[3], dir[3], cr[3];
    sub3(x, a, e);
    sub3(b, a, dir);
    double len = norm3(dir);
    cross3(e, dir, cr);
    return len > 0 ? norm3(cr) / len : norm3(e);
}

/* The chord error at one point of a triangle: the distance between the
 * surface point x and the triangle's point flat at the same barycentric
 * domain point, measured along the surface's unit normal n (the whole
 * distance where n is zero or normal_only is 0); on a boundary edge from a
 * to b (a and b not NULL) at least x's distance to that edge's line, so a
 * curved boundary is followed too. */
static inline double chord_gap(const double x[3], const double flat[3], const double n[3],
                               int normal_only, const double *a, const double *b)
{
    double e[3];
    sub3(x, flat, e);
    double dev = normal_only && (n[0] || n[1] || n[2]) ? fabs(dot3(e, n)) : norm3(e);
    return a ? fmax(dev, line_gap(x, a, b)) : dev;
}

/* The squared sideways distance (between a face's point and its surface
 * point, in the tangent plane) from which the normal part of chord_gap
 * misses too much, for the face abc: a twentieth of its smallest height.
 * The surface bends away from its tangent plane over a sideways distance
 * s by k s^2 / 2; across a face of height w whose chord error is within a
 * tolerance E, the curvature is at most about 8 E / w^2 (k w^2 / 8 is the
 * error of a chord of length w), so below s = w / 20 the missed part stays
 * within about 1 % of E, in whichever direction the face is long.  The
 * face is t (3 indices into pos, 3 coordinates each). */
static inline double chord_side_reach2(const double *pos, const uint32_t t[3])
{
    const double *a = &pos[3 * (size_t)t[0]], *b = &pos[3 * (size_t)t[1]], *c = &pos[3 * (size_t)t[2]];
    double n[3], e1[3], e2[3], e3[3];
    sub3(b, a, e1);
    sub3(c, a, e2);
    sub3(c, b, e3);
    cross3(e1, e2, n);
    double longest = fmax(norm3(e1), fmax(norm3(e2), norm3(e3)));
    double h = longest > 0 ? norm3(n) / longest : 0;
    return 0.0025 * h * h;
}

/* The points (i, j, k) / n of a triangle's barycentric lattice that are
 * not corners, and with skip > 0 not on the lattice of step skip / n
 * either, into b (room for (n + 1)(n + 2) / 2), with the edge each lies on
 * in edge (edge c joins corners c and c + 1: the weight of corner c + 2 is
 * zero), -1 inside; returns their count. */
static inline int lattice_points(int n, int skip, double (*b)[3], int *edge)
{
    int np = 0;
    for (int i = 0; i <= n; i++)
        for (int j = 0; i + j <= n; j++) {
            int k = n - i - j;
            if (i == n || j == n || k == n || (skip && i % skip == 0 && j % skip == 0))
                continue;
            edge[np] = k == 0 ? 0 : i == 0 ? 1 : j == 0 ? 2 : -1;
            b[np][0] = (double)i / n;
            b[np][1] = (double)j / n;
            b[np][2] = (double)k / n;
            np++;
        }
    return np;
}

/* The largest of the lattices lattice_points makes: n = 10. */
enum { LATTICE_MAX = 66 };

/* (b - a) x (c - a): twice the area vector of triangle abc, along its
 * counter-clockwise normal. */
static inline void tri_cross(const double a[3], const double b[3], const double c[3],
                             double n[3])
{
    double e1[3], e2[3];
    sub3(b, a, e1);
    sub3(c, a, e2);
    cross3(e1, e2, n);
}

/* Unit normal of triangle abc (zero when it has no area). */
static inline void tri_normal(const double a[3], const double b[3], const double c[3],
                              double n[3])
{
    tri_cross(a, b, c, n);
    double len = norm3(n);
    for (int k = 0; k < 3; k++)
        n[k] = len > 0 ? n[k] / len : 0;
}

static inline double tri_area(const double a[3], const double b[3], const double c[3])
{
    double n[3];
    tri_cross(a, b, c, n);
    return 0.5 * norm3(n);
}

/* Signed volume of the tetrahedron (0, a, b, c): summed over a closed mesh
 * whose faces wind outward, the enclosed volume. */
static inline double tri_volume(const double a[3], const double b[3], const double c[3])
{
    return (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
            a[2] * (b[0] * c[1] - b[1] * c[0])) / 6;
}

/* The point q of triangle abc nearest to x, and its squared distance
 * (C. Ericson, "Real-Time Collision Detection", 5.1.5: the closest point
 * by Voronoi regions). */
static inline double tg_closest_on_tri(const double x[3], const double a[3],
                                       const double b[3], const double c[3], double q[3])
{
    double ab[3], ac[3], ax[3], bx[3], cx[3];
    sub3(b, a, ab);
    sub3(c, a, ac);
    sub3(x, a, ax);
    double d1 = dot3(ab, ax), d2 = dot3(ac, ax), v = 0, w = 0;
    sub3(x, b, bx);
    double d3 = dot3(ab, bx), d4 = dot3(ac, bx);
    sub3(x, c, cx);
    double d5 = dot3(ab, cx), d6 = dot3(ac, cx);
    double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
    if (d1 <= 0 && d2 <= 0) {
        /* vertex a */
    } else if (d3 >= 0 && d4 <= d3) {
        v = 1;
    } else if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        v = d1 / (d1 - d3);
    } else if (d6 >= 0 && d5 <= d6) {
        w = 1;
    } else if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        w = d2 / (d2 - d6);
    } else if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
        w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        v = 1 - w;
    } else {
        double den = 1 / (va + vb + vc);
        v = vb * den;
        w = vc * den;
    }
    double e[3];
    for (int k = 0; k < 3; k++) {
        q[k] = a[k] + v * ab[k] + w * ac[k];
        e[k] = x[k] - q[k];
    }
    return dot3(e, e);
}

#endif
