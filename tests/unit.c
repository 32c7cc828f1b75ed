/* tests/unit.c - one small named test per behaviour of the library
 * (cJSON style).  Built with AddressSanitizer and UBSan against
 * build/san/libtoricgen.a; the public API is toricgen.h, and the tests of
 * internal stages (lexer, expressions, lattice, evaluation) include their
 * headers.  Prints "ok NAME 0.012s" or "FAIL NAME: why" per test and
 * "unit: done" at the end.
 *
 *   build/unit [PATTERN]   only the tests whose names contain PATTERN */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "conepoint.h"
#include "crossing.h"
#include "decimate.h"
#include "distfield.h"
#include "edgemap.h"
#include "expr.h"
#include "lattice.h"
#include "levelplanes.h"
#include "levelsplit.h"
#include "lex.h"
#include "marching.h"
#include "out.h"
#include "pieces.h"
#include "spec.h"
#include "toric.h"
#include "toricgen.h"

static int failures;
static const char *current;

#define CHECK(cond)                                                             \
    do {                                                                        \
        if (!(cond)) {                                                          \
            printf("FAIL %s: %s (line %d)\n", current, #cond, __LINE__);        \
            failures++;                                                         \
            return;                                                             \
        }                                                                       \
    } while (0)

#define TEST(name) static void name(void)

static const char sphere_spec[] =
    "name sphere\n"
    "polygon (0,0) (1,0) (1,1) (0,1)\n"
    "involution (y, x)\n"
    "normals (1,1):t (-1,-1):1-t (1,-1):z (-1,1):zbar\n"
    "point P0 (0,0) = E0 - E3\n"
    "pair P1 (1,0) (0,1) cos E1 sin E2\n"
    "point P2 (1,1) = E0 + E3\n";

static const char moebius_spec[] =
    "name moebius\n"
    "polygon (1,0) (2,0) (0,2) (0,1)\n"
    "involution (y, x)\n"
    "normals (1,0):z (0,1):zbar (-1,-1):t\n"
    "domain t [0, 1/2]\n"
    "point P1 (1,1) = E0\n"
    "pair P1 (2,0) (0,2) cos E1 sin E2\n"
    "pair P0 (1,0) (0,1) cos E2 - E3 sin E2 + E3\n";

static int parse(const char *text, tg_spec *s, tg_diag *d)
{
    memset(d, 0, sizeof *d);
    return tg_spec_parse(text, strlen(text), "t.toric", NULL, 0, s, d);
}

static int build(const char *text, tg_spec *sp, tg_surface *s, tg_diag *d)
{
    if (parse(text, sp, d))
        return -1;
    return tg_surface_build(sp, s, d);
}

/* A meshed job from spec text (res: segments, 0 for the spec's). */
static tg_job *job_of(const char *text, int r0, int r1, tg_diag *d)
{
    memset(d, 0, sizeof *d);
    tg_mesh_options mo = {.res = {r0, r1}};
    tg_job *job = tg_job_from_text(text, strlen(text), "t.toric", NULL, 0, d);
    if (job && tg_job_mesh(job, &mo, d)) {
        tg_job_free(job);
        return NULL;
    }
    return job;
}

/* A mesh of spec text, with its topology. */
static tg_mesh *mesh_of(const char *text, int r0, int r1, tg_topology *t, tg_diag *d)
{
    tg_spec sp;
    tg_surface s;
    tg_mesh *m = NULL;
    tg_mesh_options mo = {.res = {r0, r1}};
    memset(d, 0, sizeof *d);
    if (tg_spec_parse(text, strlen(text), "t.toric", NULL, 0, &sp, d))
        return NULL;
    if (!tg_surface_build(&sp, &s, d)) {
        m = tg_mesh_build(&s, &mo, d);
        tg_adjacency *a = m ? tg_adjacency_build(m) : NULL;
        if (m && (!a || tg_topology_compute(m, a, t))) {
            tg_mesh_free(m);
            m = NULL;
        }
        tg_adjacency_free(a);
        tg_surface_free(&s);
    }
    tg_spec_free(&sp);
    return m;
}

TEST(fmt_double_round_trips)
{
    double xs[] = {0.1, 1.0 / 3, 1e-300, 6.02214076e23, 123456789.123456789, -2.5, 4.0 / 3 * 3.14159265358979};
    char buf[32];
    for (size_t i = 0; i < sizeof xs / sizeof *xs; i++)
        CHECK(strtod(tg_fmt_double(buf, xs[i]), NULL) == xs[i]);
    CHECK(!strcmp(tg_fmt_double(buf, 0.1), "0.1"));
    CHECK(!strcmp(tg_fmt_double(buf, -0.0), "0"));
    CHECK(!strcmp(tg_fmt_double(buf, 2), "2"));
}

TEST(membuf_collects_output)
{
    tg_membuf b = {0};
    tg_out o = {tg_membuf_write, &b, 0};
    tg_out_str(&o, "a=");
    tg_out_double(&o, 0.5);
    tg_out_printf(&o, ";%d", 7);
    CHECK(!o.failed && !strcmp(b.data, "a=0.5;7"));
    tg_membuf_free(&b);
}

TEST(lexer_positions)
{
    tg_diag d = {0};
    tg_lexer lx;
    const char *src = "name x # comment\n  polygon (1,-2)";
    tg_lex_init(&lx, src, strlen(src), &d);
    CHECK(tg_tok_word(&lx.tok, "name") && lx.tok.loc.line == 1 && lx.tok.loc.col == 1);
    tg_lex_next(&lx);
    tg_lex_next(&lx);
    CHECK(lx.tok.kind == TK_NEWLINE);
    tg_lex_next(&lx);
    CHECK(tg_tok_word(&lx.tok, "polygon") && lx.tok.loc.line == 2 && lx.tok.loc.col == 3);
}

static double eval_num(const char *src, int *err)
{
    tg_diag d = {0};
    tg_lexer lx;
    tg_value v;
    tg_expr_env env = {NULL, 0, NULL, 0, NULL};
    tg_lex_init(&lx, src, strlen(src), &d);
    *err = tg_expr_eval(&lx, &env, 1, &v) || v.is_point;
    return v.v[0];
}

TEST(expr_precedence)
{
    int err;
    CHECK(eval_num("-2^2", &err) == -4 && !err);
    CHECK(eval_num("2^3^2", &err) == 512 && !err);
    CHECK(eval_num("1/2 + 3*4", &err) == 12.5 && !err);
    CHECK(fabs(eval_num("sqrt(2)^2", &err) - 2) < 1e-15 && !err);
    CHECK(fabs(eval_num("cos(pi)", &err) + 1) < 1e-15 && !err);
}

TEST(expr_points)
{
    tg_diag d = {0};
    tg_lexer lx;
    tg_value v;
    tg_expr_env env = {NULL, 0, NULL, 0, NULL};
    const char *src = "2*(E0 + E3)/4 - (0, 1, 0, 0)";
    tg_lex_init(&lx, src, strlen(src), &d);
    CHECK(!tg_expr_eval(&lx, &env, 1, &v));
    CHECK(v.is_point && v.v[0] == 0.5 && v.v[1] == -1 && v.v[2] == 0 && v.v[3] == 0.5);
}

/* A sum that cancels to under 1e-7 of its terms is reported once, with the
 * parameters it reads; an exact zero or an ordinary difference is not. */
TEST(expr_cancellation_warns)
{
    tg_spec_param par[2] = {{"d", 3.0000000001, {0, 0}, 0}, {"c", 3, {0, 0}, 0}};
    const char *srcs[3] = {"d^2 - c^2", "c^2 - 9", "d - 1"};
    int want[3] = {1, 0, 0};
    for (int i = 0; i < 3; i++) {
        char w[200] = "";
        tg_loc at = {0, 0};
        tg_diag d = {0};
        tg_lexer lx;
        tg_value v;
        tg_expr_env env = {par, 2, w, sizeof w, &at};
        tg_lex_init(&lx, srcs[i], strlen(srcs[i]), &d);
        CHECK(!tg_expr_eval(&lx, &env, 1, &v));
        CHECK((w[0] != 0) == want[i]);
        CHECK(!want[i] || (strstr(w, "(it reads d, c)") && at.col == 5));
    }
}

/* x0 = 1 - 2x vanishes on a line across the triangle: refused at build
 * time, wherever the mesh nodes would fall. */
TEST(infinity_refused_before_meshing)
{
    static const char spec[] = "name w\npolygon (0,0) (1,0) (0,1)\npoint (0,0) = E0\n"
                               "point (1,0) = -E0 - E1\npoint (0,1) = E0 + E2\n";
    tg_diag d = {0};
    tg_job *job = tg_job_from_text(spec, strlen(spec), "w", NULL, 0, &d);
    CHECK(!job && strstr(d.msg, "goes through infinity (x0 = 0) at x = 0.5, y = 0.5"));
}

TEST(expr_errors)
{
    int err;
    eval_num("sqrt(-1)", &err);
    CHECK(err);
    eval_num("1/0", &err);
    CHECK(err);
    eval_num("(-8)^(1/3)", &err);
    CHECK(err);
    eval_num("10^400", &err);
    CHECK(err);
}

TEST(spec_defines_override)
{
    tg_define def = {"a=3"};
    tg_spec s;
    tg_diag d = {0};
    const char *src = "name x\nparam a = 1\nparam b = a*2\npolygon (0,0) (1,0) (0,1)\n";
    CHECK(!tg_spec_parse(src, strlen(src), "t", &def, 1, &s, &d));
    CHECK(s.params[0].value == 3 && s.params[1].value == 6 && s.params[0].overridden);
    tg_spec_free(&s);
}

TEST(lattice_polygon_facts)
{
    tg_lpt hex[] = {{0, 0}, {1, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 1}};
    tg_polygon p;
    int bad;
    CHECK(tg_polygon_make(hex, 6, &p, &bad) == TG_POLY_OK);
    CHECK(tg_polygon_vol2(&p) == 6 && tg_polygon_points(&p, NULL) == 7);
    tg_lpt cone[] = {{-1, 0}, {1, 0}, {0, 1}};
    CHECK(tg_polygon_make(cone, 3, &p, &bad) == TG_POLY_OK);
    CHECK(tg_polygon_theta_vol2(&p, 2) == 2 && tg_polygon_theta_vol2(&p, 0) == 1);
    tg_lpt cw[] = {{0, 0}, {0, 1}, {1, 0}};
    CHECK(tg_polygon_make(cw, 3, &p, &bad) == TG_POLY_OK && tg_polygon_vol2(&p) == 1);
    tg_lpt star[] = {{0, 0}, {2, 0}, {1, 1}, {2, 2}, {0, 2}};
    CHECK(tg_polygon_make(star, 5, &p, &bad) == TG_POLY_NOT_CONVEX && bad == 2);
}

TEST(sphere_points_and_normals)
{
    tg_spec sp;
    tg_surface s;
    tg_diag d;
    CHECK(!build(sphere_spec, &sp, &s, &d));
    for (int i = 0; i <= 10; i++) {
        double q[2] = {i / 10.0, i * 0.7}, p[3], n[3];
        CHECK(tg_surface_point(&s, q, p, NULL, NULL));
        CHECK(fabs(p[0] * p[0] + p[1] * p[1] + p[2] * p[2] - 1) < 1e-14);
        if (i > 0 && i < 10) {
            CHECK(tg_surface_normal(&s, q, n));
            CHECK(fabs(fabs(n[0] * p[0] + n[1] * p[1] + n[2] * p[2]) - 1) < 1e-13);
        }
    }
    double pole[2] = {0, 1.0}, n[3], k1, k2, mid[2] = {0.3, 2};
    CHECK(!tg_surface_normal(&s, pole, n)); /* p_phi vanishes at the pole */
    CHECK(tg_surface_normal_limit(&s, pole, 1, n));
    CHECK(fabs(fabs(n[2]) - 1) < 1e-14);
    CHECK(tg_surface_curvatures(&s, mid, &k1, &k2) && fabs(fabs(k1) - 1) < 1e-12 && fabs(k1 - k2) < 1e-12);
    tg_surface_free(&s);
    tg_spec_free(&sp);
}

/* A point y outside the unit sphere at distance delta, and the surface
 * point x of a domain point beside y's own, where y - x is tangent to the
 * sphere at x: the normal part of y - x is 0, the distance is delta. */
TEST(deviation_measures_at_the_foot_point)
{
    tg_spec sp;
    tg_surface s;
    tg_diag d;
    CHECK(!build(sphere_spec, &sp, &s, &d));
    double q2[2] = {0.5, 1.0}, q[2] = {0.5, 1.05}, u2[3], x[3];
    CHECK(tg_surface_point(&s, q2, u2, NULL, NULL) && tg_surface_point(&s, q, x, NULL, NULL));
    double c = u2[0] * x[0] + u2[1] * x[1] + u2[2] * x[2], delta = 1 / c - 1, y[3];
    for (int i = 0; i < 3; i++)
        y[i] = (1 + delta) * u2[i];
    double normal_only = tg_point_deviation(&s, q, 0, y, 1, NULL, NULL, INFINITY, x);
    double stepped = tg_point_deviation(&s, q, 0, y, 1, NULL, NULL, 0, x);
    CHECK(delta > 1e-4 && normal_only < 1e-3 * delta);
    CHECK(fabs(stepped - delta) < 1e-6 * delta);
    tg_surface_free(&s);
    tg_spec_free(&sp);
}

TEST(edges_from_structure)
{
    tg_spec sp;
    tg_surface s;
    tg_diag d;
    CHECK(!build(sphere_spec, &sp, &s, &d));
    CHECK(tg_surface_edge(&s, 0) == TG_EDGE_POINT && tg_surface_edge(&s, 1) == TG_EDGE_POINT);
    CHECK(tg_surface_edge(&s, 0.5) == TG_EDGE_PLAIN);
    tg_surface_free(&s);
    tg_spec_free(&sp);
    CHECK(!build(moebius_spec, &sp, &s, &d));
    CHECK(tg_surface_edge(&s, 0) == TG_EDGE_FOLD && tg_surface_edge(&s, 0.5) == TG_EDGE_PLAIN);
    tg_surface_free(&s);
    tg_spec_free(&sp);
}

TEST(describe_reads_like_the_paper)
{
    tg_spec sp;
    tg_surface s;
    tg_diag d;
    char buf[512];
    CHECK(!build(sphere_spec, &sp, &s, &d));
    tg_surface_describe(&s, buf, sizeof buf);
    CHECK(!strcmp(buf, "P0 B0^2(t) + B1^2(t) (P1c cos φ + P1s sin φ) + P2 B2^2(t)"));
    tg_surface_free(&s);
    tg_spec_free(&sp);
}

TEST(moebius_mesh_topology)
{
    tg_diag d;
    tg_topology t;
    tg_mesh *m = mesh_of(moebius_spec, 4, 16, &t, &d);
    CHECK(m);
    CHECK(t.euler == 0 && !t.orientable && t.boundary_components == 1 && !t.closed);
    /* the core row is glued: 8 vertices, not 16 */
    CHECK(t.vertices == 8 + 4 * 16);
    tg_mesh_free(m);
    CHECK(!mesh_of(moebius_spec, 4, 15, &t, &d) && d.set); /* a fold needs an even count */
}

TEST(sphere_mesh_is_outward)
{
    tg_diag d;
    tg_topology t;
    tg_mesh *m = mesh_of(sphere_spec, 8, 16, &t, &d);
    CHECK(m);
    CHECK(t.euler == 2 && t.oriented && t.closed && t.volume > 0 && t.degenerate_faces == 0);
    CHECK(t.vertices == 2 + 7 * 16);
    for (uint32_t a = 0; a < m->nattrs; a++)
        CHECK(fabs(m->normal[3 * a] * m->normal[3 * a] + m->normal[3 * a + 1] * m->normal[3 * a + 1] +
                   m->normal[3 * a + 2] * m->normal[3 * a + 2] - 1) < 1e-12);
    tg_mesh_free(m);
}

/* The adjacency lists every edge use once, sorted by (lo, hi, face,
 * corner), and its runs are exactly the distinct edges. */
TEST(adjacency_sorted_and_complete)
{
    tg_diag d;
    tg_topology t;
    tg_mesh *m = mesh_of(moebius_spec, 6, 20, &t, &d);
    CHECK(m);
    tg_adjacency *a = tg_adjacency_build(m);
    CHECK(a && a->nuses == 3 * m->nfaces && a->nedges == t.edges);
    for (uint32_t i = 0; i + 1 < a->nuses; i++) {
        const tg_edge_use *u = &a->use[i], *v = &a->use[i + 1];
        int less = u->lo < v->lo || (u->lo == v->lo && (u->hi < v->hi || (u->hi == v->hi &&
                   (u->face < v->face || (u->face == v->face && u->corner < v->corner)))));
        CHECK(less && u->lo < u->hi);
    }
    uint32_t seen = 0;
    for (uint32_t e = 0; e < a->nedges; e++) {
        CHECK(tg_edge_faces(a, e) >= 1 && tg_edge_faces(a, e) <= 2);
        seen += tg_edge_faces(a, e);
    }
    CHECK(seen == a->nuses);
    tg_adjacency_free(a);
    tg_mesh_free(m);
}

/* Every format through a job computes each stage at most once: the shell
 * and limits once for all writers, the edges once for topology and shell;
 * SCAD twice from the mesh on (its fine and coarse levels of detail). */
/* The Moebius job (8 x 32) written in format f into *b, with thickness
 * 0.05 when thick; NULL (d set) when meshing or writing fails. */
static tg_job *moebius_written(tg_format f, int thick, tg_membuf *b, tg_diag *d)
{
    tg_job *job = job_of(moebius_spec, 8, 32, d);
    tg_out o = {tg_membuf_write, b, 0};
    tg_write_options wo = tg_write_defaults();
    wo.has_thickness = thick;
    wo.thickness = 0.05;
    if (job && tg_job_write(job, f, &wo, &o, d)) {
        tg_job_free(job);
        return NULL;
    }
    return job;
}

TEST(job_runs_each_stage_once)
{
    static const tg_format formats[] = {TG_FORMAT_INFO, TG_FORMAT_OBJ, TG_FORMAT_STL,
                                        TG_FORMAT_SCAD, TG_FORMAT_POV, TG_FORMAT_SCENE};
    for (size_t f = 0; f < sizeof formats / sizeof *formats; f++) {
        unsigned long before[TG_STAGE_COUNT], after[TG_STAGE_COUNT];
        tg_stage_counts(before);
        tg_diag d;
        tg_membuf b = {0};
        tg_job *job = moebius_written(formats[f], formats[f] == TG_FORMAT_STL, &b, &d);
        CHECK(job && b.len > 0);
        tg_membuf_free(&b);
        tg_job_free(job);
        tg_stage_counts(after);
        /* scad: the fine and the coarse level, whose mesh may take up to
         * three tries to fit in TG_SCAD_COARSE_FACES; each measured once */
        int scad = formats[f] == TG_FORMAT_SCAD;
        unsigned long meshes = after[TG_STAGE_MESH] - before[TG_STAGE_MESH];
        for (int s = 0; s < TG_STAGE_COUNT; s++)
            CHECK(after[s] - before[s] <= (s == TG_STAGE_THICKNESS && scad ? 2
                                           : s >= TG_STAGE_MESH && s != TG_STAGE_SOLID ? meshes : 1));
        CHECK(scad ? meshes >= 2 && meshes <= 4 : meshes == 1);
    }
}

/* pov with a thickness: the surface and the solid of stl (the shell's
 * faces, each once), inside one guard; a thickness beyond the limit is
 * refused before anything is written. */
TEST(pov_solid_through_the_job)
{
    tg_diag d;
    tg_membuf b = {0};
    tg_job *job = moebius_written(TG_FORMAT_POV, 1, &b, &d);
    CHECK(job);
    if (!job)
        return;
    const tg_shell *sh = tg_job_shell(job, &d);
    CHECK(sh && sh->kind == TG_SHELL_ONESIDED);
    const char *solid = b.data ? strstr(b.data, "#declare Toric_moebius_Solid = mesh2 {") : NULL;
    char count[64];
    snprintf(count, sizeof count, "  face_indices {\n    %u,", sh ? sh->nfaces : 0);
    CHECK(solid && strstr(solid, count) && strstr(solid, "inside_vector"));
    CHECK(strstr(b.data, "#ifndef (Toric_moebius_Inc)") && strstr(b.data, "#version Toric_moebius_Inc;\n#end"));
    tg_membuf_free(&b);
    tg_membuf c = {0};
    tg_out oc = {tg_membuf_write, &c, 0};
    tg_write_options wo = tg_write_defaults();
    wo.has_thickness = 1;
    wo.thickness = 10;
    memset(&d, 0, sizeof d);
    CHECK(tg_job_write(job, TG_FORMAT_POV, &wo, &oc, &d) == -1 && d.set && c.len == 0);
    CHECK(strstr(d.msg, "safe range") != NULL);
    tg_membuf_free(&c);
    tg_job_free(job);
}

TEST(job_refuses_a_second_mesh)
{
    tg_diag d;
    tg_job *job = job_of(sphere_spec, 4, 8, &d);
    CHECK(job);
    tg_mesh_options mo = {.res = {0, 0}};
    CHECK(tg_job_mesh(job, &mo, &d) == -1 && d.set);
    tg_job_free(job);
}

/* An octahedron: no collapse within error 0 (every vertex is a corner),
 * and at any error never below the smallest closed manifold it can
 * reach, with every edge still in two faces. */
/* Random adds and removals, enough to grow the table several times and to
 * shift long probe runs back, against a plain list of the same edges. */
TEST(edge_map_matches_a_list)
{
    enum { N = 5000, V = 300 };
    static uint32_t lo[N], hi[N], face[N];
    size_t n = 0;
    tg_edge_map m;
    CHECK(!tg_edge_map_init(&m, 0));
    uint32_t x = 12345;
    for (int step = 0; step < 60000; step++) {
        x = x * 1103515245u + 12345u;
        uint32_t a = (x >> 8) % V, b = (x >> 20) % V;
        if (a == b)
            continue;
        size_t i = 0;
        while (i < n && !(lo[i] == (a < b ? a : b) && hi[i] == (a < b ? b : a)))
            i++;
        if (((x >> 4) & 3) != 0 && n < N) { /* add, three times in four */
            CHECK(!tg_edge_add(&m, a, b, (uint32_t)step));
            if (i == n) {
                lo[n] = a < b ? a : b, hi[n] = a < b ? b : a, face[n] = (uint32_t)step;
                n++;
            }
        } else {
            tg_edge_remove(&m, b, a);
            if (i < n) {
                n--;
                lo[i] = lo[n], hi[i] = hi[n], face[i] = face[n];
            }
        }
    }
    CHECK(m.n == n && m.cap >= 2 * n);
    for (size_t i = 0; i < n; i++) {
        const tg_edge_rec *r = tg_edge_find(&m, hi[i], lo[i]);
        CHECK(r && r->lo == lo[i] && r->hi == hi[i] && r->f[0] == face[i] && r->err_rel < 0);
    }
    for (uint32_t a = 0; a < V; a++) /* nothing else is found */
        for (uint32_t b = a + 1; b < V; b++) {
            size_t i = 0;
            while (i < n && !(lo[i] == a && hi[i] == b))
                i++;
            CHECK((tg_edge_find(&m, a, b) != NULL) == (i < n));
        }
    CHECK(!tg_edge_add(&m, lo[0], hi[0], 7) && tg_edge_find(&m, lo[0], hi[0])->f[1] == 7);
    tg_edge_map_free(&m);
    CHECK(m.n == 0 && !m.e && !m.slot);
}

TEST(decimate_keeps_a_closed_manifold)
{
    static const double pos[] = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1};
    static const uint32_t oct[] = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4,
                                   2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
    uint32_t tri[24];
    memcpy(tri, oct, sizeof tri);
    CHECK(tg_decimate(pos, 6, tri, 8, 0, NULL) == 8 && !memcmp(tri, oct, sizeof tri));
    uint32_t n = tg_decimate(pos, 6, tri, 8, 100, NULL);
    CHECK(n >= 4 && n <= 8);
    tg_mesh *m = tg_mesh_new(6, 0, n);
    memcpy(m->pos, pos, sizeof pos);
    memcpy(m->tri, tri, 3 * n * sizeof *tri);
    tg_adjacency *a = tg_adjacency_build(m);
    tg_topology t;
    CHECK(a && !tg_topology_compute(m, a, &t) && t.closed && t.manifold_fans && t.oriented &&
          t.euler - (long)t.unused_vertices == 2);
    tg_adjacency_free(a);
    tg_mesh_free(m);
}

/* A face whose vertices are all fixed survives any error bound; with every
 * vertex fixed nothing changes. */
TEST(decimate_leaves_fixed_faces)
{
    static const double pos[] = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1};
    static const uint32_t oct[] = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4,
                                   2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
    uint8_t all[6] = {1, 1, 1, 1, 1, 1}, some[6] = {1, 0, 1, 0, 1, 0};
    uint32_t tri[24];
    memcpy(tri, oct, sizeof tri);
    CHECK(tg_decimate(pos, 6, tri, 8, 100, all) == 8 && !memcmp(tri, oct, sizeof tri));
    uint32_t n = tg_decimate(pos, 6, tri, 8, 100, some), kept = 0;
    CHECK(n >= 4 && n < 8);
    for (uint32_t f = 0; f < n; f++)
        for (int r = 0; r < 3; r++)
            kept += tri[3 * f + r] == 0 && tri[3 * f + (r + 1) % 3] == 2 &&
                    tri[3 * f + (r + 2) % 3] == 4;
    CHECK(kept == 1);
}

TEST(empty_input_every_entry_point)
{
    tg_spec sp;
    tg_diag d;
    tg_polygon p;
    int bad;
    CHECK(parse("", &sp, &d) == -1 && d.set);
    CHECK(tg_spec_parse(NULL, 0, "e", NULL, 0, &sp, &d) == -1);
    CHECK(tg_polygon_make(NULL, 0, &p, &bad) == TG_POLY_TOO_FEW);
    memset(&d, 0, sizeof d);
    CHECK(!tg_job_from_text("", 0, "e", NULL, 0, &d) && d.set);
    memset(&d, 0, sizeof d);
    CHECK(!tg_job_from_file("/nonexistent/e.toric", NULL, 0, &d) && d.set);
    memset(&d, 0, sizeof d);
    CHECK(tg_mesh_build(NULL, NULL, &d) == NULL && d.set);
    tg_mesh empty;
    memset(&empty, 0, sizeof empty);
    tg_adjacency *a = tg_adjacency_build(&empty);
    CHECK(a && a->nuses == 0 && a->nedges == 0);
    tg_topology t;
    CHECK(!tg_topology_compute(&empty, a, &t) && t.vertices == 0 && t.euler == 0 && t.area == 0);
    uint32_t *loops, *starts;
    CHECK(tg_boundary_loops(&empty, a, &loops, &starts) == 0);
    free(loops);
    free(starts);
    tg_shell sh;
    memset(&d, 0, sizeof d);
    CHECK(tg_shell_build(&empty, a, &t, &sh, &d) == -1 && d.set);
    tg_thickness th;
    CHECK(tg_thickness_limits(NULL, &empty, &t, NULL, &th) == -1 && th.kind == TG_SHELL_DISPLAY);
    tg_adjacency_free(a);
    tg_membuf b = {0};
    tg_out o = {tg_membuf_write, &b, 0};
    tg_job *job = job_of(sphere_spec, 2, 2, &d);
    CHECK(job);
    const tg_surface *s = tg_job_surface(job);
    tg_write_options wo = tg_write_defaults();
    CHECK(tg_job_warning(job) == NULL);
    CHECK(!tg_write_obj(&o, s, &empty, 1, &d));
    CHECK(!tg_write_stl_surface(&o, s, &empty, &t, 1, &d));
    memset(&d, 0, sizeof d);
    CHECK(tg_write_pov(&o, s, &empty, &t, &wo, &d) == -1 && d.set);
    tg_solid_options so = {.thickness = 0, .scale = 1};
    memset(&d, 0, sizeof d);
    CHECK(!tg_solid_build(s, &so, NULL, &d) && d.set && strstr(d.msg, "thickness"));
    so = (tg_solid_options){.thickness = 0.1, .scale = NAN};
    memset(&d, 0, sizeof d);
    CHECK(!tg_solid_build(s, &so, NULL, &d) && d.set && strstr(d.msg, "scale"));
    so = (tg_solid_options){.thickness = 1e-9, .scale = 1};
    memset(&d, 0, sizeof d);
    CHECK(!tg_solid_build(s, &so, NULL, &d) && d.set && strstr(d.msg, "too small"));
    CHECK(tg_decimate(NULL, 0, NULL, 0, 1, NULL) == 0);
    tg_edge_map em;
    CHECK(!tg_edge_map_init(&em, 0) && !tg_edge_find(&em, 0, 1));
    tg_edge_remove(&em, 0, 1);
    tg_edge_map_free(&em);
    tg_edge_map_free(&em);
    tg_soup none = {0};
    tg_field nofield = {0};
    CHECK(tg_level_split(&none, &nofield, 1, NULL) == 0 && none.nfaces == 0);
    CHECK(tg_cone_points(&none, &nofield, 1, NULL) == 0 && none.nfaces == 0);
    double at[3] = {0, 0, 0};
    CHECK(!tg_planes_meet(NULL, NULL, 0, at) && !tg_level_planes_meet(&none, NULL, 0, at));
    CHECK(tg_mark_crossings(NULL, NULL, 0, 1, 0, NULL) == 0);
    size_t before = b.len;
    CHECK(!tg_write_stl_offset(&o, s, &empty, 1, &d) && b.len == before + 84);
    wo.thickness = 1;
    before = b.len;     /* the STL header holds zero bytes: search after it */
    CHECK(!tg_write_scad_offset(&o, s, &empty, &wo, &d) &&
          strstr(b.data + before, "module toric_sphere_offset()"));
    tg_membuf_free(&b);
    tg_job_free(job);
    tg_spec_free(&sp);
    tg_mesh_free(NULL);
    tg_adjacency_free(NULL);
    tg_job_free(NULL);
    tg_shell_free(&(tg_shell){0});
    tg_pieces pc;
    memset(&d, 0, sizeof d);
    CHECK(tg_pieces_build(NULL, &empty, &pc, &d) == -1 && d.set && pc.nlevels == 0);
    tg_pieces_free(&pc);
    tg_thickening tk;
    memset(&d, 0, sizeof d);
    CHECK(tg_thickening_compute(NULL, NULL, 0, &tk, &d) == -1 && d.set);
}

/* The crossing squares' frame: their second plane is turned by
 * CROSS_ANGLE from the first about the y axis, and both are rotated by
 * the turn in tilt() so that no plane or crease lies along the grid. */
#define CROSS_ANGLE 1.0

static void tilt(const double p[3], double q[3], int back)
{
    const double a = back ? -0.4 : 0.4, b = back ? -0.3 : 0.3;
    double r[3];
    if (back) {     /* undo about x, then about z */
        r[0] = p[0], r[1] = cos(b) * p[1] - sin(b) * p[2], r[2] = sin(b) * p[1] + cos(b) * p[2];
        q[0] = cos(a) * r[0] - sin(a) * r[1], q[1] = sin(a) * r[0] + cos(a) * r[1], q[2] = r[2];
    } else {        /* about z, then about x */
        r[0] = cos(a) * p[0] - sin(a) * p[1], r[1] = sin(a) * p[0] + cos(a) * p[1], r[2] = p[2];
        q[0] = r[0], q[1] = cos(b) * r[1] - sin(b) * r[2], q[2] = sin(b) * r[1] + cos(b) * r[2];
    }
}

/* Two squares crossing along the y axis, n x n quads each, tilted: the
 * plane z = 0 and the plane turned from it by CROSS_ANGLE, |y| <= 1 and
 * the other coordinate in [-1, 1]. */
static tg_mesh *crossing_squares(uint32_t n)
{
    uint32_t side = (n + 1) * (n + 1);
    tg_mesh *m = tg_mesh_new(2 * side, 0, 4 * n * n);
    if (!m)
        return NULL;
    for (uint32_t sq = 0; sq < 2; sq++)
        for (uint32_t j = 0; j <= n; j++)
            for (uint32_t i = 0; i <= n; i++) {
                double u = 2.0 * i / n - 1, y = 2.0 * j / n - 1, a = sq ? CROSS_ANGLE : 0;
                double p[3] = {u * cos(a), y, u * sin(a)};
                tilt(p, &m->pos[3 * (size_t)(sq * side + j * (n + 1) + i)], 0);
            }
    uint32_t *t = m->tri;
    for (uint32_t sq = 0; sq < 2; sq++)
        for (uint32_t j = 0; j < n; j++)
            for (uint32_t i = 0; i < n; i++) {
                uint32_t a = sq * side + j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
                uint32_t q[6] = {a, b, d, a, d, c};
                memcpy(t, q, sizeof q);
                t += 6;
            }
    return m;
}

/* The distance of p (tilted back) to the two planes, and its coordinates
 * in the first plane's frame. */
static double crossing_distance(const double p[3], double q[3])
{
    tilt(p, q, 1);
    return fmin(fabs(q[2]), fabs(cos(CROSS_ANGLE) * q[2] - sin(CROSS_ANGLE) * q[0]));
}

/* The largest |distance - level| / level over the centroids and edge
 * midpoints of the faces of s away from the squares' ends (|y| < 0.5,
 * within 0.6 of the y axis), by the closed form. */
static double worst_off_level(const tg_soup *s, double level)
{
    double worst = 0;
    for (uint32_t f = 0; f < s->nfaces; f++) {
        const uint32_t *t = &s->tri[3 * (size_t)f];
        for (int k = 0; k < 4; k++) {
            const double *a = &s->pos[3 * (size_t)t[k % 3]], *b = &s->pos[3 * (size_t)t[(k + 1) % 3]],
                         *c = &s->pos[3 * (size_t)t[(k + 2) % 3]];
            double p[3], q[3];
            for (int i = 0; i < 3; i++)
                p[i] = k == 3 ? (a[i] + b[i] + c[i]) / 3 : (a[i] + b[i]) / 2;
            double dist = crossing_distance(p, q);
            if (fabs(q[1]) < 0.5 && hypot(q[0], q[2]) < 0.6)
                worst = fmax(worst, fabs(dist - level) / level);
        }
    }
    return worst;
}

/* Mesh m (taken over), its distance field of spacing cell and the level
 * set distance = level, marched. */
typedef struct {
    tg_mesh *m;
    tg_adjacency *a;
    tg_field f;
    tg_soup s;
} marched_level;

/* 1 when every step worked. */
static int march_level(marched_level *ml, tg_mesh *m, double level, double cell)
{
    tg_diag d = {0};
    memset(ml, 0, sizeof *ml);
    ml->m = m;
    ml->a = m ? tg_adjacency_build(m) : NULL;
    return ml->a &&
           !tg_field_build(&ml->f, m->pos, m->tri, m->nfaces, ml->a, cell, level + 2 * cell, &d) &&
           !tg_march(&ml->f, level, &ml->s, &d);
}

static void marched_level_free(marched_level *ml)
{
    tg_soup_free(&ml->s);   /* zero until marched; tg_march frees on failure */
    tg_field_free(&ml->f);
    tg_adjacency_free(ml->a);
    tg_mesh_free(ml->m);
}

/* Marching bridges the concave creases of two crossing slabs (the valleys
 * between them, where the distances to both planes are the level): with
 * cells of 0.4 of the level, a face's middle stands up to 14 % of the
 * level off it, by the closed form of the distance.  Split onto the
 * creases, within 5 % (a few slivers next to a crease stay as marched). */
TEST(crease_split_follows_two_crossing_planes)
{
    const double level = 0.25, cell = 0.1;
    marched_level ml;
    int ok = march_level(&ml, crossing_squares(8), level, cell);
    double before = ok ? worst_off_level(&ml.s, level) : 0;
    long split = ok ? tg_level_split(&ml.s, &ml.f, level, NULL) : 0;
    double after = ok ? worst_off_level(&ml.s, level) : 1;
    marched_level_free(&ml);
    CHECK(ok && before > 0.1 && split > 0 && after <= 0.05 && after < before / 2);
}

#define PI 3.14159265358979323846

/* A torus of radii R = 1, r = 1/2 about the z axis, n x n/2 quads. */
static tg_mesh *torus_mesh(uint32_t n)
{
    uint32_t nv = n / 2;
    tg_mesh *m = tg_mesh_new(n * nv, 0, 2 * n * nv);
    if (!m)
        return NULL;
    for (uint32_t j = 0; j < nv; j++)
        for (uint32_t i = 0; i < n; i++) {
            double u = 2 * PI * i / n, v = 2 * PI * j / nv, w = 1 + 0.5 * cos(v);
            double *p = &m->pos[3 * (size_t)(j * n + i)];
            p[0] = w * cos(u), p[1] = w * sin(u), p[2] = 0.5 * sin(v);
        }
    uint32_t *t = m->tri;
    for (uint32_t j = 0; j < nv; j++)
        for (uint32_t i = 0; i < n; i++) {
            uint32_t a = j * n + i, b = j * n + (i + 1) % n, c = (j + 1) % nv * n + i,
                     d = (j + 1) % nv * n + (i + 1) % n;
            uint32_t q[6] = {a, b, d, a, d, c};
            memcpy(t, q, sizeof q);
            t += 6;
        }
    return m;
}

/* The nearest vertex of s to x: its distance. */
static double nearest_vertex(const tg_soup *s, const double x[3])
{
    double best = INFINITY;
    for (uint32_t v = 0; v < s->nverts; v++)
        best = fmin(best, hypot(hypot(s->pos[3 * (size_t)v] - x[0], s->pos[3 * (size_t)v + 1] - x[1]),
                                s->pos[3 * (size_t)v + 2] - x[2]));
    return best;
}

/* The points at distance 0.6 from that torus include the two on its axis
 * at z = +-sqrt(1.1^2 - 1), nearest to the whole inner equator: there the
 * level set is a cone, whose tips marching misses by a share of a cell
 * (cells of 0.12).  tg_level_split puts a vertex at each, within 1 % of
 * the level (the closed form; the mesh's own torus is within 1e-3 of the
 * exact one). */
TEST(cone_points_on_a_torus_axis)
{
    const double level = 0.6, cell = 0.12, z = sqrt(1.1 * 1.1 - 1);
    const double up[3] = {0, 0, z}, down[3] = {0, 0, -z};
    marched_level ml;
    int ok = march_level(&ml, torus_mesh(128), level, cell);
    double before = ok ? fmin(nearest_vertex(&ml.s, up), nearest_vertex(&ml.s, down)) : 0;
    long split = ok ? tg_level_split(&ml.s, &ml.f, level, NULL) : 0;
    double after = ok ? fmax(nearest_vertex(&ml.s, up), nearest_vertex(&ml.s, down)) : 1;
    marched_level_free(&ml);
    CHECK(ok && split > 0 && before > 0.02 * level && after <= 0.01 * level);
}

/* The unit sphere thickened is a shell (one part, one cavity) until the
 * cavity fills at h = 2 (its diameter), known to two grid cells. */
TEST(thickened_sphere_fills_at_its_diameter)
{
    tg_diag d = {0};
    tg_job *job = job_of(sphere_spec, 2, 2, &d);
    tg_thickening t;
    CHECK(job && !tg_thickening_compute(tg_job_surface(job), NULL, 0, &t, &d));
    CHECK(t.parts == 1 && t.holes == 0 && t.cavities == 1 && t.shells == 2 && t.euler == 4);
    CHECK(fabs(t.limit - 2) <= 2 * t.cell && t.resolved && t.cell > 0 && t.cell < 0.05);
    CHECK(t.after[0] == 1 && t.after[1] == 0 && t.after[2] == 0 && !strcmp(t.change, "a cavity fills"));
    tg_job_free(job);
}

/* Balls of radius 0.8 + h/2 at the unit sphere's poles meet at its centre
 * at h = 0.4: the union's cavity turns from a ball into a solid ring
 * there.  A level above the sphere's own limit (h = 2) is not swept. */
TEST(thickening_balls_change_a_cavity)
{
    tg_diag d = {0};
    tg_job *job = job_of(sphere_spec, 2, 2, &d);
    const double centre[6] = {0, 0, 1, 0, 0, -1}, reach[2] = {0.8, 0.8}, lo[2] = {0, 2.5},
                 hi[2] = {1.5, 3};
    double first[2] = {-1, -1};
    tg_thickening_balls balls = {centre, 2, 2, reach, lo, hi, first, NULL};
    tg_thickening t;
    CHECK(job && !tg_thickening_compute(tg_job_surface(job), &balls, 0, &t, &d));
    CHECK(fabs(first[0] - 0.4) <= 2 * t.cell && first[1] == 3);
    tg_job_free(job);
}

/* The same balls at the poles of the unit sphere, on a level that ends
 * below that change (h < 0.2), whose smallest ball is then 0.9 at most:
 * a larger ball keeps the topology until the two meet at the centre, at
 * radius 1 whatever h (past it the cavity is a ring), so the largest
 * ball is 1 to within the grid.  The level above the sphere's limit gets
 * no bound. */
TEST(thickening_largest_ball_is_where_balls_meet)
{
    tg_diag d = {0};
    tg_job *job = job_of(sphere_spec, 2, 2, &d);
    const double centre[6] = {0, 0, 1, 0, 0, -1}, reach[2] = {0.8, 0.8}, lo[2] = {0, 2.5},
                 hi[2] = {0.2, 3};
    double first[2] = {-1, -1}, ball_max[2] = {-1, -1};
    tg_thickening_balls balls = {centre, 2, 2, reach, lo, hi, first, ball_max};
    tg_thickening t;
    CHECK(job && !tg_thickening_compute(tg_job_surface(job), &balls, 250000, &t, &d));
    CHECK(first[0] == 0.2 && fabs(ball_max[0] - 1) <= 2 * t.cell);
    CHECK(isinf(ball_max[1]));
    tg_job_free(job);
}

typedef struct {
    uint32_t v[3], piece;
    int odd;        /* the corners' cyclic order against sorted order */
} keyed_face;

static int cmp_keyed_face(const void *pa, const void *pb)
{
    const keyed_face *a = pa, *b = pb;
    return memcmp(a->v, b->v, sizeof a->v);
}

static int cmp_u64(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return (x > y) - (x < y);
}

/* Whether faces tri[lo..hi) use every directed edge once and its reverse
 * once: a closed, oriented surface. */
static int closed_oriented(const uint32_t *tri, uint32_t lo, uint32_t hi)
{
    size_t n = 3 * (size_t)(hi - lo);
    uint64_t *e = malloc(n * sizeof *e), *r = malloc(n * sizeof *r);
    for (uint32_t f = lo; f < hi; f++)
        for (int k = 0; k < 3; k++) {
            uint64_t a = tri[3 * f + k], b = tri[3 * f + (k + 1) % 3];
            e[3 * (f - lo) + k] = a << 32 | b;
            r[3 * (f - lo) + k] = b << 32 | a;
        }
    qsort(e, n, sizeof *e, cmp_u64);
    qsort(r, n, sizeof *r, cmp_u64);
    int ok = !memcmp(e, r, n * sizeof *e);
    for (size_t i = 1; ok && i < n; i++)
        ok = e[i] != e[i - 1];
    free(e);
    free(r);
    return ok;
}

/* The rim edge whose wall holds point j of pc's rim wall points. */
static uint32_t rim_of_point(const tg_pieces *pc, uint32_t j)
{
    uint32_t k = 0;
    while (k + 1 < pc->nrims && pc->rim_first[k + 1] <= j)
        k++;
    return k;
}

/* Whether point p of pc (pieces.h) stands on non-singular vertices of m:
 * a sheet point on its own, a rim wall's point on both ends of its edge. */
static int regular_point(const tg_mesh *m, const tg_pieces *pc, uint32_t p)
{
    uint32_t n = m->nverts, k;
    if (p < 2 * n)
        return !(m->vflags[p % n] & TG_VERT_SINGULAR);
    if (p - 2 * n >= pc->nrimpts)
        return 0;
    k = rim_of_point(pc, p - 2 * n);
    return !(m->vflags[pc->rim[2 * k]] & TG_VERT_SINGULAR) &&
           !(m->vflags[pc->rim[2 * k + 1]] & TG_VERT_SINGULAR);
}

/* Whether every rim edge's wall points are corners of level l's faces as
 * its wall makes them (a fan's one point: 4 corners; a diamond's five: 24,
 * or 4 where its piece takes the fan) or, where the cut took its face, of
 * none; all: never none. */
static int rim_walls(const tg_mesh *m, const tg_pieces *pc, const tg_piece_level *l, int all)
{
    uint32_t *uses = calloc((size_t)pc->nrims + 1, sizeof *uses);
    int ok = 1;
    for (size_t i = 0; i < 3 * (size_t)l->nfaces; i++)
        if (l->tri[i] >= 2 * m->nverts)
            uses[rim_of_point(pc, l->tri[i] - 2 * m->nverts)]++;
    for (uint32_t k = 0; k < pc->nrims; k++) {
        uint32_t want = pc->rim_first[k + 1] - pc->rim_first[k] == 1 ? 4 : 24;
        ok = ok && (uses[k] == want || uses[k] == 4 || (!all && uses[k] == 0));
    }
    free(uses);
    return ok;
}

/* The rim edges whose walls in level l are diamonds: their five points
 * corners of 24 faces (rim_walls). */
static uint32_t rim_diamonds(const tg_mesh *m, const tg_pieces *pc, const tg_piece_level *l)
{
    uint32_t *uses = calloc((size_t)pc->nrims + 1, sizeof *uses), n = 0;
    for (size_t i = 0; i < 3 * (size_t)l->nfaces; i++)
        if (l->tri[i] >= 2 * m->nverts)
            uses[rim_of_point(pc, l->tri[i] - 2 * m->nverts)]++;
    for (uint32_t k = 0; k < pc->nrims; k++)
        n += uses[k] == 24;
    free(uses);
    return n;
}

/* The job of the spec at path meshed to tolerance, its pieces in *pc;
 * NULL (nothing to free) when any stage fails. */
static tg_job *pieces_of(const char *path, double tolerance, tg_pieces *pc)
{
    tg_diag d = {0};
    tg_mesh_options mo = {.tolerance = tolerance};
    tg_job *job = tg_job_from_file(path, NULL, 0, &d);
    if (job && !tg_job_mesh(job, &mo, &d) &&
        !tg_pieces_build(tg_job_surface(job), tg_job_get_mesh(job), pc, &d))
        return job;
    tg_job_free(job);
    return NULL;
}

/* The printable union's pieces (pieces.h) of the cross-cap: every slab a
 * closed oriented surface on non-singular points, the walls two pieces
 * share the same triangles turned opposite ways (so union() removes them),
 * the walls on open rims fans or diamonds around their points, levels of
 * growing cut and limit, balls that reach past their cut; the Moebius
 * strip, without singular points, one level of cut 0, every rim edge's
 * wall made. */
TEST(pieces_are_closed_slabs_with_shared_walls)
{
    tg_pieces pc;
    tg_job *job = pieces_of("scenes/cross_cap.toric", 2e-3, &pc);
    CHECK(job);
    const tg_mesh *m = tg_job_get_mesh(job);
    CHECK(pc.nballs == 2 && pc.nlevels >= 2);
    for (int i = 0; i < pc.nlevels; i++) {
        const tg_piece_level *l = &pc.level[i];
        CHECK(l->limit > 0 && (i == 0 || l->limit > pc.level[i - 1].limit));
        CHECK(l->aim > 0 && l->reach[0] > 0 && l->reach[1] > 0);
        CHECK(i == 0 || (l->reach[0] >= pc.level[i - 1].reach[0] && l->reach[1] >= pc.level[i - 1].reach[1]));
        keyed_face *kf = malloc((size_t)l->nfaces * sizeof *kf);
        for (uint32_t k = 0; k < l->npieces; k++) {
            CHECK(closed_oriented(l->tri, l->first[k], l->first[k + 1]));
            for (uint32_t f = l->first[k]; f < l->first[k + 1]; f++) {
                const uint32_t *t = &l->tri[3 * f];
                uint32_t a = t[0], b = t[1], c = t[2], x;
                CHECK(regular_point(m, &pc, a) && regular_point(m, &pc, b) && regular_point(m, &pc, c));
                int odd = 0;    /* sort the corners, counting swaps */
                if (a > b) x = a, a = b, b = x, odd ^= 1;
                if (b > c) x = b, b = c, c = x, odd ^= 1;
                if (a > b) x = a, a = b, b = x, odd ^= 1;
                kf[f] = (keyed_face){{a, b, c}, k, odd};
            }
        }
        CHECK(rim_walls(m, &pc, l, 0));
        qsort(kf, l->nfaces, sizeof *kf, cmp_keyed_face);
        for (uint32_t f = 0; f + 1 < l->nfaces; f++)
            if (!cmp_keyed_face(&kf[f], &kf[f + 1])) {
                CHECK(kf[f].piece != kf[f + 1].piece && kf[f].odd != kf[f + 1].odd);
                CHECK(f + 2 >= l->nfaces || cmp_keyed_face(&kf[f + 1], &kf[f + 2]));
            }
        free(kf);
    }
    tg_pieces_free(&pc);
    tg_job_free(job);
    tg_diag d = {0};
    job = job_of(moebius_spec, 24, 8, &d);
    CHECK(job && !tg_pieces_build(tg_job_surface(job), tg_job_get_mesh(job), &pc, &d));
    CHECK(pc.nballs == 0 && pc.nlevels == 1 && pc.level[0].npieces >= 1 && pc.nrims > 0);
    for (uint32_t k = 0; k < pc.level[0].npieces; k++)
        CHECK(closed_oriented(pc.level[0].tri, pc.level[0].first[k], pc.level[0].first[k + 1]));
    CHECK(rim_walls(tg_job_get_mesh(job), &pc, &pc.level[0], 1));
    tg_pieces_free(&pc);
    tg_job_free(job);
}

/* The walls on the pentagon patch's open rims (pieces.h): fans, and
 * diamonds where the normals twist fast next to its smooth corner (0,0),
 * every piece still a closed oriented surface. */
TEST(rim_walls_are_fans_and_diamonds)
{
    tg_pieces pc;
    tg_job *job = pieces_of("tests/print/pentagon_patch.toric", 1e-3, &pc);
    CHECK(job);
    const tg_mesh *m = tg_job_get_mesh(job);
    CHECK(pc.nrims > 0 && pc.nrimpts > pc.nrims && pc.rim_first[pc.nrims] == pc.nrimpts);
    for (int i = 0; i < pc.nlevels; i++) {
        const tg_piece_level *l = &pc.level[i];
        for (uint32_t k = 0; k < l->npieces; k++)
            CHECK(closed_oriented(l->tri, l->first[k], l->first[k + 1]));
        CHECK(rim_walls(m, &pc, l, 0) && rim_diamonds(m, &pc, l) > 0);
    }
    tg_pieces_free(&pc);
    tg_job_free(job);
}

/* The cone's adaptive mesh at tolerance 1e-4 of its size, by default and
 * isotropic: the number of its triangles, and their largest distance to the
 * exact cone x^2 + y^2 = (1 - z)^2 (apex (0,0,1), base the unit circle in
 * z = 0, so the box's diagonal is sqrt(9)), at each triangle's barycentric
 * lattice of step 1/6, over that diagonal. */
static uint32_t cone_mesh(int isotropic, double *worst)
{
    tg_diag d = {0};
    tg_mesh_options mo = {.tolerance = 1e-4, .isotropic = isotropic};
    tg_job *job = tg_job_from_file("scenes/cone.toric", NULL, 0, &d);
    if (!job || tg_job_mesh(job, &mo, &d)) {
        tg_job_free(job);
        return 0;
    }
    const tg_mesh *m = tg_job_get_mesh(job);
    *worst = 0;
    for (uint32_t f = 0; f < m->nfaces; f++)
        for (int i = 0; i <= 6; i++)
            for (int j = 0; i + j <= 6; j++) {
                double b[3] = {i / 6.0, j / 6.0, (6 - i - j) / 6.0}, p[3] = {0, 0, 0};
                for (int k = 0; k < 3; k++)
                    for (int c = 0; c < 3; c++)
                        p[c] += b[k] * m->pos[3 * (size_t)m->tri[3 * (size_t)f + k] + c];
                double dist = fabs(hypot(p[0], p[1]) - (1 - p[2])) / sqrt(2);
                *worst = fmax(*worst, dist / 3);
            }
    uint32_t n = m->nfaces;
    tg_job_free(job);
    return n;
}

/* Faces long along the cone's straight rulings and short around it: fewer
 * triangles than an isotropic mesh of the same tolerance, both within it
 * by the cone's own equation. */
TEST(adaptive_faces_follow_the_rulings)
{
    double worst, worst_iso;
    uint32_t n = cone_mesh(0, &worst), n_iso = cone_mesh(1, &worst_iso);
    CHECK(n > 0 && n_iso > 0);
    CHECK(n < 0.7 * n_iso);
    CHECK(worst <= 1e-4 && worst_iso <= 1e-4);
}

/* Exact corner normals point to the same side as their own face, for every
 * catalogue surface: seams, poles, the Moebius core and singular points get
 * the right normal on each corner. */
TEST(catalogue_normals_agree_with_faces)
{
    static const char *const names[] = {
        "plane", "sphere", "cone", "moebius", "cubic_revolution", "cross_cap", "ring_cyclide",
        "horn2_cyclide", "spindle_cyclide", "horn1_cyclide", "horn2_biangle", "horn1_part", "torus",
        "torus_deformed", "pear", "pear_inclined", "bezier_triangle", "bezier_quad", "hexagon_patch",
    };
    for (size_t k = 0; k < sizeof names / sizeof *names; k++) {
        char path[128];
        tg_diag d = {0};
        tg_mesh_options mo = {.res = {24, 48}};
        snprintf(path, sizeof path, "scenes/%s.toric", names[k]);
        tg_job *job = tg_job_from_file(path, NULL, 0, &d);
        CHECK(job && !tg_job_mesh(job, &mo, &d));
        const tg_mesh *m = tg_job_get_mesh(job);
        uint32_t bad = 0, poor = 0;
        for (uint32_t f = 0; f < m->nfaces; f++) {
            const double *a = m->pos + 3 * m->tri[3 * f], *b = m->pos + 3 * m->tri[3 * f + 1],
                         *c = m->pos + 3 * m->tri[3 * f + 2];
            double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
            double fn[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
            double len = sqrt(fn[0] * fn[0] + fn[1] * fn[1] + fn[2] * fn[2]);
            /* next to a singular point (pinch, apex) the normal turns within
             * one face, so only the share of poor corners is bounded there */
            int near_singular = 0;
            for (int j = 0; j < 3; j++)
                near_singular |= m->vflags[m->tri[3 * f + j]] & TG_VERT_SINGULAR;
            for (int j = 0; j < 3; j++) {
                const double *n = m->normal + 3 * m->tri_attr[3 * f + j];
                double dot = (n[0] * fn[0] + n[1] * fn[1] + n[2] * fn[2]) / len;
                bad += !(dot > 0) && !near_singular;
                poor += !(dot > 0.9);
            }
        }
        if (bad || poor > m->nfaces * 3 / 100)
            printf("  %s: %u corners against their face, %u poor\n", names[k], bad, poor);
        CHECK(bad == 0 && poor <= m->nfaces * 3 / 100);
        tg_job_free(job);
    }
}

static char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    char *buf = f ? malloc(1 << 16) : NULL;
    *len = buf ? fread(buf, 1, (1 << 16) - 64, f) : 0;
    if (f)
        fclose(f);
    return buf;
}

/* Mutated specs (deterministic: a fixed linear congruential sequence) are
 * rejected with a positioned message or accepted and meshed; under the
 * sanitizers any crash, leak or undefined behaviour fails the run. */
TEST(mutated_specs_never_crash)
{
    static const char *const names[] = {"sphere", "moebius", "ring_cyclide", "pear_inclined",
                                        "hexagon_patch", "cross_cap", "horn1_cyclide"};
    static const char *const snippets[] = {"(", ")", ",", "-", "^", "/0", "1e308", "pi", "E0",
                                           "\n", "#", "\"", "sqrt(", "(y, x)", "24", ":z", ".", "all"};
    uint32_t rng = 12345;
    for (size_t k = 0; k < sizeof names / sizeof *names; k++) {
        char path[128];
        size_t len;
        snprintf(path, sizeof path, "scenes/%s.toric", names[k]);
        char *orig = slurp(path, &len);
        CHECK(orig && len > 0);
        for (int it = 0; it < 60; it++) {
            char buf[1 << 16];
            size_t n = len;
            memcpy(buf, orig, len);
            for (int e = 0; e < 3; e++) {
                rng = rng * 1103515245u + 12345u;
                size_t pos = (rng >> 8) % (n + 1);
                const char *ins = snippets[(rng >> 4) % (sizeof snippets / sizeof *snippets)];
                size_t il = strlen(ins);
                if (rng & 1) { /* insert */
                    memmove(buf + pos + il, buf + pos, n - pos);
                    memcpy(buf + pos, ins, il);
                    n += il;
                } else if (pos < n) { /* delete a few bytes */
                    size_t del = 1 + (rng >> 20) % 4;
                    if (del > n - pos)
                        del = n - pos;
                    memmove(buf + pos, buf + pos + del, n - pos - del);
                    n -= del;
                }
            }
            tg_diag d = {0};
            tg_mesh_options mo = {.res = {6, 6}};
            tg_job *job = tg_job_from_text(buf, n, "m.toric", NULL, 0, &d);
            if (!job) {
                CHECK(d.set && strstr(d.msg, "m.toric"));
                continue;
            }
            if (tg_job_mesh(job, &mo, &d) == 0) {
                tg_membuf b = {0};
                tg_out o = {tg_membuf_write, &b, 0};
                tg_write_options wo = tg_write_defaults();
                tg_job_write(job, TG_FORMAT_INFO, &wo, &o, &d);
                tg_membuf_free(&b);
            }
            tg_job_free(job);
        }
        free(orig);
    }
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

int main(int argc, char **argv)
{
    static const struct {
        const char *name;
        void (*fn)(void);
    } tests[] = {
#define T(x) {#x, x}
        T(fmt_double_round_trips), T(membuf_collects_output), T(lexer_positions),
        T(expr_precedence), T(expr_points), T(expr_cancellation_warns), T(expr_errors),
        T(infinity_refused_before_meshing), T(spec_defines_override),
        T(lattice_polygon_facts), T(sphere_points_and_normals), T(deviation_measures_at_the_foot_point),
        T(edges_from_structure),
        T(describe_reads_like_the_paper), T(moebius_mesh_topology), T(sphere_mesh_is_outward),
        T(adjacency_sorted_and_complete), T(job_runs_each_stage_once),
        T(job_refuses_a_second_mesh), T(pov_solid_through_the_job),
        T(empty_input_every_entry_point), T(decimate_keeps_a_closed_manifold), T(edge_map_matches_a_list), T(decimate_leaves_fixed_faces),
        T(pieces_are_closed_slabs_with_shared_walls), T(rim_walls_are_fans_and_diamonds),
        T(thickened_sphere_fills_at_its_diameter), T(thickening_balls_change_a_cavity),
        T(thickening_largest_ball_is_where_balls_meet),
        T(crease_split_follows_two_crossing_planes),
        T(cone_points_on_a_torus_axis),
        T(adaptive_faces_follow_the_rulings), T(catalogue_normals_agree_with_faces),
        T(mutated_specs_never_crash),
    };
    const char *pattern = argc > 1 ? argv[1] : "";
    for (size_t i = 0; i < sizeof tests / sizeof *tests; i++) {
        if (!strstr(tests[i].name, pattern))
            continue;
        int before = failures;
        current = tests[i].name;
        double t0 = now();
        tests[i].fn();
        if (failures == before)
            printf("ok %s %.3fs\n", tests[i].name, now() - t0);
    }
    printf("unit: done\n");
    return failures != 0;
}
