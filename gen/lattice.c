/* lattice.c - integer geometry of lattice polygons. */
#include "lattice.h"

#include <stdlib.h>

int tg_lpt_eq(tg_lpt a, tg_lpt b) { return a.x == b.x && a.y == b.y; }

int tg_gcd(int a, int b)
{
    a = abs(a);
    b = abs(b);
    while (b) {
        int r = a % b;
        a = b;
        b = r;
    }
    return a;
}

static long cross3(tg_lpt o, tg_lpt a, tg_lpt b)
{
    return (long)(a.x - o.x) * (b.y - o.y) - (long)(a.y - o.y) * (b.x - o.x);
}

static long signed_vol2(const tg_lpt *v, int n)
{
    long s = 0;
    for (int i = 0; i < n; i++) {
        tg_lpt a = v[i], b = v[(i + 1) % n];
        s += (long)a.x * b.y - (long)a.y * b.x;
    }
    return s;
}

tg_poly_status tg_polygon_make(const tg_lpt *v, int n, tg_polygon *out,
                               int *bad)
{
    *bad = 0;
    if (n < 3)
        return TG_POLY_TOO_FEW;
    if (n > TG_MAX_POLY)
        return TG_POLY_TOO_LARGE;
    for (int i = 0; i < n; i++) {
        if (abs(v[i].x) > TG_MAX_COORD || abs(v[i].y) > TG_MAX_COORD) {
            *bad = i;
            return TG_POLY_TOO_LARGE;
        }
        for (int j = 0; j < i; j++)
            if (tg_lpt_eq(v[i], v[j])) {
                *bad = i;
                return TG_POLY_DUPLICATE;
            }
    }
    int ccw = signed_vol2(v, n) > 0;
    out->n = n;
    for (int i = 0; i < n; i++) {
        int k = ccw ? i : n - 1 - i;
        out->v[i] = v[k];
        out->src[i] = k;
    }
    /* Every turn must be strictly left; a zero turn is a vertex that is not
     * a corner, which would make the edge normals ambiguous. */
    for (int i = 0; i < n; i++) {
        tg_lpt a = out->v[(i + n - 1) % n], b = out->v[i], c = out->v[(i + 1) % n];
        long t = cross3(a, b, c);
        if (t == 0) {
            *bad = out->src[i];
            return TG_POLY_COLLINEAR;
        }
        if (t < 0) {
            *bad = out->src[i];
            return TG_POLY_NOT_CONVEX;
        }
    }
    /* Turning left everywhere can still wind twice (a pentagram); in a
     * convex polygon every fan triangle from vertex 0 turns left too. */
    for (int i = 1; i + 1 < n; i++)
        if (cross3(out->v[0], out->v[i], out->v[i + 1]) <= 0) {
            *bad = out->src[i + 1];
            return TG_POLY_NOT_CONVEX;
        }
    return TG_POLY_OK;
}

int tg_polygon_vol2(const tg_polygon *p) { return (int)signed_vol2(p->v, p->n); }

int tg_polygon_contains(const tg_polygon *p, tg_lpt m)
{
    for (int i = 0; i < p->n; i++)
        if (cross3(p->v[i], p->v[(i + 1) % p->n], m) < 0)
            return 0;
    return 1;
}

int tg_polygon_points(const tg_polygon *p, tg_lpt *pts)
{
    int xmin = p->v[0].x, xmax = xmin, ymin = p->v[0].y, ymax = ymin, k = 0;
    for (int i = 1; i < p->n; i++) {
        if (p->v[i].x < xmin) xmin = p->v[i].x;
        if (p->v[i].x > xmax) xmax = p->v[i].x;
        if (p->v[i].y < ymin) ymin = p->v[i].y;
        if (p->v[i].y > ymax) ymax = p->v[i].y;
    }
    for (int y = ymin; y <= ymax; y++)
        for (int x = xmin; x <= xmax; x++) {
            tg_lpt m = {x, y};
            if (tg_polygon_contains(p, m)) {
                if (pts)
                    pts[k] = m;
                k++;
            }
        }
    return k;
}

tg_lpt tg_polygon_edge_normal(const tg_polygon *p, int i)
{
    tg_lpt a = p->v[i], b = p->v[(i + 1) % p->n];
    int dx = b.x - a.x, dy = b.y - a.y, g = tg_gcd(dx, dy);
    tg_lpt n = {-dy / g, dx / g};  /* left of a counter-clockwise edge: inward */
    return n;
}

int tg_polygon_support(const tg_polygon *p, tg_lpt n)
{
    int lo = n.x * p->v[0].x + n.y * p->v[0].y;
    for (int i = 1; i < p->n; i++) {
        int d = n.x * p->v[i].x + n.y * p->v[i].y;
        if (d < lo)
            lo = d;
    }
    return -lo;
}

int tg_polygon_theta_vol2(const tg_polygon *p, int i)
{
    tg_lpt m = p->v[i], a = p->v[(i + p->n - 1) % p->n], b = p->v[(i + 1) % p->n];
    int ax = a.x - m.x, ay = a.y - m.y, bx = b.x - m.x, by = b.y - m.y;
    int ga = tg_gcd(ax, ay), gb = tg_gcd(bx, by);
    return abs((ax / ga) * (by / gb) - (ay / ga) * (bx / gb));
}
