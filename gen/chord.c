/* chord.c - the chord error: how far a face's point is from the surface
 * (tg_point_deviation, which the refinement measures with too), and the
 * measured chord error of a finished mesh.  Each corner's domain point comes back
 * from its uv (uv is the domain point scaled to [0, 1]^2, on each side of a
 * seam its own, at a pole its face's direction), so the measurement needs
 * nothing but the mesh and the surface. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "geom.h"
#include "toric.h"

/* The surface point nearest to y within reach of q: Gauss-Newton steps
 * towards y's foot point, each halved until it comes nearer to y (up to
 * STEP_HALVINGS times), while x lies farther than sqrt(reach2) to the
 * side of y in its tangent plane (up to FOOT_STEPS steps).  On entry x, n,
 * pu, pv are the point, unit normal and partials at q; on return x and n
 * are the nearest point found (unchanged when no step came nearer). */
enum { FOOT_STEPS = 4, STEP_HALVINGS = 4 };
static void foot_point(const tg_surface *s, const double q0[2], int copy, const double y[3],
                       double reach2, double x[3], double n[3], double pu[3], double pv[3])
{
    double q[2] = {q0[0], q0[1]};
    for (int it = 0; it < FOOT_STEPS; it++) {
        double e[3];
        sub3(x, y, e);
        double en = dot3(e, n), d2 = dot3(e, e);
        if (!(d2 - en * en > reach2))
            return;
        double guu = dot3(pu, pu), guv = dot3(pu, pv), gvv = dot3(pv, pv);
        double det = guu * gvv - guv * guv;
        if (!(det > 1e-12 * guu * gvv))
            return;
        double eu = dot3(pu, e), ev = dot3(pv, e);
        double step[2] = {-(gvv * eu - guv * ev) / det, -(guu * ev - guv * eu) / det};
        int k = 0;
        for (; k <= STEP_HALVINGS; k++, step[0] *= 0.5, step[1] *= 0.5) {
            double q2[2] = {q[0] + step[0], q[1] + step[1]}, x2[3], n2[3], u2[3], v2[3], e2[3];
            if (tg_surface_eval_d(s, q2, copy, x2, n2, u2, v2) != 1)
                continue;
            sub3(x2, y, e2);
            if (!(dot3(e2, e2) < d2))
                continue;
            memcpy(q, q2, sizeof q);
            memcpy(x, x2, 3 * sizeof *x);
            memcpy(n, n2, 3 * sizeof *n);
            memcpy(pu, u2, 3 * sizeof *pu);
            memcpy(pv, v2, 3 * sizeof *pv);
            break;
        }
        if (k > STEP_HALVINGS)
            return;
    }
}

double tg_point_deviation(const tg_surface *s, const double q[2], int copy, const double flat[3],
                          int normal_only, const double *a, const double *b, double reach2,
                          double x[3])
{
    double n[3], pu[3], pv[3], e[3];
    int r = tg_surface_eval_d(s, q, copy, x, n, pu, pv);
    if (!r)
        return INFINITY;
    sub3(x, flat, e);
    double en = dot3(e, n);
    if (!normal_only || r != 1 || !(dot3(e, e) - en * en > reach2))
        return chord_gap(x, flat, n, normal_only, a, b);
    /* x lies well to the side of flat: the normal part there is off by the
     * surface's bending between x and flat's foot point, so it is taken at
     * a point nearer to that foot as well, and the larger counts (the
     * measure stays conservative where the foot is found badly; taking
     * the foot's alone also made the refinement's path longer, 65 % more
     * faces on one random spec, for a mesh no closer to the surface) */
    double y[3], m[3], ey[3];
    memcpy(y, x, sizeof y);
    memcpy(m, n, sizeof m);
    foot_point(s, q, copy, flat, reach2, y, m, pu, pv);
    sub3(y, flat, ey);
    double dev = fmax(fabs(en), fabs(dot3(ey, m)));
    return a ? fmax(dev, line_gap(x, a, b)) : dev;
}

static void corner_param(const tg_surface *s, const tg_mesh *m, uint32_t a, double q[2])
{
    for (int k = 0; k < 2; k++)
        q[k] = s->param[k].lo + m->uv[2 * (size_t)a + k] * (s->param[k].hi - s->param[k].lo);
}

/* Distance along the surface normal between the face's point at
 * barycentric b and the surface point at the same barycentric domain point
 * (the whole distance where there is no normal); on a boundary edge
 * (edge k, from corner k to k+1) also the distance to that edge's line. */
static double deviation(const tg_surface *s, const tg_mesh *m, uint32_t f, const double b[3],
                        int edge, double reach2)
{
    double q[2] = {0, 0}, flat[3] = {0, 0, 0}, x[3];
    for (int k = 0; k < 3; k++) {
        double qk[2];
        corner_param(s, m, m->tri_attr[3 * (size_t)f + k], qk);
        q[0] += b[k] * qk[0];
        q[1] += b[k] * qk[1];
        for (int i = 0; i < 3; i++)
            flat[i] += b[k] * m->pos[3 * (size_t)m->tri[3 * (size_t)f + k] + i];
    }
    int chart = m->fchart ? m->fchart[f] : 0;
    const uint32_t *t = &m->tri[3 * (size_t)f];
    const double *a = edge >= 0 ? &m->pos[3 * (size_t)t[edge]] : NULL;
    const double *c = edge >= 0 ? &m->pos[3 * (size_t)t[(edge + 1) % 3]] : NULL;
    return tg_point_deviation(s, q, chart, flat, 1, a, c, reach2, x);
}

/* Bit k of flags[f]: edge k of face f is on the boundary (one face).  The
 * points on an edge are measured from each of its faces, as the
 * refinement measures them: whether the normal part is taken at steps
 * towards the foot point too depends on the face's shape
 * (chord_side_reach2). */
static unsigned char *edge_flags(const tg_mesh *m, const tg_adjacency *a)
{
    unsigned char *fl = calloc(m->nfaces ? m->nfaces : 1, 1);
    if (!fl || !a)
        return fl;
    for (uint32_t e = 0; e < a->nedges; e++) {
        const tg_edge_use *u = &a->use[a->first[e]];
        if (tg_edge_faces(a, e) == 1)
            fl[u->face] |= (unsigned char)(1u << u->corner);
    }
    return fl;
}

/* The largest deviation at the points (i, j, k) / n of face f's
 * barycentric lattice that are not corners, with skip > 0 not those of the
 * lattice of step skip / n either (flags: edge_flags). */
static double lattice_error(const tg_surface *s, const tg_mesh *m, uint32_t f,
                            unsigned char flags, double reach2, int n, int skip)
{
    double b[LATTICE_MAX][3], err = 0;
    int edge[LATTICE_MAX], np = lattice_points(n, skip, b, edge);
    for (int p = 0; p < np; p++) {
        int boundary = edge[p] >= 0 && (flags >> edge[p] & 1);
        err = fmax(err, deviation(s, m, f, b[p], boundary ? edge[p] : -1, reach2));
    }
    return err;
}

double tg_mesh_chord_error(const tg_surface *s, const tg_mesh *m, const tg_adjacency *a)
{
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (uint32_t v = 0; v < m->nverts; v++)
        for (int k = 0; k < 3; k++) {
            lo[k] = fmin(lo[k], m->pos[3 * (size_t)v + k]);
            hi[k] = fmax(hi[k], m->pos[3 * (size_t)v + k]);
        }
    double ext[3] = {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]}, diag = norm3(ext), err = 0;
    unsigned char *fl = edge_flags(m, a);
    if (!fl)
        return -1;
    /* the 1/5 lattice and the centroid of every face, then the 1/10
     * lattice where a face comes near the tolerance it was refined to (the
     * points and the rule of the refinement, refine.c), on a grid near the
     * largest of the first pass */
    float *coarse = malloc((m->nfaces ? m->nfaces : 1) * sizeof *coarse);
    if (!coarse) {
        free(fl);
        return -1;
    }
    for (uint32_t f = 0; f < m->nfaces; f++) {
        double c[3] = {1.0 / 3, 1.0 / 3, 1.0 / 3};
        double r2 = chord_side_reach2(m->pos, &m->tri[3 * (size_t)f]);
        double e = fmax(lattice_error(s, m, f, fl[f], r2, 5, 0), deviation(s, m, f, c, -1, r2));
        coarse[f] = (float)e;
        err = fmax(err, e);
    }
    /* (the bound lowered by a float's rounding of the first pass's value,
     * so that no face the refinement measured finely is left out) */
    double bound = m->tolerance > 0 ? m->tolerance * diag : err;
    for (uint32_t f = 0; f < m->nfaces; f++)
        if ((double)coarse[f] * TG_CHORD_FINE_MARGIN > bound * (1 - 1e-6))
            err = fmax(err, lattice_error(s, m, f, fl[f],
                                          chord_side_reach2(m->pos, &m->tri[3 * (size_t)f]), 10, 2));
    free(coarse);
    free(fl);
    return diag > 0 ? err / diag : 0;
}
