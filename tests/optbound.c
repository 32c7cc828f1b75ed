/* tests/optbound.c - the fewest triangles any mesh of a surface can have
 * at a chord error E, asymptotically as E -> 0 (for tests/bench chord):
 *
 *     N(E) = ( int_{K>0} sqrt(K) dA / (3 sqrt(3) / 2)
 *            + int_{K<0} sqrt(-K) dA / (2 sqrt(5)) ) / (E * diag)
 *
 * Near a point the surface is the graph of a quadratic form q over its
 * tangent plane (to second order), and a triangle's chord error is that
 * of q's linear interpolant.  The largest triangle whose interpolation
 * error of q is at most e has area 3 sqrt(3)/2 e / sqrt(|det q''|) where q
 * is definite (the equilateral triangle in q's metric: the error of
 * (x^2 + y^2)/2 peaks at the circumcentre, at R^2/2) and 2 sqrt(5) e /
 * sqrt(|det q''|) where it is indefinite (found numerically: the largest
 * area over unit error of (x^2 - y^2)/2 over all triangles, by random
 * restarts of a local search with the error's exact maximum, edge
 * midpoints and the interior critical point, is 4.4721359, 2 sqrt(5) to
 * 1e-9).  |det q''| is |K|, so no mesh can do with fewer triangles than
 * the area integral of the density sqrt(|K|) / (constant * e); a real mesh
 * needs more, since its triangles are neither all of the optimal shape
 * nor all at the tolerance.
 *
 *   build/optbound SPEC [N]   the integrals on an N x 2N midpoint grid of
 *                             the parameter domain (default 600) and N(E)
 *                             for E = 1e-3, 1e-4, 1e-5
 *
 * Only for surfaces meshed over their parameter rectangle (not polygon
 * domains or sign copies); uses the library's exact curvatures. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "toric.h"
#include "toricgen.h"

int main(int argc, char **argv)
{
    if (argc < 2 || argc > 3) {
        fprintf(stderr, "usage: optbound SPEC [N]\n");
        return 2;
    }
    int n = argc > 2 ? atoi(argv[2]) : 600;
    if (n < 1 || n > 10000) {
        fprintf(stderr, "optbound: N must be in 1..10000\n");
        return 2;
    }
    tg_diag d = {0};
    tg_job *job = tg_job_from_file(argv[1], NULL, 0, &d);
    if (!job) {
        fprintf(stderr, "%s\n", d.msg);
        return 1;
    }
    const tg_surface *s = tg_job_surface(job);
    const double lo0 = s->param[0].lo, w0 = s->param[0].hi - lo0;
    const double lo1 = s->param[1].lo, w1 = s->param[1].hi - lo1;
    double pos = 0, neg = 0, area = 0, lo[3] = {INFINITY, INFINITY, INFINITY},
           hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (int a = 0; a < n; a++)
        for (int b = 0; b < 2 * n; b++) {
            double q[2] = {lo0 + (a + 0.5) / n * w0, lo1 + (b + 0.5) / (2.0 * n) * w1};
            double p[3], pu[3], pv[3], c[3], k1, k2;
            if (!tg_surface_point(s, q, p, pu, pv))
                continue;
            c[0] = pu[1] * pv[2] - pu[2] * pv[1];
            c[1] = pu[2] * pv[0] - pu[0] * pv[2];
            c[2] = pu[0] * pv[1] - pu[1] * pv[0];
            double da = sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]) * (w0 / n) * (w1 / (2.0 * n));
            for (int i = 0; i < 3; i++) {
                lo[i] = fmin(lo[i], p[i]);
                hi[i] = fmax(hi[i], p[i]);
            }
            area += da;
            if (!tg_surface_curvatures(s, q, &k1, &k2))
                continue;
            double k = k1 * k2;
            if (k > 0)
                pos += sqrt(k) * da;
            else
                neg += sqrt(-k) * da;
        }
    double diag = sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                       (hi[2] - lo[2]) * (hi[2] - lo[2]));
    double density = pos / (1.5 * sqrt(3.0)) + neg / (2 * sqrt(5.0));
    printf("area: %.6g\nsqrtK_elliptic: %.6g\nsqrtK_hyperbolic: %.6g\ndiag: %.6g\n", area, pos, neg,
           diag);
    for (double e = 1e-3; e > 5e-6; e /= 10)
        printf("optimum %.0e: %.0f\n", e, diag > 0 ? density / (e * diag) : 0);
    tg_job_free(job);
    return 0;
}
