/* eval.c - exact evaluation of a toric surface: points, derivatives,
 * normals (with limits where p_q1 vanishes), curvatures, edge analysis. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "toric.h"
#include "geom.h"

/* Value, gradient and Hessian (uu, uv, vv) of a scalar function of q. */
typedef struct {
    double f, g[2], h[3];
} jet1;

static double ipow(double x, int e)
{
    double r = 1;
    while (e-- > 0)
        r *= x;
    return r;
}

/* The facet form l(q) with its derivatives. */
static jet1 form_jet(const tg_surface *s, const tg_form *f, const double q[2])
{
    jet1 j = {0, {0, 0}, {0, 0, 0}};
    int proj = s->param[0].kind == TG_PARAM_PROJ;
    switch (f->kind) {
    case TG_FORM_T:
        if (proj) {
            j.f = sin(q[0]);
            j.g[0] = cos(q[0]);
            j.h[0] = -j.f;
        } else {
            j.f = q[0];
            j.g[0] = 1;
        }
        break;
    case TG_FORM_1MT:
        if (proj) {
            j.f = cos(q[0]);
            j.g[0] = -sin(q[0]);
            j.h[0] = -j.f;
        } else {
            j.f = 1 - q[0];
            j.g[0] = -1;
        }
        break;
    case TG_FORM_AFFINE:
        j.f = f->n.x * q[0] + f->n.y * q[1] + f->a;
        j.g[0] = f->n.x;
        j.g[1] = f->n.y;
        break;
    }
    return j;
}

/* l^e with derivatives, without dividing by l (l may be zero). */
static jet1 power_jet(jet1 l, int e)
{
    jet1 r = {1, {0, 0}, {0, 0, 0}};
    if (e == 0)
        return r;
    double pe = ipow(l.f, e), pe1 = ipow(l.f, e - 1), pe2 = e >= 2 ? ipow(l.f, e - 2) : 0;
    r.f = pe;
    for (int i = 0; i < 2; i++)
        r.g[i] = e * pe1 * l.g[i];
    double a = e * (e - 1) * pe2, c = e * pe1;
    r.h[0] = a * l.g[0] * l.g[0] + c * l.h[0];
    r.h[1] = a * l.g[0] * l.g[1] + c * l.h[1];
    r.h[2] = a * l.g[1] * l.g[1] + c * l.h[2];
    return r;
}

static jet1 mul_jet(jet1 a, jet1 b)
{
    jet1 r;
    r.f = a.f * b.f;
    r.g[0] = a.g[0] * b.f + a.f * b.g[0];
    r.g[1] = a.g[1] * b.f + a.f * b.g[1];
    r.h[0] = a.h[0] * b.f + 2 * a.g[0] * b.g[0] + a.f * b.h[0];
    r.h[1] = a.h[1] * b.f + a.g[0] * b.g[1] + a.g[1] * b.g[0] + a.f * b.h[1];
    r.h[2] = a.h[2] * b.f + 2 * a.g[1] * b.g[1] + a.f * b.h[2];
    return r;
}

static jet1 real_factor(const tg_surface *s, const tg_term *t, const double q[2])
{
    jet1 r = {t->coef, {0, 0}, {0, 0, 0}};
    for (int i = 0; i < s->nforms; i++)
        if (t->e[i])
            r = mul_jet(r, power_jet(form_jet(s, &s->forms[i], q), t->e[i]));
    return r;
}

/* e^{i k q} for k = 0 .. kmax, by repeated multiplication of e^{i q}: one
 * sincos per parameter instead of two libm calls per term. */
static void phase_table(double q, int kmax, double *c, double *sn)
{
    c[0] = 1;
    sn[0] = 0;
    if (kmax < 1)
        return;
    c[1] = cos(q);
    sn[1] = sin(q);
    for (int k = 2; k <= kmax; k++) {
        /* every 8th power fresh from libm, so rounding cannot pile up */
        if (k % 8 == 0) {
            c[k] = cos(k * q);
            sn[k] = sin(k * q);
        } else {
            c[k] = c[k - 1] * c[1] - sn[k - 1] * sn[1];
            sn[k] = sn[k - 1] * c[1] + c[k - 1] * sn[1];
        }
    }
}

/* cos and sin of f0 q0 + f1 q1 from the tables. */
static void phase(const double *c0, const double *s0, const double *c1, const double *s1,
                  int f0, int f1, double *c, double *sn)
{
    double a = c0[f0 < 0 ? -f0 : f0], b = f0 < 0 ? -s0[-f0] : s0[f0];
    double e = c1[f1 < 0 ? -f1 : f1], g = f1 < 0 ? -s1[-f1] : s1[f1];
    *c = a * e - b * g;
    *sn = b * e + a * g;
}

const char *tg_copy_name(int copy)
{
    static const char *names[4] = {"(+,+)", "(-,+)", "(+,-)", "(-,-)"};
    return names[copy & 3];
}

void tg_point_text(const tg_surface *s, const double q[2], int copy, char *buf, size_t size)
{
    char v0[32];
    if (s->param[0].kind == TG_PARAM_PROJ) {
        /* (1 - t : t) = (cos psi : sin psi) */
        double c = cos(q[0]), sn = sin(q[0]), den = c + sn;
        if (fabs(den) <= 1e-12 * (fabs(c) + fabs(sn)))
            snprintf(v0, sizeof v0, "infinity");
        else
            snprintf(v0, sizeof v0, "%.6g", sn / den);
    } else {
        snprintf(v0, sizeof v0, "%.6g", q[0]);
    }
    snprintf(buf, size, "%s = %s, %s = %.6g%s%s", s->param[0].name, v0, s->param[1].name, q[1],
             s->charts > 1 ? " in the copy " : "", s->charts > 1 ? tg_copy_name(copy) : "");
}

/* The homogeneous jet from each term's real factor rf[k] (with its
 * derivatives) and the phase tables of both parameters, to first (order 1)
 * or second order; *w_abs receives the size x0 would have without
 * cancellation (the sum of the absolute values of its contributions),
 * which is what "x0 = 0" is measured against, so the test does not depend
 * on the surface's size. */
static void jet_from(const tg_surface *s, jet1 *rf, const double *c0, const double *s0,
                     const double *c1, const double *s1, int copy, int order, tg_jet *j,
                     double *w_abs)
{
    memset(j, 0, sizeof *j);
    *w_abs = 0;
    for (int k = 0; k < s->nterms; k++) {
        const tg_term *t = &s->terms[k];
        jet1 r = rf[k];
        double sg = copy ? tg_copy_sign(copy, t->m) : 1, c = sg, sn = 0;
        if (t->pair) {
            phase(c0, s0, c1, s1, t->freq[0], t->freq[1], &c, &sn);
            c *= sg;
            sn *= sg;
        }
        double T[4], Tg[2][4];
        for (int i = 0; i < 4; i++) {
            T[i] = t->pc[i] * c + t->ps[i] * sn;
            double dT = t->pair ? -t->pc[i] * sn + t->ps[i] * c : 0;
            Tg[0][i] = t->freq[0] * dT;
            Tg[1][i] = t->freq[1] * dT;
        }
        *w_abs += fabs(r.f) * (fabs(t->pc[0] * c) + fabs(t->ps[0] * sn));
        for (int i = 0; i < 4; i++) {
            j->X[i] += r.f * T[i];
            j->Xu[i] += r.g[0] * T[i] + r.f * Tg[0][i];
            j->Xv[i] += r.g[1] * T[i] + r.f * Tg[1][i];
        }
        if (order < 2)
            continue;
        /* T'' = -f_a f_b T for the trigonometric factor */
        double f0 = t->freq[0], f1 = t->freq[1];
        for (int i = 0; i < 4; i++) {
            j->Xuu[i] += r.h[0] * T[i] + 2 * r.g[0] * Tg[0][i] - r.f * f0 * f0 * T[i];
            j->Xuv[i] += r.h[1] * T[i] + r.g[0] * Tg[1][i] + r.g[1] * Tg[0][i] - r.f * f0 * f1 * T[i];
            j->Xvv[i] += r.h[2] * T[i] + 2 * r.g[1] * Tg[1][i] - r.f * f1 * f1 * T[i];
        }
    }
}

enum { MAX_STACK_TERMS = 64 };

/* The jet at one point. */
static void jet(const tg_surface *s, const double q[2], int copy, int order, tg_jet *j,
                double *w_abs)
{
    double c0[TG_MAX_FREQ + 1], s0[TG_MAX_FREQ + 1], c1[TG_MAX_FREQ + 1], s1[TG_MAX_FREQ + 1];
    jet1 small[MAX_STACK_TERMS], *rf = small;
    if (s->nterms > MAX_STACK_TERMS && !(rf = malloc((size_t)s->nterms * sizeof *rf))) {
        memset(j, 0, sizeof *j);   /* no memory: reads as a point at infinity */
        *w_abs = 0;
        return;
    }
    phase_table(q[0], s->maxfreq[0], c0, s0);
    phase_table(q[1], s->maxfreq[1], c1, s1);
    for (int k = 0; k < s->nterms; k++)
        rf[k] = real_factor(s, &s->terms[k], q);
    jet_from(s, rf, c0, s0, c1, s1, copy, order, j, w_abs);
    if (rf != small)
        free(rf);
}

void tg_surface_jet(const tg_surface *s, const double q[2], tg_jet *j)
{
    double w;
    jet(s, q, 0, 2, j, &w);
}

/* x0 is not negligible: neither zero nor lost in cancellation. */
static int finite_point(const double X[4], double w_abs)
{
    return fabs(X[0]) > 1e-12 * w_abs && isfinite(X[0]) && isfinite(X[1]) &&
           isfinite(X[2]) && isfinite(X[3]);
}

/* p = Xbar/x0 and its first partials. */
static void affine1(const tg_jet *j, double p[3], double pu[3], double pv[3])
{
    double w = j->X[0];
    for (int i = 0; i < 3; i++) {
        p[i] = j->X[i + 1] / w;
        pu[i] = (j->Xu[i + 1] - j->Xu[0] * p[i]) / w;
        pv[i] = (j->Xv[i + 1] - j->Xv[0] * p[i]) / w;
    }
}

int tg_surface_point_c(const tg_surface *s, const double q[2], int copy, double p[3],
                       double pu[3], double pv[3])
{
    tg_jet j;
    double w;
    jet(s, q, copy, 1, &j, &w);
    if (!finite_point(j.X, w))
        return 0;
    double du[3], dv[3];
    affine1(&j, p, pu ? pu : du, pv ? pv : dv);
    return 1;
}

int tg_surface_point(const tg_surface *s, const double q[2], double p[3],
                     double pu[3], double pv[3])
{
    return tg_surface_point_c(s, q, 0, p, pu, pv);
}

/* Numerator M of p_u x p_v = M / x0^3, written so that it stays exact where
 * p_v vanishes identically (no division by x0 before the cross product). */
static void normal_numerator(const double X[4], const double Xu[4], const double Xv[4], double M[3])
{
    double a[3], b[3], c[3];
    cross3(Xu + 1, Xv + 1, a);
    cross3(X + 1, Xu + 1, b);
    cross3(Xv + 1, X + 1, c);
    for (int i = 0; i < 3; i++)
        M[i] = X[0] * a[i] + Xv[0] * b[i] + Xu[0] * c[i];
}

/* Scales n to unit length, or zeroes it when its length is not above
 * `scale`; both are measured without underflow (n is first divided by its
 * largest component). */
static int unit_or_zero(double n[3], double scale)
{
    double m = tg_fmax(fabs(n[0]), tg_fmax(fabs(n[1]), fabs(n[2])));
    if (!(m > 0) || !isfinite(m)) {
        n[0] = n[1] = n[2] = 0;
        return 0;
    }
    double a[3] = {n[0] / m, n[1] / m, n[2] / m}, len = sqrt(dot3(a, a));
    if (!(len > scale / m)) {
        n[0] = n[1] = n[2] = 0;
        return 0;
    }
    for (int i = 0; i < 3; i++)
        n[i] = a[i] / len;
    return 1;
}

/* The normal from a jet.  M = x0 (Xu x Xv) + ... counts as zero, rather
 * than noise, below 1e-11 of the size its three products would have
 * without cancellation: a measure in M's own units, so the decision does
 * not depend on the surface's size or the weights' scale. */
static int normal_of_jet(const tg_jet *j, double n[3])
{
    normal_numerator(j->X, j->Xu, j->Xv, n);
    double x = norm3(j->X + 1), u = norm3(j->Xu + 1), v = norm3(j->Xv + 1);
    double size = fabs(j->X[0]) * u * v + fabs(j->Xv[0]) * x * u + fabs(j->Xu[0]) * v * x;
    if (j->X[0] < 0)
        for (int i = 0; i < 3; i++)
            n[i] = -n[i];
    return unit_or_zero(n, 1e-11 * size);
}

int tg_surface_normal_c(const tg_surface *s, const double q[2], int copy, double n[3])
{
    tg_jet j;
    double w;
    jet(s, q, copy, 1, &j, &w);
    if (!finite_point(j.X, w)) {
        n[0] = n[1] = n[2] = 0;
        return 0;
    }
    return normal_of_jet(&j, n);
}

int tg_surface_normal(const tg_surface *s, const double q[2], double n[3])
{
    return tg_surface_normal_c(s, q, 0, n);
}

void tg_surface_point_projective(const tg_surface *s, const double q[2], int copy, double p[3])
{
    tg_jet j;
    double w;
    jet(s, q, copy, 0, &j, &w);
    double len = sqrt(j.X[0] * j.X[0] + j.X[1] * j.X[1] + j.X[2] * j.X[2] + j.X[3] * j.X[3]);
    double sg = j.X[0] < 0 ? -1 : 1;
    for (int i = 0; i < 3; i++)
        p[i] = len > 0 && isfinite(len) ? sg * j.X[i + 1] / len : 0;
}

int tg_surface_eval_d(const tg_surface *s, const double q[2], int copy, double p[3], double n[3],
                      double pu[3], double pv[3])
{
    tg_jet j;
    double w;
    jet(s, q, copy, 1, &j, &w);
    if (!finite_point(j.X, w))
        return 0;
    affine1(&j, p, pu, pv);
    return normal_of_jet(&j, n) ? 1 : 2;
}

int tg_surface_eval(const tg_surface *s, const double q[2], int copy, double p[3], double n[3])
{
    double du[3], dv[3];
    return tg_surface_eval_d(s, q, copy, p, n, du, dv);
}

/* ---- truncated power series in s = q0 - q0*, for normal limits ---- */

enum { SER = 14 };
typedef struct {
    double c[SER];
} series;

static series ser_mul(const series *a, const series *b)
{
    series r;
    memset(&r, 0, sizeof r);
    for (int i = 0; i < SER; i++)
        for (int k = 0; i + k < SER; k++)
            r.c[i + k] += a->c[i] * b->c[k];
    return r;
}

/* Snaps cos/sin of multiples of pi/2 to exact values, so that a facet
 * variable that vanishes there is exactly zero in the series. */
static double snap(double x) { return fabs(x) < 1e-15 ? 0 : x; }

/* Series of sin(x0 + a s) if want_sin, else cos(x0 + a s). */
static series trig_series(double x0, double a, int want_sin)
{
    series r;
    double c = snap(cos(x0)), sn = snap(sin(x0)), ak = 1, fact = 1;
    for (int k = 0; k < SER; k++) {
        /* d^k/dx^k of sin at x0: sin, cos, -sin, -cos ... */
        double dsin[4] = {sn, c, -sn, -c}, dcos[4] = {c, -sn, -c, sn};
        r.c[k] = (want_sin ? dsin[k % 4] : dcos[k % 4]) * ak / fact;
        ak *= a;
        fact *= k + 1;
    }
    return r;
}

static series form_series(const tg_surface *s, const tg_form *f, const double q[2])
{
    series r;
    memset(&r, 0, sizeof r);
    int proj = s->param[0].kind == TG_PARAM_PROJ;
    if (proj && f->kind != TG_FORM_AFFINE)
        return trig_series(q[0], 1, f->kind == TG_FORM_T);
    jet1 j = form_jet(s, f, q);
    r.c[0] = j.f;
    r.c[1] = j.g[0];
    return r;
}

typedef struct {
    series X[4], Xu[4], Xv[4];
} jet_series;

static void surface_series(const tg_surface *s, const double q[2], jet_series *js)
{
    memset(js, 0, sizeof *js);
    for (int k = 0; k < s->nterms; k++) {
        const tg_term *t = &s->terms[k];
        series r;
        memset(&r, 0, sizeof r);
        r.c[0] = t->coef;
        for (int i = 0; i < s->nforms; i++)
            if (t->e[i]) {
                series l = form_series(s, &s->forms[i], q);
                for (int e = 0; e < t->e[i]; e++)
                    r = ser_mul(&r, &l);
            }
        double th = t->freq[0] * q[0] + t->freq[1] * q[1];
        series cs = trig_series(th, t->freq[0], 0), sn = trig_series(th, t->freq[0], 1);
        if (!t->pair) {
            memset(&cs, 0, sizeof cs);
            memset(&sn, 0, sizeof sn);
            cs.c[0] = 1;
        }
        series rc = ser_mul(&r, &cs), rs = ser_mul(&r, &sn);
        for (int i = 0; i < 4; i++)
            for (int n = 0; n < SER; n++) {
                js->X[i].c[n] += rc.c[n] * t->pc[i] + rs.c[n] * t->ps[i];
                /* d/dq1 of pc cos + ps sin = f1 (ps cos - pc sin) */
                js->Xv[i].c[n] += t->freq[1] * (rc.c[n] * t->ps[i] - rs.c[n] * t->pc[i]);
            }
    }
    for (int i = 0; i < 4; i++)
        for (int n = 0; n + 1 < SER; n++)
            js->Xu[i].c[n] = (n + 1) * js->X[i].c[n + 1];
}

static void cross_series(const series *a, const series *b, series r[3])
{
    for (int i = 0; i < 3; i++) {
        int j = (i + 1) % 3, k = (i + 2) % 3;
        series p = ser_mul(&a[j], &b[k]), m = ser_mul(&a[k], &b[j]);
        for (int n = 0; n < SER; n++)
            r[i].c[n] = p.c[n] - m.c[n];
    }
}

int tg_surface_normal_limit(const tg_surface *s, const double q[2], int side,
                            double n[3])
{
    jet_series js;
    series a[3], b[3], c[3], M[3];
    surface_series(s, q, &js);
    cross_series(js.Xu + 1, js.Xv + 1, a);
    cross_series(js.X + 1, js.Xu + 1, b);
    cross_series(js.Xv + 1, js.X + 1, c);
    for (int i = 0; i < 3; i++) {
        series t0 = ser_mul(&js.X[0], &a[i]), t1 = ser_mul(&js.Xv[0], &b[i]),
               t2 = ser_mul(&js.Xu[0], &c[i]);
        for (int k = 0; k < SER; k++)
            M[i].c[k] = t0.c[k] + t1.c[k] + t2.c[k];
    }
    double big = 0;
    for (int k = 0; k < SER - 2; k++)
        for (int i = 0; i < 3; i++)
            big = fmax(big, fabs(M[i].c[k]));
    n[0] = n[1] = n[2] = 0;
    tg_jet j0;
    double w;
    jet(s, q, 0, 1, &j0, &w);
    if (!finite_point(j0.X, w))
        return 0;
    /* The last two orders are incomplete (X_u loses one), so stop before. */
    for (int k = 0; k < SER - 2; k++) {
        double v[3] = {M[0].c[k], M[1].c[k], M[2].c[k]};
        if (norm3(v) <= 1e-9 * big)
            continue;
        double sg = (js.X[0].c[0] < 0 ? -1 : 1) * ((k % 2 && side < 0) ? -1 : 1);
        for (int i = 0; i < 3; i++)
            n[i] = sg * v[i];
        return unit_or_zero(n, 0);
    }
    return 0;
}

/* Affine second partials from the homogeneous jet (p already known). */
static void affine2(const tg_jet *j, const double p[3], const double pu[3], const double pv[3],
                    double puu[3], double puv[3], double pvv[3])
{
    double w = j->X[0];
    for (int i = 0; i < 3; i++) {
        puu[i] = (j->Xuu[i + 1] - j->Xuu[0] * p[i] - 2 * j->Xu[0] * pu[i]) / w;
        puv[i] = (j->Xuv[i + 1] - j->Xuv[0] * p[i] - j->Xu[0] * pv[i] - j->Xv[0] * pu[i]) / w;
        pvv[i] = (j->Xvv[i + 1] - j->Xvv[0] * p[i] - 2 * j->Xv[0] * pv[i]) / w;
    }
}

/* In an orthonormal tangent frame (p_u = a e1, p_v = b e1 + c e2) the shape
 * operator is symmetric and its eigenvalues come without the sqrt(H^2 - K)
 * cancellation that costs half the digits at umbilics (sphere, pear poles). */
int tg_surface_curvatures_n(const tg_surface *s, const double q[2], int copy, double *k1,
                            double *k2, double n[3])
{
    tg_jet j;
    double p[3], pu[3], pv[3], puu[3], puv[3], pvv[3], w;
    jet(s, q, copy, 2, &j, &w);
    if (!finite_point(j.X, w) || !normal_of_jet(&j, n))
        return 0;
    affine1(&j, p, pu, pv);
    affine2(&j, p, pu, pv, puu, puv, pvv);
    double a = norm3(pu);
    if (!(a > 0))
        return 0;
    double b = dot3(pv, pu) / a, c2 = dot3(pv, pv) - b * b;
    if (!(c2 > 0))
        return 0;
    double c = sqrt(c2);
    /* Second fundamental form against -n: positive where the surface bends
     * away from n (the unit sphere with outward n has curvature +1). */
    double L = -dot3(puu, n), M = -dot3(puv, n), N = -dot3(pvv, n);
    double s11 = L / (a * a);
    double s12 = (M - L * b / a) / (a * c);
    double s22 = (N - 2 * M * b / a + L * b * b / (a * a)) / (c * c);
    double mid = 0.5 * (s11 + s22), rad = hypot(0.5 * (s11 - s22), s12);
    *k1 = mid - rad;
    *k2 = mid + rad;
    return isfinite(*k1) && isfinite(*k2);
}

int tg_surface_curvatures_c(const tg_surface *s, const double q[2], int copy, double *k1,
                            double *k2)
{
    double n[3];
    return tg_surface_curvatures_n(s, q, copy, k1, k2, n);
}

int tg_surface_curvatures(const tg_surface *s, const double q[2], double *k1, double *k2)
{
    return tg_surface_curvatures_c(s, q, 0, k1, k2);
}

static int vanishes(const tg_surface *s, const tg_form *f, double q0)
{
    const double eps = 1e-12;
    int proj = s->param[0].kind == TG_PARAM_PROJ;
    if (f->kind == TG_FORM_AFFINE)
        return 0;
    if (proj) {
        double r = fmod(q0, TG_PI);
        int at0 = fabs(r) < eps || fabs(r - TG_PI) < eps;
        int at90 = fabs(r - TG_PI / 2) < eps;
        return f->kind == TG_FORM_T ? at0 : at90;
    }
    return f->kind == TG_FORM_T ? fabs(q0) < eps : fabs(q0 - 1) < eps;
}

tg_edge_kind tg_surface_edge(const tg_surface *s, double q0)
{
    int any = 0, survivors = 0, g = 0, all_odd = 1;
    for (int i = 0; i < s->nforms; i++)
        any |= vanishes(s, &s->forms[i], q0);
    if (!any || s->param[1].kind != TG_PARAM_ANGLE)
        return TG_EDGE_PLAIN;
    for (int k = 0; k < s->nterms; k++) {
        const tg_term *t = &s->terms[k];
        int alive = 1;
        for (int i = 0; i < s->nforms; i++)
            if (t->e[i] && vanishes(s, &s->forms[i], q0))
                alive = 0;
        if (!alive)
            continue;
        survivors++;
        if (t->pair)
            g = tg_gcd(g, t->freq[1]);
        all_odd &= t->pair && (t->freq[1] & 1);
    }
    if (!survivors)
        return TG_EDGE_BAD;
    if (g == 0)
        return TG_EDGE_POINT;
    /* every frequency odd: X(q1 + pi) = -X(q1), the same projective point,
     * so the curve is run twice (it passes through infinity: x0 changes
     * sign on it, which only a whole surface allows) */
    if (all_odd && s->param[1].periodic && s->param[1].hi - s->param[1].lo >= TG_TWO_PI - 1e-9)
        return TG_EDGE_FOLD;
    if (g == 1)
        return TG_EDGE_PLAIN;
    return g == 2 && s->param[1].periodic ? TG_EDGE_FOLD : TG_EDGE_BAD;
}

int tg_surface_ruling_curvature(const tg_surface *s, const double q[2], const double n[3],
                                double *kappa)
{
    tg_jet j;
    double p[3], pu[3], pv[3], puu[3], puv[3], pvv[3], w;
    jet(s, q, 0, 2, &j, &w);
    if (!finite_point(j.X, w))
        return 0;
    affine1(&j, p, pu, pv);
    affine2(&j, p, pu, pv, puu, puv, pvv);
    double l2 = dot3(pu, pu);
    if (!(l2 > 0))
        return 0;
    /* positive where the curve bends away from n, as tg_surface_curvatures */
    *kappa = -dot3(puu, n) / l2;
    return isfinite(*kappa);
}

/* ---- every node of a grid at once ------------------------------------------ */

/* On a grid domain the real factors depend on q0 only (q1 is an angle) and
 * the phases split by parameter, so they are computed once per row and
 * once per column: each node costs only the sum over the terms. */
int tg_surface_eval_grid(const tg_surface *s, const double *a, int na, const double *b, int nb,
                         double *pos, double *nrm, uint8_t *kind)
{
    size_t nt = (size_t)s->nterms, k1 = (size_t)s->maxfreq[1] + 1, k0 = (size_t)s->maxfreq[0] + 1;
    jet1 *rf = malloc((nt ? nt : 1) * sizeof *rf);
    double *col = malloc(2 * k1 * (size_t)nb * sizeof *col), *c0 = malloc(2 * k0 * sizeof *c0);
    int rc = rf && col && c0 ? 0 : -1;
    for (int j = 0; j < nb && !rc; j++)
        phase_table(b[j], s->maxfreq[1], col + 2 * k1 * (size_t)j, col + 2 * k1 * (size_t)j + k1);
    for (int i = 0; i < na && !rc; i++) {
        double q[2] = {a[i], b[0]}, du[3], dv[3], w;
        phase_table(a[i], s->maxfreq[0], c0, c0 + k0);
        for (size_t t = 0; t < nt; t++)
            rf[t] = real_factor(s, &s->terms[t], q);
        for (int j = 0; j < nb; j++) {
            size_t n = (size_t)i * (size_t)nb + (size_t)j;
            const double *cj = col + 2 * k1 * (size_t)j;
            tg_jet jt;
            jet_from(s, rf, c0, c0 + k0, cj, cj + k1, 0, 1, &jt, &w);
            double *p = &pos[3 * n], *nv = &nrm[3 * n];
            if (!finite_point(jt.X, w)) {
                kind[n] = 0;
                continue;
            }
            affine1(&jt, p, du, dv);
            kind[n] = normal_of_jet(&jt, nv) ? 1 : 2;
        }
    }
    free(rf);
    free(col);
    free(c0);
    return rc;
}
