/* toric.h - a toric surface: polygon, real structure, terms, evaluation.
 *
 * Built from a parsed spec (spec.h).  For each lattice point m the term is
 *     coef(m) * prod_i l_i^{h_i(m)} * T_m(angles)
 * where the l_i are the real facet variables (t, 1-t; or, for the standard
 * real structure, the affine facet forms on the polygon itself), coef(m) is
 * the multinomial coefficient of the real exponents (so the real factors are
 * Bernstein polynomials B_i^n(t), as the paper writes them), and T_m is the
 * control point P_m, or P^c cos(k.angles) + P^s sin(k.angles) for a
 * conjugate pair.
 *
 * The surface has exactly two parameters q = (q0, q1):
 *   - t and an angle (a reflection or swap: one real normal direction);
 *   - psi and an angle, for "domain t all": (1-t : t) = (cos psi : sin psi),
 *     psi in [0, pi), covers t over the whole projective line;
 *   - two angles (central symmetry: two conjugate pairs of normals);
 *   - the lattice coordinates (x, y) on the polygon (standard structure).
 * Angles are scaled so that their frequencies have gcd 1: the paper's alpha
 * is 2 arg z when only even powers of z occur. */
#ifndef TG_TORIC_H
#define TG_TORIC_H

#include <stdint.h>

#include "lattice.h"
#include "spec.h"
#include "toricgen.h"

typedef enum {
    TG_PARAM_REAL,          /* t on an interval */
    TG_PARAM_PROJ,          /* psi in [0, pi): t over the projective line */
    TG_PARAM_ANGLE,         /* an angle on an interval of length <= 2 pi */
    TG_PARAM_LATTICE,       /* a lattice coordinate (standard structure) */
} tg_param_kind;

typedef struct {
    tg_param_kind kind;
    char name[TG_NAME_LEN];
    double lo, hi;
    int periodic;           /* the domain wraps: hi is glued to lo */
} tg_param;

typedef enum {
    TG_FORM_T,              /* t (REAL) or sin psi (PROJ) */
    TG_FORM_1MT,            /* 1 - t (REAL) or cos psi (PROJ) */
    TG_FORM_AFFINE,         /* <n, (x,y)> + a on the polygon (standard) */
} tg_form_kind;

typedef struct {
    tg_form_kind kind;
    tg_lpt n;               /* the normal of nu this form belongs to */
    int a;                  /* support offset */
} tg_form;

typedef struct {
    tg_lpt m, m2;           /* m2 = c(m); m2 == m for a real point */
    char label[TG_NAME_LEN];
    double coef;
    int e[TG_MAX_NORMALS];  /* exponent of each real form */
    int freq[2];            /* frequency on q0, q1 (nonzero only on angles) */
    int pair;               /* T_m = pc cos + ps sin; else T_m = pc */
    double pc[4], ps[4];
} tg_term;

typedef struct {
    tg_lpt m;
    int theta_vol2;         /* Vol2(Theta_m); != 1: singular (Theorem 2.6) */
} tg_vertex_info;

struct tg_surface {
    char name[TG_NAME_LEN];
    char title[160];
    int standard;           /* standard real structure: domain = polygon */
    tg_polygon poly;
    int nlattice, vol2;
    tg_vertex_info vinfo[TG_MAX_POLY];

    int nnormals;           /* the collection nu actually used */
    tg_lpt nu[TG_MAX_NORMALS];
    tg_role nu_role[TG_MAX_NORMALS];

    tg_param param[2];
    int nforms;
    tg_form forms[TG_MAX_NORMALS];
    int nterms;
    tg_term *terms;         /* owned */
    int res[2];             /* default mesh resolution (segments) */
    double tolerance;       /* the spec's chord-error tolerance, 0: default */
    int maxfreq[2];         /* largest |frequency| on each parameter */
    int charts;             /* sign copies of a whole real toric surface: bit
                               e1 + 2 e2 for (+-1, +-1); 1 = the patch over the
                               polygon itself */
    int covering;           /* times the domain covers the image (1 unless refused) */
    char covering_note[400];/* how the spec's domain was reduced, or "" */
    int twist;              /* the angle's ends are glued with t -> -t */
    int whole;              /* the spec asks for a closed whole: 'domain all',
                               'domain signs', 'domain t all' */
    int at_infinity;        /* a whole surface that meets x0 = 0: 1, or 2 when
                               it only comes too close to tell (no bounded mesh;
                               its topology is still known) */
    int infinity_copy;      /* ... where: sign copy and domain point */
    double infinity_q[2];
    int bounded_charts;     /* the copies on which x0 keeps one sign */
    int nvalues;            /* the spec's named numbers after -D (scenes */
    tg_spec_param values[TG_MAX_PARAMS];    /* declare them for templates) */
};

/* Checks the spec against the polygon and real structure and builds the
 * surface.  Every semantic error is reported at the spec position it
 * concerns.  Returns 0, or -1 with d set and *s left empty. */
int tg_surface_build(const tg_spec *spec, tg_surface *s, tg_diag *d);
void tg_surface_free(tg_surface *s);

/* Where covering errors are reported. */
typedef struct {
    tg_loc poly_loc, normals_loc, domain_loc;
} tg_covering_ctx;

/* Decides from the terms how many times the domain covers the surface and
 * reduces it to a fundamental domain, or refuses (covering.c).  Sets
 * covering, covering_note and twist.  Returns 0, or -1 with d set. */
int tg_surface_reduce_covering(tg_surface *s, const tg_covering_ctx *cx, tg_diag *d);

enum { TG_MAX_FREQ = 256 };    /* frequencies beyond are refused */

/* Homogeneous point X(q) in R^4 with first and second partials. */
typedef struct {
    double X[4], Xu[4], Xv[4], Xuu[4], Xuv[4], Xvv[4];
} tg_jet;
void tg_surface_jet(const tg_surface *s, const double q[2], tg_jet *j);

/* tg_surface_point and tg_surface_normal (toricgen.h) are in eval.c: the
 * point is at infinity where |x0| is negligible against the sum of its
 * contributions; the normal is the direction of p_u x p_v.  The _c forms
 * evaluate sign copy `copy` of a whole real toric surface (0: the patch
 * over the polygon itself). */
int tg_surface_point_c(const tg_surface *s, const double q[2], int copy, double p[3],
                       double pu[3], double pv[3]);
int tg_surface_normal_c(const tg_surface *s, const double q[2], int copy, double n[3]);
int tg_surface_curvatures_c(const tg_surface *s, const double q[2], int copy, double *k1,
                            double *k2);
/* The same, with the unit normal there (that of tg_surface_normal_c) from
 * the same evaluation: for callers that need both at every vertex. */
int tg_surface_curvatures_n(const tg_surface *s, const double q[2], int copy, double *k1,
                            double *k2, double n[3]);

/* The sign of lattice point m on sign copy `copy` of a whole real toric
 * surface: (-1)^(e1 m.x + e2 m.y), copy = e1 + 2 e2; and the copy's name,
 * "(+,-)" for e = (0, 1). */
static inline double tg_copy_sign(int copy, tg_lpt m)
{
    int odd = ((copy & 1) && (m.x & 1)) ^ ((copy & 2) && (m.y & 1));
    return odd ? -1 : 1;
}
const char *tg_copy_name(int copy);

/* "t = 0.5, phi = 1.5708" for the domain point q, in the spec's terms (psi
 * of "domain t all" back to t, "t = infinity" included), with " in the
 * copy (+,-)" for a sign copy of a whole surface; for messages. */
void tg_point_text(const tg_surface *s, const double q[2], int copy, char *buf, size_t size);

/* Whether x0 vanishes on the domain of one of the sign copies in the mask
 * `copies` (infinity.c): 0 no (proved by interval bounds), 1 yes, at q in
 * copy *copy, 2 undecided (it comes so close to 0 near q that no bound
 * separates them). */
int tg_surface_find_infinity(const tg_surface *s, int copies, int *copy, double q[2]);

/* The homogeneous point at q normalized to a unit 4-vector with x0 >= 0,
 * its (x1, x2, x3) in p: finite everywhere, also at infinity; what a mesh
 * of a surface that meets infinity is built on (for its topology). */
void tg_surface_point_projective(const tg_surface *s, const double q[2], int copy, double p[3]);

/* Point and unit normal from one first-order jet: returns 0 (point at
 * infinity), 1, or 2 (a point without normal; n zeroed). */
int tg_surface_eval(const tg_surface *s, const double q[2], int copy, double p[3], double n[3]);

/* tg_surface_eval, and the point's first partials in pu, pv (on return 1
 * or 2). */
int tg_surface_eval_d(const tg_surface *s, const double q[2], int copy, double p[3], double n[3],
                      double pu[3], double pv[3]);

/* The chord error at one point of a face: how far the face's point flat is
 * from the surface, judged from the surface point x at the face's domain
 * point q (copy: the sign copy), as chord_gap (geom.h) measures it.  Where
 * x lies to the side of flat by more than sqrt(reach2) in its tangent
 * plane, the normal part there can miss the surface's bending over that
 * distance, so the normal part at the point that Gauss-Newton steps from q
 * towards flat's foot point reach is measured too, and the larger of the
 * two counts.  Returns INFINITY at a point at infinity. */
/* How near the largest deviation on a face's lattice of step 1/5 must
 * come to a bound before the face is also measured on the lattice of step
 * 1/10.  A deviation that is quadratic over the face (up to a cubic term)
 * peaks at most 3.7 % above its largest value on the 1/5 lattice, the edge
 * midpoints and the centroid; faces next to a horn point of the 2-horn
 * biangle peaked 4.4 % above.  With the finer lattice on those faces the
 * independent checker (tests/check_implicit.c) finds the catalogue's
 * meshes within their tolerance; it costs about a fifth more time. */
#define TG_CHORD_FINE_MARGIN 1.05

double tg_point_deviation(const tg_surface *s, const double q[2], int copy, const double flat[3],
                          int normal_only, const double *a, const double *b, double reach2,
                          double x[3]);

/* tg_surface_eval at every node (a[i], b[j]) of a grid domain (not the
 * standard structure: its real factors depend on both parameters), node
 * (i, j) at index i * nb + j of pos, nrm (3 each) and kind (the return
 * code).  Real factors are computed once per row, phases once per column.
 * Returns 0, or -1 when memory runs out. */
int tg_surface_eval_grid(const tg_surface *s, const double *a, int na, const double *b, int nb,
                         double *pos, double *nrm, uint8_t *kind);

/* Limit of the unit normal at q approached along q0 from the side
 * sign(side) (+1: from larger q0), at fixed q1.  Exact: it is the leading
 * Taylor coefficient in q0 of the cross product numerator.  Works where
 * p_q1 vanishes identically (poles, apexes, horn points).  Returns 0 if
 * no coefficient up to a fixed order is nonzero. */
int tg_surface_normal_limit(const tg_surface *s, const double q[2], int side,
                            double n[3]);

/* Principal curvatures k1 <= k2 at q, positive where the surface bends
 * away from the normal of tg_surface_normal (the unit sphere with outward
 * normal has +1).  Returns 0 where the normal does not exist. */
int tg_surface_curvatures(const tg_surface *s, const double q[2], double *k1,
                          double *k2);

/* Normal curvature, against the unit normal n, of the curve q1 = const at
 * q (the ruling through a pole, where the surface's own curvature formula
 * has no tangent frame): -p_q0q0 . n / |p_q0|^2.  Returns 0 if undefined. */
int tg_surface_ruling_curvature(const tg_surface *s, const double q[2], const double n[3],
                                double *kappa);

/* What the curve q0 = value is on the surface, decided from the terms
 * (not from coordinates): where a real facet variable vanishes only the
 * terms of one face of the polygon survive. */
typedef enum {
    TG_EDGE_PLAIN,          /* an ordinary curve (or no facet variable vanishes) */
    TG_EDGE_POINT,          /* collapses to one point: pole, apex, horn point */
    TG_EDGE_FOLD,           /* a curve covered twice: q1 ~ q1 + pi (Moebius core,
                               cross-cap rim) */
    TG_EDGE_BAD,            /* covered more than twice, or every term vanishes */
} tg_edge_kind;
tg_edge_kind tg_surface_edge(const tg_surface *s, double q0);

/* tg_surface_describe (toricgen.h, describe.c) writes e.g.
 * "P0 B0^2(t) + B1^2(t) (P1c cos phi + P1s sin phi) + P2 B2^2(t)". */

#endif
